#include "sfaeViewerWindow.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRect.h>
#include <vtkXOpenGLRenderWindow.h>
#include <vtk_glew.h>

#include <GL/glx.h>

namespace sfae
{
namespace
{

class ViewerRenderWindow : public vtkXOpenGLRenderWindow
{
public:
  static ViewerRenderWindow* New();
  vtkTypeMacro(ViewerRenderWindow, vtkXOpenGLRenderWindow);

  void Frame() override
  {
    this->MakeCurrent();
    // Off screen, or no swap wanted: VTK's own path (its framebuffers are all there is).
    if (!this->copiesStraight())
    {
      this->Superclass::Frame();
      return;
    }
    vtkOpenGLState* state = this->GetState();
    const int* size = this->RenderFramebuffer->GetLastSize();
    state->PushFramebufferBindings();
    {
      vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
      state->vtkglDisable(GL_SCISSOR_TEST); // a blit honours the scissor box
      this->RenderFramebuffer->Bind(GL_READ_FRAMEBUFFER);
      this->RenderFramebuffer->ActivateReadBuffer(0);
      state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      state->vtkglDrawBuffer(GL_BACK_LEFT);
      state->vtkglViewport(0, 0, this->Size[0], this->Size[1]);
      state->vtkglBlitFramebuffer(0, 0, size[0], size[1], 0, 0, size[0], size[1],
                                  GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    state->PopFramebufferBindings();
    if (!this->AbortRender) glXSwapBuffers(this->DisplayId, this->WindowId);
  }

protected:
  // The display framebuffer is not kept up to date on screen: a read of the "front" picture
  // reads the render framebuffer, which holds the frame on screen.
  int ReadPixels(const vtkRecti& rect, int front, int glFormat, int glType, void* data,
                 int right) override
  {
    return this->Superclass::ReadPixels(rect, this->copiesStraight() ? 0 : front, glFormat, glType,
                                        data, right);
  }

  ViewerRenderWindow() = default;
  ~ViewerRenderWindow() override = default;

private:
  // Whether Frame() copies the render framebuffer straight to the X window (and so leaves the
  // display framebuffer behind).
  bool copiesStraight()
  {
    return this->SwapBuffers && !this->GetOffScreenRendering() && this->DoubleBuffer &&
           this->WindowId != 0 && this->RenderFramebuffer;
  }

  ViewerRenderWindow(const ViewerRenderWindow&) = delete;
  void operator=(const ViewerRenderWindow&) = delete;
};
vtkStandardNewMacro(ViewerRenderWindow);

} // namespace

vtkSmartPointer<vtkRenderWindow> newViewerRenderWindow()
{
  return vtkSmartPointer<ViewerRenderWindow>::New();
}

} // namespace sfae
