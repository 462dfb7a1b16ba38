// Pictures of the FAP deformation (vtkSFAEFapDeformFilter -> vtkSFAEPointNormals ->
// vtkSFAEHeadPoseFilter) into examples/gallery/: smile, frown, raised brows, the six
// expressions, four visemes, head and eyes turned. Each is checked against the neutral
// rendering: the face is there and the expression changed the region it should.
#include "../unit/test_fap_deform_mesh.h"
#include "sfaeDiagnostics.h"
#include "sfaeMath.h"
#include "sfaeShading.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEHeadPoseFilter.h"
#include "vtkSFAEPointNormals.h"

#include "gallery_path.h"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <map>

namespace
{
using Setup = std::function<void(vtkSFAEFapDeformFilter*)>;
constexpr int kWidth = 600, kHeight = 700;

using sfae::test::galleryPath;

vtkPolyData* face()
{
  static vtkSmartPointer<vtkPolyData> model = sfaetest::makeFace();
  return model;
}

/// An image region as fractions of width and height (y from the bottom): x0, x1, y0, y1.
using Box = std::array<double, 4>;

struct Shot
{
  std::vector<unsigned char> rgb; // kWidth x kHeight, bottom row first
  Box mouth{}, brows{};           // where the neutral face's lips and brows are in the picture
  double diffIn(const Shot& o, const Box& b) const { return diffIn(o, b[0], b[1], b[2], b[3]); }
  double diffIn(const Shot& o, double x0, double x1, double y0, double y1) const
  {
    double sum = 0;
    int n = 0;
    for (int y = int(y0 * kHeight); y < int(y1 * kHeight); ++y)
      for (int x = int(x0 * kWidth); x < int(x1 * kWidth); ++x, ++n)
        for (int c = 0; c < 3; ++c)
          sum +=
              std::abs(int(rgb[3 * (y * kWidth + x) + c]) - int(o.rgb[3 * (y * kWidth + x) + c]));
    return n ? sum / n : 0;
  }
  double coverage() const // fraction of pixels that are not the background
  {
    int n = 0;
    for (size_t i = 0; i < rgb.size(); i += 3)
      n += (rgb[i] != 40 || rgb[i + 1] != 44 || rgb[i + 2] != 52) ? 1 : 0;
    return double(n) / (kWidth * kHeight);
  }
};

// Renders the face deformed by `setup`; three-quarter view when `turned`.
Shot render(const Setup& setup, const std::string& png, double azimuth = 0)
{
  vtkNew<vtkSFAEFapDeformFilter> deform;
  deform->SetInputData(face());
  setup(deform);
  vtkNew<vtkSFAEPointNormals> normals;
  normals->SetInputConnection(deform->GetOutputPort());
  vtkNew<vtkSFAEHeadPoseFilter> head;
  head->SetInputConnection(normals->GetOutputPort());
  head->Update();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(head->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("BaseColor");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  sfae::applyShading(actor, sfae::ShadingMode::Gouraud); // lit per vertex, as the viewer
  actor->GetProperty()->SetSpecular(0.12);
  actor->GetProperty()->SetSpecularPower(18);
  actor->GetProperty()->SetDiffuse(0.85);
  actor->GetProperty()->SetAmbient(0.12);

  vtkNew<vtkRenderer> ren;
  ren->AddActor(actor);
  ren->SetBackground(40 / 255.0, 44 / 255.0, 52 / 255.0);
  ren->RemoveAllLights();
  vtkNew<vtkLight> key, fill, rim;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-0.6, 0.7, 1);
  key->SetIntensity(0.85);
  fill->SetLightTypeToCameraLight();
  fill->SetPosition(0.8, -0.1, 1);
  fill->SetIntensity(0.4);
  rim->SetLightTypeToCameraLight();
  rim->SetPosition(0, 0.4, -1);
  rim->SetIntensity(0.2);
  ren->AddLight(key);
  ren->AddLight(fill);
  ren->AddLight(rim);

  // Frame the face from the neutral feature points (hairline 11.1 to chin 2.1).
  double bounds[6];
  face()->GetBounds(bounds);
  vtkDataArray* codes = face()->GetFieldData()->GetArray("FeaturePointCodes");
  vtkDataArray* pos = face()->GetFieldData()->GetArray("FeaturePointPositions");
  double chin[3] = {0, 0, 0}, hair[3] = {0, 0, 0}, nose[3] = {0, 0, 0};
  for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
  {
    const int c = static_cast<int>(codes->GetComponent(k, 0));
    if (c == 201) pos->GetTuple(k, chin);
    if (c == 1101) pos->GetTuple(k, hair);
    if (c == 903) pos->GetTuple(k, nose);
  }
  const double cy = 0.5 * (chin[1] + hair[1]) - 0.3;
  const double h = (hair[1] - chin[1]) * 1.35;
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0, cy, nose[2] - 3.0);
  cam->SetPosition(0, cy, nose[2] - 3.0 + 60);
  cam->SetViewUp(0, 1, 0);
  cam->SetViewAngle(2 * std::atan(0.5 * h / 60) * 180 / sfae::kPi);
  cam->Azimuth(azimuth);
  ren->ResetCameraClippingRange();

  vtkNew<vtkRenderWindow> win;
  Shot shot;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetSize(kWidth, kHeight);
  win->AddRenderer(ren);
  ren->UseFXAAOn();
  win->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  // The regions the checks compare, from the neutral feature points seen through this camera,
  // with a margin: the outer lip contour (8.x) and the brows (4.1-4.6).
  auto boxOf = [&](std::initializer_list<int> fps, double mx, double below, double above)
  {
    Box b{1, 0, 1, 0};
    for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
    {
      const int c = static_cast<int>(codes->GetComponent(k, 0));
      if (std::find(fps.begin(), fps.end(), c) == fps.end()) continue;
      double p[3];
      pos->GetTuple(k, p);
      ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
      ren->WorldToDisplay();
      const double* d = ren->GetDisplayPoint();
      b = {std::min(b[0], d[0] / kWidth), std::max(b[1], d[0] / kWidth),
           std::min(b[2], d[1] / kHeight), std::max(b[3], d[1] / kHeight)};
    }
    return Box{std::max(0.0, b[0] - mx), std::min(1.0, b[1] + mx), std::max(0.0, b[2] - below),
               std::min(1.0, b[3] + above)};
  };
  shot.mouth = boxOf({801, 802, 803, 804, 805, 806, 807, 808}, 0.06, 0.06, 0.04);
  shot.brows = boxOf({401, 402, 403, 404, 405, 406}, 0.08, 0.03, 0.07);
  const auto* p = static_cast<unsigned char*>(img->GetScalarPointer());
  const int nc = img->GetNumberOfScalarComponents();
  shot.rgb.resize(3 * kWidth * kHeight);
  for (int i = 0; i < kWidth * kHeight; ++i)
    for (int c = 0; c < 3; ++c)
      shot.rgb[3 * i + c] = p[nc * i + c];
  if (!png.empty())
    sfae::writeFileAtomically(galleryPath(png),
                              [&](const std::string& tmp)
                              {
                                vtkNew<vtkPNGWriter> w;
                                w->SetFileName(tmp.c_str());
                                w->SetInputConnection(grab->GetOutputPort());
                                w->Write();
                              });
  return shot;
}

int F(const char* name)
{
  return *sfae::fapByName(name);
}

Setup faps(std::map<std::string, double> values)
{
  return [values](vtkSFAEFapDeformFilter* f)
  {
    for (const auto& [n, v] : values)
      f->SetFap(F(n.c_str()), v);
  };
}

const Shot& neutral()
{
  static Shot s = render([](vtkSFAEFapDeformFilter*) {}, "deform_neutral.png");
  return s;
}
} // namespace

TEST(DeformPictures, Smile)
{
  ASSERT_GT(neutral().coverage(), 0.2);
  const Shot s = render(faps({{"raise_l_cornerlip", 150},
                              {"raise_r_cornerlip", 150},
                              {"raise_l_cornerlip_o", 170},
                              {"raise_r_cornerlip_o", 170},
                              {"stretch_l_cornerlip_o", 120},
                              {"stretch_r_cornerlip_o", 120},
                              {"lift_l_cheek", 60},
                              {"lift_r_cheek", 60}}),
                        "deform_smile.png");
  EXPECT_GT(s.diffIn(neutral(), neutral().mouth), 3 * s.diffIn(neutral(), neutral().brows) + 0.5);
}

TEST(DeformPictures, FrownAndRaisedBrows)
{
  const Shot frown = render(faps({{"raise_l_i_eyebrow", -180},
                                  {"raise_r_i_eyebrow", -180},
                                  {"raise_l_m_eyebrow", -100},
                                  {"raise_r_m_eyebrow", -100},
                                  {"squeeze_l_eyebrow", 110},
                                  {"squeeze_r_eyebrow", 110}}),
                            "deform_frown.png");
  const Shot raised = render(faps({{"raise_l_i_eyebrow", 250},
                                   {"raise_r_i_eyebrow", 250},
                                   {"raise_l_m_eyebrow", 300},
                                   {"raise_r_m_eyebrow", 300},
                                   {"raise_l_o_eyebrow", 220},
                                   {"raise_r_o_eyebrow", 220}}),
                             "deform_brows_raised.png");
  for (const Shot* s : {&frown, &raised})
    EXPECT_GT(s->diffIn(neutral(), neutral().brows),
              3 * s->diffIn(neutral(), neutral().mouth) + 0.5);
}

TEST(DeformPictures, Expressions)
{
  for (const auto& e : sfae::expressionTable())
  {
    if (e.code == 0) continue;
    const Shot s = render([&](vtkSFAEFapDeformFilter* f) { f->SetExpression(e.code, 63, 0, 0); },
                          "expr_" + std::string(e.name) + ".png");
    EXPECT_GT(s.diffIn(neutral(), 0, 1, 0, 1), 0.3) << e.name;
  }
}

TEST(DeformPictures, Visemes)
{
  for (const char* name : {"aa", "ou", "PP", "FF"})
  {
    int code = -1;
    for (const auto& v : sfae::visemeTable())
      if (v.name == name) code = v.code;
    std::string file = std::string("viseme_") + name + ".png";
    for (char& c : file)
      c = static_cast<char>(std::tolower(c));
    const Shot s = render([&](vtkSFAEFapDeformFilter* f) { f->SetViseme(code, 0, 63); }, file);
    EXPECT_GT(s.diffIn(neutral(), neutral().mouth), s.diffIn(neutral(), neutral().brows)) << name;
  }
}

TEST(DeformPictures, HeadAndEyesTurned)
{
  const Shot s = render(faps({{"head_yaw", 25000},
                              {"head_pitch", 6000},
                              {"yaw_l_eyeball", 30000},
                              {"yaw_r_eyeball", 30000}}),
                        "deform_head_eyes.png");
  EXPECT_GT(s.diffIn(neutral(), 0, 1, 0, 1), 2.0);
}
