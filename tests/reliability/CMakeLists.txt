# Long-running reliability tests in their own binary, so they get their own time limit: the
# 100,000-frame soak takes about two minutes in a Release build (SFAE_SOAK_FRAMES lowers it for
# the sanitizer build, where each frame costs several times as much).
add_executable(sfae_soak_tests test_soak.cpp)
target_link_libraries(sfae_soak_tests PRIVATE sfae_core SFAE::Filters GTest::gtest_main
  ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS sfae_soak_tests MODULES ${VTK_LIBRARIES})
gtest_discover_tests(sfae_soak_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS soak)
