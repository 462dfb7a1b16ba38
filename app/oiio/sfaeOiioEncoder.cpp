#include "sfaeOiioEncoder.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
std::string encode(const unsigned char* pixels, int w, int h, int nc, const std::string& path,
                   std::vector<unsigned char>& encoded)
{
  const std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  const bool exr = ext == ".exr" || ext == ".EXR";
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create(path, &memory);
  if (!out) return "cannot create an image writer: " + OIIO::geterror();
  if (!out->supports("ioproxy")) return "internal error: the writer cannot encode into memory";
  OIIO::ImageSpec spec(w, h, nc, exr ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec)) return out->geterror();
  // VTK's first row is the bottom one; OpenImageIO wants the top row first, so start at the
  // last row and walk back with a negative stride.
  const OIIO::stride_t row = OIIO::stride_t(w) * nc;
  bool ok = false;
  if (exr)
  {
    std::vector<float> linear(std::size_t(w) * h * nc);
    for (std::size_t i = 0; i < linear.size(); ++i)
      linear[i] = pixels[i] / 255.0f;
    ok = out->write_image(OIIO::TypeDesc::FLOAT, linear.data() + (h - 1) * row, OIIO::AutoStride,
                          -row * OIIO::stride_t(sizeof(float)));
  }
  else
    ok = out->write_image(OIIO::TypeDesc::UINT8, pixels + (h - 1) * row, OIIO::AutoStride, -row);
  if (!ok || !out->close()) return "encoding failed: " + out->geterror();
  return {};
}
} // namespace

extern "C" __attribute__((visibility("default"))) int
sfae_oiio_encode(const unsigned char* pixels, int width, int height, int nc, const char* path,
                 SfaeOiioSink sink, void* context, char* error, std::size_t errorSize)
{
  std::string message;
  std::vector<unsigned char> encoded;
  try
  {
    // One picture at a time needs none of OpenImageIO's or OpenEXR's worker threads.
    static const bool singleThreaded =
        OIIO::attribute("threads", 1) && OIIO::attribute("exr_threads", -1);
    (void)singleThreaded;
    message = encode(pixels, width, height, nc, path, encoded);
  }
  catch (const std::exception& e)
  {
    message = e.what();
  }
  if (!message.empty())
  {
    if (errorSize > 0) std::snprintf(error, errorSize, "%s", message.c_str());
    return 0;
  }
  sink(context, encoded.data(), encoded.size());
  return 1;
}
