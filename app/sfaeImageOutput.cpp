#include "sfaeImageOutput.h"

#include "sfaeDiagnostics.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace sfae::app
{
namespace
{
std::string lowerExtension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}

void writePixels(const unsigned char* pixels, int w, int h, int nc, const std::string& path)
{
  const std::string ext = lowerExtension(path);
  if (!isSupportedImageExtension(ext))
    throw std::runtime_error(path + ": unsupported image type '" + ext +
                             "' (expected .png, .tif, .tiff or .exr)");
  const bool exr = ext == ".exr";

  // Encoded into memory first: OpenImageIO's PNG writer does not notice a short write (a full
  // disk left truncated frames and a success code), so the bytes go to disk through checked
  // writes of our own.
  std::vector<unsigned char> encoded;
  {
    OIIO::Filesystem::IOVecOutput memory(encoded);
    auto out = OIIO::ImageOutput::create(path, &memory);
    if (!out)
      throw std::runtime_error(path + ": cannot create an image writer: " + OIIO::geterror());
    if (!out->supports("ioproxy"))
      throw std::runtime_error(path + ": internal error: the " + ext +
                               " writer cannot encode into memory");
    OIIO::ImageSpec spec(w, h, nc, exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    // zlib level 1 instead of 6: measured 3x faster per 1280x720 frame (a fifth of a batch
    // render was deflate), files about a fifth larger, pixels the same.
    // One fixed row filter ("up") instead of libpng's per-row trial of all five: measured 10 ms
    // instead of 22 ms per 1280x720 frame, the file the same size.
    constexpr int kPngFilterUp = 0x20; // PNG_FILTER_UP in libpng's png.h
    if (ext == ".png")
    {
      spec.attribute("png:compressionLevel", 1);
      spec.attribute("png:filter", kPngFilterUp);
    }
    if (!out->open(path, spec)) throw std::runtime_error(path + ": " + out->geterror());
    // VTK's first row is the bottom one; OpenImageIO wants the top row first, so start at the
    // last row and walk back with a negative stride.
    const OIIO::stride_t row = OIIO::stride_t(w) * nc;
    bool ok = false;
    if (exr)
    {
      std::vector<float> linear(size_t(w) * h * nc);
      for (size_t i = 0; i < linear.size(); ++i)
        linear[i] = pixels[i] / 255.0f;
      ok = out->write_image(OIIO::TypeDesc::FLOAT, linear.data() + (h - 1) * row, OIIO::AutoStride,
                            -row * OIIO::stride_t(sizeof(float)));
    }
    else
    {
      ok = out->write_image(OIIO::TypeDesc::UINT8, pixels + (h - 1) * row, OIIO::AutoStride, -row);
    }
    if (!ok || !out->close())
      throw std::runtime_error(path + ": encoding failed: " + out->geterror());
  }
  writeFileAtomically(path, [&](const std::string& tmp) { writeBytes(tmp, encoded, path); });
}
} // namespace

bool isSupportedImageExtension(const std::string& ext)
{
  std::string e = ext;
  std::transform(e.begin(), e.end(), e.begin(), ::tolower);
  return e == ".png" || e == ".tif" || e == ".tiff" || e == ".exr";
}

RgbImage grabRenderedWindow(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  if (image->GetScalarType() != VTK_UNSIGNED_CHAR || image->GetNumberOfScalarComponents() != 3)
    throw std::runtime_error("internal error: the window read back is not 8-bit RGB");
  RgbImage out;
  out.width = dims[0];
  out.height = dims[1];
  out.pixels.resize(size_t(dims[0]) * dims[1] * 3);
  std::memcpy(out.pixels.data(), image->GetScalarPointer(), out.pixels.size());
  return out;
}

void writeImage(const RgbImage& image, const std::string& path)
{
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != size_t(image.width) * image.height * 3)
    throw std::runtime_error(path + ": internal error: empty or mis-sized picture");
  writePixels(image.pixels.data(), image.width, image.height, 3, path);
}

void writeScreenshot(vtkRenderWindow* window, const std::string& path)
{
  writeImage(grabRenderedWindow(window), path);
}

} // namespace sfae::app
