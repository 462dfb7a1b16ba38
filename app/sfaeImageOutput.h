// Writing rendered frames, atomically: PNG with libpng, TIFF and EXR through OpenImageIO (a
// plugin loaded on the first such file: oiio/sfaeOiioEncoder.h).
#pragma once

#include <string>
#include <vector>

class vtkRenderWindow;

namespace sfae::app
{

/// Image formats `sfae render` writes, chosen by extension.
bool isSupportedImageExtension(const std::string& ext); // ".png", ".tif", ".tiff", ".exr"

/// An 8-bit RGB picture as VTK reads it back: rows bottom to top, 3 bytes per pixel.
struct RgbImage
{
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
};

/// Reads back what the window's last Render() drew (the back buffer). It does not render again:
/// vtkWindowToImageFilter would by default, and on llvmpipe that doubled the cost of a frame.
RgbImage grabRenderedWindow(vtkRenderWindow* window);

/// Writes an RGB picture to `path`, rows top to bottom. PNG files use fast zlib settings; EXR files
/// get half-float channels in linear 0..1. Goes through a temporary file renamed at the end. Throws
/// std::runtime_error on failure.
void writeImage(const RgbImage& image, const std::string& path);

/// Grabs the window as it was last rendered and writes it with writeImage.
void writeScreenshot(vtkRenderWindow* window, const std::string& path);

} // namespace sfae::app
