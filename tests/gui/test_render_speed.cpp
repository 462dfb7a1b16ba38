// What the render path skips for speed must not change a byte of the picture: FXAA limited to
// the screen rectangle of the 3D props (FaceScene's FxaaRegion prop) against FXAA over the whole
// window, in every shading mode, from every camera, with the translucent ellipsoid overlay; and
// two renders of the same frame give the same bytes; the gradient background copied in from
// its first drawing (BackgroundCache) against VTK drawing it, through colour and size changes;
// back-face culling only where no back face can show.
#include "sfaeFacePipeline.h"
#include "sfaeFaceScene.h"
#include "sfaeOverlays.h"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkWindowToImageFilter.h>

#include <cstring>
#include <vector>

using namespace sfae;

namespace
{
std::vector<unsigned char> grab(vtkRenderWindow* win)
{
  win->Render();
  vtkNew<vtkWindowToImageFilter> f;
  f->SetInput(win);
  f->SetInputBufferTypeToRGB();
  f->ReadFrontBufferOff();
  f->ShouldRerenderOff();
  f->Update();
  vtkImageData* img = f->GetOutput();
  const auto* p = static_cast<const unsigned char*>(img->GetScalarPointer());
  return {p, p + 3 * size_t(img->GetNumberOfPoints())};
}

vtkProp* propOfClass(vtkRenderer* ren, const char* name)
{
  vtkPropCollection* props = ren->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
    if (std::strcmp(p->GetClassName(), name) == 0) return p;
  return nullptr;
}

vtkProp* fxaaRegion(vtkRenderer* ren)
{
  return propOfClass(ren, "FxaaRegion");
}

long differingBytes(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  if (a.size() != b.size()) return -1;
  long n = 0;
  for (size_t i = 0; i < a.size(); ++i)
    n += a[i] != b[i];
  return n;
}
} // namespace

TEST(RenderSpeed, FxaaOnTheSceneRectangleGivesTheBytesOfFxaaOnTheWholeWindow)
{
  FacePipeline pipeline;
  FapFrame smile;
  smile.set(3, 300);  // open_jaw
  smile.set(12, 200); // raise_l_cornerlip
  smile.set(13, 200); // raise_r_cornerlip
  smile.set(48, 90);  // head_pitch: the head moves in the picture
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Flat})
    for (CameraPreset camera : {CameraPreset::Front, CameraPreset::ThreeQuarter, CameraPreset::Side,
                                CameraPreset::Closeup})
    {
      SCOPED_TRACE(std::string(shadingModeName(mode)) + " " + cameraPresetName(camera));
      FaceScene scene;
      scene.setInputConnection(pipeline.outputPort());
      scene.setShading(mode);
      vtkNew<vtkRenderWindow> window;
      window->SetOffScreenRendering(1);
      window->SetMultiSamples(0);
      window->SetSize(640, 360);
      scene.renderer()->UseFXAAOn();
      scene.attach(window);
      Overlays overlays(pipeline, scene);
      const bool overlay[4] = {true, false, false, false}; // translucent ellipsoids
      pipeline.setFrame(FapFrame{});
      scene.setCamera(camera);
      pipeline.setFrame(smile);
      overlays.update(overlay, 31, true);
      const std::vector<unsigned char> limited = grab(window);
      EXPECT_EQ(differingBytes(limited, grab(window)), 0) << "two renders, same bytes";
      vtkSmartPointer<vtkProp> region = fxaaRegion(scene.renderer());
      ASSERT_NE(region, nullptr) << "FaceScene limits FXAA with its FxaaRegion prop";
      scene.renderer()->RemoveViewProp(region);
      const std::vector<unsigned char> whole = grab(window);
      EXPECT_EQ(differingBytes(limited, whole), 0);
      scene.renderer()->UseFXAAOff();
      EXPECT_GT(differingBytes(whole, grab(window)), 1000) << "FXAA changes the picture";
    }
}

namespace
{
struct CullingRun
{
  bool culled = false;
  std::vector<unsigned char> picture;
};

// One render of `pipeline` at `frame`: whether the face was drawn with back faces culled, and the
// picture; with `forceTwoSided` culling is switched off after FaceScene decided (the reference).
CullingRun renderOnce(FacePipeline& pipeline, const FapFrame& frame, CameraPreset camera,
                      bool forceTwoSided, vtkAlgorithm* after = nullptr)
{
  FaceScene scene;
  if (after)
  {
    after->SetInputConnection(pipeline.outputPort());
    scene.setInputConnection(after->GetOutputPort());
  }
  else
    scene.setInputConnection(pipeline.outputPort());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(480, 480);
  scene.attach(window);
  pipeline.setFrame(FapFrame{});
  scene.setCamera(camera);
  pipeline.setFrame(frame);
  CullingRun run;
  if (forceTwoSided)
  {
    // An observer after FaceScene's own: the face drawn two-sided whatever it decided.
    vtkNew<vtkCallbackCommand> twoSided;
    twoSided->SetClientData(scene.faceActor());
    twoSided->SetCallback([](vtkObject*, unsigned long, void* actor, void*)
                          { static_cast<vtkActor*>(actor)->GetProperty()->BackfaceCullingOff(); });
    scene.renderer()->AddObserver(vtkCommand::StartEvent, twoSided, -1.0);
  }
  run.picture = grab(window);
  run.culled = scene.faceActor()->GetProperty()->GetBackfaceCulling();
  return run;
}
} // namespace

// Back faces are culled on the built-in face (wound outward: half the triangles are not
// rasterised), not on a model without that promise, and not on a frame where a triangle has
// turned over (culled, a fold would open a hole); from the front the pictures are the same bytes.
TEST(RenderSpeed, BackFacesAreCulledOnlyWhereNoneCanShow)
{
  FacePipeline face;
  FapFrame speech;
  speech.set(3, 500);  // open_jaw
  speech.set(5, -300); // raise_b_midlip
  const CullingRun culled = renderOnce(face, speech, CameraPreset::Front, false);
  EXPECT_TRUE(culled.culled);
  const CullingRun twoSided = renderOnce(face, speech, CameraPreset::Front, true);
  EXPECT_FALSE(twoSided.culled);
  EXPECT_EQ(differingBytes(culled.picture, twoSided.picture), 0)
      << "from the front no back face of the built-in face shows";

  // A frame that turns skin over is drawn two-sided. The fold relaxation mends the built-in
  // face's own folds (open_jaw far past its range used to turn a few triangles), so the turn is
  // made here: the frame mirrored after the pipeline turns every triangle over its neutral
  // orientation, which NeutralPoints still holds.
  FapFrame far;
  far.set(3, 1000);
  EXPECT_TRUE(renderOnce(face, far, CameraPreset::Front, false).culled);
  vtkNew<vtkTransform> mirror;
  mirror->Scale(-1, 1, 1);
  vtkNew<vtkTransformPolyDataFilter> mirrored;
  mirrored->SetTransform(mirror);
  EXPECT_FALSE(renderOnce(face, far, CameraPreset::Front, false, mirrored).culled);

  // The lattice makes no promise about its back: it is drawn two-sided.
  auto lattice = FacePipeline::onLattice();
  FapFrame push;
  push.set(16, 512);
  EXPECT_FALSE(renderOnce(*lattice, push, CameraPreset::ThreeQuarter, false).culled);
}

TEST(RenderSpeed, TheCachedBackgroundGivesTheBytesOfTheDrawnOne)
{
  FacePipeline pipeline;
  FaceScene scene;
  scene.setInputConnection(pipeline.outputPort());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(640, 360);
  scene.attach(window);
  FapFrame open, turned;
  open.set(3, 400);     // open_jaw
  turned.set(49, 9000); // head_yaw: the head moves, so stale pixels would show
  pipeline.setFrame(open);
  scene.setCamera(CameraPreset::ThreeQuarter);
  vtkRenderer* ren = scene.renderer();
  vtkProp* cache = propOfClass(ren, "BackgroundCache");
  ASSERT_NE(cache, nullptr) << "FaceScene caches its background with a BackgroundCache prop";
  // The first frame draws the background and captures it, the next (another pose) copies it in;
  // each must have the bytes VTK gives when it draws the gradient itself (cache hidden).
  auto check = [&](const char* what)
  {
    SCOPED_TRACE(what);
    cache->VisibilityOn();
    pipeline.setFrame(open);
    const std::vector<unsigned char> first = grab(window);
    EXPECT_FALSE(ren->GetPreserveColorBuffer()) << "the first frame draws the background";
    pipeline.setFrame(turned);
    const std::vector<unsigned char> copied = grab(window);
    EXPECT_TRUE(ren->GetPreserveColorBuffer()) << "later frames copy it in instead";
    cache->VisibilityOff();
    const std::vector<unsigned char> drawn = grab(window);
    EXPECT_FALSE(ren->GetPreserveColorBuffer());
    EXPECT_EQ(differingBytes(copied, drawn), 0);
    pipeline.setFrame(open);
    const std::vector<unsigned char> drawnFirst = grab(window);
    EXPECT_EQ(differingBytes(first, drawnFirst), 0);
    EXPECT_GT(differingBytes(first, drawn), 1000) << "the two poses differ";
    return drawn;
  };
  const std::vector<unsigned char> before = check("the scene's colours");
  ren->SetBackground(0.5, 0.1, 0.1);
  ren->SetBackground2(0.1, 0.1, 0.6);
  const std::vector<unsigned char> recoloured = check("new colours");
  EXPECT_GT(differingBytes(before, recoloured), 100000) << "the new colours are not the cached";
  window->SetSize(500, 300);
  check("a smaller window");
}
