#include "sfaeFaceScene.h"

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <malloc.h>

#include <algorithm>
#include <cmath>

namespace sfae
{

std::optional<CameraPreset> parseCameraPreset(const std::string& name)
{
  if (name == "front") return CameraPreset::Front;
  if (name == "side") return CameraPreset::Side;
  if (name == "three-quarter" || name == "3/4" || name == "threequarter")
    return CameraPreset::ThreeQuarter;
  if (name == "closeup") return CameraPreset::Closeup;
  return std::nullopt;
}

const char* cameraPresetName(CameraPreset preset)
{
  switch (preset)
  {
  case CameraPreset::Front:
    return "front";
  case CameraPreset::Side:
    return "side";
  case CameraPreset::ThreeQuarter:
    return "three-quarter";
  case CameraPreset::Closeup:
    return "closeup";
  }
  return "front";
}

namespace
{
// Mesa's llvmpipe allocates its per-frame scene (bins, vertex data, state copies) in chunks and
// frees them when the frame is rasterised. glibc gives the freed top of the heap back to the
// kernel (trim threshold 128 kB) and the next frame faults the same pages in again: perf put a
// tenth of a 1280x720 viewer frame in the page-fault handler and a drag frame took 44 ms of CPU
// instead of 31 (measured). Keeping up to 512 MB of freed memory in the process avoids that; the
// mmap threshold is pinned at glibc's own dynamic ceiling (32 MB), which a fixed trim threshold
// would otherwise freeze at 128 kB. Process-wide, once, and only for processes that render.
void keepFreedMemoryForRendering()
{
  static const bool done = []
  {
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    return true;
  }();
  (void)done;
}
} // namespace

FaceScene::FaceScene()
{
  this->Actor->SetMapper(this->Mapper);
  applyShading(this->Actor, this->Shading); // real Gouraud by default: see sfaeShading.h
  vtkProperty* p = this->Actor->GetProperty();
  // Skin reads as skin with a broad, weak highlight: a sharp or strong one looks like plastic.
  p->SetAmbient(0.15);
  p->SetDiffuse(0.85);
  p->SetSpecular(0.12);
  p->SetSpecularPower(14);
  p->SetColor(0.93, 0.76, 0.66);
  this->useBaseColor();
  this->Renderer->AddActor(this->Actor);
  this->Renderer->GradientBackgroundOn();
  this->Renderer->SetBackground(0.16, 0.17, 0.20);
  this->Renderer->SetBackground2(0.36, 0.38, 0.43);

  // Three-point rig in camera coordinates, so it follows the view: a warm key from the upper
  // left, a cool dimmer fill from the right, a rim from behind to separate the head from the
  // background; plus a weak warm bounce from below (light off the chest and a table in a real
  // room), without which the undersides of the nose and the jaw fall to the ambient level and
  // read as dark bars.
  this->Renderer->AutomaticLightCreationOff();
  auto addLight = [this](double x, double y, double z, double r, double g, double b, double i)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToCameraLight();
    light->SetPosition(x, y, z);
    light->SetFocalPoint(0, 0, 0);
    light->SetColor(r, g, b);
    light->SetIntensity(i);
    this->Renderer->AddLight(light);
  };
  addLight(-0.6, 0.7, 1.0, 1.0, 0.97, 0.92, 0.85);
  addLight(0.9, -0.1, 0.8, 0.85, 0.9, 1.0, 0.40);
  addLight(0.2, 0.6, -1.0, 1.0, 1.0, 1.0, 0.30);
  addLight(0.0, -1.0, 0.55, 1.0, 0.9, 0.82, 0.22);
}

FaceScene::~FaceScene() = default;

void FaceScene::setInputConnection(vtkAlgorithmOutput* port)
{
  this->Mapper->SetInputConnection(port);
}

void FaceScene::attach(vtkRenderWindow* window)
{
  keepFreedMemoryForRendering();
  window->AddRenderer(this->Renderer);
}

void FaceScene::useBaseColor()
{
  this->Mapper->SetScalarModeToUsePointFieldData();
  this->Mapper->SelectColorArray("BaseColor");
  this->Mapper->SetColorModeToDirectScalars();
  this->Mapper->ScalarVisibilityOn();
}

void FaceScene::setShading(ShadingMode mode)
{
  this->Shading = mode;
  applyShading(this->Actor, mode);
}

void FaceScene::setCamera(CameraPreset preset)
{
  this->Preset = preset;
  this->Mapper->Update();
  double b[6];
  this->Mapper->GetBounds(b);
  if (!(b[1] >= b[0])) return;
  const double cx = 0.5 * (b[0] + b[1]), cy = 0.5 * (b[2] + b[3]), cz = 0.5 * (b[4] + b[5]);
  const double height = b[3] - b[2];
  vtkCamera* cam = this->Renderer->GetActiveCamera();
  cam->SetViewAngle(30);
  // Distance framing the head's height with a margin; the close-up frames the face only.
  const double frame = preset == CameraPreset::Closeup ? 0.55 * height : 1.1 * height;
  const double dist = 0.5 * frame / std::tan(0.5 * 30 * M_PI / 180.0);
  const double fy = preset == CameraPreset::Closeup ? cy - 0.02 * height : cy;
  double dx = 0, dy = 0, dz = 1;
  switch (preset)
  {
  case CameraPreset::Front:
  case CameraPreset::Closeup:
    break;
  case CameraPreset::Side:
    dx = 1;
    dz = 0;
    break;
  case CameraPreset::ThreeQuarter:
    dx = std::sin(35 * M_PI / 180.0);
    dz = std::cos(35 * M_PI / 180.0);
    dy = 0.12;
    break;
  }
  const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
  cam->SetFocalPoint(cx, fy, cz);
  cam->SetPosition(cx + dist * dx / n, fy + dist * dy / n, cz + dist * dz / n);
  cam->SetViewUp(0, 1, 0);
  this->Renderer->ResetCameraClippingRange();
}

vtkRenderer* FaceScene::renderer() const
{
  return this->Renderer;
}
vtkActor* FaceScene::faceActor() const
{
  return this->Actor;
}
vtkPolyDataMapper* FaceScene::faceMapper() const
{
  return this->Mapper;
}

} // namespace sfae
