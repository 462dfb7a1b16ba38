#include "sfaeViewerInteractor.h"

#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkXRenderWindowInteractor.h>

#include <X11/Xlib.h>
#include <sys/select.h>

namespace sfae
{
namespace
{

// How long the loop sleeps when no X event is waiting: the timers fire at most this late. The
// viewer's playback tick is 10 ms, so 2 ms keeps it on time at about 500 idle wake-ups a second.
constexpr long kIdleWaitMicroseconds = 2000;

class ViewerInteractor : public vtkXRenderWindowInteractor
{
public:
  static ViewerInteractor* New();
  vtkTypeMacro(ViewerInteractor, vtkXRenderWindowInteractor);

  // Maps the window and takes its X display and window, without joining VTK's list.
  void Initialize() override
  {
    if (this->Initialized) return;
    vtkRenderWindow* window = this->RenderWindow;
    if (!window)
    {
      vtkErrorMacro(<< "no render window to interact with");
      return;
    }
    // The window opens its own display connection and X window, so it closes them too.
    window->Start();
    window->End();
    this->DisplayId = static_cast<Display*>(window->GetGenericDisplayId());
    this->WindowId = reinterpret_cast<Window>(window->GetGenericWindowId());
    if (!this->DisplayId || !this->WindowId)
    {
      vtkErrorMacro(<< "the render window has no X display or window");
      return;
    }
    this->Initialized = 1;
    XSync(this->DisplayId, False);
    XWindowAttributes attributes;
    XGetWindowAttributes(this->DisplayId, this->WindowId, &attributes);
    this->Size[0] = attributes.width;
    this->Size[1] = attributes.height;
    window->SetSize(attributes.width, attributes.height);
    this->Enable();
  }

  // Ends the event loop and nothing else: VTK 9.1's X interactor also destroys the window and
  // closes its display here, so the viewer could neither render nor run its loop again. The
  // window closes with the viewer. (The loop wakes every few milliseconds, so no X message is
  // needed to wake it.)
  void TerminateApp() override { this->Done = true; }

protected:
  ViewerInteractor() = default;

  // Motion compression: a pointer motion followed in the queue by another one with the same
  // buttons held is dropped, the later one has the newer position. Every motion of a slider
  // drag re-runs the pipeline and renders; when rendering is slower than the pointer reports
  // (llvmpipe, a large window), the queue would grow and the knob lag behind the pointer. This
  // way the viewer renders at most once per batch of queued moves, and presses and releases keep
  // their order.
  bool supersededMotion(const XEvent& event)
  {
    if (event.type != MotionNotify || XPending(this->DisplayId) == 0) return false;
    XEvent next;
    XPeekEvent(this->DisplayId, &next);
    return next.type == MotionNotify && next.xmotion.window == event.xmotion.window &&
           next.xmotion.state == event.xmotion.state;
  }

  // Dispatches this window's X events and fires its timers until TerminateApp().
  void StartEventLoop() override
  {
    this->Done = false;
    while (!this->Done)
    {
      // The window may have reopened its display or window since (an off-screen window is
      // remade when it is resized), so take them afresh on every pass.
      this->DisplayId = static_cast<Display*>(this->RenderWindow->GetGenericDisplayId());
      this->WindowId = reinterpret_cast<Window>(this->RenderWindow->GetGenericWindowId());
      if (!this->DisplayId) break;
      bool dispatched = false;
      while (!this->Done && XPending(this->DisplayId) > 0)
      {
        XEvent event;
        XNextEvent(this->DisplayId, &event);
        if (supersededMotion(event)) continue;
        this->DispatchEvent(&event);
        dispatched = true;
      }
      if (this->Done) break;
      this->FireTimers();
      if (dispatched || this->Done) continue;
      fd_set readable;
      FD_ZERO(&readable);
      const int connection = ConnectionNumber(this->DisplayId);
      FD_SET(connection, &readable);
      timeval wait{0, kIdleWaitMicroseconds};
      select(connection + 1, &readable, nullptr, nullptr, &wait);
    }
  }
};
vtkStandardNewMacro(ViewerInteractor);

} // namespace

vtkSmartPointer<vtkRenderWindowInteractor> newViewerInteractor()
{
  return vtkSmartPointer<ViewerInteractor>::New();
}

} // namespace sfae
