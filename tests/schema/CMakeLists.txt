# The JSON Schemas of the data files (data/*.schema.json): every shipped data file and example
# feature-point file validates, a known-bad fixture (bad/) does not. Debian's /usr/bin/python3 with
# python3-jsonschema (scripts/setup.sh installs it); without the module the test fails, it is not
# skipped.
find_program(SFAE_SCHEMA_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME schema.data_files
  COMMAND ${SFAE_SCHEMA_PYTHON} -B -m unittest -v test_data_schemas
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(schema.data_files PROPERTIES ENVIRONMENT "SFAE_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  LABELS schema TIMEOUT 120)
