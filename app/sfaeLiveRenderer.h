// The headless renderer of `sfae serve --render WxH`: it draws the served face off screen, as
// `sfae render` does, and encodes the picture in the formats the clients asked for (JPEG, PNG).
#pragma once

#include "sfaeFacePipeline.h"
#include "sfaeImageOutput.h"
#include "sfaeLookOptions.h"
#include "sfaeOffscreenRenderer.h"

#include <memory>
#include <string>

namespace sfae::app
{

/// Reads "WxH" (each 16..4096, even, as a video's); throws std::runtime_error naming the option.
void parsePictureSize(const std::string& text, int& width, int& height);

/// A picture as a file's bytes: "jpeg" (quality 90) or "png".
std::string encodePicture(const RgbImage& picture, const std::string& format);

class LiveRenderer
{
public:
  /// Needs an X display (DISPLAY); throws std::runtime_error saying how to get one without.
  LiveRenderer(FacePipeline& pipeline, const std::string& size, const LookOptions& look);

  /// Draws the face as the pipeline has it now and reads the picture back.
  RgbImage render() { return Renderer->render(); }

private:
  std::unique_ptr<OffscreenRenderer> Renderer;
};

} // namespace sfae::app
