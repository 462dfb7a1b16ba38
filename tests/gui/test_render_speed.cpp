// What the render path skips for speed must not change a byte of the picture: FXAA limited to
// the screen rectangle of the 3D props (FaceScene's FxaaRegion prop) against FXAA over the whole
// window, in every shading mode, from every camera, with the translucent ellipsoid overlay; and
// two renders of the same frame give the same bytes.
#include "sfaeFacePipeline.h"
#include "sfaeFaceScene.h"
#include "sfaeOverlays.h"

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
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

vtkProp* fxaaRegion(vtkRenderer* ren)
{
  vtkPropCollection* props = ren->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
    if (std::strcmp(p->GetClassName(), "FxaaRegion") == 0) return p;
  return nullptr;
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
