// vtkSFAEWrinkleFilter on the synthetic face patch: normals tilt in bands over the forehead rows,
// points never move, nothing happens with neutral or lowered brows, each side follows its brows.
#include "sfaeMath.h"
#include "test_fx_model.h"

#include "cli_runner.h"
#include "reference_head.h"
#include "sfaeDataPath.h"
#include "sfaeVtkMessages.h"
#include "vtkSFAEWrinkleFilter.h"

#include <vtkExecutive.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
using namespace fxtest;

// period 4 rows, 0.001 rad per unit of intensity (the mean of a side's three raises), 0.5 rad max.
const char* kCalibration = R"({"format": "sfae-wrinkles",
  "period_rows": 4, "phase": 0, "tilt_per_unit": 0.001, "max_tilt": 0.5,
  "fade_rows_bottom": 2, "fade_rows_top": 3, "fade_side_u": 0.3, "midline_blend_u": 0.2,
  "left": {"terms": [{"fap": 31, "weight": 0.3333333333333333}, {"fap": 33, "weight": 0.3333333333333333},
                     {"fap": 35, "weight": 0.3333333333333333}]},
  "right": {"terms": [{"fap": 32, "weight": 0.3333333333333333}, {"fap": 34, "weight": 0.3333333333333333},
                      {"fap": 36, "weight": 0.3333333333333333}]}})";

constexpr int kTopRow = static_cast<int>((kYMax - kForeheadY) / kStep);

vtkIdType foreheadVertex(double u, int row)
{
  return vertexNear(u * kXMax, kForeheadY + row * kStep);
}

void raise(vtkPolyData* pd, bool left, bool right, double value)
{
  for (int fap : {31, 33, 35})
    setFap(pd, fap, left ? value : 0);
  for (int fap : {32, 34, 36})
    setFap(pd, fap, right ? value : 0);
}

struct Wrinkled
{
  vtkSmartPointer<vtkPolyData> in, out;
  std::array<double, 3> normalIn(vtkIdType i) const
  {
    std::array<double, 3> n;
    in->GetPointData()->GetNormals()->GetTuple(i, n.data());
    return n;
  }
  std::array<double, 3> normalOut(vtkIdType i) const
  {
    std::array<double, 3> n;
    out->GetPointData()->GetNormals()->GetTuple(i, n.data());
    return n;
  }
  /// Signed tilt angle toward +y.
  double tilt(vtkIdType i) const
  {
    const auto a = normalIn(i), b = normalOut(i);
    const double dot = std::clamp(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.0, 1.0);
    return std::acos(dot) * (b[1] >= a[1] ? 1 : -1);
  }
};

Wrinkled run(vtkSFAEWrinkleFilter* filter, vtkPolyData* frame)
{
  filter->SetInputData(frame);
  filter->Update();
  Wrinkled w;
  w.in = frame;
  w.out = vtkSmartPointer<vtkPolyData>::New();
  w.out->DeepCopy(filter->GetOutput());
  return w;
}

vtkSmartPointer<vtkSFAEWrinkleFilter> makeFilter()
{
  auto f = vtkSmartPointer<vtkSFAEWrinkleFilter>::New();
  f->SetCalibrationFile(writeTemp("wrinkle_test.json", kCalibration).c_str());
  return f;
}

// A calibration `text` that the filter must refuse on `frame`: no output, one error naming the
// file with its line and containing `expected`.
void expectCalibrationError(const std::string& name, const std::string& text, vtkPolyData* frame,
                            const std::string& expected)
{
  auto filter = vtkSmartPointer<vtkSFAEWrinkleFilter>::New();
  const std::string file = writeTemp(name, text);
  filter->SetCalibrationFile(file.c_str());
  filter->SetInputData(frame);
  sfae::VtkErrorCapture errors;
  EXPECT_FALSE(filter->GetExecutive()->Update());
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  const std::string msg = errors.firstError();
  EXPECT_NE(msg.find(file + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find(expected), std::string::npos) << msg;
}

bool sameNormals(const Wrinkled& w)
{
  vtkDataArray* a = w.in->GetPointData()->GetNormals();
  vtkDataArray* b = w.out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 3; ++c)
      if (a->GetComponent(i, c) != b->GetComponent(i, c)) return false;
  return true;
}

} // namespace

TEST(Wrinkle, PointsAreUnchangedBitForBit)
{
  auto frame = frameOf(makeModel());
  raise(frame, true, true, 300);
  auto filter = makeFilter();
  filter->SetInputData(frame);
  filter->Update();
  vtkPoints* in = frame->GetPoints();
  vtkPoints* out = filter->GetOutput()->GetPoints();
  ASSERT_EQ(in->GetNumberOfPoints(), out->GetNumberOfPoints());
  ASSERT_EQ(out->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(std::memcmp(in->GetVoidPointer(0), out->GetVoidPointer(0),
                        sizeof(float) * 3 * in->GetNumberOfPoints()),
            0);
  EXPECT_FALSE(sameNormals(run(filter, frame))) << "raised brows must change the normals";
}

TEST(Wrinkle, NormalsTiltUpAndDownAlongTheRows)
{
  auto frame = frameOf(makeModel());
  raise(frame, true, true, 300); // amplitude 0.3 rad
  const Wrinkled w = run(makeFilter(), frame);
  // Row 5: sin(2 pi 5/4) = 1, every fade is 1 at u = 0.3 -> +0.3 rad; row 7: -0.3 rad.
  EXPECT_NEAR(w.tilt(foreheadVertex(0.3, 5)), 0.3, 1e-4);
  EXPECT_NEAR(w.tilt(foreheadVertex(0.3, 7)), -0.3, 1e-4);
  EXPECT_NEAR(w.tilt(foreheadVertex(-0.3, 9)), 0.3, 1e-4);
  // Row 6: sin(3 pi) = 0.
  EXPECT_NEAR(w.tilt(foreheadVertex(0.3, 6)), 0.0, 1e-6);
  // Unit length kept.
  const auto n = w.normalOut(foreheadVertex(0.3, 5));
  EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-5);
  // The tilt alternates up and down along a column: count the sign changes.
  int changes = 0;
  double last = 0;
  for (int r = 0; r <= kTopRow; ++r)
  {
    const double t = w.tilt(foreheadVertex(0.3, r));
    if (std::abs(t) < 0.01) continue;
    if (last != 0 && (t > 0) != (last > 0)) ++changes;
    last = t;
  }
  EXPECT_GE(changes, 8); // 24 rows / period 4, less the faded ends
}

TEST(Wrinkle, BordersAndTheRestOfTheFaceKeepTheirNormals)
{
  auto frame = frameOf(makeModel());
  raise(frame, true, true, 400);
  const Wrinkled w = run(makeFilter(), frame);
  for (double u : {-0.5, 0.0, 0.5})
  {
    EXPECT_EQ(w.normalIn(foreheadVertex(u, 0)), w.normalOut(foreheadVertex(u, 0))) << "brow line";
    EXPECT_EQ(w.normalIn(foreheadVertex(u, kTopRow)), w.normalOut(foreheadVertex(u, kTopRow)))
        << "top row";
  }
  EXPECT_EQ(w.normalIn(foreheadVertex(1.0, 5)), w.normalOut(foreheadVertex(1.0, 5))) << "temple";
  // Fading: one row above the brow line, smoothstep(0, 2, 1) = 0.5 of the middle's 0.4 rad.
  EXPECT_NEAR(w.tilt(foreheadVertex(0.3, 1)), 0.2, 1e-4);
  EXPECT_NEAR(w.tilt(foreheadVertex(0.3, 5)), 0.4, 1e-4);
  for (vtkIdType i = 0; i < frame->GetNumberOfPoints(); ++i)
  {
    if (frame->GetPointData()->GetArray("ForeheadRow")->GetComponent(i, 0) < 0)
    {
      ASSERT_EQ(w.normalIn(i), w.normalOut(i)) << "vertex " << i << " is not on the forehead";
    }
  }
}

TEST(Wrinkle, NeutralOrLoweredBrowsLeaveTheNormalsUntouched)
{
  auto filter = makeFilter();
  for (double value : {0.0, -300.0, -3000.0})
  {
    auto frame = frameOf(makeModel());
    raise(frame, true, true, value);
    setFap(frame, 37, 200); // squeezing is no raise either
    EXPECT_TRUE(sameNormals(run(filter, frame))) << "brows at " << value;
  }
}

TEST(Wrinkle, EachSideFollowsItsOwnBrows)
{
  auto filter = makeFilter();
  auto left = frameOf(makeModel());
  raise(left, true, false, 300);
  const Wrinkled wl = run(filter, left);
  // +x is the face's left; u = x / 7 here.
  EXPECT_NEAR(wl.tilt(foreheadVertex(0.4, 5)), 0.3, 1e-4);
  EXPECT_EQ(wl.normalIn(foreheadVertex(-0.4, 5)), wl.normalOut(foreheadVertex(-0.4, 5)));
  // Blended smoothly across the midline: half of the left amplitude at u = 0.
  EXPECT_NEAR(wl.tilt(foreheadVertex(0.0, 5)), 0.15, 1e-4);

  auto right = frameOf(makeModel());
  raise(right, false, true, 300);
  const Wrinkled wr = run(filter, right);
  EXPECT_NEAR(wr.tilt(foreheadVertex(-0.4, 5)), 0.3, 1e-4);
  EXPECT_EQ(wr.normalIn(foreheadVertex(0.4, 5)), wr.normalOut(foreheadVertex(0.4, 5)));
}

TEST(Wrinkle, AmplitudeFollowsTheFapUpToTheMaximumTilt)
{
  auto filter = makeFilter();
  double previous = 0;
  for (double value : {50.0, 100.0, 200.0, 400.0})
  {
    auto frame = frameOf(makeModel());
    raise(frame, true, true, value);
    const double t = run(filter, frame).tilt(foreheadVertex(0.3, 5));
    EXPECT_NEAR(t, 0.001 * value, 1e-4);
    EXPECT_GT(t, previous);
    previous = t;
  }
  auto extreme = frameOf(makeModel());
  raise(extreme, true, true, 9000); // 10x the eyebrow range
  const Wrinkled w = run(filter, extreme);
  EXPECT_NEAR(w.tilt(foreheadVertex(0.3, 5)), 0.5, 1e-4);
  for (vtkIdType i = 0; i < extreme->GetNumberOfPoints(); ++i)
  {
    const auto n = w.normalOut(i);
    ASSERT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]));
    ASSERT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-4);
  }
  EXPECT_EQ(filter->GetPrecomputeCount(), 5); // one per model built here
}

TEST(Wrinkle, PrintSelfNamesEveryParameter)
{
  vtkNew<vtkSFAEWrinkleFilter> f;
  f->SetAmplitudeScale(2);
  std::ostringstream s;
  f->Print(s);
  for (const char* key : {"wrinkles.json", "AmplitudeScale: 2", "PrecomputeCount: 0"})
    EXPECT_NE(s.str().find(key), std::string::npos) << key;
}

// Several periodic functions: the tilt is their weighted sum over the sum of |weight|.
TEST(Wrinkle, SeveralWavesAddUpNormalisedByTheirWeights)
{
  std::string text = kCalibration;
  const std::string oneWave = "\"period_rows\": 4, \"phase\": 0,";
  text.replace(text.find(oneWave), oneWave.size(),
               "\"waves\": [{\"period_rows\": 4, \"phase\": 0, \"weight\": 1},"
               " {\"period_rows\": 8, \"phase\": 0, \"weight\": 0.5}],");
  auto filter = vtkSmartPointer<vtkSFAEWrinkleFilter>::New();
  filter->SetCalibrationFile(writeTemp("wrinkle_waves.json", text).c_str());
  auto frame = frameOf(makeModel());
  raise(frame, true, true, 300); // amplitude 0.3 rad
  const Wrinkled w = run(filter, frame);
  for (int r : {5, 6, 7, 9})
  {
    const double profile =
        (std::sin(2 * sfae::kPi * r / 4.0) + 0.5 * std::sin(2 * sfae::kPi * r / 8.0)) / 1.5;
    EXPECT_NEAR(w.tilt(foreheadVertex(0.3, r)), 0.3 * profile, 1e-4) << "row " << r;
  }
}

TEST(Wrinkle, WavesAndASinglePeriodTogetherAreAnErrorWithTheLine)
{
  std::string text = kCalibration;
  const std::string oneWave = "\"period_rows\": 4, \"phase\": 0,";
  text.replace(text.find(oneWave), oneWave.size(),
               oneWave + "\n  \"waves\": [{\"period_rows\": 4, \"weight\": 1}],");
  auto frame = frameOf(makeModel());
  raise(frame, true, true, 300);
  expectCalibrationError("wrinkle_both.json", text, frame, "not both");
}

namespace
{
// A patch on the synthetic face: the axis from the mean of 4.1/4.2 (0, 2.5) down to 9.15
// (0, -1.5), lines every 0.75 cm from 1 cm above 4.1/4.2 to 2 cm below, 1 cm to each side, on
// the nose and the forehead; 0.001 rad per unit of raise_nose (63), 0.5 rad at most. The grid
// wrinkles are off (their FAPs stay 0).
std::string patchCalibration(const std::string& patchBody)
{
  std::string text = kCalibration;
  text.insert(text.rfind('}'), ",\n  \"patches\": [" + patchBody + "]");
  return text;
}

const char* kNosePatch = R"({"name": "bridge", "from": ["4.1", "4.2"], "to": "9.15",
    "along": [-1.0, 2.0], "half_width": 1.0, "fade": 0.3, "period": 0.75, "phase": 0,
    "areas": {"nose": 1.0, "forehead": 1.0}, "tilt_per_unit": 0.001, "max_tilt": 0.5,
    "intensity": {"terms": [{"fap": "raise_nose", "weight": 1}]}})";

/// Signed tilt of a vertex's normal toward -y (the patch's axis points down).
double tiltDown(const Wrinkled& w, vtkIdType i)
{
  return -w.tilt(i);
}
} // namespace

// The patch tilts the normals in bands across its axis (sin of the distance along it over the
// period), as much as raise_nose asks up to max_tilt, inside its extent and areas only; with
// raise_nose 0 or lowered, and on a model without the patch's feature points, nothing changes.
TEST(Wrinkle, APatchOnFeaturePointsWrinklesAcrossItsAxis)
{
  auto filter = vtkSmartPointer<vtkSFAEWrinkleFilter>::New();
  filter->SetCalibrationFile(writeTemp("wrinkle_patch.json", patchCalibration(kNosePatch)).c_str());
  auto frame = frameOf(makeModel());
  EXPECT_TRUE(sameNormals(run(filter, frame))) << "raise_nose 0";
  setFap(frame, 63, -200);
  frame->Modified();
  EXPECT_TRUE(sameNormals(run(filter, frame))) << "raise_nose lowered";

  setFap(frame, 63, 300); // 0.3 rad
  frame->Modified();      // setFap writes the array in place
  const Wrinkled w = run(filter, frame);
  // On the axis (x = 0), s = 2.5 - y cm below 4.1/4.2, clear of the fades (0.9 cm at each end of
  // the 3 cm extent, 0.3 cm across) for s in 0..1: the tilt is 0.3 * sin(2 pi s / 0.75). The
  // surface curves, so the projection of -y on the tangent plane is not -y itself: a few percent.
  int checked = 0;
  for (double s = 0.0; s <= 1.0 + 1e-9; s += 0.25)
  {
    const double expected = 0.3 * std::sin(2 * sfae::kPi * s / 0.75);
    EXPECT_NEAR(tiltDown(w, vertexNear(0.0, 2.5 - s)), expected, 0.02 + 0.05 * std::abs(expected))
        << "s = " << s;
    ++checked;
  }
  EXPECT_GE(checked, 4);
  // Bands: the tilt changes sign every half period along the axis.
  EXPECT_GT(tiltDown(w, vertexNear(0.0, 2.5 - 0.25)), 0.1);
  EXPECT_LT(tiltDown(w, vertexNear(0.0, 2.5 - 0.5)), -0.1);
  // Outside the extent (3 cm below 4.1/4.2), beside it (x = 2 cm) and outside its areas: the
  // normals as they were, bit for bit.
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{0.0, -1.0}, {2.0, 2.0}, {1.5, 0.0}})
  {
    const vtkIdType v = vertexNear(x, y);
    EXPECT_EQ(w.normalIn(v), w.normalOut(v)) << "at " << x << ", " << y;
  }
  // max_tilt caps the amplitude.
  setFap(frame, 63, 5000);
  frame->Modified();
  const Wrinkled capped = run(filter, frame);
  EXPECT_NEAR(tiltDown(capped, vertexNear(0.0, 2.25)), 0.5 * std::sin(2 * sfae::kPi * 0.25 / 0.75),
              0.03);

  // A model without 9.15: the patch has nowhere to go, the frame passes unchanged.
  auto model = makeModel();
  vtkIntArray* codes =
      vtkIntArray::SafeDownCast(model->GetFieldData()->GetArray("FeaturePointCodes"));
  for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
    if (codes->GetValue(k) == 915) codes->SetValue(k, 999);
  vtkDataArray* fpArray = model->GetPointData()->GetArray("FeaturePoint");
  for (vtkIdType k = 0; k < fpArray->GetNumberOfTuples(); ++k)
    if (fpArray->GetComponent(k, 0) == 915) fpArray->SetComponent(k, 0, 0);
  auto lacking = frameOf(model);
  setFap(lacking, 63, 300);
  auto other = vtkSmartPointer<vtkSFAEWrinkleFilter>::New();
  other->SetCalibrationFile(writeTemp("wrinkle_patch2.json", patchCalibration(kNosePatch)).c_str());
  EXPECT_TRUE(sameNormals(run(other, lacking)));
}

TEST(Wrinkle, APatchWithABadExtentIsAnErrorWithTheLine)
{
  std::string patch = kNosePatch;
  const std::string along = "\"along\": [-1.0, 2.0]";
  patch.replace(patch.find(along), along.size(), "\"along\": [-1.0, 2.0, 3.0]");
  auto frame = frameOf(makeModel());
  setFap(frame, 63, 300);
  expectCalibrationError("wrinkle_bad_patch.json", patchCalibration(patch), frame,
                         "[start, end] along the axis");
}

// The patch is anchored on feature points, so a loaded head has it too: the ICT head exported
// with raise_nose 400, with the shipped wrinkles.json and with the same file without "patches",
// differs only in the normals, and only within a few centimetres of the root of the nose.
TEST(Wrinkle, TheNoseBridgeWrinklesOnALoadedHead)
{
  const auto head = sfae::test::referenceHead();
  if (!head) GTEST_SKIP() << "no ../shared/reference";
  namespace fs = std::filesystem;
  const fs::path dir = sfae::test::scratchDir("nose_patch");
  const fs::path data = dir / "data";
  fs::remove_all(data);
  fs::copy(sfae::dataFile("wrinkles.json"), dir / "shipped_wrinkles.json",
           fs::copy_options::overwrite_existing);
  fs::copy(fs::path(sfae::dataFile("wrinkles.json")).parent_path(), data,
           fs::copy_options::recursive);
  {
    std::ifstream in(dir / "shipped_wrinkles.json");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find(",\n  \"patches\"");
    ASSERT_NE(at, std::string::npos) << "the shipped wrinkles.json has its patches last";
    text = text.substr(0, at) + "\n}\n";
    std::ofstream(data / "wrinkles.json") << text;
  }
  const std::string model = "--model " + sfae::test::shellQuote(head->mesh) + " --fp " +
                            sfae::test::shellQuote(head->featurePoints) + " --set raise_nose=400";
  const fs::path with = dir / "with.vtp", without = dir / "without.vtp";
  ASSERT_EQ(sfae::test::runSfae("export " + model + " -o " + sfae::test::shellQuote(with.string()))
                .status,
            0);
  ::setenv("SFAE_DATA_DIR", data.c_str(), 1);
  const auto r =
      sfae::test::runSfae("export " + model + " -o " + sfae::test::shellQuote(without.string()));
  ::unsetenv("SFAE_DATA_DIR");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto read = [](const fs::path& f)
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(f.c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> pd = reader->GetOutput();
    return pd;
  };
  const auto a = read(with), b = read(without);
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  const double* fp = nullptr;
  vtkDataArray* codes = a->GetFieldData()->GetArray("FeaturePointCodes");
  vtkDataArray* positions = a->GetFieldData()->GetArray("FeaturePointPositions");
  for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
    if (codes->GetComponent(k, 0) == 906) fp = positions->GetTuple3(k);
  ASSERT_NE(fp, nullptr);
  const std::array<double, 3> root{fp[0], fp[1], fp[2]};
  int changed = 0;
  double farthest = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double pa[3], pb[3], na[3], nb[3];
    a->GetPoint(i, pa);
    b->GetPoint(i, pb);
    ASSERT_TRUE(pa[0] == pb[0] && pa[1] == pb[1] && pa[2] == pb[2]) << "point " << i << " moved";
    a->GetPointData()->GetNormals()->GetTuple(i, na);
    b->GetPointData()->GetNormals()->GetTuple(i, nb);
    if (na[0] == nb[0] && na[1] == nb[1] && na[2] == nb[2]) continue;
    ++changed;
    double np[3];
    a->GetPointData()->GetArray("NeutralPoints")->GetTuple(i, np);
    farthest = std::max(farthest, std::hypot(np[0] - root[0], np[1] - root[1], np[2] - root[2]));
  }
  std::cout << changed << " normals tilted, the farthest " << farthest << " cm from 9.6\n";
  EXPECT_GT(changed, 50);
  EXPECT_LT(farthest, 3.5);
}
