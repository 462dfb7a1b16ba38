# Python-side tests: Debian's /usr/bin/python3 (the one python3-vtk9 is built for) imports the
# sfae package from the build tree. Each test_*.py file is one ctest test, labelled python.
find_program(SFAE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(sfae_python_env
  "PYTHONPATH=${SFAE_PYTHON_SITE_DIR}"
  "LD_LIBRARY_PATH=${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
  "SFAE_TEST_DATA=${CMAKE_SOURCE_DIR}/tests/data"
  "SFAE_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "SFAE_EXE=$<TARGET_FILE:sfae>"
  "SFAE_BINARY_DIR=${CMAKE_BINARY_DIR}"
  "VTK_SMP_MAX_THREADS=1")
file(GLOB sfae_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(t IN LISTS sfae_python_tests)
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python.${name} COMMAND ${SFAE_SYSTEM_PYTHON} -m unittest -v ${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${sfae_python_env}"
    LABELS python TIMEOUT 300)
endforeach()

# The example script, run as a user would (it renders, so under Xvfb).
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME python.example_pipeline
  COMMAND ${SFAE_WITH_DISPLAY} ${SFAE_SYSTEM_PYTHON}
    ${CMAKE_SOURCE_DIR}/examples/python/sfae_pipeline.py
    --fap ${CMAKE_SOURCE_DIR}/examples/fap/smile.fap
    --out ${CMAKE_CURRENT_BINARY_DIR}/example_pipeline --every 5)
set_tests_properties(python.example_pipeline PROPERTIES ENVIRONMENT "${sfae_python_env}"
  LABELS "python;gui" TIMEOUT 300)
