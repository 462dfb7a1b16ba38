// Writing rendered frames: PNG, TIFF and EXR through OpenImageIO, atomically.
#pragma once

#include <string>

class vtkImageData;
class vtkRenderWindow;

namespace sfae::app
{

/// Image formats `sfae render` writes, chosen by extension.
bool isSupportedImageExtension(const std::string& ext); // ".png", ".tif", ".tiff", ".exr"

/// Writes an RGB(A) uint8 vtkImageData (origin bottom-left, as VTK renders) to `path`, flipping
/// rows for OpenImageIO. EXR files get half-float channels in linear 0..1. Goes through a
/// temporary file renamed at the end. Throws std::runtime_error on failure.
void writeImage(vtkImageData* image, const std::string& path);

/// Grabs the back buffer of a rendered window (RGB) and writes it with writeImage.
void writeScreenshot(vtkRenderWindow* window, const std::string& path);

} // namespace sfae::app
