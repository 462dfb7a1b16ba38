# Every vtkSFAE*.h / .cxx pair in this folder is a class of the SFAE::Filters module;
# helper sources (no VTK class) live in *.cpp files beside them.
file(GLOB sfae_filter_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} vtkSFAE*.h)
set(sfae_filter_classes)
foreach(h IN LISTS sfae_filter_headers)
  get_filename_component(c ${h} NAME_WE)
  list(APPEND sfae_filter_classes ${c})
endforeach()
file(GLOB sfae_filter_private CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.cpp)
file(GLOB sfae_filter_private_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} sfae*.h)
vtk_module_add_module(SFAE::Filters
  CLASSES ${sfae_filter_classes}
  SOURCES ${sfae_filter_private}
  PRIVATE_HEADERS ${sfae_filter_private_headers})
vtk_module_link(SFAE::Filters PUBLIC sfae_core)
# The face source reads its parameters with nlohmann-json and uses GLM vectors internally.
vtk_module_link(SFAE::Filters PRIVATE nlohmann_json::nlohmann_json glm::glm)
# The glTF export (sfaeGltf*.cpp) writes through Debian's tinygltf library (libtinygltf-dev).
find_package(TinyGLTF REQUIRED)
vtk_module_link(SFAE::Filters PRIVATE TinyGLTF::TinyGLTF)
