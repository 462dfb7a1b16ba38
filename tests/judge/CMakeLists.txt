# Faces that read: front renders judged by an expression recogniser nobody here wrote
# (@vladmandic/face-api's detector and FER model, installed by scripts/setup.sh into
# .tools/face-api). The ICT-FaceKit head of ../shared/reference joins when it is there (CI has it).
find_program(SFAE_NODE node)
set(sfae_face_api ${CMAKE_SOURCE_DIR}/.tools/face-api/node_modules)
set(sfae_ict_mesh ${CMAKE_SOURCE_DIR}/../shared/reference/ict-head/generic_neutral_mesh.obj)
set(sfae_judge_heads "")
if(EXISTS ${sfae_ict_mesh})
  set(sfae_judge_heads ${sfae_ict_mesh} ${CMAKE_SOURCE_DIR}/examples/models/ict-head.fp.json)
endif()
if(SFAE_NODE AND EXISTS ${sfae_face_api}/@vladmandic/face-api/package.json)
  add_test(NAME judge.expressions_read
    COMMAND ${SFAE_WITH_DISPLAY} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/expressions_read.py
      $<TARGET_FILE:sfae> ${SFAE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/judge_expressions.js
      ${CMAKE_CURRENT_BINARY_DIR}/renders ${sfae_judge_heads})
  set_tests_properties(judge.expressions_read PROPERTIES ENVIRONMENT "NODE_PATH=${sfae_face_api}"
    LABELS "gui;judge" TIMEOUT 600)
else()
  message(STATUS "face-api not installed (scripts/setup.sh needs npm): judge.expressions_read skipped")
endif()
