cmake_minimum_required(VERSION 3.16)
# C must be enabled: VTK's InteractionStyle/Widgets drag in VTK::mpi, which needs MPI::MPI_C.
project(SFAE VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})

option(SFAE_BUILD_TESTS "Build the test suite" ON)
option(SFAE_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SFAE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SFAE_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
if(SFAE_SANITIZE)
  # -fno-sanitize-recover: an undefined-behaviour report ends the process, so a test that hits one
  # fails instead of printing a line nobody reads.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
if(SFAE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SFAE_BUILD_FUZZERS needs clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # Coverage instrumentation for everything the fuzz targets reach; the targets themselves link
  # libFuzzer's main (tests/fuzz/CMakeLists.txt). Other binaries of this build run normally.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms CommonSystem
  CommonComputationalGeometry FiltersCore FiltersGeneral FiltersSources FiltersModeling
  IOLegacy IOXML IOPLY IOImage IOGeometry
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle InteractionWidgets RenderingLabel RenderingUI TestingRendering)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# find_package(OpenImageIO) is broken on Debian 12; the pkg-config file works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(PNG REQUIRED)

# Where the calibration and model parameters live. The binaries look here unless
# SFAE_DATA_DIR is set in the environment or --data is given.
set(SFAE_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# MPEG-4 core: plain C++ (no VTK), the single source of the standard's tables.
add_subdirectory(filters/core)

# The VTK modules: SFAE::Filters (filters/) and SFAE::Widgets (widgets/).
vtk_module_find_modules(sfae_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES ${sfae_module_files}
  REQUEST_MODULES SFAE::Filters SFAE::Widgets
  PROVIDES_MODULES sfae_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${sfae_modules}
  INSTALL_EXPORT SFAEModules
  HEADERS_DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sfae
  CMAKE_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sfae
  VERSION ${PROJECT_VERSION}
  SOVERSION 0)

# find_package(SFAE) from an installed tree (filters/SFAEConfig.cmake.in says what it gives).
include(CMakePackageConfigHelpers)
set(SFAE_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/sfae/data)
configure_package_config_file(filters/SFAEConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/SFAEConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sfae
  PATH_VARS SFAE_INSTALL_DATA_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SFAEConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/SFAEConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/SFAEConfigVersion.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sfae)
install(DIRECTORY data/ DESTINATION ${SFAE_INSTALL_DATA_DIR})

add_subdirectory(app)

if(SFAE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SFAE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# tinygltf (Debian's libtinygltf-dev, a shared library) writes the .glb files of sfae export --gltf
# (filters/io/sfaeGltf*.cpp link it); the unit tests read them back with its loader.
find_package(TinyGLTF REQUIRED)
if(SFAE_BUILD_TESTS)
  target_link_libraries(sfae_unit_tests PRIVATE TinyGLTF::TinyGLTF)
  add_subdirectory(tests/gltf)
  add_subdirectory(tests/judge)
endif()
option(SFAE_WRAP_PYTHON "Wrap the VTK modules for Python (the sfae package)" ON)
if(SFAE_WRAP_PYTHON)
  # here, not in python/: the Python3::Module target VTK::Python links must be visible where
  # VTK's imported targets live
  set(sfae_vtk_libraries ${VTK_LIBRARIES})
  find_package(VTK REQUIRED COMPONENTS Python WrappingPythonCore)
  # find_package resets VTK_LIBRARIES to the components just asked for; later targets need all.
  set(VTK_LIBRARIES ${sfae_vtk_libraries})
  add_subdirectory(python)
  if(SFAE_BUILD_TESTS)
    add_subdirectory(tests/python)
  endif()
endif()
if(SFAE_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
