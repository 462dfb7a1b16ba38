# sfae serve end to end: a running server, the example client, garbage at it (Debian's
# /usr/bin/python3 with python3-websockets, which scripts/setup.sh installs; without the module
# the test fails, it is not skipped).
find_program(SFAE_LIVE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME live.serve
  COMMAND ${SFAE_WITH_DISPLAY} ${SFAE_LIVE_PYTHON} -B -m unittest -v test_serve
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# Sanitized, the renderer draws slower than 25 frames a second: the test then asks for a picture
# of the newest frame after each look, not one of every frame.
set(sfae_live_env "SFAE_EXE=$<TARGET_FILE:sfae>")
if(SFAE_SANITIZE)
  list(APPEND sfae_live_env "SFAE_SANITIZED=1")
endif()
set_tests_properties(live.serve PROPERTIES ENVIRONMENT "${sfae_live_env}"
  LABELS live TIMEOUT 300)
