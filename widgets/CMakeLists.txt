# SFAE::Widgets: the scene, the FAP slider panel, the overlays and the viewer, every file by name.
# Public (installed): the slider panel, the module's one VTK class. The rest serves sfae view and
# sfae render inside this project.
vtk_module_add_module(SFAE::Widgets
  CLASSES
    vtkSFAEFapSliderPanel
  SOURCES
    sfaeAudioClock.cpp
    sfaeBackgroundCache.cpp
    sfaeFaceScene.cpp
    sfaeFaceViewer.cpp
    sfaeKeyBindings.cpp
    sfaeOverlays.cpp
    sfaeShading.cpp
    sfaeViewerInteractor.cpp
    sfaeViewerWindow.cpp
  PRIVATE_HEADERS
    sfaeAudioClock.h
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
# The viewer's audio clock (sfaeAudioClock.cpp) plays a FAP stream's WAV through SDL2's audio
# (Debian's libsdl2-dev).
find_package(SDL2 REQUIRED)
vtk_module_link(SFAE::Widgets PRIVATE SDL2::SDL2)
