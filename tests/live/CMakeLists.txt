# sfae serve end to end: a running server, the example client, garbage at it (Debian's
# /usr/bin/python3 with python3-websockets, which scripts/setup.sh installs; without the module
# the test fails, it is not skipped).
find_program(SFAE_LIVE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME live.serve
  COMMAND ${SFAE_WITH_DISPLAY} ${SFAE_LIVE_PYTHON} -B -m unittest -v test_serve
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(live.serve PROPERTIES ENVIRONMENT "SFAE_EXE=$<TARGET_FILE:sfae>"
  LABELS live TIMEOUT 300)
