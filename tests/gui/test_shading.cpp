// Shading modes (sfaeShading.h) under Xvfb: Gouraud lights the vertices and blends their
// colours (no highlight inside a large triangle, where Phong has one), flat is one colour per
// triangle, the face's wrinkle bands show under Gouraud as under Phong, the
// CLI checks --shading, the viewer's key cycles the mode, and the overlays show in every mode.
#include "../unit/cli_runner.h"
#include "sfaeFacePipeline.h"
#include "sfaeFaceScene.h"
#include "sfaeFaceViewer.h"
#include "sfaeMath.h"
#include "sfaeShading.h"

#include "viewer_keys.h"
#include "window_shot.h"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace sfae;
using sfae::test::runSfae;
using sfae::test::shellQuote;

using sfae::test::grab;
using sfae::test::Shot;

namespace
{

// One large equilateral triangle facing the camera, its centroid on the view axis, with flat
// vertex normals and a directional light from the camera: Phong's highlight sits at the
// centroid, where the view direction meets the mirror direction; at the vertices (27 degrees
// off axis) the highlight has faded to a few percent.
struct TriangleScene
{
  static constexpr int kSize = 300;
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;

  explicit TriangleScene(bool vertexColors)
  {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("Colors");
    colors->SetNumberOfComponents(3);
    for (int k = 0; k < 3; ++k)
    {
      const double a = (90 + 120 * k) * sfae::kPi / 180;
      pts->InsertNextPoint(std::cos(a), std::sin(a), 0);
      normals->InsertNextTuple3(0, 0, 1);
      colors->InsertNextTuple3(k == 0 ? 255 : 0, k == 1 ? 255 : 0, k == 2 ? 255 : 0);
    }
    vtkNew<vtkCellArray> tri;
    const vtkIdType ids[3] = {0, 1, 2};
    tri->InsertNextCell(3, ids);
    mesh->SetPoints(pts);
    mesh->SetPolys(tri);
    mesh->GetPointData()->SetNormals(normals);
    mesh->GetPointData()->SetScalars(colors);
    mapper->SetInputData(mesh);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarVisibility(vertexColors);
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetColor(0.8, 0.5, 0.3);
    p->SetSpecularColor(1, 1, 1); // SetColor set it to the surface colour too
    p->SetAmbient(0.1);
    p->SetDiffuse(0.6);
    p->SetSpecular(0.8);
    p->SetSpecularPower(30);
    renderer->AddActor(actor);
    renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(0, 0, 1);
    light->SetFocalPoint(0, 0, 0);
    renderer->AddLight(light);
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetPosition(0, 0, 2);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(60);
    renderer->ResetCameraClippingRange();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(kSize, kSize);
    window->AddRenderer(renderer);
  }
  Shot render(ShadingMode mode)
  {
    applyShading(actor, mode);
    return grab(window);
  }
  /// Pixels of the disc of `radius` (world units) around the centroid, on screen.
  std::vector<std::pair<int, int>> disc(double radius)
  {
    // World (x, y, 0) is at pixel centre + (x, y) * kSize / (2 * 2 * tan(30 deg)).
    const double scale = kSize / (4 * std::tan(sfae::kPi / 6));
    std::vector<std::pair<int, int>> out;
    const int r = int(radius * scale);
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (dx * dx + dy * dy <= r * r) out.push_back({kSize / 2 + dx, kSize / 2 + dy});
    return out;
  }
};
} // namespace

TEST(Shading, NamesParseAndCycle)
{
  for (ShadingMode m : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Flat})
    EXPECT_EQ(parseShadingMode(shadingModeName(m)), m);
  EXPECT_FALSE(parseShadingMode("Gouraud"));
  EXPECT_FALSE(parseShadingMode(""));
  EXPECT_EQ(nextShadingMode(ShadingMode::Gouraud), ShadingMode::Phong);
  EXPECT_EQ(nextShadingMode(ShadingMode::Phong), ShadingMode::Flat);
  EXPECT_EQ(nextShadingMode(ShadingMode::Flat), ShadingMode::Gouraud);
  FaceScene scene;
  EXPECT_EQ(scene.shading(), ShadingMode::Gouraud) << "Gouraud is the default";
}

TEST(Shading, GouraudHasNoHighlightInsideALargeTriangle)
{
  TriangleScene scene(false);
  const Shot gouraud = scene.render(ShadingMode::Gouraud);
  const Shot phong = scene.render(ShadingMode::Phong);
  const int c = TriangleScene::kSize / 2;
  const double g = gouraud.luminance(c, c), p = phong.luminance(c, c);
  std::cout << "triangle centre luminance: gouraud " << g << ", phong " << p << "\n";
  EXPECT_GT(p, 240) << "Phong: the highlight at the centroid";
  EXPECT_LT(g, p - 60) << "Gouraud: no highlight inside the triangle";
  // The vertices have one colour (by symmetry), so Gouraud's interior is one colour: the blend
  // of equal colours. Phong's falls off from the highlight.
  double gMin = 255, gMax = 0, pMin = 255, pMax = 0;
  for (const auto& [x, y] : scene.disc(0.35))
  {
    gMin = std::min(gMin, gouraud.luminance(x, y));
    gMax = std::max(gMax, gouraud.luminance(x, y));
    pMin = std::min(pMin, phong.luminance(x, y));
    pMax = std::max(pMax, phong.luminance(x, y));
  }
  std::cout << "interior luminance range: gouraud " << gMin << ".." << gMax << ", phong " << pMin
            << ".." << pMax << "\n";
  EXPECT_LE(gMax - gMin, 2.0);
  EXPECT_GT(pMax - pMin, 20.0); // (its peak is clipped at white)
}

TEST(Shading, GouraudBlendsTheLitVertexColours)
{
  // Red, green and blue vertices: at the centroid Gouraud shows the mean of the three lit
  // vertex colours, a dim grey; Phong lights the mean colour there with its full highlight.
  TriangleScene scene(true);
  const Shot gouraud = scene.render(ShadingMode::Gouraud);
  const Shot phong = scene.render(ShadingMode::Phong);
  const int c = TriangleScene::kSize / 2;
  // Lit vertex k: (ambient + diffuse) * colour_k + specular * cos(27 deg)^30 (white light).
  const double cosAtVertex = 2 / std::sqrt(5.0);
  const double spec = 0.8 * std::pow(cosAtVertex, 30);
  const double expected = 255 * ((0.1 + 0.6) / 3 + spec);
  for (int ch = 0; ch < 3; ++ch)
  {
    EXPECT_NEAR(gouraud.at(c, c)[ch], expected, 3) << "channel " << ch;
    EXPECT_GT(phong.at(c, c)[ch], 240) << "channel " << ch;
  }
  // Saturation: a grey at the centre, the pure vertex colour near each vertex.
  const unsigned char* nearTop = gouraud.at(c, c + int(0.8 * (c / (2 * std::tan(sfae::kPi / 6)))));
  EXPECT_GT(int(nearTop[0]) - int(nearTop[1]), 60) << "red near the red vertex";
}

// The vertex shader written for the renderer's lights (sfaeShading.h) gives the generic shader's
// bytes: four directional lights (front and back faces lit in one pass), a mix with a positional
// spot light, and a single light; on a sphere seen from outside and from inside (its back faces).
TEST(Shading, TheShaderWrittenForTheScenesLightsGivesTheGenericBytes)
{
  struct LightSpec
  {
    double x, y, z;
    bool positional;
  };
  const std::vector<std::vector<LightSpec>> setups = {
      {{-0.6, 0.7, 1.0, false},
       {0.9, -0.1, 0.8, false},
       {0.2, 0.6, -1.0, false},
       {0.0, -1.0, 0.55, false}},
      {{-0.6, 0.7, 1.0, false}, {0.5, 0.3, 1.5, true}},
      {{0.3, 0.4, 1.0, false}}};
  for (std::size_t k = 0; k < setups.size(); ++k)
    for (double eye : {3.0, 0.2})
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetThetaResolution(24);
      sphere->SetPhiResolution(16);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(sphere->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.9, 0.7, 0.6);
      actor->GetProperty()->SetSpecular(0.4);
      actor->GetProperty()->SetSpecularPower(12);
      vtkNew<vtkRenderer> renderer;
      renderer->AutomaticLightCreationOff();
      for (const LightSpec& l : setups[k])
      {
        vtkNew<vtkLight> light;
        light->SetLightTypeToCameraLight();
        light->SetPosition(l.x, l.y, l.z);
        light->SetFocalPoint(0, 0, 0);
        light->SetPositional(l.positional);
        light->SetConeAngle(40);
        renderer->AddLight(light);
      }
      renderer->AddActor(actor);
      renderer->GetActiveCamera()->SetPosition(0.1, 0.2, eye);
      renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
      renderer->GetActiveCamera()->SetViewAngle(eye > 1 ? 30 : 100);
      renderer->ResetCameraClippingRange();
      vtkNew<vtkRenderWindow> window;
      window->SetOffScreenRendering(1);
      window->SetMultiSamples(0);
      window->SetSize(160, 160);
      window->AddRenderer(renderer);
      applyShading(actor, ShadingMode::Gouraud);
      const Shot generic = grab(window);
      applyShading(actor, ShadingMode::Gouraud, renderer->GetLights());
      const Shot written = grab(window);
      applyShading(actor, ShadingMode::Phong);
      const Shot phong = grab(window);
      SCOPED_TRACE("lights " + std::to_string(k) + ", eye at " + std::to_string(eye));
      EXPECT_EQ(written.rgb, generic.rgb);
      EXPECT_NE(written.rgb, phong.rgb); // the comparison sees the lighting at all
    }
}

TEST(Shading, FlatIsOneColourPerTriangle)
{
  // A coarse sphere; every triangle gets its own colour in an unlit id picture, then each
  // triangle's pixels (away from its edges) are compared in the shaded pictures.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(8);
  sphere->SetPhiResolution(6);
  sphere->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(sphere->GetOutput());
  vtkNew<vtkUnsignedCharArray> colors; // smooth vertex colours: flat must still hold one
  colors->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    colors->InsertNextTuple3(150 + 200 * p[0], 150 + 200 * p[1], 180);
  }
  mesh->GetPointData()->SetScalars(colors);
  vtkNew<vtkUnsignedCharArray> ids;
  ids->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfCells(); ++i)
    ids->InsertNextTuple3(4 * (i % 64), 255 - 3 * (i % 64), 60 + 100 * (i / 64));
  mesh->GetCellData()->SetScalars(ids);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->RotateX(70);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(20);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  FaceScene rig; // the scene's own lights, in camera coordinates
  renderer->AutomaticLightCreationOff();
  renderer->SetLightCollection(rig.renderer()->GetLights());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(300, 300);
  window->AddRenderer(renderer);
  renderer->ResetCamera();

  mapper->SetScalarModeToUseCellData();
  actor->GetProperty()->LightingOff();
  const Shot id = grab(window);
  actor->GetProperty()->LightingOn();
  mapper->SetScalarModeToUsePointData();
  std::map<ShadingMode, double> spread; // mean over triangles of their distinct colours
  for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong})
  {
    applyShading(actor, mode);
    const Shot shot = grab(window);
    std::map<int, std::set<int>> colorsOf;
    std::map<int, int> maxDiff;
    std::map<int, std::array<int, 3>> first;
    for (int y = 2; y < id.h - 2; ++y)
      for (int x = 2; x < id.w - 2; ++x)
      {
        auto key = [&](int u, int v)
        {
          const unsigned char* p = id.at(u, v);
          return (p[0] << 16) | (p[1] << 8) | p[2];
        };
        const int k = key(x, y);
        bool inside = true; // the 5x5 block around it shows the same triangle
        for (int v = -2; v <= 2 && inside; ++v)
          for (int u = -2; u <= 2 && inside; ++u)
            inside = key(x + u, y + v) == k;
        if (!inside || (id.at(x, y)[0] == 0 && id.at(x, y)[1] == 0 && id.at(x, y)[2] == 0))
          continue;
        const unsigned char* p = shot.at(x, y);
        colorsOf[k].insert((p[0] << 16) | (p[1] << 8) | p[2]);
        if (!first.count(k)) first[k] = {p[0], p[1], p[2]};
        for (int c = 0; c < 3; ++c)
          maxDiff[k] = std::max(maxDiff[k], std::abs(int(p[c]) - first[k][c]));
      }
    ASSERT_GT(colorsOf.size(), 20u) << "triangles seen";
    double sum = 0;
    int worst = 0;
    for (const auto& [k, set] : colorsOf)
    {
      sum += double(set.size());
      worst = std::max(worst, maxDiff[k]);
    }
    spread[mode] = sum / colorsOf.size();
    std::cout << shadingModeName(mode) << ": " << colorsOf.size() << " triangles, " << spread[mode]
              << " colours per triangle on average, largest difference " << worst << "\n";
    // Flat: one colour (the normal comes from screen derivatives: at most one level off).
    if (mode == ShadingMode::Flat)
    {
      EXPECT_LE(worst, 1);
    }
  }
  EXPECT_LT(spread[ShadingMode::Flat], 1.5);
  EXPECT_GT(spread[ShadingMode::Gouraud], 10);
  EXPECT_GT(spread[ShadingMode::Phong], 10);
}

namespace
{
// The face posed by `frame` in the scene of `sfae render`: front camera, 640x640, no FXAA.
Shot renderFace(ShadingMode mode, const FapFrame& frame)
{
  FacePipeline pipeline;
  FaceScene scene;
  scene.setInputConnection(pipeline.outputPort());
  scene.setShading(mode);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(640, 640);
  scene.attach(window);
  pipeline.setFrame(FapFrame{});
  scene.setCamera(CameraPreset::Front);
  pipeline.setFrame(frame);
  return grab(window);
}

// How banded the forehead is: the rows' mean luminance over the crop, minus its running mean
// over 9 rows (the smooth shading ramp), as a standard deviation.
double bandStrength(const Shot& s, int x0, int x1, int y0, int y1)
{
  std::vector<double> rows;
  for (int y = y0; y < y1; ++y)
  {
    double sum = 0;
    for (int x = x0; x < x1; ++x)
      sum += s.luminance(x, y);
    rows.push_back(sum / (x1 - x0));
  }
  double var = 0;
  int n = 0;
  for (int i = 4; i + 4 < int(rows.size()); ++i)
  {
    double mean = 0;
    for (int j = -4; j <= 4; ++j)
      mean += rows[i + j] / 9;
    var += (rows[i] - mean) * (rows[i] - mean);
    ++n;
  }
  return n ? std::sqrt(var / n) : 0;
}
} // namespace

TEST(Shading, WrinkleBandsShowUnderGouraudAsUnderPhong)
{
  // Measured here (640x640, front): the bands' wiggle is 0.48 -> 2.52 under Gouraud and
  // 0.80 -> 3.19 under Phong. Phong adds a glint on every ridge (its specular is evaluated per
  // pixel), so its absolute wiggle is about a fifth larger; against the neutral forehead the
  // Gouraud bands stand out more (x5.3 against x4.0). The checks: the bands are there in both,
  // stand out from the neutral frame at least as much under Gouraud, and reach at least 3/4 of
  // Phong's absolute strength.
  FapFrame raised;
  for (int n : {31, 32, 33, 34})
    raised.set(n, 250);
  for (int n : {35, 36})
    raised.set(n, 200);
  std::map<ShadingMode, double> neutralBands, raisedBands;
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong})
  {
    const Shot neutral = renderFace(mode, FapFrame{});
    const Shot brows = renderFace(mode, raised);
    // The forehead above the nose, from above the raised brows to below the hairline.
    const int x0 = 260, x1 = 380, y0 = 478, y1 = 540;
    neutralBands[mode] = bandStrength(neutral, x0, x1, y0, y1);
    raisedBands[mode] = bandStrength(brows, x0, x1, y0, y1);
    std::cout << shadingModeName(mode) << ": forehead band strength (luminance std) neutral "
              << neutralBands[mode] << ", brows raised " << raisedBands[mode] << "\n";
    EXPECT_GT(raisedBands[mode], 3 * neutralBands[mode]) << shadingModeName(mode);
  }
  const auto G = ShadingMode::Gouraud, P = ShadingMode::Phong;
  EXPECT_GE(raisedBands[G] / neutralBands[G], raisedBands[P] / neutralBands[P]);
  EXPECT_GE(raisedBands[G], 0.75 * raisedBands[P]);
}

TEST(Shading, CliChecksTheModeAndRendersDeterministically)
{
  const fs::path dir = sfae::test::scratchDir("shading_cli");
  auto bad = runSfae("render --out " + shellQuote((dir / "x.png").string()) + " --shading toon");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--shading toon: expected gouraud, phong or flat"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  bad = runSfae("view --screenshot " + shellQuote((dir / "v.png").string()) + " --shading Phong");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("expected gouraud, phong or flat"), std::string::npos) << bad.err;
  std::map<std::string, std::string> bytes;
  for (const char* mode : {"gouraud", "phong", "flat"})
    for (int run = 0; run < 2; ++run)
    {
      const fs::path out = dir / (std::string(mode) + std::to_string(run) + ".png");
      const auto r = runSfae("render --set 31=250 --set 32=250 --size 320x240 --shading " +
                             std::string(mode) + " --out " + shellQuote(out.string()));
      ASSERT_EQ(r.status, 0) << r.err;
      const std::string png = sfae::test::slurpFile(out);
      if (run == 0)
        bytes[mode] = png;
      else
        EXPECT_EQ(png, bytes[mode]) << mode << ": two renders differ";
    }
  EXPECT_NE(bytes["gouraud"], bytes["phong"]);
  EXPECT_NE(bytes["gouraud"], bytes["flat"]);
  // The default is Gouraud.
  const fs::path out = dir / "default.png";
  ASSERT_EQ(
      runSfae("render --set 31=250 --set 32=250 --size 320x240 --out " + shellQuote(out.string()))
          .status,
      0);
  EXPECT_EQ(sfae::test::slurpFile(out), bytes["gouraud"]);
}

namespace
{
ViewerOptions viewerOptions()
{
  ViewerOptions o;
  o.width = 960;
  o.height = 540;
  o.offscreen = true;
  return o;
}
} // namespace

TEST(Shading, ViewerKeyCyclesTheModeShownInTheStatusLine)
{
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, viewerOptions());
  EXPECT_EQ(viewer.shading(), ShadingMode::Gouraud);
  EXPECT_NE(viewer.statusText().find("gouraud"), std::string::npos) << viewer.statusText();
  Shot previous = grab(viewer.window());
  for (ShadingMode expected : {ShadingMode::Phong, ShadingMode::Flat, ShadingMode::Gouraud})
  {
    sfae::test::pressKey(viewer, "m");
    EXPECT_EQ(viewer.shading(), expected);
    EXPECT_EQ(viewer.scene().shading(), expected);
    EXPECT_NE(viewer.statusText().find(std::string("| ") + shadingModeName(expected)),
              std::string::npos)
        << viewer.statusText();
    const Shot now = grab(viewer.window());
    EXPECT_GT(now.changed(previous, 3), 500) << shadingModeName(expected) << ": picture changed";
    previous = now;
  }
}

TEST(Shading, OverlaysAndPickingWorkInEveryMode)
{
  FacePipeline pipeline;
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong, ShadingMode::Flat})
  {
    SCOPED_TRACE(shadingModeName(mode));
    ViewerOptions o = viewerOptions();
    o.shading = mode;
    FaceViewer viewer(pipeline, o);
    viewer.selectFap(53);
    const Shot base = grab(viewer.window());
    for (Overlay ov :
         {Overlay::Ellipsoids, Overlay::Weights, Overlay::Areas, Overlay::FeaturePoints})
    {
      SCOPED_TRACE(overlayName(ov));
      viewer.toggleOverlay(ov);
      const Shot on = grab(viewer.window());
      EXPECT_GT(on.changed(base), 1000);
      viewer.toggleOverlay(ov);
    }
    // The heatmap colours the face by scalars: its colours must show, not the skin's. Yellow-
    // white at the FP of FAP 53 (the left lip corner), dark blue elsewhere: many blue pixels.
    viewer.toggleOverlay(Overlay::Weights);
    const Shot heat = grab(viewer.window());
    const auto blue = [](const Shot& s)
    {
      long n = 0;
      for (int y = 0; y < s.h; ++y)
        for (int x = s.w / 3; x < s.w; ++x)
          n += s.at(x, y)[2] > s.at(x, y)[0] + 40;
      return n;
    };
    EXPECT_GT(blue(heat), blue(base) + 20000) << "the weight colours show";
    viewer.toggleOverlay(Overlay::Weights);
    // Picking is geometric and does not depend on the shading, but must still answer.
    vtkPolyData* face = pipeline.update();
    double b[6];
    face->GetBounds(b);
    vtkRenderer* ren = viewer.scene().renderer();
    ren->SetWorldPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[5], 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    EXPECT_NE(viewer.pickAt(int(d[0]), int(d[1])).find("vertex"), std::string::npos);
  }
}
