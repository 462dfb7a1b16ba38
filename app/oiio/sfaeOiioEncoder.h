// The C interface of libsfae_oiio, the plugin that encodes TIFF and EXR frames with OpenImageIO.
//
// Why a plugin: OpenImageIO on Debian 12 brings some 260 shared libraries (OpenCV, GDAL, FFmpeg,
// DICOM...). Linked into sfae, the dynamic loader resolved them on every start, about half a
// second of CPU for every command, most of a one-frame render. PNG, the format of nearly every
// render, is written with libpng; the plugin is loaded only when a .tif or .exr is asked for.
#pragma once

#include <cstddef>

extern "C"
{
  /// Receives the encoded file's bytes.
  typedef void (*SfaeOiioSink)(void* context, const unsigned char* bytes, std::size_t size);

  /// Encodes 8-bit pixels (rows bottom to top, `nc` channels) in the format of `path`'s extension;
  /// EXR gets half floats in linear 0..1. Returns 1 on success; 0 with a message in `error`.
  typedef int (*SfaeOiioEncode)(const unsigned char* pixels, int width, int height, int nc,
                                const char* path, SfaeOiioSink sink, void* context, char* error,
                                std::size_t errorSize);
}

#define SFAE_OIIO_ENCODE_SYMBOL "sfae_oiio_encode"
