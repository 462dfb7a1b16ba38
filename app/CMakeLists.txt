# The sfae executable: main.cpp plus one file per subcommand (cmd_*.cpp), each registering itself.
file(GLOB sfae_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sfae ${sfae_app_sources})
target_link_libraries(sfae PRIVATE sfae_core SFAE::Filters SFAE::Widgets CLI11::CLI11 nlohmann_json::nlohmann_json
  PkgConfig::OIIO glm::glm ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS sfae MODULES ${VTK_LIBRARIES})
