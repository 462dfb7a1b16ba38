#include "sfaeImageOutput.h"

#include "sfaeDiagnostics.h"

#include "oiio/sfaeOiioEncoder.h"
#include "sfaePngEncoder.h"

#include <dlfcn.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace sfae::app
{
namespace
{

// The OpenImageIO plugin (oiio/sfaeOiioEncoder.h), opened on the first TIFF or EXR: lib/ beside
// the executable's bin/, as the build and an install lay them out.
SfaeOiioEncode oiioEncoder(const std::string& path)
{
  static SfaeOiioEncode encode = nullptr;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once,
                 []
                 {
                   std::error_code ec;
                   const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
                   const fs::path plugin =
                       exe.parent_path().parent_path() / SFAE_OIIO_PLUGIN_DIR / "libsfae_oiio.so";
                   void* handle = dlopen(plugin.c_str(), RTLD_NOW | RTLD_LOCAL);
                   if (!handle)
                   {
                     const char* why = dlerror();
                     failure = "cannot load the TIFF/EXR writer " + plugin.string() + ": " +
                               (why ? why : "unknown error");
                     return;
                   }
                   encode =
                       reinterpret_cast<SfaeOiioEncode>(dlsym(handle, SFAE_OIIO_ENCODE_SYMBOL));
                   if (!encode) failure = plugin.string() + ": no " SFAE_OIIO_ENCODE_SYMBOL;
                 });
  if (!encode) throw std::runtime_error(path + ": " + failure);
  return encode;
}

void appendBytes(void* context, const unsigned char* bytes, std::size_t size)
{
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  out->insert(out->end(), bytes, bytes + size);
}

void writePixels(const unsigned char* pixels, int w, int h, int nc, const std::string& path)
{
  const std::string ext = lowercaseExtension(path);
  if (!isSupportedImageExtension(ext))
    throw std::runtime_error(path + ": unsupported image type '" + ext +
                             "' (expected .png, .tif, .tiff or .exr)");
  // Encoded into memory first, then written with checked writes of our own (OpenImageIO's PNG
  // writer did not notice a short write: a full disk left truncated frames and a success code).
  std::vector<unsigned char> encoded;
  if (ext == ".png")
    encoded = encodePng(pixels, w, h, nc);
  else
  {
    char error[512] = "";
    if (!oiioEncoder(path)(pixels, w, h, nc, path.c_str(), appendBytes, &encoded, error,
                           sizeof error))
      throw std::runtime_error(path + ": " + error);
  }
  writeFileAtomically(path, [&](const std::string& tmp) { writeBytes(tmp, encoded, path); });
}
} // namespace

bool isSupportedImageExtension(const std::string& ext)
{
  const std::string e = lowercaseExtension("x" + ext);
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
