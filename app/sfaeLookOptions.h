// --camera and --shading: how the commands that draw the face (render, view) look at it, read
// and checked in one place.
#pragma once

#include "sfaeFaceScene.h"
#include "sfaeShading.h"

#include <CLI/CLI.hpp>

#include <string>

namespace sfae::app
{

struct LookOptions
{
  std::string camera = "front";
  std::string shading = "gouraud";

  void addTo(CLI::App* cmd);
  /// The camera preset; throws std::runtime_error naming the choices for another name.
  CameraPreset cameraPreset() const;
  /// The shading mode; throws likewise.
  ShadingMode shadingMode() const;
};

} // namespace sfae::app
