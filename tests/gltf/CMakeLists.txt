# glTF export through the command line: files the validator checks (the unit tests in
# tests/unit/test_gltf_export.cpp check the content numerically).
set(gltf_dir ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME gltf.export_static
  COMMAND $<TARGET_FILE:sfae> export --gltf ${gltf_dir}/face.glb)
add_test(NAME gltf.export_talk
  COMMAND $<TARGET_FILE:sfae> export --gltf ${gltf_dir}/talk.gltf
    --fap ${CMAKE_SOURCE_DIR}/examples/fap/talk.fap)
add_test(NAME gltf.export_look_around
  COMMAND $<TARGET_FILE:sfae> export --gltf ${gltf_dir}/look_around.glb
    --fap ${CMAKE_SOURCE_DIR}/examples/fap/look_around.fap)
set_tests_properties(gltf.export_static gltf.export_talk gltf.export_look_around PROPERTIES
  FIXTURES_SETUP sfae_gltf_files LABELS gltf TIMEOUT 300)

# The Khronos validator, where scripts/setup.sh could install it (needs node and npm).
find_program(SFAE_NODE node)
set(sfae_validator ${CMAKE_SOURCE_DIR}/.tools/gltf-validator/node_modules)
if(SFAE_NODE AND EXISTS ${sfae_validator}/gltf-validator/package.json)
  add_test(NAME gltf.validate
    COMMAND ${SFAE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js
      ${gltf_dir}/face.glb ${gltf_dir}/talk.gltf ${gltf_dir}/look_around.glb)
  set_tests_properties(gltf.validate PROPERTIES ENVIRONMENT "NODE_PATH=${sfae_validator}"
    FIXTURES_REQUIRED sfae_gltf_files LABELS gltf TIMEOUT 120)
else()
  message(STATUS "gltf-validator not installed (scripts/setup.sh needs npm): gltf.validate skipped")
endif()
