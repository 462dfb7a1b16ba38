// Draws a renderer's gradient background once and copies it in on every later frame.
//
// Why: VTK 9.1 draws a gradient background as a full-viewport shaded quad on every render, and
// Mesa's llvmpipe (no GPU) runs a fragment shader for every one of its pixels: 2 ms of a
// 1280x720 frame on two cores (an empty window renders at 163 fps with the gradient, 245 fps
// with a plain clear; measured), an eighth of a slider-drag frame. The gradient only changes
// with the viewport's size and colours, so the first frame keeps the freshly drawn background
// (copied out before any prop draws) and later frames copy it back instead of drawing it: a
// same-format copy, which llvmpipe does with memcpy. The pictures are the same bytes.
//
// Use: add the prop to the renderer before any other prop (it captures in the first opaque
// draw of a frame, when the colour buffer holds only the background) and call beforeRender()
// from the renderer's StartEvent. The renderer's PreserveColorBuffer flag is the cache's to
// set.
#pragma once

#include <vtkNew.h>
#include <vtkProp.h>

class vtkOpenGLFramebufferObject;
class vtkRenderer;

namespace sfae
{

class BackgroundCache : public vtkProp
{
public:
  static BackgroundCache* New();
  vtkTypeMacro(BackgroundCache, vtkProp);

  /// Never culled, not part of the scene's bounds.
  double* GetBounds() override { return nullptr; }
  /// Before the renderer clears: copy the cached background in and keep the renderer from
  /// drawing its own, or (first frame, new size or colours) let it draw and capture that.
  void beforeRender(vtkRenderer* renderer);
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  BackgroundCache();
  ~BackgroundCache() override;

private:
  BackgroundCache(const BackgroundCache&) = delete;
  void operator=(const BackgroundCache&) = delete;

  // What the cached pixels depend on.
  struct Key
  {
    int Box[4] = {0, 0, 0, 0}; // viewport origin and size in window pixels
    double Colors[6] = {0, 0, 0, 0, 0, 0};
    unsigned long Context = 0; // the window's context creation time
    bool operator==(const Key& o) const;
  };
  Key keyOf(vtkRenderer* renderer) const;

  vtkNew<vtkOpenGLFramebufferObject> Pixels;
  Key Cached;
  bool Valid = false;
  bool CaptureThisFrame = false;
};

} // namespace sfae
