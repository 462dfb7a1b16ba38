# libFuzzer targets (configure with -DSFAE_BUILD_FUZZERS=ON and clang; scripts/fuzz.sh runs them).
# Seed corpora live in corpus/<target>/ (made from the test fixtures and data/ files), libFuzzer
# dictionaries in dict/.
function(sfae_add_fuzzer name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE sfae_core ${ARGN})
endfunction()

sfae_add_fuzzer(fuzz_fap_reader fuzz_fap_reader.cpp)

# The JSON layer under every data file, against nlohmann's SAX events as a reference.
sfae_add_fuzzer(fuzz_json_parse fuzz_json_parse.cpp nlohmann_json::nlohmann_json)

foreach(format face influence rigid visemes expressions furrows wrinkles auxiliary lattice arkit
    oculus_visemes phonemes speech)
  sfae_add_fuzzer(fuzz_${format}_json fuzz_data_file.cpp SFAE::Filters nlohmann_json::nlohmann_json)
  target_compile_definitions(fuzz_${format}_json PRIVATE SFAE_FUZZ_FORMAT="${format}")
endforeach()

# The face builder, from a face.json that loads (the loader alone is fuzz_face_json).
sfae_add_fuzzer(fuzz_face_build fuzz_face_build.cpp SFAE::Filters)

# The project's own readers of loaded heads: OBJ and the feature-point file.
sfae_add_fuzzer(fuzz_obj_reader fuzz_obj_reader.cpp SFAE::Filters ${VTK_LIBRARIES})
sfae_add_fuzzer(fuzz_feature_points_json fuzz_feature_points_json.cpp SFAE::Filters)
# Face trackers' CSV (OpenFace 2, Live Link Face), and the Live Link CSV written back.
sfae_add_fuzzer(fuzz_capture_csv fuzz_capture_csv.cpp SFAE::Filters)
# Other tools' phoneme timings, one target per format (the file's extension picks the reader).
function(sfae_add_timing_fuzzer name extension)
  sfae_add_fuzzer(${name} fuzz_timing_file.cpp SFAE::Filters)
  target_compile_definitions(${name} PRIVATE SFAE_FUZZ_EXTENSION="${extension}")
endfunction()
sfae_add_timing_fuzzer(fuzz_mbrola_pho .pho)
sfae_add_timing_fuzzer(fuzz_rhubarb_json .json)
sfae_add_timing_fuzzer(fuzz_rhubarb_tsv .tsv)
sfae_add_timing_fuzzer(fuzz_phoneme_list .phonemes)
# WAV audio (what sfae render muxes and the viewer plays), and what writeWav writes back.
sfae_add_fuzzer(fuzz_wav fuzz_wav.cpp SFAE::Filters)

foreach(ext vtp vtk)
  sfae_add_fuzzer(fuzz_model_${ext} fuzz_model_file.cpp SFAE::Filters ${VTK_LIBRARIES})
  target_compile_definitions(fuzz_model_${ext} PRIVATE SFAE_FUZZ_EXTENSION=".${ext}")
  vtk_module_autoinit(TARGETS fuzz_model_${ext} MODULES ${VTK_LIBRARIES})
endforeach()

# A user's head mesh (.ply, .vtk, .vtp) with a feature-point file: the bring-your-own-head loader.
sfae_add_fuzzer(fuzz_head_mesh fuzz_head_mesh.cpp SFAE::Filters ${VTK_LIBRARIES})
target_compile_definitions(fuzz_head_mesh PRIVATE
  SFAE_FUZZ_HEAD_FP="${CMAKE_CURRENT_SOURCE_DIR}/head.fp.json")
vtk_module_autoinit(TARGETS fuzz_head_mesh MODULES ${VTK_LIBRARIES})

# The live protocol's messages (sfae serve): whatever a client sends.
sfae_add_fuzzer(fuzz_live_message fuzz_live_message.cpp SFAE::Filters)
