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
# The face-control standards: one morph target per shape, named as the standard names it.
foreach(morphs arkit facs visemes)
  add_test(NAME gltf.export_${morphs}
    COMMAND $<TARGET_FILE:sfae> export --gltf ${gltf_dir}/face_${morphs}.glb --morphs ${morphs})
endforeach()
add_test(NAME gltf.export_arkit_talk
  COMMAND $<TARGET_FILE:sfae> export --gltf ${gltf_dir}/talk_arkit.glb --morphs arkit
    --fap ${CMAKE_SOURCE_DIR}/examples/fap/talk.fap)
set_tests_properties(gltf.export_arkit gltf.export_facs gltf.export_visemes
  gltf.export_arkit_talk PROPERTIES FIXTURES_SETUP sfae_gltf_files LABELS gltf TIMEOUT 300)
set_tests_properties(gltf.export_static gltf.export_talk gltf.export_look_around PROPERTIES
  FIXTURES_SETUP sfae_gltf_files LABELS gltf TIMEOUT 300)

# The Khronos validator, where scripts/setup.sh could install it (needs node and npm).
find_program(SFAE_NODE node)
set(sfae_validator ${CMAKE_SOURCE_DIR}/.tools/gltf-validator/node_modules)
if(SFAE_NODE AND EXISTS ${sfae_validator}/gltf-validator/package.json)
  add_test(NAME gltf.validate
    COMMAND ${SFAE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.js
      ${gltf_dir}/face.glb ${gltf_dir}/talk.gltf ${gltf_dir}/look_around.glb
      ${gltf_dir}/face_arkit.glb ${gltf_dir}/face_facs.glb ${gltf_dir}/face_visemes.glb
      ${gltf_dir}/talk_arkit.glb)
  set_tests_properties(gltf.validate PROPERTIES ENVIRONMENT "NODE_PATH=${sfae_validator}"
    FIXTURES_REQUIRED sfae_gltf_files LABELS gltf TIMEOUT 120)
else()
  message(STATUS "gltf-validator not installed (scripts/setup.sh needs npm): gltf.validate skipped")
endif()

# A real consumer: three.js in Debian's headless Chromium sets shapes and plays a frame
# (tests/web/test_morphs_in_browser.py; scripts/setup.sh installs chromium and three.js).
add_test(NAME gltf.browser_morphs
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/web/test_morphs_in_browser.py
    $<TARGET_FILE:sfae> ${CMAKE_SOURCE_DIR} ${gltf_dir}/browser)
set_tests_properties(gltf.browser_morphs PROPERTIES LABELS gltf TIMEOUT 600
  SKIP_RETURN_CODE 77)
