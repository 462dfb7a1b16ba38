// The viewer's interactor: VTK 9.1's X interactor with an event loop of its own.
//
// Why: VTK 9.1's vtkXRenderWindowInteractor puts itself on a process-wide list when it is
// initialized and comes off only when an event loop sees it terminated; its destructor leaves
// it there. A viewer built and destroyed without running its loop (a program that renders and
// exports only, or one of several viewers in a test) left a freed interactor on the list, and
// the next viewer's event loop read it and crashed. Its TerminateApp() also destroys the window
// and closes the display, so a viewer could not render or run its loop again after the first.
// This interactor never joins the list: it takes the window's own X display and window, runs a
// loop over that connection only, and ending the loop leaves the window to the viewer.
//
// The header stays free of X11's headers (their macros, None and Status among them, would leak
// into whoever includes it).
#pragma once

#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

namespace sfae
{

/// A new interactor for one viewer window.
vtkSmartPointer<vtkRenderWindowInteractor> newViewerInteractor();

} // namespace sfae
