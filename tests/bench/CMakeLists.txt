# Benchmarks (Google Benchmark): built with the project, run by scripts/bench.sh, which prints the
# README's performance table. ctest's bench_smoke runs each once, briefly, so they cannot rot; no
# test asserts a time.
find_package(benchmark REQUIRED)

add_library(sfae_bench_common STATIC bench_common.cpp bench_subdivide.cpp)
target_link_libraries(sfae_bench_common PUBLIC sfae_core SFAE::Filters ${VTK_LIBRARIES})
target_include_directories(sfae_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sfae_bench_common PRIVATE
  SFAE_STREAMS_DIR="${CMAKE_SOURCE_DIR}/tests/data/streams")

# The filter benchmarks read the calibration loaders: private headers of SFAE::Filters, on its
# build-tree include path.
foreach(name deform frame scale speech)
  add_executable(sfae_bench_${name} bench_${name}.cpp bench_main.cpp)
  target_link_libraries(sfae_bench_${name} PRIVATE sfae_bench_common benchmark::benchmark)
  vtk_module_autoinit(TARGETS sfae_bench_${name} MODULES ${VTK_LIBRARIES})
endforeach()

add_executable(sfae_bench_interactive bench_interactive.cpp)
target_link_libraries(sfae_bench_interactive PRIVATE sfae_bench_common SFAE::Widgets)
vtk_module_autoinit(TARGETS sfae_bench_interactive MODULES ${VTK_LIBRARIES})

add_executable(sfae_bench_batch bench_batch.cpp)
target_link_libraries(sfae_bench_batch PRIVATE sfae_bench_common)
add_dependencies(sfae_bench_batch sfae)

if(SFAE_BUILD_TESTS)
  find_program(XVFB_RUN xvfb-run REQUIRED)
  add_test(NAME bench_smoke
    COMMAND ${SFAE_WITH_DISPLAY}
      ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.sh $<TARGET_FILE_DIR:sfae_bench_deform>
      $<TARGET_FILE:sfae> ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 600 LABELS bench)
endif()
