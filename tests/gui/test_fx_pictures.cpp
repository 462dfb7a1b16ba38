// Rendering checks and gallery pictures of the effects filters (furrows, wrinkles, frown).
// The wrinkle check reads the luminance along a vertical line over the forehead: raised brows
// must turn a smooth ramp into alternating light and dark bands.
#include "../unit/test_fx_model.h"
#include "sfaeShading.h"

#include "sfaeDiagnostics.h"
#include "vtkSFAEAuxiliaryDeformFilter.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEFurrowFilter.h"
#include "vtkSFAEHeadPoseFilter.h"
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

#include "gallery_path.h"

#include <gtest/gtest.h>

#include <algorithm>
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

// An offscreen scene of one model (no multisampling, fixed size) with its BaseColor when it has
// one, point normals, SFAE's Gouraud (lit per vertex, sfaeShading.h), a key light from
// above-left-front and a weak fill.
struct Scene
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkImageData> image;

  Scene(vtkPolyData* model, const View& view, int w, int h)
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
    sfae::applyShading(actor, sfae::ShadingMode::Gouraud);
    actor->GetProperty()->SetColor(0.86, 0.68, 0.58);
    actor->GetProperty()->SetAmbient(0.12);
    actor->GetProperty()->SetDiffuse(0.8);
    actor->GetProperty()->SetSpecular(0.12);
    actor->GetProperty()->SetSpecularPower(18);

    renderer->AddActor(actor);
    renderer->SetBackground(0.16, 0.17, 0.2);
    renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> key, fill;
    key->SetLightTypeToSceneLight();
    key->SetPosition(view.focal[0] + 30, view.focal[1] + 45, view.focal[2] + 60);
    key->SetFocalPoint(view.focal);
    key->SetIntensity(0.95);
    fill->SetLightTypeToSceneLight();
    fill->SetPosition(view.focal[0] - 40, view.focal[1] - 10, view.focal[2] + 40);
    fill->SetFocalPoint(view.focal);
    fill->SetIntensity(0.3);
    renderer->AddLight(key);
    renderer->AddLight(fill);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetPosition(view.position);
    cam->SetFocalPoint(view.focal);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(view.viewAngle);
    renderer->ResetCameraClippingRange();

    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(w, h);
    window->AddRenderer(renderer);
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
  }

  /// Display coordinates (pixels, origin bottom-left) of a world point.
  std::array<double, 2> project(const double p[3])
  {
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    return {d[0], d[1]};
  }
};

using sfae::test::galleryPath;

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
  /// Until the profile has moved by minSwing in one direction, the range seen so far is the
  /// reference (following every step would miss a smooth ramp of small steps, which is what
  /// Gouraud shading draws).
  int extrema(double minSwing) const
  {
    if (values.empty()) return 0;
    int count = 0;
    int dir = 0; // +1 rising, -1 falling, 0 not known yet
    double hi = values[0], lo = values[0], anchor = values[0];
    for (double v : values)
    {
      if (dir == 0)
      {
        hi = std::max(hi, v);
        lo = std::min(lo, v);
        if (v < hi - minSwing)
          dir = -1, anchor = v;
        else if (v > lo + minSwing)
          dir = 1, anchor = v;
      }
      else if (dir == 1)
      {
        if (v > anchor)
          anchor = v;
        else if (v < anchor - minSwing)
          ++count, dir = -1, anchor = v; // a maximum was passed
      }
      else
      {
        if (v < anchor)
          anchor = v;
        else if (v > anchor + minSwing)
          ++count, dir = 1, anchor = v; // a minimum was passed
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

// The forehead vertex nearest to ForeheadU = u on `row`.
vtkIdType foreheadVertex(vtkPolyData* model, double u, int row)
{
  vtkDataArray* rows = model->GetPointData()->GetArray("ForeheadRow");
  vtkDataArray* us = model->GetPointData()->GetArray("ForeheadU");
  vtkIdType best = -1;
  double bestDu = 1e9;
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
    if (static_cast<int>(rows->GetComponent(i, 0)) == row &&
        std::abs(us->GetComponent(i, 0) - u) < bestDu)
    {
      bestDu = std::abs(us->GetComponent(i, 0) - u);
      best = i;
    }
  return best;
}

int topForeheadRow(vtkPolyData* model)
{
  vtkDataArray* rows = model->GetPointData()->GetArray("ForeheadRow");
  double range[2];
  rows->GetRange(range, 0);
  return static_cast<int>(range[1]);
}

// Renders the forehead of `first` and `second` (same camera) and reads the luminance along the
// screen line through the forehead column at ForeheadU = u, from row 2 to two rows below the top
// (the brow line and the hairline have their own shading); saves the second picture as
// `picture` when it is not empty.
std::pair<Profile, Profile> foreheadProfiles(vtkPolyData* first, vtkPolyData* second,
                                             const View& view, double u, const std::string& picture)
{
  const int w = 500, h = 500;
  Scene a(first, view, w, h), b(second, view, w, h);
  if (!picture.empty()) savePng(b.image, picture);
  const int top = topForeheadRow(first);
  double p0[3], p1[3];
  first->GetPoint(foreheadVertex(first, u, 2), p0);
  first->GetPoint(foreheadVertex(first, u, top - 2), p1);
  const auto d0 = a.project(p0), d1 = a.project(p1);
  Profile pa, pb;
  EXPECT_GT(d1[1] - d0[1], 40) << "the forehead must be tall enough on screen";
  for (int y = static_cast<int>(d0[1]); y <= static_cast<int>(d1[1]); ++y)
  {
    const double t = (y - d0[1]) / (d1[1] - d0[1]);
    const int x = static_cast<int>(std::lround(d0[0] + t * (d1[0] - d0[0])));
    pa.values.push_back(luminance(a.image, x, y));
    pb.values.push_back(luminance(b.image, x, y));
  }
  std::cout << "forehead profile over " << pa.values.size() << " px: extrema " << pa.extrema(6)
            << " -> " << pb.extrema(6) << ", wiggle " << pa.wiggle() << " -> " << pb.wiggle()
            << "\n";
  return {pa, pb};
}

// Neutral brows shade smoothly; raised ones show alternating light and dark bands.
void expectBands(vtkPolyData* neutral, vtkPolyData* raised, const View& view, double u,
                 const std::string& picture)
{
  const auto [pa, pb] = foreheadProfiles(neutral, raised, view, u, picture);
  // A neutral forehead shades smoothly: on the face, up from the brow, the brow ridge's
  // highlight, the hollow above it and the forehead's broad highlight (3 extrema), on the patch
  // a plain ramp. Raised brows add at least two light and dark bands.
  EXPECT_LE(pa.extrema(6), 3) << "a neutral forehead shades smoothly";
  EXPECT_GE(pb.extrema(6), pa.extrema(6) + 4) << "raised brows: alternating light and dark bands";
  EXPECT_GT(pb.wiggle(), 5 * pa.wiggle() + 0.2);
}

} // namespace

TEST(FxPictures, RaisedBrowsDrawBandsAcrossThePatchForehead)
{
  auto model = makeModel();
  auto neutral = effectsChain(frameOf(model), true);
  auto raisedFrame = frameOf(model);
  for (int fap : {31, 32, 33, 34, 35, 36})
    setFap(raisedFrame, fap, 300);
  auto raised = effectsChain(raisedFrame, true);
  expectBands(neutral, raised, View{{0, 6, 40}, {0, 6, 8}, 18}, 0.3,
              std::string(SFAE_BINARY_DIR) + "/fx_patch_wrinkles.png");
}

TEST(FxPictures, PatchSmileShowsACreaseAtTheNasolabialLine)
{
  auto model = makeModel();
  const View view{{14, -2, 36}, {1.5, -2.5, 8}, 22};
  auto frame = frameOf(model);
  applySmile(frame, 0.6, 120);
  auto with = effectsChain(frame, true);
  auto without = effectsChain(frame, false);
  Scene a(with, view, 500, 500), b(without, view, 500, 500);
  savePng(a.image, std::string(SFAE_BINARY_DIR) + "/fx_patch_furrow.png");
  savePng(b.image, std::string(SFAE_BINARY_DIR) + "/fx_patch_nofurrow.png");
  // The furrow changes the shading on the cheek side of the line, and nothing on the forehead.
  vtkDataArray* areas = with->GetPointData()->GetArray("SpecificArea");
  double cheekDiff = 0, foreheadDiff = 0;
  int cheekN = 0, foreheadN = 0;
  for (vtkIdType i = 0; i < with->GetNumberOfPoints(); ++i)
  {
    const int ar = static_cast<int>(areas->GetComponent(i, 0));
    const bool cheek = ar == area("nasolabial_outer_l");
    const bool forehead = ar == area("forehead");
    if (!cheek && !forehead) continue;
    double p[3];
    with->GetPoint(i, p);
    const auto d = a.project(p);
    const int x = static_cast<int>(d[0]), y = static_cast<int>(d[1]);
    if (x < 0 || y < 0 || x >= 500 || y >= 500) continue;
    const double diff = std::abs(luminance(a.image, x, y) - luminance(b.image, x, y));
    (cheek ? cheekDiff : foreheadDiff) += diff;
    ++(cheek ? cheekN : foreheadN);
  }
  ASSERT_GT(cheekN, 20);
  ASSERT_GT(foreheadN, 20);
  std::cout << "mean luminance change: cheek side " << cheekDiff / cheekN << ", forehead "
            << foreheadDiff / foreheadN << "\n";
  EXPECT_GT(cheekDiff / cheekN, 1.5);
  EXPECT_EQ(foreheadDiff, 0);
}

// ---------------------------------------------------------------------------------------------
// The built-in face through the whole chain.

namespace
{

struct FaceChain
{
  vtkNew<vtkSFAEFaceSource> face;
  vtkNew<vtkSFAEFapDeformFilter> deform;
  vtkNew<vtkSFAEAuxiliaryDeformFilter> aux;
  vtkNew<vtkSFAEFurrowFilter> furrow;
  vtkNew<vtkSFAEPointNormals> normals;
  vtkNew<vtkSFAEWrinkleFilter> wrinkle;
  vtkNew<vtkSFAEHeadPoseFilter> pose;

  FaceChain()
  {
    deform->SetInputConnection(face->GetOutputPort());
    aux->SetInputConnection(deform->GetOutputPort());
    furrow->SetInputConnection(aux->GetOutputPort());
    normals->SetInputConnection(furrow->GetOutputPort());
    wrinkle->SetInputConnection(normals->GetOutputPort());
    pose->SetInputConnection(wrinkle->GetOutputPort());
  }
  vtkSmartPointer<vtkPolyData> run(const std::vector<std::pair<int, double>>& faps)
  {
    deform->ResetFaps();
    for (const auto& [n, v] : faps)
      deform->SetFap(n, v);
    pose->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(pose->GetOutput());
    return out;
  }
};

// Joy's mouth and cheeks (data/expressions.json "joy" without the jaw and brows).
const std::vector<std::pair<int, double>> kSmile = {{12, 180}, {13, 180}, {59, 200}, {60, 200},
                                                    {6, 90},   {7, 90},   {53, 110}, {54, 110},
                                                    {41, 110}, {42, 110}, {21, 120}, {22, 120}};
const std::vector<std::pair<int, double>> kRaisedBrows = {{31, 260}, {32, 260}, {33, 240},
                                                          {34, 240}, {35, 200}, {36, 200}};
const std::vector<std::pair<int, double>> kFrown = {{37, 160},  {38, 160},  {31, -170}, {32, -170},
                                                    {33, -110}, {34, -110}, {35, -40},  {36, -40}};

std::array<double, 3> fpPosition(vtkPolyData* model, int code)
{
  vtkDataArray* codes = model->GetFieldData()->GetArray("FeaturePointCodes");
  vtkDataArray* pos = model->GetFieldData()->GetArray("FeaturePointPositions");
  for (vtkIdType i = 0; i < codes->GetNumberOfTuples(); ++i)
    if (static_cast<int>(codes->GetComponent(i, 0)) == code)
    {
      std::array<double, 3> p;
      pos->GetTuple(i, p.data());
      return p;
    }
  return {0, 0, 0};
}

// Mean |luminance difference| at the projected vertices of the named areas.
double meanChange(Scene& a, Scene& b, vtkPolyData* model, const std::vector<std::string>& names,
                  int w, int h)
{
  vtkDataArray* areas = model->GetPointData()->GetArray("SpecificArea");
  auto* areaNames =
      vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  std::vector<int> ids;
  for (vtkIdType i = 0; i < areaNames->GetNumberOfValues(); ++i)
    for (const auto& n : names)
      if (areaNames->GetValue(i) == n) ids.push_back(static_cast<int>(i));
  double sum = 0;
  int count = 0;
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    const int ar = static_cast<int>(areas->GetComponent(i, 0));
    if (std::find(ids.begin(), ids.end(), ar) == ids.end()) continue;
    double p[3], n[3];
    model->GetPoint(i, p);
    model->GetPointData()->GetNormals()->GetTuple(i, n);
    // Vertices facing away may project onto other geometry (the scalp onto the cheek).
    const double* eye = a.renderer->GetActiveCamera()->GetPosition();
    if ((eye[0] - p[0]) * n[0] + (eye[1] - p[1]) * n[1] + (eye[2] - p[2]) * n[2] <= 0) continue;
    const auto d = a.project(p);
    const int x = static_cast<int>(d[0]), y = static_cast<int>(d[1]);
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    sum += std::abs(luminance(a.image, x, y) - luminance(b.image, x, y));
    ++count;
  }
  return count ? sum / count : 0.0;
}

} // namespace

TEST(FxPictures, SmileShowsTheNasolabialFurrowAndTheCheekBulge)
{
  FaceChain chain;
  auto with = chain.run(kSmile);
  chain.furrow->SetBulgeScale(0);
  auto without = chain.run(kSmile);
  const auto mouth = fpPosition(with, 803);
  const View view{{14, mouth[1] + 6, mouth[2] + 34}, {0.5, mouth[1] + 1.5, mouth[2] - 2}, 22};
  const int w = 600, h = 600;
  Scene a(with, view, w, h), b(without, view, w, h);
  savePng(a.image, galleryPath("fx_smile_furrow.png"));
  savePng(b.image, galleryPath("fx_smile_nofurrow.png"));
  const double cheek = meanChange(a, b, with, {"nasolabial_outer_l", "cheek_l"}, w, h);
  const double forehead = meanChange(a, b, with, {"forehead"}, w, h);
  std::cout << "furrow on/off, mean luminance change: cheek " << cheek << ", forehead " << forehead
            << "\n";
  // K1 0.9 (data/furrows.json): the cheek beside the line changes by about 2 grey levels on
  // average, the forehead not at all.
  EXPECT_GT(cheek, 1.5);
  EXPECT_EQ(forehead, 0.0);
  // The bulge is real geometry: zone B rises, zone A not.
  vtkDataArray* bulge = with->GetPointData()->GetArray("FurrowBulge");
  ASSERT_NE(bulge, nullptr);
  double range[2];
  bulge->GetRange(range, 0);
  std::cout << "largest bulge " << range[1] << " cm\n";
  EXPECT_GT(range[1], 0.08);
}

TEST(FxPictures, RaisedBrowsDrawWrinklesOnTheFace)
{
  FaceChain chain;
  auto neutral = chain.run({});
  auto raised = chain.run(kRaisedBrows);
  chain.wrinkle->SetAmplitudeScale(0);
  auto flat = chain.run(kRaisedBrows);
  const auto brow = fpPosition(neutral, 403);
  const View view{{7, brow[1] + 4, brow[2] + 38}, {0, brow[1] + 1.5, brow[2] - 1}, 21};
  // Neutral and raised brows (the test the brief asks for), and raised brows with the wrinkle
  // filter off: the bands must come from the wrinkles, not from the brows' own deformation.
  expectBands(neutral, raised, view, 0.3, galleryPath("fx_wrinkles.png"));
  // The brows' own deformation shades the forehead a little; the wrinkles add several bands.
  const auto [off, on] = foreheadProfiles(flat, raised, view, 0.3, "");
  EXPECT_GE(on.extrema(6), off.extrema(6) + 4);
  EXPECT_GT(on.wiggle(), 2 * off.wiggle());
  Scene flatScene(flat, view, 500, 500);
  savePng(flatScene.image, galleryPath("fx_nowrinkles.png"));
}

// The bridge of the nose wrinkles with raise_nose (data/wrinkles.json "patches", anchored on
// 9.6, 9.7 and 9.12): the same raised nose with the wrinkle filter on and off differs on the
// nose and the glabella, and nowhere else.
TEST(FxPictures, RaisedNoseWrinklesTheBridgeOfTheNose)
{
  FaceChain chain;
  const std::vector<std::pair<int, double>> raisedNose = {{63, 400}};
  auto with = chain.run(raisedNose);
  chain.wrinkle->SetAmplitudeScale(0);
  auto without = chain.run(raisedNose);
  const auto root = fpPosition(with, 906);
  const View view{{4, root[1] + 2, root[2] + 30}, {0, root[1] - 0.3, root[2] - 1}, 16};
  const int w = 600, h = 600;
  Scene a(with, view, w, h), b(without, view, w, h);
  savePng(a.image, galleryPath("fx_nose_wrinkles.png"));
  savePng(b.image, std::string(SFAE_BINARY_DIR) + "/fx_nose_nowrinkles.png");
  const double nose = meanChange(a, b, with, {"nose", "forehead"}, w, h);
  const double elsewhere = meanChange(a, b, with, {"cheek_l", "cheek_r", "upper_lip"}, w, h);
  std::cout << "nose wrinkles on/off, mean luminance change: nose and glabella " << nose
            << ", cheeks and upper lip " << elsewhere << "\n";
  EXPECT_GT(nose, 0.6);
  // A few pixels of those areas border the nose (the screen's area map is per pixel).
  EXPECT_LT(elsewhere, 0.01);
}

TEST(FxPictures, FrownBunchesTheSkinBetweenTheBrows)
{
  FaceChain chain;
  auto with = chain.run(kFrown);
  chain.aux->SetScale(0);
  auto without = chain.run(kFrown);
  const auto brow = fpPosition(with, 401);
  const View view{{7, brow[1] + 3, brow[2] + 32}, {0, brow[1] - 1, brow[2] - 2}, 20};
  const int w = 600, h = 600;
  Scene a(with, view, w, h), b(without, view, w, h);
  savePng(a.image, galleryPath("fx_frown.png"));
  savePng(b.image, std::string(SFAE_BINARY_DIR) + "/fx_frown_noaux.png");
  const double between = meanChange(a, b, with, {"forehead", "nose"}, w, h);
  std::cout << "auxiliary on/off, mean luminance change on forehead+nose " << between << "\n";
  EXPECT_GT(between, 0.5);
}
