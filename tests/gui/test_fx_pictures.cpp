// Rendering checks and gallery pictures of the effects filters (furrows, wrinkles, frown).
// The wrinkle check reads the luminance along a vertical line over the forehead: raised brows
// must turn a smooth ramp into alternating light and dark bands.
#include "../unit/test_fx_model.h"

#include "sfaeDiagnostics.h"
#include "vtkSFAEAuxiliaryDeformFilter.h"
#include "vtkSFAEFurrowFilter.h"
#include "vtkSFAEPointNormals.h"
#include "vtkSFAEWrinkleFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
using namespace fxtest;

struct View
{
  double position[3];
  double focal[3];
  double viewAngle = 30;
};

// Renders `model` offscreen (no multisampling, fixed size) with its BaseColor when it has one,
// point normals, Gouraud, a key light from above-left-front and a weak fill.
vtkSmartPointer<vtkImageData> render(vtkPolyData* model, const View& view, int w, int h)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(model);
  if (model->GetPointData()->GetArray("BaseColor"))
  {
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("BaseColor");
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToGouraud();
  actor->GetProperty()->SetColor(0.86, 0.68, 0.58);
  actor->GetProperty()->SetAmbient(0.12);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.12);
  actor->GetProperty()->SetSpecularPower(18);

  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetBackground(0.16, 0.17, 0.2);
  ren->AutomaticLightCreationOff();
  vtkNew<vtkLight> key, fill;
  key->SetLightTypeToSceneLight();
  key->SetPosition(view.focal[0] + 30, view.focal[1] + 45, view.focal[2] + 60);
  key->SetFocalPoint(view.focal);
  key->SetIntensity(0.95);
  fill->SetLightTypeToSceneLight();
  fill->SetPosition(view.focal[0] - 40, view.focal[1] - 10, view.focal[2] + 40);
  fill->SetFocalPoint(view.focal);
  fill->SetIntensity(0.3);
  ren->AddLight(key);
  ren->AddLight(fill);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(view.position);
  cam->SetFocalPoint(view.focal);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(view.viewAngle);
  ren->ResetCameraClippingRange();

  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetSize(w, h);
  win->AddRenderer(ren);
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->DeepCopy(grab->GetOutput());
  return img;
}

[[maybe_unused]] std::string galleryPath(const std::string& name)
{
  // SFAE_SOURCE_DATA_DIR is <source>/data; the gallery is <source>/examples/gallery.
  return std::string(SFAE_SOURCE_DATA_DIR) + "/../examples/gallery/" + name;
}

void savePng(vtkImageData* img, const std::string& path)
{
  sfae::writeFileAtomically(path,
                            [&](const std::string& tmp)
                            {
                              vtkNew<vtkPNGWriter> png;
                              png->SetFileName(tmp.c_str());
                              png->SetInputData(img);
                              png->Write();
                              if (png->GetErrorCode() != 0)
                                throw std::runtime_error("cannot write " + tmp);
                            });
}

/// Luminance (0..255) of pixel (x, y), y counted from the bottom as VTK does.
double luminance(vtkImageData* img, int x, int y)
{
  auto* px = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
  return 0.299 * px[0] + 0.587 * px[1] + 0.114 * px[2];
}

struct Profile
{
  std::vector<double> values;
  /// Local extrema whose prominence over both neighbours' running extremes exceeds `minSwing`.
  int extrema(double minSwing) const
  {
    int count = 0;
    int dir = 0; // +1 rising, -1 falling
    double anchor = values.empty() ? 0 : values[0];
    for (double v : values)
    {
      if (dir >= 0 && v < anchor - minSwing)
      {
        if (dir == 1) ++count; // a maximum was passed
        dir = -1;
        anchor = v;
      }
      else if (dir <= 0 && v > anchor + minSwing)
      {
        if (dir == -1) ++count; // a minimum was passed
        dir = 1;
        anchor = v;
      }
      else if ((dir >= 0 && v > anchor) || (dir <= 0 && v < anchor))
      {
        anchor = v;
      }
    }
    return count;
  }
  /// Variance of the second difference: how much the profile wiggles, ignoring smooth ramps.
  double wiggle() const
  {
    std::vector<double> d2;
    for (size_t i = 1; i + 1 < values.size(); ++i)
      d2.push_back(values[i - 1] - 2 * values[i] + values[i + 1]);
    double mean = 0, var = 0;
    for (double v : d2)
      mean += v / d2.size();
    for (double v : d2)
      var += (v - mean) * (v - mean) / d2.size();
    return var;
  }
};

Profile verticalProfile(vtkImageData* img, int x, int y0, int y1)
{
  Profile p;
  for (int y = y0; y <= y1; ++y)
    p.values.push_back(luminance(img, x, y));
  return p;
}

// The synthetic patch through the effects chain as the engine orders it (without the FAP
// deform filter, whose part the test model plays: Displacement and FAPValues set by hand).
vtkSmartPointer<vtkPolyData> effectsChain(vtkPolyData* frame, bool furrows)
{
  vtkNew<vtkSFAEAuxiliaryDeformFilter> aux;
  vtkNew<vtkSFAEFurrowFilter> furrow;
  vtkNew<vtkSFAEPointNormals> normals;
  vtkNew<vtkSFAEWrinkleFilter> wrinkle;
  aux->SetInputData(frame);
  furrow->SetInputConnection(aux->GetOutputPort());
  furrow->SetBulgeScale(furrows ? 1.0 : 0.0);
  normals->SetInputConnection(furrow->GetOutputPort());
  wrinkle->SetInputConnection(normals->GetOutputPort());
  wrinkle->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(wrinkle->GetOutput());
  return out;
}

} // namespace

TEST(FxPictures, RaisedBrowsDrawBandsAcrossTheForehead)
{
  auto model = makeModel();
  const View view{{0, 6, 40}, {0, 6, 8}, 18};
  const int w = 400, h = 400;
  auto neutral = effectsChain(frameOf(model), true);
  auto raisedFrame = frameOf(model);
  for (int fap : {31, 32, 33, 34, 35, 36})
    setFap(raisedFrame, fap, 300);
  auto raised = effectsChain(raisedFrame, true);
  auto a = render(neutral, view, w, h);
  auto b = render(raised, view, w, h);
  savePng(b, std::string(SFAE_BINARY_DIR) + "/fx_patch_wrinkles.png");

  // A vertical line at x = 2 cm from y = 3.5 to 8.5 cm: where is it on the screen? The camera
  // looks down -z at (0, 6, 8) with an 18 degree view angle from 32 cm: 1 cm ~ h / (2 * 32 *
  // tan 9deg) pixels.
  const double pxPerCm = h / (2 * 32 * std::tan(9 * 3.14159265358979 / 180));
  const int x = static_cast<int>(w / 2 + 2 * pxPerCm);
  const int y0 = static_cast<int>(h / 2 + (3.5 - 6) * pxPerCm);
  const int y1 = static_cast<int>(h / 2 + (8.5 - 6) * pxPerCm);
  const Profile pa = verticalProfile(a, x, y0, y1), pb = verticalProfile(b, x, y0, y1);
  std::cout << "forehead profile: extrema " << pa.extrema(6) << " -> " << pb.extrema(6)
            << ", wiggle " << pa.wiggle() << " -> " << pb.wiggle() << "\n";
  EXPECT_LE(pa.extrema(6), 1) << "a neutral forehead shades smoothly";
  EXPECT_GE(pb.extrema(6), 6) << "raised brows: alternating light and dark bands";
  EXPECT_GT(pb.wiggle(), 10 * pa.wiggle() + 0.5);
}

TEST(FxPictures, PatchSmileShowsACreaseAtTheNasolabialLine)
{
  auto model = makeModel();
  const View view{{14, -2, 36}, {1.5, -2.5, 8}, 22};
  auto frame = frameOf(model);
  applySmile(frame, 0.6, 120);
  auto with = effectsChain(frame, true);
  auto without = effectsChain(frame, false);
  auto a = render(with, view, 500, 500);
  auto b = render(without, view, 500, 500);
  savePng(a, std::string(SFAE_BINARY_DIR) + "/fx_patch_furrow.png");
  savePng(b, std::string(SFAE_BINARY_DIR) + "/fx_patch_nofurrow.png");
}
