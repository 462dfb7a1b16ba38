#include "sfaePngEncoder.h"

#include <png.h>

#include <csetjmp>
#include <stdexcept>
#include <string>

namespace sfae::app
{
namespace
{
struct Sink
{
  std::vector<unsigned char>* bytes;
  std::string error;
};

void append(png_structp png, png_bytep data, png_size_t size)
{
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  sink->bytes->insert(sink->bytes->end(), data, data + size);
}

void flushNothing(png_structp) {}

void fail(png_structp png, png_const_charp message)
{
  auto* sink = static_cast<Sink*>(png_get_error_ptr(png));
  sink->error = message ? message : "libpng error";
  png_longjmp(png, 1);
}

void ignoreWarning(png_structp, png_const_charp) {}
} // namespace

std::vector<unsigned char> encodePng(const unsigned char* pixels, int width, int height, int nc)
{
  if (width <= 0 || height <= 0 || (nc != 3 && nc != 4))
    throw std::runtime_error("internal error: a PNG of " + std::to_string(width) + "x" +
                             std::to_string(height) + "x" + std::to_string(nc));
  std::vector<unsigned char> bytes;
  bytes.reserve(std::size_t(width) * height * nc / 8);
  Sink sink{&bytes, {}};
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, fail, ignoreWarning);
  if (!png) throw std::runtime_error("cannot start libpng");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png)))
  {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    throw std::runtime_error("PNG encoding failed: " + sink.error);
  }
  png_set_write_fn(png, &sink, append, flushNothing);
  // zlib level 1 instead of 6: measured 3x faster per 1280x720 frame (a fifth of a batch render
  // was deflate), files about a fifth larger, pixels the same. One fixed row filter ("up")
  // instead of libpng's per-row trial of all five: 10 ms instead of 22 ms per 1280x720 frame,
  // the file the same size.
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8,
               nc == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  const std::size_t row = std::size_t(width) * nc;
  for (int y = height - 1; y >= 0; --y) // VTK's first row is the bottom one
    png_write_row(png, pixels + std::size_t(y) * row);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

} // namespace sfae::app
