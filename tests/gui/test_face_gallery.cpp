// Renders the built-in face (sfae::FaceScene: BaseColor, Gouraud, the viewer's lights, FXAA)
// from the front, side and three-quarter, plus shaded + wireframe close-ups of the mouth, an
// eye, the forehead and a nasolabial furrow. Checks that the face fills the frame and is lit;
// writes the PNGs to $SFAE_GALLERY_DIR (e.g. examples/gallery) or the build directory.
#include "sfaeFaceScene.h"
#include "vtkSFAEFaceSource.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace
{
struct View
{
  const char* name;
  double eye[3], focus[3], angle;
  bool wire;
};

std::string galleryDir()
{
  if (const char* d = std::getenv("SFAE_GALLERY_DIR"); d && *d) return d;
  const auto d = std::filesystem::path(SFAE_BINARY_DIR) / "gallery";
  std::filesystem::create_directories(d);
  return d.string();
}

TEST(FaceGallery, RendersTheFaceFromAllSides)
{
  vtkNew<vtkSFAEFaceSource> face;
  face->Update();
  // The scene `sfae render` and the viewer use (material, light rig, bounce from below), so the
  // pictures show the face as users see it; a flat background keeps the coverage check simple.
  sfae::FaceScene scene;
  scene.setInputConnection(face->GetOutputPort());
  scene.faceMapper()->SetResolveCoincidentTopologyToPolygonOffset();
  vtkNew<vtkPolyDataMapper> wireMapper;
  wireMapper->SetInputConnection(face->GetOutputPort());
  wireMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> wire;
  wire->SetMapper(wireMapper);
  wire->GetProperty()->SetRepresentationToWireframe();
  wire->GetProperty()->SetColor(0.15, 0.1, 0.1);
  wire->GetProperty()->LightingOff();

  vtkRenderer* ren = scene.renderer();
  ren->AddActor(wire);
  ren->GradientBackgroundOff();
  ren->SetBackground(0.24, 0.26, 0.3);
  ren->UseFXAAOn();
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->AddRenderer(ren);
  win->SetSize(800, 800);

  const View views[] = {
      {"face_front", {0, 2, 60}, {0, 2, 0}, 30, false},
      {"face_side", {60, 2, 0}, {0, 2, 0}, 30, false},
      {"face_three_quarter", {40, 5, 45}, {0, 2, 0}, 30, false},
      {"closeup_mouth", {1.5, -2.5, 40}, {0, -3.1, 10}, 11, true},
      {"closeup_eye", {4.5, 4.0, 40}, {3.1, 3.5, 9}, 8, true},
      {"closeup_forehead", {0, 9, 45}, {0, 8, 8}, 17, true},
      {"closeup_nasolabial", {12, -1, 36}, {2.6, -2.4, 9.5}, 11, true},
  };
  const std::string dir = galleryDir();
  for (const View& v : views)
  {
    wire->SetVisibility(v.wire);
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetPosition(v.eye);
    cam->SetFocalPoint(v.focus);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(v.angle);
    ren->ResetCameraClippingRange();
    win->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(win);
    grab->ShouldRerenderOff();
    grab->Update();
    vtkImageData* img = grab->GetOutput();
    // the face covers a good part of the frame and is not black
    auto* px = vtkUnsignedCharArray::SafeDownCast(img->GetPointData()->GetScalars());
    ASSERT_NE(px, nullptr);
    long covered = 0, bright = 0;
    for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
    {
      const double r = px->GetComponent(i, 0), g = px->GetComponent(i, 1),
                   b = px->GetComponent(i, 2);
      if (std::abs(r - 0.24 * 255) + std::abs(g - 0.26 * 255) + std::abs(b - 0.3 * 255) > 12)
        ++covered;
      if (r > 150 && r > b) ++bright;
    }
    const double frac = double(covered) / px->GetNumberOfTuples();
    EXPECT_GT(frac, 0.2) << v.name;
    EXPECT_GT(bright, 1000) << v.name << ": no lit skin";
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    const std::string file = dir + "/" + v.name + ".png";
    png->SetFileName(file.c_str());
    png->Write();
    EXPECT_TRUE(std::filesystem::exists(file));
  }
}
} // namespace
