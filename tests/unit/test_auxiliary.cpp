// vtkSFAEAuxiliaryDeformFilter on the synthetic face patch: the intensity formula, the falloff
// and area weights at chosen vertices, Displacement accumulating, the built-in frown and smile.
#include "sfaeMath.h"
#include "test_fx_model.h"

#include "sfaeDiagnostics.h"
#include "sfaeFxCalibration.h"
#include "vtkSFAEAuxiliaryDeformFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace
{
using namespace fxtest;

std::array<double, 3> pointOf(vtkPolyData* pd, vtkIdType i)
{
  std::array<double, 3> p;
  pd->GetPoint(i, p.data());
  return p;
}

std::array<double, 3> moved(vtkPolyData* in, vtkPolyData* out, vtkIdType i)
{
  const auto a = pointOf(in, i), b = pointOf(out, i);
  return {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
}

vtkSmartPointer<vtkPolyData> run(vtkSFAEAuxiliaryDeformFilter* filter, vtkPolyData* frame)
{
  filter->SetInputData(frame);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(filter->GetOutput());
  return out;
}

// One entry centred on the neutral position of the cheek vertex near (4, -2): radius 2 cm,
// the cheek at weight 0.5, straight up, I = FAP12 + 0.5 FAP53 (both parts) in MNS, scale 2.
std::string testCalibration(const std::array<double, 3>& centre, const std::string& clamp)
{
  char buf[1024];
  std::snprintf(buf, sizeof buf, R"({"format": "sfae-auxiliary", "deformations": [{
    "name": "test", "region": {"centre": [%.9g, %.9g, %.9g], "radii": [2, 2, 2],
                               "areas": {"cheek_l": 0.5}},
    "direction": [0, 2, 0],
    "intensity": {"terms": [{"fap": 12, "weight": 1}, {"fap": "stretch_l_cornerlip_o", "weight": 0.5}],
                  "clamp": "%s"},
    "unit": "MNS", "scale": 2}]})",
                centre[0], centre[1], centre[2], clamp.c_str());
  return buf;
}

} // namespace

TEST(Auxiliary, IntensityIsTheWeightedSumOfFapParts)
{
  sfae::fx::FapCombination c;
  c.terms = {{37, 1.0, sfae::fx::Part::Positive},
             {31, -0.5, sfae::fx::Part::Negative},
             {12, 2.0, sfae::fx::Part::Both}};
  std::array<double, 68> v{};
  v[36] = 100; // FAP 37
  v[30] = -40; // FAP 31
  v[11] = -10; // FAP 12
  EXPECT_DOUBLE_EQ(c.evaluate(v.data()), 100 + 20 - 20);
  v[36] = -100; // squeeze the other way: its positive part is 0
  v[30] = 40;   // raised: its negative part is 0
  EXPECT_DOUBLE_EQ(c.evaluate(v.data()), -20);
  c.clamp = sfae::fx::Part::Positive;
  EXPECT_DOUBLE_EQ(c.evaluate(v.data()), 0);
  c.clamp = sfae::fx::Part::Negative;
  EXPECT_DOUBLE_EQ(c.evaluate(v.data()), -20);
}

TEST(Auxiliary, DisplacementFollowsIntensityFalloffAndAreaWeight)
{
  auto model = makeModel();
  const vtkIdType centre = vertexNear(4.0, -2.0), off = vertexNear(5.0, -2.0);
  ASSERT_EQ(model->GetPointData()->GetArray("SpecificArea")->GetComponent(centre, 0),
            area("cheek_l"));
  vtkNew<vtkSFAEAuxiliaryDeformFilter> filter;
  filter->SetCalibrationFile(
      writeTemp("aux_formula.json", testCalibration(pointOf(model, centre), "none")).c_str());
  auto frame = frameOf(model);
  setFap(frame, 12, 100);
  setFap(frame, 53, 40);
  auto out = run(filter, frame);
  const double unit = 2.5 / 1024; // MNS0 / 1024 of the test model
  const double atCentre = (100 + 0.5 * 40) * unit * 2 * 0.5;
  auto d = moved(frame, out, centre);
  EXPECT_NEAR(d[0], 0, 1e-7);
  EXPECT_NEAR(d[1], atCentre, 1e-6);
  EXPECT_NEAR(d[2], 0, 1e-7);
  // 1 cm (and a little z) away: the raised cosine of r = distance / 2.
  const auto a = pointOf(model, centre), b = pointOf(model, off);
  const double r = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                             (a[2] - b[2]) * (a[2] - b[2])) /
                   2;
  EXPECT_NEAR(moved(frame, out, off)[1], atCentre * 0.5 * (1 + std::cos(sfae::kPi * r)), 1e-6);
  // Areas not listed do not move, even inside the ellipsoid (the outer nasolabial area at 3, -2).
  const vtkIdType other = vertexNear(3.0, -2.0);
  ASSERT_EQ(model->GetPointData()->GetArray("SpecificArea")->GetComponent(other, 0),
            area("nasolabial_outer_l"));
  EXPECT_EQ(pointOf(frame, other), pointOf(out, other));
  // The Displacement array carries the same motion, added to what was there.
  double dIn[3], dOut[3];
  frame->GetPointData()->GetArray("Displacement")->GetTuple(centre, dIn);
  out->GetPointData()->GetArray("Displacement")->GetTuple(centre, dOut);
  EXPECT_NEAR(dOut[1] - dIn[1], atCentre, 1e-6);

  // Negative intensity with clamp "positive": nothing moves.
  vtkNew<vtkSFAEAuxiliaryDeformFilter> clamped;
  clamped->SetCalibrationFile(
      writeTemp("aux_clamp.json", testCalibration(pointOf(model, centre), "positive")).c_str());
  auto down = frameOf(model);
  setFap(down, 12, -100);
  auto outDown = run(clamped, down);
  for (vtkIdType i = 0; i < down->GetNumberOfPoints(); ++i)
    ASSERT_EQ(pointOf(down, i), pointOf(outDown, i));
}

TEST(Auxiliary, AddsToAnExistingDisplacementAndCreatesOneWhenMissing)
{
  auto model = makeModel();
  const vtkIdType v = vertexNear(4.0, -2.0);
  vtkNew<vtkSFAEAuxiliaryDeformFilter> filter;
  filter->SetCalibrationFile(
      writeTemp("aux_accumulate.json", testCalibration(pointOf(model, v), "none")).c_str());
  auto frame = frameOf(model);
  applySmile(frame, 0.5, 100); // sets FAP 12 and 53 to 100 too, and a Displacement
  auto out = run(filter, frame);
  double dIn[3], dOut[3];
  frame->GetPointData()->GetArray("Displacement")->GetTuple(v, dIn);
  out->GetPointData()->GetArray("Displacement")->GetTuple(v, dOut);
  const auto d = moved(frame, out, v);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(dOut[c], dIn[c] + d[c], 1e-5);
  EXPECT_GT(d[1], 0.1);

  auto bare = frameOf(model);
  bare->GetPointData()->RemoveArray("Displacement");
  setFap(bare, 12, 100);
  auto outBare = run(filter, bare);
  vtkDataArray* created = outBare->GetPointData()->GetArray("Displacement");
  ASSERT_NE(created, nullptr);
  EXPECT_NEAR(created->GetComponent(v, 1), moved(bare, outBare, v)[1], 1e-6);
}

TEST(Auxiliary, FrownBunchesTheSkinBetweenTheBrows)
{
  auto model = makeModel();
  vtkNew<vtkSFAEAuxiliaryDeformFilter> filter; // the project's data/auxiliary.json
  auto frame = frameOf(model);
  setFap(frame, 37, 200);
  setFap(frame, 38, 200);
  setFap(frame, 31, -150);
  setFap(frame, 32, -150);
  auto out = run(filter, frame);
  // Above the inner brows, either side of the midline: toward the midline, and forward.
  const auto l = moved(frame, out, vertexNear(0.5, 3.25));
  const auto r = moved(frame, out, vertexNear(-0.5, 3.25));
  EXPECT_LT(l[0], -0.02);
  EXPECT_GT(r[0], 0.02);
  // The glabella bulges forward, with a vertical groove on either side: the frown lines.
  const double mid = moved(frame, out, vertexNear(0.0, 3.25))[2];
  EXPECT_GT(mid, 0.02) << "the glabella bulges";
  EXPECT_LT(l[2], mid - 0.02);
  EXPECT_LT(r[2], mid - 0.02);
  // Nothing crosses the midline: the vertices on it do not move sideways.
  EXPECT_NEAR(moved(frame, out, vertexNear(0.0, 3.25))[0], 0.0, 1e-5);
  // Far from the brows nothing moves.
  EXPECT_EQ(moved(frame, out, vertexNear(0.0, 8.0)), (std::array<double, 3>{0, 0, 0}));
  // Raising the brows instead is no frown.
  auto up = frameOf(model);
  setFap(up, 31, 150);
  setFap(up, 32, 150);
  auto outUp = run(filter, up);
  EXPECT_EQ(moved(up, outUp, vertexNear(0.5, 3.25)), (std::array<double, 3>{0, 0, 0}));
}

TEST(Auxiliary, SmileSwellsTheCheeksUpAndOutward)
{
  auto model = makeModel();
  vtkNew<vtkSFAEAuxiliaryDeformFilter> filter;
  double previous = 0;
  for (double value : {50.0, 100.0, 200.0})
  {
    auto frame = frameOf(model);
    for (int fap : {12, 13, 59, 60, 53, 54})
      setFap(frame, fap, value);
    auto out = run(filter, frame);
    const auto l = moved(frame, out, vertexNear(3.75, -1.0));
    const auto r = moved(frame, out, vertexNear(-3.75, -1.0));
    EXPECT_GT(l[1], previous);
    EXPECT_GT(l[0], 0);
    EXPECT_LT(r[0], 0);
    EXPECT_GT(l[2], 0);
    EXPECT_NEAR(l[1], r[1], 1e-6);
    previous = l[1];
  }
  EXPECT_EQ(filter->GetPrecomputeCount(), 1);
}

TEST(Auxiliary, FiniteAtTenTimesTheRangeAndStillWithoutFaps)
{
  auto model = makeModel();
  vtkNew<vtkSFAEAuxiliaryDeformFilter> filter;
  auto still = frameOf(model);
  auto outStill = run(filter, still);
  for (vtkIdType i = 0; i < still->GetNumberOfPoints(); ++i)
    ASSERT_EQ(pointOf(still, i), pointOf(outStill, i));

  auto frame = frameOf(model);
  for (int fap = 3; fap <= 68; ++fap)
  {
    const auto& info = sfae::fap(fap);
    setFap(frame, fap, 10 * (fap % 2 ? info.maxValue : info.minValue));
  }
  setFap(frame, 12, std::numeric_limits<double>::infinity());
  auto out = run(filter, frame);
  ASSERT_EQ(out->GetNumberOfPoints(), frame->GetNumberOfPoints());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    for (double c : pointOf(out, i))
      ASSERT_TRUE(std::isfinite(c));
}

TEST(Auxiliary, CalibrationErrorsNameFileLineAndKey)
{
  auto expectError =
      [](const std::string& name, const std::string& text, int line, const std::string& fragment)
  {
    const std::string path = writeTemp(name, text);
    try
    {
      sfae::fx::loadAuxiliaryCalibration(path);
      ADD_FAILURE() << name << " was accepted";
    }
    catch (const sfae::InputError& e)
    {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    }
  };
  const std::string head = "{\"deformations\": [{\"name\": \"x\",\n";
  const std::string region =
      "\"region\": {\"centre\": \"4.1\", \"radii\": [1, 1, 1], \"areas\": {\"forehead\": 1}},\n";
  const std::string tail = "\"intensity\": {\"terms\": [{\"fap\": 37}]}, \"unit\": \"ES\"}]}";
  expectError("aux_bad_fp.json",
              head +
                  "\"region\": {\"centre\": \"4.9\", \"radii\": [1, 1, 1],\n"
                  "\"areas\": {\"forehead\": 1}},\n\"direction\": \"normal\",\n" +
                  tail,
              2, "region.centre");
  expectError("aux_bad_dir.json", head + region + "\"direction\": [0, 0, 0],\n" + tail, 3,
              "direction");
  expectError("aux_unknown_key.json",
              head + region + "\"direction\": \"normal\", \"scael\": 2,\n" + tail, 3, "scael");
  expectError("aux_bad_fap.json",
              head + region + "\"direction\": \"normal\",\n" +
                  "\"intensity\": {\"terms\": [{\"fap\": \"yaw_l_eyeball\"}]}, \"unit\": \"ES\"}]}",
              4, "translational");
  expectError(
      "aux_fade_no_side.json",
      head +
          "\"region\": {\"centre\": \"4.1\", \"radii\": [1, 1, 1], \"areas\": {\"forehead\": 1},\n"
          "\"midline_fade\": 0.5},\n\"direction\": \"normal\",\n" +
          tail,
      3, "side");
  expectError("aux_syntax.json", "{\"deformations\": [\n\n  {\"name\": }]}", 3, "JSON");
}

TEST(Auxiliary, PrintSelfNamesEveryParameter)
{
  vtkNew<vtkSFAEAuxiliaryDeformFilter> aux;
  std::ostringstream a;
  aux->Print(a);
  EXPECT_NE(a.str().find("auxiliary.json"), std::string::npos);
  EXPECT_NE(a.str().find("Scale: 1"), std::string::npos);
}
