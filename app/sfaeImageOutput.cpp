#include "sfaeImageOutput.h"

#include "sfaeDiagnostics.h"

#include <OpenImageIO/imageio.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace sfae::app
{

bool isSupportedImageExtension(const std::string& ext)
{
  std::string e = ext;
  std::transform(e.begin(), e.end(), e.begin(), ::tolower);
  return e == ".png" || e == ".tif" || e == ".tiff" || e == ".exr";
}

void writeImage(vtkImageData* image, const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (!isSupportedImageExtension(ext))
    throw std::runtime_error(path + ": unsupported image type '" + ext +
                             "' (expected .png, .tif, .tiff or .exr)");
  if (!image || image->GetScalarType() != VTK_UNSIGNED_CHAR)
    throw std::runtime_error(path + ": internal error: expected an 8-bit image");
  int dims[3];
  image->GetDimensions(dims);
  const int w = dims[0], h = dims[1], nc = image->GetNumberOfScalarComponents();
  const auto* pixels = static_cast<const unsigned char*>(image->GetScalarPointer());
  const bool exr = ext == ".exr";

  writeFileAtomically(
      path,
      [&](const std::string& tmp)
      {
        auto out = OIIO::ImageOutput::create(tmp);
        if (!out)
          throw std::runtime_error(path + ": cannot create an image writer: " + OIIO::geterror());
        OIIO::ImageSpec spec(w, h, nc, exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
        // zlib level 1 instead of 6: measured 3x faster per 1280x720 frame (a fifth of a batch
        // render was deflate), files about a fifth larger, pixels the same.
        if (ext == ".png") spec.attribute("png:compressionLevel", 1);
        if (!out->open(tmp, spec)) throw std::runtime_error(path + ": " + out->geterror());
        // VTK's first row is the bottom one; OpenImageIO wants the top row first, so start at the
        // last row and walk back with a negative stride.
        const OIIO::stride_t row = OIIO::stride_t(w) * nc;
        bool ok = false;
        if (exr)
        {
          std::vector<float> linear(size_t(w) * h * nc);
          for (size_t i = 0; i < linear.size(); ++i)
            linear[i] = pixels[i] / 255.0f;
          ok = out->write_image(OIIO::TypeDesc::FLOAT, linear.data() + (h - 1) * row,
                                OIIO::AutoStride, -row * OIIO::stride_t(sizeof(float)));
        }
        else
        {
          ok = out->write_image(OIIO::TypeDesc::UINT8, pixels + (h - 1) * row, OIIO::AutoStride,
                                -row);
        }
        if (!ok || !out->close())
          throw std::runtime_error(path + ": write failed: " + out->geterror());
      });
}

void writeScreenshot(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  writeImage(grab->GetOutput(), path);
}

} // namespace sfae::app
