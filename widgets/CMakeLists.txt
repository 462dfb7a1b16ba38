# SFAE::Widgets: the scene, the FAP slider panel, the overlays and the viewer, every file by name.
# Public (installed): the slider panel, the module's one VTK class. The rest serves sfae view and
# sfae render inside this project.
vtk_module_add_module(SFAE::Widgets
  CLASSES
    vtkSFAEFapSliderPanel
  SOURCES
    sfaeBackgroundCache.cpp
    sfaeFaceScene.cpp
    sfaeFaceViewer.cpp
    sfaeKeyBindings.cpp
    sfaeOverlays.cpp
    sfaeShading.cpp
    sfaeViewerInteractor.cpp
    sfaeViewerWindow.cpp
  PRIVATE_HEADERS
    sfaeBackgroundCache.h
    sfaeFaceScene.h
    sfaeFaceViewer.h
    sfaeKeyBindings.h
    sfaeOverlays.h
    sfaeShading.h
    sfaeViewerInteractor.h
    sfaeViewerWindow.h)
# sfaeViewerWindow swaps the viewer window's buffers itself (glXSwapBuffers).
find_package(OpenGL REQUIRED COMPONENTS GLX)
vtk_module_link(SFAE::Widgets PRIVATE OpenGL::GLX)
