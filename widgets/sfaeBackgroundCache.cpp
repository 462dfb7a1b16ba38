#include "sfaeBackgroundCache.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>

#include <algorithm>

namespace sfae
{

vtkStandardNewMacro(BackgroundCache);

BackgroundCache::BackgroundCache() = default;
BackgroundCache::~BackgroundCache() = default;

bool BackgroundCache::Key::operator==(const Key& o) const
{
  return std::equal(Box, Box + 4, o.Box) && std::equal(Colors, Colors + 6, o.Colors) &&
         Context == o.Context;
}

BackgroundCache::Key BackgroundCache::keyOf(vtkRenderer* renderer) const
{
  Key k;
  renderer->GetTiledSizeAndOrigin(&k.Box[2], &k.Box[3], &k.Box[0], &k.Box[1]);
  renderer->GetBackground(k.Colors);
  renderer->GetBackground2(k.Colors + 3);
  if (auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()))
    k.Context = window->GetContextCreationTime();
  return k;
}

void BackgroundCache::beforeRender(vtkRenderer* renderer)
{
  this->CaptureThisFrame = false;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  // Only a plain gradient is cached; anything else the renderer draws as it always does.
  if (!window || !this->GetVisibility() || !renderer->GetGradientBackground() ||
      renderer->GetTexturedBackground() || !renderer->GetErase() || !window->GetErase() ||
      window->GetMultiSamples() > 1) // a copy into a multisampled buffer is not a plain copy
  {
    renderer->PreserveColorBufferOff();
    this->Valid = false;
    return;
  }
  const Key key = this->keyOf(renderer);
  if (!this->Valid || !(key == this->Cached) || key.Box[2] <= 0 || key.Box[3] <= 0)
  {
    this->Valid = false;
    this->Cached = key;
    this->CaptureThisFrame = key.Box[2] > 0 && key.Box[3] > 0;
    renderer->PreserveColorBufferOff();
    return;
  }
  // The window's Start() has bound its render framebuffer for drawing.
  vtkOpenGLState* state = window->GetState();
  const int* b = key.Box;
  state->PushFramebufferBindings();
  {
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST); // a blit honours the scissor box
    this->Pixels->Bind(GL_READ_FRAMEBUFFER);
    this->Pixels->ActivateReadBuffer(0);
    state->vtkglBlitFramebuffer(0, 0, b[2], b[3], b[0], b[1], b[0] + b[2], b[1] + b[3],
                                GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  state->PopFramebufferBindings();
  renderer->PreserveColorBufferOn(); // the depth is still cleared
}

int BackgroundCache::RenderOpaqueGeometry(vtkViewport* viewport)
{
  if (!this->CaptureThisFrame) return 0;
  this->CaptureThisFrame = false;
  auto* renderer = vtkOpenGLRenderer::SafeDownCast(viewport);
  auto* window =
      renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  if (!window || !window->GetRenderFramebuffer()) return 0;
  vtkOpenGLState* state = window->GetState();
  const int* b = this->Cached.Box;
  state->PushFramebufferBindings();
  this->Pixels->ReleaseGraphicsResources(window); // a new size: a new framebuffer
  this->Pixels->SetContext(window);
  const bool made =
      this->Pixels->PopulateFramebuffer(b[2], b[3], true, 1, VTK_UNSIGNED_CHAR, false, 0, 0, false);
  if (made)
  {
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    window->GetRenderFramebuffer()->Bind(GL_READ_FRAMEBUFFER);
    window->GetRenderFramebuffer()->ActivateReadBuffer(0);
    this->Pixels->Bind(GL_DRAW_FRAMEBUFFER);
    this->Pixels->ActivateDrawBuffer(0);
    state->vtkglBlitFramebuffer(b[0], b[1], b[0] + b[2], b[1] + b[3], 0, 0, b[2], b[3],
                                GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  state->PopFramebufferBindings();
  this->Valid = made;
  return 0;
}

void BackgroundCache::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Pixels->ReleaseGraphicsResources(window);
  this->Valid = false;
}

} // namespace sfae
