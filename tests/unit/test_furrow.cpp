// vtkSFAEFurrowFilter on the synthetic face patch: eq. 2 at chosen vertices, zone A flat, zone B
// rising, the line found without the field arrays, monotonic in the FAP, robust at extremes.
#include "sfaeMath.h"
#include "test_fx_model.h"

#include "sfaeDiagnostics.h"
#include "sfaeFxCalibration.h"
#include "sfaeFxFurrowLine.h"
#include "vtkSFAEFurrowFilter.h"

#include "vtkIdTypeArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace
{
using namespace fxtest;

// K1 = 0.8, K2 = 0.5 cm, radius 4 cm around 8.3, the outer area at weight 1, the cheek at 0.5;
// only FAP 12 drives it, in full from 50 units.
std::string testCalibration(const std::string& lineField)
{
  return R"({"format": "sfae-furrows", "furrows": [{
    "name": "test_l", "line_field": ")" +
         lineField + R"(",
    "inner_area": "nasolabial_inner_l", "outer_area": "nasolabial_outer_l",
    "bulge_areas": {"nasolabial_outer_l": 1.0, "cheek_l": 0.5},
    "feature_point": "8.3", "radius": 4.0, "K1": 0.8, "K2": 0.5,
    "drive": {"terms": [{"fap": 12}], "full": 50}}]})";
}

// The left line as grid vertices, one per row from y = -1 down to y = -5.
std::vector<vtkIdType> lineVertices()
{
  std::vector<vtkIdType> ids;
  for (double y = -1; y >= -5 - 1e-9; y -= kStep)
    ids.push_back(vertexNear(lineX(y), y));
  return ids;
}

void addLineField(vtkPolyData* pd, const char* name)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  for (vtkIdType id : lineVertices())
    a->InsertNextValue(id);
  pd->GetFieldData()->AddArray(a);
}

std::array<double, 3> pointOf(vtkPolyData* pd, vtkIdType i)
{
  std::array<double, 3> p;
  pd->GetPoint(i, p.data());
  return p;
}

// Distance to the polyline by dense sampling: independent of the filter's closed form.
double sampledLineDistance(vtkPolyData* neutral, const std::array<double, 3>& p)
{
  const auto ids = lineVertices();
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < ids.size(); ++k)
  {
    const auto a = pointOf(neutral, ids[k]), b = pointOf(neutral, ids[k + 1]);
    for (int s = 0; s <= 2000; ++s)
    {
      const double t = s / 2000.0;
      double d2 = 0;
      for (int c = 0; c < 3; ++c)
      {
        const double q = p[c] - (a[c] + t * (b[c] - a[c]));
        d2 += q * q;
      }
      best = std::min(best, d2);
    }
  }
  return std::sqrt(best);
}

double expectedBulge(vtkPolyData* neutral, vtkPolyData* frame, vtkIdType i, double areaWeight,
                     double gate)
{
  const auto p = pointOf(neutral, i);
  const auto fp = pointOf(neutral, vertexNear(2.0, -3.75));
  const double d = std::sqrt((p[0] - fp[0]) * (p[0] - fp[0]) + (p[1] - fp[1]) * (p[1] - fp[1]) +
                             (p[2] - fp[2]) * (p[2] - fp[2])) /
                   4.0;
  if (d >= 1) return 0;
  double dx[3];
  frame->GetPointData()->GetArray("Displacement")->GetTuple(i, dx);
  const double mag = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
  const double dLine = sampledLineDistance(neutral, p);
  return mag * 0.8 * areaWeight * 0.5 * (1 + std::cos(sfae::kPi * d)) *
         (1 - std::exp(-dLine / 0.5)) * gate;
}

struct FurrowRun
{
  vtkSmartPointer<vtkPolyData> in, out;
};

FurrowRun runFurrow(vtkSFAEFurrowFilter* filter, vtkPolyData* frame)
{
  filter->SetInputData(frame);
  filter->Update();
  FurrowRun r;
  r.in = frame;
  r.out = vtkSmartPointer<vtkPolyData>::New();
  r.out->DeepCopy(filter->GetOutput());
  return r;
}

double bulgeAt(const FurrowRun& r, vtkIdType i)
{
  return r.out->GetPointData()->GetArray("FurrowBulge")->GetComponent(i, 0);
}

} // namespace

TEST(Furrow, ZoneBRisesAlongTheNormalByEquationTwo)
{
  auto model = makeModel();
  addLineField(model, "TestLineL");
  auto frame = frameOf(model);
  applySmile(frame, 0.6, 100);
  vtkNew<vtkSFAEFurrowFilter> filter;
  filter->SetCalibrationFile(writeTemp("furrow_eq2.json", testCalibration("TestLineL")).c_str());
  const FurrowRun r = runFurrow(filter, frame);

  const vtkIdType outer = vertexNear(3.5, -3.0), cheek = vertexNear(4.25, -3.5);
  ASSERT_EQ(frame->GetPointData()->GetArray("SpecificArea")->GetComponent(outer, 0),
            area("nasolabial_outer_l"));
  ASSERT_EQ(frame->GetPointData()->GetArray("SpecificArea")->GetComponent(cheek, 0),
            area("cheek_l"));
  for (auto [v, w] : {std::pair<vtkIdType, double>{outer, 1.0}, {cheek, 0.5}})
  {
    const double h = expectedBulge(model, frame, v, w, 1.0);
    ASSERT_GT(h, 0.01) << "the chosen vertex must bulge visibly";
    EXPECT_NEAR(bulgeAt(r, v), h, 1e-4 + 1e-3 * h);
    // The point moved by h along the neutral normal, and Displacement carries it too.
    double n[3], before[3], after[3], dIn[3], dOut[3];
    model->GetPointData()->GetNormals()->GetTuple(v, n);
    frame->GetPoint(v, before);
    r.out->GetPoint(v, after);
    frame->GetPointData()->GetArray("Displacement")->GetTuple(v, dIn);
    r.out->GetPointData()->GetArray("Displacement")->GetTuple(v, dOut);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(after[c] - before[c], h * n[c], 1e-4);
      EXPECT_NEAR(dOut[c] - dIn[c], h * n[c], 1e-4);
    }
  }

  // The gate: FAP 12 at half of "full" halves every bulge.
  auto half = frameOf(model);
  applySmile(half, 0.6, 100);
  setFap(half, 12, 25);
  const FurrowRun rh = runFurrow(filter, half);
  EXPECT_NEAR(bulgeAt(rh, outer), 0.5 * bulgeAt(r, outer), 1e-5);
}

TEST(Furrow, ZoneADoesNotBulgeSoTheLineCreases)
{
  auto model = makeModel();
  auto frame = frameOf(model);
  applySmile(frame, 0.6, 100);
  vtkNew<vtkSFAEFurrowFilter> filter; // the project's data/furrows.json
  const FurrowRun r = runFurrow(filter, frame);
  vtkDataArray* areaArray = frame->GetPointData()->GetArray("SpecificArea");
  double maxB = 0, maxDx = 0;
  int innerMoved = 0, inner = 0;
  for (vtkIdType i = 0; i < frame->GetNumberOfPoints(); ++i)
  {
    const int a = static_cast<int>(areaArray->GetComponent(i, 0));
    double dx[3];
    frame->GetPointData()->GetArray("Displacement")->GetTuple(i, dx);
    if (a == area("nasolabial_inner_l") || a == area("nasolabial_inner_r"))
    {
      ++inner;
      maxDx = std::max(maxDx, std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]));
      if (pointOf(frame, i) != pointOf(r.out, i) || bulgeAt(r, i) != 0) ++innerMoved;
    }
    if (a == area("nasolabial_outer_l") || a == area("nasolabial_outer_r"))
      maxB = std::max(maxB, bulgeAt(r, i));
  }
  EXPECT_GT(inner, 50);
  EXPECT_GT(maxDx, 0.3) << "zone A is displaced by the smile";
  EXPECT_EQ(innerMoved, 0) << "zone A must not bulge";
  EXPECT_GT(maxB, 0.05) << "zone B must bulge (cm)";

  // Right at the line the bulge is small and it grows away from it (1 - exp(-d'/K2)): walking
  // out from the line along y = -3, the first outer vertex bulges less than one 1 cm further.
  const double y = -3.0, x0 = std::ceil(lineX(y) / kStep) * kStep;
  EXPECT_LT(bulgeAt(r, vertexNear(x0, y)), bulgeAt(r, vertexNear(x0 + 1.0, y)));
  // Both sides bulge alike: the model is symmetric but for its triangle diagonals, which shift
  // the area boundary and the normals a little.
  const double bl = bulgeAt(r, vertexNear(3.5, -3.0)), br = bulgeAt(r, vertexNear(-3.5, -3.0));
  EXPECT_NEAR(bl, br, 0.03 * bl);
}

TEST(Furrow, LineFromTheAreaBoundaryMatchesTheFieldLine)
{
  auto model = makeModel();
  addLineField(model, "TestLineL");
  auto frame = frameOf(model);
  applySmile(frame, 0.6, 100);
  vtkNew<vtkSFAEFurrowFilter> withField, withoutField;
  withField->SetCalibrationFile(
      writeTemp("furrow_field.json", testCalibration("TestLineL")).c_str());
  withoutField->SetCalibrationFile(
      writeTemp("furrow_nofield.json", testCalibration("NoSuchField")).c_str());
  const FurrowRun a = runFurrow(withField, frame);
  const FurrowRun b = runFurrow(withoutField, frame);
  int compared = 0;
  // Away from the line (d' >= 0.75 cm): the grid-vertex polyline zig-zags by up to half a grid
  // step around the area boundary, which matters only close to it.
  for (double y = -4.5; y <= -2.0; y += 0.5)
    for (double x = lineX(y) + 0.75; x <= 4.5; x += 0.25)
    {
      const vtkIdType v = vertexNear(x, y);
      if (bulgeAt(a, v) < 0.02) continue;
      EXPECT_NEAR(bulgeAt(b, v), bulgeAt(a, v), 0.12 * bulgeAt(a, v)) << "at " << x << ", " << y;
      ++compared;
    }
  EXPECT_GT(compared, 5);
}

TEST(Furrow, BulgeGrowsWithTheFapAndVanishesWithoutIt)
{
  auto model = makeModel();
  vtkNew<vtkSFAEFurrowFilter> filter;
  const vtkIdType v = vertexNear(3.5, -3.0);
  double previous = -1;
  for (double s : {0.0, 0.25, 0.5, 1.0, 2.0})
  {
    auto frame = frameOf(model);
    applySmile(frame, 0.3 * s, 60 * s); // what an eq.-3 deformation does: dx proportional to FAP
    const double b = bulgeAt(runFurrow(filter, frame), v);
    if (s == 0)
      EXPECT_EQ(b, 0);
    else
      EXPECT_GT(b, previous);
    previous = b;
  }
  // Lip corners pulled down (negative FAPs) displace the skin but build no smile fold.
  auto sad = frameOf(model);
  applySmile(sad, 0.3, -60);
  const FurrowRun r = runFurrow(filter, sad);
  for (vtkIdType i = 0; i < sad->GetNumberOfPoints(); ++i)
    ASSERT_EQ(pointOf(sad, i), pointOf(r.out, i));
}

TEST(Furrow, FiniteAtTenTimesTheRange)
{
  auto model = makeModel();
  vtkNew<vtkSFAEFurrowFilter> filter;
  auto frame = frameOf(model);
  applySmile(frame, 30.0, 6000); // 10x the lip corners' range, a 30 cm displacement
  setFap(frame, 3, std::numeric_limits<double>::quiet_NaN()); // garbage in an unrelated FAP
  const FurrowRun r = runFurrow(filter, frame);
  ASSERT_EQ(r.out->GetNumberOfPoints(), frame->GetNumberOfPoints());
  for (vtkIdType i = 0; i < r.out->GetNumberOfPoints(); ++i)
    for (double c : pointOf(r.out, i))
      ASSERT_TRUE(std::isfinite(c)) << "vertex " << i;
  EXPECT_GT(bulgeAt(r, vertexNear(3.5, -3.0)), 1.0);
}

TEST(Furrow, PrecomputesOncePerModelAndNeverTouchesItsInput)
{
  auto model = makeModel();
  vtkNew<vtkSFAEFurrowFilter> filter;
  for (int f = 0; f < 3; ++f)
  {
    auto frame = frameOf(model);
    applySmile(frame, 0.2 * f, 40.0 * f);
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(frame);
    runFurrow(filter, frame);
    for (vtkIdType i = 0; i < frame->GetNumberOfPoints(); i += 7)
      ASSERT_EQ(pointOf(frame, i), pointOf(copy, i));
  }
  EXPECT_EQ(filter->GetPrecomputeCount(), 1);
  runFurrow(filter, frameOf(makeModel())); // a new model (new area array)
  EXPECT_EQ(filter->GetPrecomputeCount(), 2);
}

TEST(Furrow, CalibrationErrorsNameFileLineAndKey)
{
  const std::string path = writeTemp("furrow_bad.json", "{\n  \"furrows\": [\n    {\n"
                                                        "      \"name\": \"x\",\n"
                                                        "      \"K1\": \"big\"\n    }\n  ]\n}\n");
  try
  {
    sfae::fx::loadFurrowCalibration(path);
    FAIL() << "a bad furrow calibration was accepted";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 3); // the entry's object: the first missing key is reported there
    EXPECT_NE(e.message().find("inner_area"), std::string::npos) << e.what();
  }
  const std::string typed = writeTemp(
      "furrow_bad_k1.json",
      "{\"furrows\": [{\"name\": \"x\", \"inner_area\": \"a\", \"outer_area\": \"b\",\n"
      "\"bulge_areas\": {\"b\": 1}, \"feature_point\": \"8.3\", \"radius\": 1,\n"
      "\"K1\": \"big\", \"K2\": 1, \"drive\": {\"terms\": [{\"fap\": 12}], \"full\": 1}}]}");
  try
  {
    sfae::fx::loadFurrowCalibration(typed);
    FAIL();
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.message().find("furrows[0].K1"), std::string::npos) << e.what();
  }
  // The filter reports it and produces no output rather than a half-made one.
  vtkNew<vtkSFAEFurrowFilter> filter;
  filter->SetCalibrationFile(typed.c_str());
  auto frame = frameOf(makeModel());
  applySmile(frame, 0.5, 100);
  filter->SetInputData(frame);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(Furrow, SmoothedAreaBoundaryFollowsTheLineTheAreasStandFor)
{
  auto model = makeModel();
  std::vector<sfae::fx::Point3> pts(model->GetNumberOfPoints());
  std::vector<int> areas(model->GetNumberOfPoints());
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    model->GetPoint(i, pts[i].data());
    areas[i] =
        static_cast<int>(model->GetPointData()->GetArray("SpecificArea")->GetComponent(i, 0));
  }
  auto meanError = [&](int smoothing)
  {
    const auto segs =
        sfae::fx::areaBoundarySegments(model->GetPolys(), areas, area("nasolabial_inner_l"),
                                       area("nasolabial_outer_l"), pts, smoothing);
    double sum = 0;
    int count = 0;
    for (const auto& s : segs)
      if (s.a[1] > -4.5 && s.a[1] < -1.5)
      {
        // The test model splits the areas at x = lineX(y).
        sum += std::abs(s.a[0] - lineX(s.a[1]));
        ++count;
      }
    EXPECT_GT(count, 10);
    return sum / count;
  };
  const double raw = meanError(0), smooth = meanError(8);
  std::cout << "mean distance to the line: raw " << raw << " cm, smoothed " << smooth << " cm\n";
  EXPECT_LT(smooth, raw);
  EXPECT_LT(smooth, 0.5 * kStep);
}

TEST(Furrow, AFurrowTheModelCannotHostIsSkippedTheOthersStillWork)
{
  const std::string good = testCalibration("TestLineL");
  // The same furrow twice, the first naming an area the model does not have.
  const std::string text =
      R"({"furrows": [{"name": "ghost", "inner_area": "no_such_area",
        "outer_area": "nasolabial_outer_l", "bulge_areas": {"nasolabial_outer_l": 1},
        "feature_point": "8.3", "radius": 4.0, "K1": 0.8, "K2": 0.5,
        "drive": {"terms": [{"fap": 12}], "full": 50}}, )" +
      good.substr(good.find('{', good.find('[')));
  vtkNew<vtkSFAEFurrowFilter> filter;
  filter->SetCalibrationFile(writeTemp("furrow_ghost.json", text).c_str());
  auto frame = frameOf(makeModel());
  applySmile(frame, 0.6, 100);
  const FurrowRun r = runFurrow(filter, frame);
  ASSERT_EQ(r.out->GetNumberOfPoints(), frame->GetNumberOfPoints());
  EXPECT_GT(bulgeAt(r, vertexNear(3.5, -3.0)), 0.02);
}

TEST(Furrow, PrintSelfNamesEveryParameter)
{
  vtkNew<vtkSFAEFurrowFilter> f;
  f->SetBulgeScale(0.5);
  std::ostringstream s;
  f->Print(s);
  for (const char* key :
       {"furrows.json", "BulgeScale: 0.5", "LineSmoothingIterations: 8", "PrecomputeCount: 0"})
    EXPECT_NE(s.str().find(key), std::string::npos) << key;
}
