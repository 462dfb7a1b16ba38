find_package(GTest REQUIRED)
# Rendering tests run through this wrapper: the suite's shared Xvfb when DISPLAY is set, else
# a private one (xvfb-run).
set(SFAE_WITH_DISPLAY ${CMAKE_CURRENT_SOURCE_DIR}/with-display.sh CACHE INTERNAL "")
include(GoogleTest)

# Unit tests: every tests/unit/test_*.cpp goes into one GoogleTest binary. Tests that run the
# sfae executable find it through SFAE_EXE; fixtures through SFAE_TEST_DATA.
file(GLOB sfae_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(sfae_unit_tests ${sfae_unit_sources})
target_link_libraries(sfae_unit_tests PRIVATE sfae_core SFAE::Filters SFAE::Widgets GTest::gtest_main
  nlohmann_json::nlohmann_json glm::glm ${VTK_LIBRARIES})
target_compile_definitions(sfae_unit_tests PRIVATE
  SFAE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SFAE_EXE="$<TARGET_FILE:sfae>"
  SFAE_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS sfae_unit_tests MODULES ${VTK_LIBRARIES})
add_dependencies(sfae_unit_tests sfae)
gtest_discover_tests(sfae_unit_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

# Soak and extreme-value tests (tests/reliability), with a longer time limit.
add_subdirectory(reliability)

# The data files against their JSON Schemas (tests/schema).
add_subdirectory(schema)
add_subdirectory(live)

# Rendering tests (tests/gui/test_*.cpp) need an X server: they run under xvfb-run.
file(GLOB sfae_gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
if(sfae_gui_sources)
  find_program(XVFB_RUN xvfb-run REQUIRED)
  add_executable(sfae_gui_tests ${sfae_gui_sources})
  target_link_libraries(sfae_gui_tests PRIVATE sfae_core SFAE::Filters GTest::gtest_main
    nlohmann_json::nlohmann_json glm::glm ${VTK_LIBRARIES})
  target_compile_definitions(sfae_gui_tests PRIVATE
    SFAE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SFAE_EXE="$<TARGET_FILE:sfae>"
    SFAE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  vtk_module_autoinit(TARGETS sfae_gui_tests MODULES ${VTK_LIBRARIES})
  add_dependencies(sfae_gui_tests sfae)
  # One process per test: a test's windows, X state and timing stay its own. (All of them also
  # pass in one process since the viewer has its own event loop, sfaeViewerInteractor.h.)
  set_target_properties(sfae_gui_tests PROPERTIES CROSSCOMPILING_EMULATOR
    "${SFAE_WITH_DISPLAY}")
  gtest_discover_tests(sfae_gui_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300 LABELS gui)
endif()
if(TARGET sfae_gui_tests)
  # X11: the `sfae view` tests send real X events to the viewer's window.
  find_package(X11 REQUIRED)
  target_link_libraries(sfae_gui_tests PRIVATE SFAE::Widgets PkgConfig::OIIO X11::X11)
endif()

# cmake --install gives a downstream project find_package(SFAE): tests/install/check_install.sh.
add_test(NAME install.find_package_downstream
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/install-check)
# The downstream project is built with this build's compilers (and, in the sanitizer build, its
# sanitizers), as a user links the libraries they installed.
set(sfae_downstream_env "SFAE_DOWNSTREAM_CC=${CMAKE_C_COMPILER}" "SFAE_DOWNSTREAM_CXX=${CMAKE_CXX_COMPILER}")
if(SFAE_SANITIZE)
  list(APPEND sfae_downstream_env "SFAE_DOWNSTREAM_FLAGS=-fsanitize=address,undefined")
endif()
set_tests_properties(install.find_package_downstream PROPERTIES TIMEOUT 600
  ENVIRONMENT "${sfae_downstream_env}")

# The README and the documents beside it: every relative link and picture resolves.
add_test(NAME docs.links_resolve
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.py ${CMAKE_SOURCE_DIR})
