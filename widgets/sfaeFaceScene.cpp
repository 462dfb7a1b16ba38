#include "sfaeFaceScene.h"

#include "sfaeBackgroundCache.h"
#include "sfaeMath.h"

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataArrayRange.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSMPTools.h>
#include <vtk_glew.h>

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
  if (name == "forehead") return CameraPreset::Forehead;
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
  case CameraPreset::Forehead:
    return "forehead";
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

// Limits the renderer's FXAA to the pixels it can change. VTK 9.1 runs FXAA over the whole
// viewport, and llvmpipe executes the whole FXAA shader for every pixel (its SIMD lanes do not
// skip the early exit), about 40 ms for 1280x720 on two cores, though the face covers a quarter
// of a 1280x720 frame. FXAA leaves a pixel alone unless its 3x3 neighbourhood has contrast
// (the background is a smooth gradient, one 8-bit step per several pixels), so pixels more than
// a pixel away from any 3D geometry come out unchanged: the result is byte-identical when the
// filter only runs on the screen rectangle of the visible props' bounds plus a margin.
// VTK runs FXAA after the opaque and translucent geometry and before the volumes and overlays,
// with the scissor test on; this prop narrows the scissor box in the opaque pass (every 3D
// fragment is inside the box, so nothing drawn after it is clipped) and gives the box back in the
// volumetric pass, before the overlays (text, widgets) draw.
class FxaaRegion : public vtkProp
{
public:
  static FxaaRegion* New();
  vtkTypeMacro(FxaaRegion, vtkProp);

  double* GetBounds() override { return nullptr; } // never culled, not in the scene's bounds

  int RenderOpaqueGeometry(vtkViewport* viewport) override
  {
    auto* ren = vtkOpenGLRenderer::SafeDownCast(viewport);
    this->Narrowed = false;
    if (!ren || !ren->GetUseFXAA()) return 0;
    int box[4];
    if (!this->screenBox(ren, box)) return 0;
    vtkOpenGLState* state = ren->GetState();
    if (!state->GetEnumState(GL_SCISSOR_TEST)) return 0;
    state->vtkglGetIntegerv(GL_SCISSOR_BOX, this->Saved);
    // Intersect with the current box (the viewport's).
    const int x0 = std::max(box[0], this->Saved[0]), y0 = std::max(box[1], this->Saved[1]);
    const int x1 = std::min(box[2], this->Saved[0] + this->Saved[2]);
    const int y1 = std::min(box[3], this->Saved[1] + this->Saved[3]);
    state->vtkglScissor(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0));
    this->Narrowed = true;
    return 0;
  }

  int RenderVolumetricGeometry(vtkViewport* viewport) override
  {
    if (!this->Narrowed) return 0;
    this->Narrowed = false;
    auto* ren = vtkOpenGLRenderer::SafeDownCast(viewport);
    ren->GetState()->vtkglScissor(this->Saved[0], this->Saved[1], this->Saved[2], this->Saved[3]);
    return 0;
  }

private:
  // The window pixels [x0, x1) x [y0, y1) that hold everything the visible 3D props draw, grown
  // by kMargin; false when there is nothing to bound or a point is behind the camera. A polydata
  // actor counts by its projected points (the face's silhouette is a third smaller than its
  // projected bounding box); any other prop by the corners of its bounds. The culler has
  // brought every mapper up to date before the opaque pass, so the points are this frame's.
  static bool screenBox(vtkRenderer* ren, int box[4])
  {
    int w = 0, h = 0, ox = 0, oy = 0;
    ren->GetTiledSizeAndOrigin(&w, &h, &ox, &oy);
    vtkMatrix4x4* view = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
        ren->GetTiledAspectRatio(), -1, 1);
    double lo[2] = {VTK_DOUBLE_MAX, VTK_DOUBLE_MAX}, hi[2] = {-VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX};
    bool inFront = true;
    const auto add = [&](const double m[16], double x, double y, double z)
    {
      const double q3 = m[12] * x + m[13] * y + m[14] * z + m[15];
      if (q3 <= 1e-9)
      {
        inFront = false;
        return;
      }
      for (int k = 0; k < 2; ++k)
      {
        const double q = m[4 * k] * x + m[4 * k + 1] * y + m[4 * k + 2] * z + m[4 * k + 3];
        const double d = (q / q3 + 1.0) * 0.5 * (k ? h : w) + (k ? oy : ox);
        lo[k] = std::min(lo[k], d);
        hi[k] = std::max(hi[k], d);
      }
    };
    vtkPropCollection* props = ren->GetViewProps();
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      if (!prop->GetVisibility() || !prop->GetUseBounds()) continue;
      const double* b = prop->GetBounds();
      if (!b || !(b[1] >= b[0] && b[3] >= b[2] && b[5] >= b[4])) continue;
      auto* actor = vtkActor::SafeDownCast(prop);
      auto* mapper = actor ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
      vtkPolyData* poly = mapper ? mapper->GetInput() : nullptr;
      if (poly && poly->GetPoints() && poly->GetNumberOfPoints() > 0)
      {
        vtkNew<vtkMatrix4x4> m;
        vtkMatrix4x4::Multiply4x4(view, actor->GetMatrix(), m);
        const auto pts = vtk::DataArrayTupleRange<3>(poly->GetPoints()->GetData());
        for (const auto p : pts)
          add(m->GetData(), p[0], p[1], p[2]);
      }
      else
        for (int c = 0; c < 8; ++c)
          add(view->GetData(), b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)]);
      if (!inFront) return false;
    }
    if (!(hi[0] >= lo[0] && hi[1] >= lo[1])) return false;
    // FXAA changes a pixel only from contrast in its 3x3 neighbourhood; 4 pixels cover that, the
    // rounding of the projection and points or lines up to 8 pixels wide.
    constexpr double kMargin = 4;
    box[0] = int(std::floor(lo[0] - kMargin));
    box[1] = int(std::floor(lo[1] - kMargin));
    box[2] = int(std::ceil(hi[0] + kMargin));
    box[3] = int(std::ceil(hi[1] + kMargin));
    return true;
  }

  bool Narrowed = false;
  int Saved[4] = {0, 0, 0, 0};
};
vtkStandardNewMacro(FxaaRegion);
} // namespace

FaceScene::FaceScene() : Background(vtkSmartPointer<BackgroundCache>::New())
{
  this->Actor->SetMapper(this->Mapper);
  vtkProperty* p = this->Actor->GetProperty();
  // Skin reads as skin with a broad, weak highlight: a sharp or strong one looks like plastic.
  p->SetAmbient(0.15);
  p->SetDiffuse(0.85);
  p->SetSpecular(0.12);
  p->SetSpecularPower(14);
  p->SetColor(0.93, 0.76, 0.66);
  this->useBaseColor();
  this->Renderer->AddViewProp(this->Background); // first: it captures before anything draws
  this->Renderer->AddActor(this->Actor);
  this->Renderer->AddViewProp(vtkNew<FxaaRegion>()); // FXAA where it can change pixels
  // Before each render: the cached background goes in, and back faces are culled when the
  // model allows it (updateCulling).
  vtkNew<vtkCallbackCommand> beforeRender;
  beforeRender->SetClientData(this);
  beforeRender->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*)
      {
        auto* scene = static_cast<FaceScene*>(self);
        scene->Background->beforeRender(scene->Renderer);
        scene->updateCulling();
      });
  this->Renderer->AddObserver(vtkCommand::StartEvent, beforeRender);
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
  // Real Gouraud by default (sfaeShading.h), its vertex shader written for these four lights.
  applyShading(this->Actor, this->Shading, this->Renderer->GetLights());
}

FaceScene::~FaceScene() = default;

void FaceScene::setInputConnection(vtkAlgorithmOutput* port)
{
  this->Mapper->SetInputConnection(port);
}

namespace
{
// Whether a triangle of the frame has turned over (more than 90 degrees) from its neutral
// orientation: culled, it would open a hole where it folds, so such a frame is drawn two-sided.
bool anyTriangleTurnedOver(vtkPolyData* frame)
{
  auto* points = vtkFloatArray::SafeDownCast(frame->GetPoints()->GetData());
  auto* neutral = vtkFloatArray::SafeDownCast(frame->GetPointData()->GetArray("NeutralPoints"));
  if (!neutral) return false; // no deformation upstream: the neutral model itself
  if (!points || neutral->GetNumberOfTuples() != points->GetNumberOfTuples()) return true;
  const float* p = points->GetPointer(0);
  const float* q = neutral->GetPointer(0);
  auto normal = [](const float* x, vtkIdType a, vtkIdType b, vtkIdType c, double n[3])
  {
    double u[3], v[3];
    for (int k = 0; k < 3; ++k)
      u[k] = x[3 * b + k] - x[3 * a + k], v[k] = x[3 * c + k] - x[3 * a + k];
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
  };
  // The connectivity read in place (a per-cell iterator costs more than the test itself).
  auto scan = [&](const auto* conn, const auto* offsets, vtkIdType cells)
  {
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (offsets[c + 1] - offsets[c] != 3) continue;
      const auto* ids = conn + offsets[c];
      double now[3], then[3];
      normal(p, ids[0], ids[1], ids[2], now);
      normal(q, ids[0], ids[1], ids[2], then);
      if (now[0] * then[0] + now[1] * then[1] + now[2] * then[2] < 0) return true;
    }
    return false;
  };
  vtkCellArray* polys = frame->GetPolys();
  const vtkIdType cells = polys->GetNumberOfCells();
  if (polys->IsStorage64Bit())
    return scan(polys->GetConnectivityArray64()->GetPointer(0),
                polys->GetOffsetsArray64()->GetPointer(0), cells);
  return scan(polys->GetConnectivityArray32()->GetPointer(0),
              polys->GetOffsetsArray32()->GetPointer(0), cells);
}

// Whether the renderer's window draws through a CPU rasteriser (Mesa's llvmpipe or softpipe).
// There the frame's pipeline runs on one thread: the rasteriser's threads take both cores the
// moment the draws are issued, and the SMP backend's workers, which spin a while after every
// parallel loop before they sleep, took CPU from them. Measured on two cores, 1280x720 slider
// drags alternating one way and the other: 55-63 fps with the pipeline in parallel against
// 57-64 fps sequential, a millisecond less CPU per frame. With a GPU the pipeline stays parallel.
bool softwareRasteriser(vtkRenderer* renderer)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window || !window->GetState()) return false;
  const std::string& name = window->GetState()->GetRenderer();
  return name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos;
}
} // namespace

void FaceScene::updateCulling()
{
  bool cull = false;
  if (this->Mapper->GetNumberOfInputConnections(0) > 0)
  {
    // The pipeline runs here instead of in the actor's render a moment later: same cost, and
    // the first picture of a run is culled like every later one.
    // The GL renderer of a window does not change: asked once per window.
    if (this->RasteriserWindow != this->Renderer->GetRenderWindow())
    {
      this->RasteriserWindow = this->Renderer->GetRenderWindow();
      this->SoftwareRasteriser = softwareRasteriser(this->Renderer);
    }
    if (this->SoftwareRasteriser)
      vtkSMPTools::LocalScope(vtkSMPTools::Config{std::string("Sequential")},
                              [this] { this->Mapper->Update(); });
    else
      this->Mapper->Update();
    if (vtkPolyData* frame = this->Mapper->GetInput())
      if (vtkDataArray* flag = frame->GetFieldData()->GetArray("FrontFacesOutward"))
        cull = flag->GetNumberOfTuples() > 0 && flag->GetComponent(0, 0) == 1 &&
               !anyTriangleTurnedOver(frame);
  }
  this->Actor->GetProperty()->SetBackfaceCulling(cull);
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
  applyShading(this->Actor, mode, this->Renderer->GetLights());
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
  // Distance framing the head's height with a margin; the close-ups frame a part of it (the
  // forehead: above the eyes).
  double frame = 1.1 * height, fy = cy;
  if (preset == CameraPreset::Closeup) frame = 0.55 * height, fy = cy - 0.02 * height;
  if (preset == CameraPreset::Forehead) frame = 0.6 * height, fy = cy + 0.16 * height;
  const double dist = 0.5 * frame / std::tan(0.5 * 30 * kPi / 180.0);
  double dx = 0, dy = 0, dz = 1;
  switch (preset)
  {
  case CameraPreset::Front:
  case CameraPreset::Closeup:
  case CameraPreset::Forehead:
    break;
  case CameraPreset::Side:
    dx = 1;
    dz = 0;
    break;
  case CameraPreset::ThreeQuarter:
    dx = std::sin(35 * kPi / 180.0);
    dz = std::cos(35 * kPi / 180.0);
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
