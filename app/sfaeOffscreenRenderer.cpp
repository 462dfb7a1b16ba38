#include "sfaeOffscreenRenderer.h"

#include <vtkRenderer.h>

#include <cstdlib>

namespace sfae::app
{

std::string missingDisplay(const std::string& command)
{
  const char* display = std::getenv("DISPLAY");
  if (display && *display) return {};
  return "no X display (DISPLAY is not set). SFAE renders through X; without a screen run it "
         "under a virtual one:\n  xvfb-run -a -s \"-screen 0 1920x1080x24\" " +
         command;
}

OffscreenRenderer::OffscreenRenderer(vtkAlgorithmOutput* face, int width, int height,
                                     ShadingMode shading, bool fxaa)
{
  Scene.setInputConnection(face);
  Scene.setShading(shading);
  Window->SetOffScreenRendering(1);
  Window->SetMultiSamples(0);
  Window->SetSize(width, height);
  // Frames are read from VTK's render framebuffer (grabRenderedWindow), never shown: VTK's
  // copies of each frame to its display framebuffer and on to the hidden window (the depth
  // through a full-window shader pass) would only cost time.
  Window->SwapBuffersOff();
  Scene.renderer()->SetUseFXAA(fxaa);
  Scene.attach(Window);
}

RgbImage OffscreenRenderer::render()
{
  Window->Render();
  return grabRenderedWindow(Window);
}

} // namespace sfae::app
