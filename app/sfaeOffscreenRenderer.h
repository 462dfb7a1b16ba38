// The face drawn off screen for pictures read back, never shown: what `sfae render` and the
// live server's renderer (`sfae serve --render`) draw with.
#pragma once

#include "sfaeFaceScene.h"
#include "sfaeImageOutput.h"
#include "sfaeShading.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <string>

class vtkAlgorithmOutput;

namespace sfae::app
{

/// Debian's VTK renders through X only. Empty when DISPLAY is set; otherwise what to tell the
/// user ("no X display ..." and the xvfb-run line that runs `command` under a virtual screen).
std::string missingDisplay(const std::string& command);

class OffscreenRenderer
{
public:
  /// `width` x `height` pictures of the face at `face`; FXAA smooths the edges at a third of a
  /// 1280x720 frame's cost on llvmpipe. The caller places the camera (scene().setCamera).
  OffscreenRenderer(vtkAlgorithmOutput* face, int width, int height, ShadingMode shading,
                    bool fxaa);
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  FaceScene& scene() { return Scene; }
  /// Draws the face as its pipeline has it now and reads the picture back.
  RgbImage render();

private:
  FaceScene Scene;
  vtkNew<vtkRenderWindow> Window;
};

} // namespace sfae::app
