#include "sfaeLiveRenderer.h"

#include "sfaePngEncoder.h"

#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkNew.h>
#include <vtkUnsignedCharArray.h>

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
  if (const std::string missing = missingDisplay("sfae serve --render " + size); !missing.empty())
    throw std::runtime_error("--render: " + missing);
  Renderer = std::make_unique<OffscreenRenderer>(pipeline.outputPort(), w, h, shading, true);
  pipeline.update();
  // One camera for the session, placed on the neutral face, so the head moves in the picture.
  Renderer->scene().setCamera(preset);
  // The first render compiles the shaders (a few hundred ms on llvmpipe): not on a client's frame.
  Renderer->render();
}

std::string encodePicture(const RgbImage& picture, const std::string& format)
{
  if (format == "png")
  {
    const std::vector<unsigned char> png =
        encodePng(picture.pixels.data(), picture.width, picture.height, 3);
    return std::string(png.begin(), png.end());
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(picture.width, picture.height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(image->GetScalarPointer(), picture.pixels.data(), picture.pixels.size());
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
