#include "sfaeLookOptions.h"

#include <stdexcept>

namespace sfae::app
{

void LookOptions::addTo(CLI::App* cmd)
{
  cmd->add_option("--camera", camera, "front, side, three-quarter, closeup or forehead");
  cmd->add_option("--shading", shading,
                  "gouraud (default: lit per vertex, as the paper), phong or flat");
}

CameraPreset LookOptions::cameraPreset() const
{
  const auto preset = parseCameraPreset(camera);
  if (!preset)
    throw std::runtime_error("--camera " + camera +
                             ": expected front, side, three-quarter, closeup or forehead");
  return *preset;
}

ShadingMode LookOptions::shadingMode() const
{
  const auto mode = parseShadingMode(shading);
  if (!mode) throw std::runtime_error("--shading " + shading + ": expected gouraud, phong or flat");
  return *mode;
}

} // namespace sfae::app
