// The viewer's render window: VTK 9.1's X window with a shorter way from a finished frame to the
// screen.
//
// Why: at the end of every render VTK copies its render framebuffer, colour and depth, into a
// display framebuffer and that into the window's back buffer before the swap. On Mesa's
// llvmpipe each copy waits for the rasteriser and moves the whole window's bytes on the CPU
// (1280x720: 3.7 MB per buffer). SFAE reads its pictures from the render framebuffer
// (grabRenderedWindow) and picks on the CPU, so nothing reads the display framebuffer or the
// window's depth: the colour goes straight to the back buffer, one copy instead of three. The
// window shows the same bytes.
#pragma once

#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

namespace sfae
{

/// A new on-screen render window for the viewer (an X window drawn with OpenGL).
vtkSmartPointer<vtkRenderWindow> newViewerRenderWindow();

} // namespace sfae
