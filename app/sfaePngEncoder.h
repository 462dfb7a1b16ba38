// PNG encoding of rendered frames with libpng, in memory.
#pragma once

#include <vector>

namespace sfae::app
{

/// Encodes 8-bit pixels (`nc` = 3 for RGB, 4 for RGBA), rows bottom to top as VTK reads them, as
/// a PNG file's bytes (rows top to bottom). The settings are a batch render's: one fixed row
/// filter ("up") and zlib level 1. Throws std::runtime_error when libpng fails.
std::vector<unsigned char> encodePng(const unsigned char* pixels, int width, int height, int nc);

} // namespace sfae::app
