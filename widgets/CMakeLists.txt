# vtkSFAE*.h/.cxx pairs are module classes; sfae*.cpp are helper sources with sfae*.h headers.
file(GLOB sfae_widget_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} vtkSFAE*.h)
set(sfae_widget_classes)
foreach(h IN LISTS sfae_widget_headers)
  get_filename_component(c ${h} NAME_WE)
  list(APPEND sfae_widget_classes ${c})
endforeach()
file(GLOB sfae_widget_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.cpp)
file(GLOB sfae_widget_private_headers CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} sfae*.h)
vtk_module_add_module(SFAE::Widgets
  CLASSES ${sfae_widget_classes}
  SOURCES ${sfae_widget_sources}
  PRIVATE_HEADERS ${sfae_widget_private_headers})
# sfaeViewerWindow swaps the viewer window's buffers itself (glXSwapBuffers).
find_package(OpenGL REQUIRED COMPONENTS GLX)
vtk_module_link(SFAE::Widgets PRIVATE OpenGL::GLX)
