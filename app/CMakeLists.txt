# The sfae executable: main.cpp plus one file per subcommand (cmd_*.cpp), each registering itself.
add_executable(sfae
  main.cpp
  cmd_check.cpp
  cmd_convert.cpp
  cmd_export.cpp
  cmd_info.cpp
  cmd_render.cpp
  cmd_serve.cpp
  cmd_speak.cpp
  cmd_view.cpp
  info_model.cpp
  sfaeAudioOption.cpp
  sfaeEffectSwitches.cpp
  sfaeFrameOptions.cpp
  sfaeFrameWriter.cpp
  sfaeGltfExport.cpp
  sfaeImageOutput.cpp
  sfaeInterrupt.cpp
  sfaeLiveRenderer.cpp
  sfaeLiveServer.cpp
  sfaeLiveSession.cpp
  sfaeLookOptions.cpp
  sfaeModelOption.cpp
  sfaeOffscreenRenderer.cpp
  sfaePngEncoder.cpp
  sfaeProgress.cpp
  sfaeSpeechOptions.cpp
  sfaeVideoEncoder.cpp)
target_link_libraries(sfae PRIVATE sfae_core SFAE::Filters SFAE::Widgets CLI11::CLI11 nlohmann_json::nlohmann_json
  PNG::PNG glm::glm ${VTK_LIBRARIES} ${CMAKE_DL_LIBS})
# sfae serve's WebSocket server: Boost.Beast over Asio (Debian's libboost-dev, header-only).
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(sfae PRIVATE Boost::headers Threads::Threads)
# TIFF and EXR go through a plugin that sfae loads when asked for (oiio/sfaeOiioEncoder.h).
add_subdirectory(oiio)
add_dependencies(sfae sfae_oiio)
file(RELATIVE_PATH sfae_oiio_dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/.. ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
target_compile_definitions(sfae PRIVATE SFAE_OIIO_PLUGIN_DIR="${sfae_oiio_dir}")
vtk_module_autoinit(TARGETS sfae MODULES ${VTK_LIBRARIES})
# Installed as bin/sfae with the plugin in lib/ beside the libraries (the same relative place).
set_target_properties(sfae PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS sfae RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
