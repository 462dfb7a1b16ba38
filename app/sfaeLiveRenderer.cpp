#include "sfaeLiveRenderer.h"

#include "sfaePngEncoder.h"

#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace sfae::app
{

void parsePictureSize(const std::string& text, int& width, int& height)
{
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &rest) != 3 || x != 'x' ||
      width < 16 || height < 16 || width > 4096 || height > 4096 || width % 2 || height % 2)
    throw std::runtime_error("--render " + text +
                             ": expected WIDTHxHEIGHT, each even and within 16..4096 "
                             "(e.g. 640x480)");
}

LiveRenderer::LiveRenderer(FacePipeline& pipeline, const std::string& size, const LookOptions& look)
{
  int w = 0, h = 0;
  parsePictureSize(size, w, h);
  const CameraPreset preset = look.cameraPreset();
  const ShadingMode shading = look.shadingMode();
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw std::runtime_error("--render: no X display (DISPLAY is not set). SFAE renders through "
                             "X; without a screen run it under a virtual one:\n  xvfb-run -a -s "
                             "\"-screen 0 1920x1080x24\" sfae serve --render " +
                             size);
  Scene.setInputConnection(pipeline.outputPort());
  Scene.setShading(shading);
  Window->SetOffScreenRendering(1);
  Window->SetMultiSamples(0);
  Window->SetSize(w, h);
  // As in a batch render: pictures are read from VTK's render framebuffer, never shown.
  Window->SwapBuffersOff();
  Scene.renderer()->SetUseFXAA(true);
  Scene.attach(Window);
  pipeline.update();
  // One camera for the session, placed on the neutral face, so the head moves in the picture.
  Scene.setCamera(preset);
  // The first render compiles the shaders (a few hundred ms on llvmpipe): not on a client's frame.
  render();
}

const RgbImage& LiveRenderer::render()
{
  Window->Render();
  Picture = grabRenderedWindow(Window);
  return Picture;
}

std::string LiveRenderer::encode(const std::string& format) const
{
  if (format == "png")
  {
    const std::vector<unsigned char> png =
        encodePng(Picture.pixels.data(), Picture.width, Picture.height, 3);
    return std::string(png.begin(), png.end());
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(Picture.width, Picture.height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(image->GetScalarPointer(), Picture.pixels.data(), Picture.pixels.size());
  vtkNew<vtkJPEGWriter> writer;
  writer->SetInputData(image);
  writer->SetQuality(90);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
    throw std::runtime_error("the JPEG encoder gave no bytes");
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                     std::size_t(bytes->GetNumberOfValues()));
}

} // namespace sfae::app
