# The sfae executable: main.cpp plus one file per subcommand (cmd_*.cpp), each registering itself.
file(GLOB sfae_app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sfae ${sfae_app_sources})
target_link_libraries(sfae PRIVATE sfae_core SFAE::Filters SFAE::Widgets CLI11::CLI11 nlohmann_json::nlohmann_json
  PNG::PNG glm::glm ${VTK_LIBRARIES} ${CMAKE_DL_LIBS})
# TIFF and EXR go through a plugin that sfae loads when asked for (oiio/sfaeOiioEncoder.h).
add_subdirectory(oiio)
add_dependencies(sfae sfae_oiio)
file(RELATIVE_PATH sfae_oiio_dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/.. ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
target_compile_definitions(sfae PRIVATE SFAE_OIIO_PLUGIN_DIR="${sfae_oiio_dir}")
vtk_module_autoinit(TARGETS sfae MODULES ${VTK_LIBRARIES})
