// Derived specific areas and sparse feature-point files on real heads: the ICT-FaceKit head of
// ../shared/reference (tests that need it say they skipped when it is not there) and the
// built-in face written as a mesh and re-derived from examples/models/builtin-face.fp.json.
#include "cli_runner.h"
#include "sfaeFapu.h"
#include "sfaeMeshIO.h"
#include "sfaeModelLoader.h"
#include "sfaeMpeg4Tables.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>

namespace fs = std::filesystem;
using sfae::test::runSfae;
using sfae::test::scratchDir;
using sfae::test::shellQuote;
using V3 = std::array<double, 3>;

namespace
{
const fs::path kSource = fs::path(SFAE_TEST_DATA) / ".." / "..";

// The ICT head: $SFAE_REFERENCE_DIR or ../shared/reference beside the source tree.
std::optional<fs::path> ictMesh()
{
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SFAE_REFERENCE_DIR")) dirs.emplace_back(env);
  dirs.push_back(kSource / ".." / "shared" / "reference");
  for (const fs::path& d : dirs)
    if (fs::exists(d / "ict-head" / "generic_neutral_mesh.obj"))
      return d / "ict-head" / "generic_neutral_mesh.obj";
  return std::nullopt;
}
#define SKIP_WITHOUT_ICT()                                                                         \
  if (!ictMesh())                                                                                  \
  GTEST_SKIP() << "skipped: no ict-head/generic_neutral_mesh.obj in $SFAE_REFERENCE_DIR or "       \
                  "../shared/reference"

const fs::path kIctFp = kSource / "examples" / "models" / "ict-head.fp.json";

sfae::LoadedModel load(const fs::path& mesh, const fs::path& fp)
{
  sfae::ModelLoadOptions o;
  o.meshPath = mesh.string();
  o.featurePointPath = fp.string();
  o.influenceOutput = (scratchDir("derived_areas") / (fp.stem().string() + ".infl.json")).string();
  return sfae::loadModel(o);
}

const sfae::LoadedModel& ict()
{
  static const sfae::LoadedModel m = load(*ictMesh(), kIctFp);
  return m;
}

vtkPolyData* builtIn()
{
  static vtkSmartPointer<vtkPolyData> face = []
  {
    vtkNew<vtkSFAEFaceSource> s;
    s->Update();
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->DeepCopy(s->GetOutput());
    return pd;
  }();
  return face;
}

// The built-in face written as VTK and loaded back as a user's mesh with its own FP file.
const sfae::LoadedModel& builtInRederived()
{
  static const sfae::LoadedModel m = []
  {
    const fs::path mesh = scratchDir("derived_areas") / "face.vtk";
    sfae::writeMesh(builtIn(), mesh.string());
    return load(mesh, kSource / "examples" / "models" / "builtin-face.fp.json");
  }();
  return m;
}

int pointInt(vtkPolyData* pd, const char* array, vtkIdType i)
{
  return static_cast<int>(pd->GetPointData()->GetArray(array)->GetComponent(i, 0));
}
int areaId(vtkPolyData* pd, const std::string& name)
{
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  for (vtkIdType i = 0; a && i < a->GetNumberOfValues(); ++i)
    if (a->GetValue(i) == name) return static_cast<int>(i);
  return -1;
}
std::string areaName(vtkPolyData* pd, int id)
{
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  return id >= 0 && id < a->GetNumberOfValues() ? a->GetValue(id) : "";
}
V3 pointOf(vtkPolyData* pd, vtkIdType i)
{
  V3 p;
  pd->GetPoint(i, p.data());
  return p;
}
V3 fpPosition(vtkPolyData* pd, int code)
{
  vtkDataArray* codes = pd->GetFieldData()->GetArray("FeaturePointCodes");
  vtkDataArray* pos = pd->GetFieldData()->GetArray("FeaturePointPositions");
  for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
    if (static_cast<int>(codes->GetComponent(k, 0)) == code)
    {
      V3 p;
      pos->GetTuple(k, p.data());
      return p;
    }
  return {NAN, NAN, NAN};
}
vtkIdType fpVertex(vtkPolyData* pd, int code)
{
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    if (pointInt(pd, "FeaturePoint", i) == code) return i;
  return -1;
}
sfae::Fapu fapuOf(vtkPolyData* pd)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray("FAPU");
  return {a->GetComponent(0, 0), a->GetComponent(1, 0), a->GetComponent(2, 0),
          a->GetComponent(3, 0), a->GetComponent(4, 0)};
}

// Connected pieces of each area over the skin (Part 0), coincident points merged (separately
// modelled pieces such as face and back of the head meet at seams a hair apart).
std::map<int, int> piecesPerArea(vtkPolyData* pd)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  double b[6];
  pd->GetBounds(b);
  const double q = 1e-4 * std::sqrt(std::pow(b[1] - b[0], 2) + std::pow(b[3] - b[2], 2) +
                                    std::pow(b[5] - b[4], 2));
  std::map<std::array<long long, 3>, vtkIdType> byPos;
  std::vector<vtkIdType> root(n);
  for (vtkIdType i = 0; i < n; ++i)
    root[i] = i;
  auto find = [&](vtkIdType i)
  {
    while (root[i] != i)
      i = root[i] = root[root[i]];
    return i;
  };
  auto unite = [&](vtkIdType a, vtkIdType c) { root[find(a)] = find(c); };
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (pointInt(pd, "Part", i) != 0) continue;
    const V3 p = pointOf(pd, i);
    const std::array<long long, 3> key = {std::llround(p[0] / q), std::llround(p[1] / q),
                                          std::llround(p[2] / q)};
    auto [it, fresh] = byPos.emplace(key, i);
    if (!fresh && pointInt(pd, "SpecificArea", it->second) == pointInt(pd, "SpecificArea", i))
      unite(i, it->second);
  }
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    for (vtkIdType e = 0; e < npts; ++e)
    {
      const vtkIdType a = ids[e], c = ids[(e + 1) % npts];
      if (pointInt(pd, "Part", a) == 0 && pointInt(pd, "Part", c) == 0 &&
          pointInt(pd, "SpecificArea", a) == pointInt(pd, "SpecificArea", c))
        unite(a, c);
    }
  std::map<int, std::set<vtkIdType>> roots;
  for (vtkIdType i = 0; i < n; ++i)
    if (pointInt(pd, "Part", i) == 0 && pointInt(pd, "SpecificArea", i) >= 0)
      roots[pointInt(pd, "SpecificArea", i)].insert(find(i));
  std::map<int, int> out;
  for (const auto& [a, r] : roots)
    out[a] = static_cast<int>(r.size());
  return out;
}

void expectOnePiecePerArea(vtkPolyData* pd, const std::string& what)
{
  const auto pieces = piecesPerArea(pd);
  int total = 0;
  for (const auto& [a, count] : pieces)
  {
    EXPECT_EQ(count, 1) << what << ": " << areaName(pd, a);
    total += count;
  }
  std::cout << "[ areas ] " << what << ": " << pieces.size() << " skin areas in " << total
            << " connected pieces\n";
}

double fapDisplacementDown(const sfae::LoadedModel& m, int fapNumber, double value, int code)
{
  vtkNew<vtkSFAEFapDeformFilter> f;
  if (!m.influenceFile.empty()) f->SetCalibrationFile(m.influenceFile.c_str());
  f->SetInputData(m.model);
  f->SetFap(fapNumber, value);
  f->Update();
  return fpPosition(m.model, code)[1] - fpPosition(f->GetOutput(), code)[1];
}

// The 51 points a person marks by eye on a photograph or a mesh: brows, the eyes' corners, lids
// and pupils, nose, the lips' inner and outer contours, chin and cheeks. Not the ear contact
// points (10.x, under the ear), the hairline and skull (11.x, under the hair), the jaw bone's
// corners 2.13/2.14 and the nose bone's lower edges 9.13/9.14 (felt rather than seen).
nlohmann::json sparseIctFile()
{
  std::ifstream in(kIctFp);
  nlohmann::json j = nlohmann::json::parse(in);
  nlohmann::json kept = nlohmann::json::object();
  for (auto it = j["feature_points"].begin(); it != j["feature_points"].end(); ++it)
  {
    const int code = *sfae::parseFeaturePoint(it.key());
    const int g = sfae::fpGroup(code);
    if (g == 10 || g == 11 || code == sfae::fpCode(2, 13) || code == sfae::fpCode(2, 14) ||
        code == sfae::fpCode(9, 13) || code == sfae::fpCode(9, 14))
      continue;
    kept[it.key()] = *it;
  }
  j["feature_points"] = kept;
  return j;
}

V3 hingeMean(vtkPolyData* pd)
{
  V3 h{0, 0, 0};
  for (int c :
       {sfae::fpCode(10, 7), sfae::fpCode(10, 8), sfae::fpCode(10, 9), sfae::fpCode(10, 10)})
    for (int k = 0; k < 3; ++k)
      h[k] += 0.25 * fpPosition(pd, c)[k];
  return h;
}
} // namespace

TEST(DerivedAreas, EverySkinAreaOfTheIctHeadIsOnePiece)
{
  SKIP_WITHOUT_ICT();
  expectOnePiecePerArea(ict().model, "ICT head");
}

TEST(DerivedAreas, IctBrowsRunThroughTheirFeaturePoints)
{
  SKIP_WITHOUT_ICT();
  vtkPolyData* pd = ict().model;
  for (const auto& [area, codes] :
       {std::pair{"brow_l", std::array{sfae::fpCode(4, 1), sfae::fpCode(4, 3), sfae::fpCode(4, 5)}},
        std::pair{"brow_r",
                  std::array{sfae::fpCode(4, 2), sfae::fpCode(4, 4), sfae::fpCode(4, 6)}}})
    for (int c : codes)
    {
      const vtkIdType v = fpVertex(pd, c);
      ASSERT_GE(v, 0) << sfae::featurePointName(c);
      EXPECT_EQ(areaName(pd, pointInt(pd, "SpecificArea", v)), area) << sfae::featurePointName(c);
    }
}

// The forehead ends at the hairline: nothing of it lies above the 11.x points or behind them
// (the scalp over and behind the hairline is "scalp").
TEST(DerivedAreas, IctForeheadStopsAtTheHairline)
{
  SKIP_WITHOUT_ICT();
  vtkPolyData* pd = ict().model;
  const double es = fapuOf(pd).ES0;
  double zHair = 1e300, yHair = -1e300;
  for (int c : {sfae::fpCode(11, 1), sfae::fpCode(11, 2), sfae::fpCode(11, 3)})
    zHair = std::min(zHair, fpPosition(pd, c)[2]), yHair = std::max(yHair, fpPosition(pd, c)[1]);
  const int forehead = areaId(pd, "forehead"), scalp = areaId(pd, "scalp");
  int count = 0, scalpCount = 0;
  double behind = -1e300, above = -1e300;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    scalpCount += pointInt(pd, "SpecificArea", i) == scalp;
    if (pointInt(pd, "SpecificArea", i) != forehead) continue;
    ++count;
    behind = std::max(behind, zHair - pointOf(pd, i)[2]);
    above = std::max(above, pointOf(pd, i)[1] - yHair);
  }
  EXPECT_GT(count, 100);
  EXPECT_GT(scalpCount, count); // the scalp is its own area, larger than the forehead
  std::cout << "[ areas ] ICT forehead: at most " << behind << " cm behind and " << above
            << " cm above the hairline points\n";
  EXPECT_LT(behind, 0.15 * es);
  EXPECT_LT(above, 0.1 * es);
}

TEST(DerivedAreas, IctNasolabialAreasLieBetweenNoseWingAndLipCorner)
{
  SKIP_WITHOUT_ICT();
  vtkPolyData* pd = ict().model;
  const sfae::Fapu fapu = fapuOf(pd);
  for (const char* side : {"_l", "_r"})
  {
    const bool left = side[1] == 'l';
    const V3 wing = fpPosition(pd, left ? sfae::fpCode(9, 1) : sfae::fpCode(9, 2));
    const V3 corner = fpPosition(pd, left ? sfae::fpCode(8, 3) : sfae::fpCode(8, 4));
    for (const char* part : {"nasolabial_inner", "nasolabial_outer"})
    {
      const std::string name = std::string(part) + side;
      const int a = areaId(pd, name);
      V3 c{0, 0, 0};
      int count = 0;
      for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
        if (pointInt(pd, "SpecificArea", i) == a)
        {
          const V3 p = pointOf(pd, i);
          for (int k = 0; k < 3; ++k)
            c[k] += p[k];
          ++count;
        }
      ASSERT_GT(count, 20) << name;
      for (double& v : c)
        v /= count;
      // Between the wing's and the corner's heights (the fold ends a little below the corner),
      // outside the wing and not far beyond the corner.
      EXPECT_LT(c[1], wing[1]) << name;
      EXPECT_GT(c[1], corner[1] - 0.6 * fapu.MNS0) << name;
      const double x = left ? c[0] : -c[0], xWing = left ? wing[0] : -wing[0],
                   xCorner = left ? corner[0] : -corner[0];
      EXPECT_GT(x, 0.8 * xWing) << name;
      EXPECT_LT(x, xCorner + 0.3 * fapu.MW0) << name;
    }
  }
}

// The built-in face re-derived from its own feature-point file: one piece per area, and most
// skin points get the built-in face's own label. Measured 2026-12: 79.4% (75.5% with the
// point-seeded growth before, in 38 pieces for 26 areas); brows, lids, lips, ears 89-99%, cheeks
// 62% and nasolabial areas 47% (the built-in face draws those borders along its own mouth
// rings, a derivation from feature points cannot know them).
TEST(DerivedAreas, BuiltInFaceRederivedAgreesWithItsOwnAreas)
{
  const sfae::LoadedModel& m = builtInRederived();
  expectOnePiecePerArea(m.model, "built-in face re-derived");
  ASSERT_EQ(m.model->GetNumberOfPoints(), builtIn()->GetNumberOfPoints());
  int same = 0, skin = 0;
  std::map<std::string, std::pair<int, int>> byArea; // built-in area: agreeing, total
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); ++i)
  {
    if (pointInt(builtIn(), "Part", i) != 0) continue;
    const int a = pointInt(builtIn(), "SpecificArea", i);
    ++skin;
    const bool agree = pointInt(m.model, "SpecificArea", i) == a;
    same += agree;
    byArea[areaName(builtIn(), a)].first += agree;
    ++byArea[areaName(builtIn(), a)].second;
  }
  const double fraction = static_cast<double>(same) / skin;
  std::cout << "[ areas ] built-in face re-derived: " << 100 * fraction
            << "% of the skin points keep the built-in area; by area:";
  for (const auto& [name, c] : byArea)
    std::cout << " " << name << " " << 100 * c.first / c.second << "%";
  std::cout << "\n";
  EXPECT_GT(fraction, 0.76);
}

// A 51-point file (what a person marks by eye) loads: the jaw's ear contact points are
// estimated, with a warning saying so, near the ones of the full file, and the jaw works.
TEST(DerivedAreas, SparseFeaturePointFileLoadsWithEstimatedPoints)
{
  SKIP_WITHOUT_ICT();
  const nlohmann::json j = sparseIctFile();
  ASSERT_EQ(j["feature_points"].size(), 51u);
  const fs::path fp = scratchDir("derived_areas") / "ict51.fp.json";
  std::ofstream(fp) << j.dump(1);
  const sfae::LoadedModel m = load(*ictMesh(), fp);
  int estimated = 0;
  for (const auto& w : m.warnings)
    if (w.message.find("estimated") != std::string::npos)
    {
      ++estimated;
      std::cout << "[ sparse ] " << w.message << "\n";
    }
  EXPECT_GE(estimated, 4); // at least the four ear contact points
  for (int c :
       {sfae::fpCode(10, 7), sfae::fpCode(10, 8), sfae::fpCode(10, 9), sfae::fpCode(10, 10)})
    EXPECT_TRUE(std::any_of(m.warnings.begin(), m.warnings.end(),
                            [&](const sfae::Warning& w)
                            {
                              return w.message.find("feature point " + sfae::featurePointName(c) +
                                                    " (") != std::string::npos &&
                                     w.message.find("estimated") != std::string::npos;
                            }))
        << sfae::featurePointName(c);
  // The hinge is the mean of the four (x set to 0, plus a fixed offset): compare the means.
  const V3 a = hingeMean(m.model), b = hingeMean(ict().model);
  const double err = std::hypot(a[1] - b[1], a[2] - b[2]);
  std::cout << "[ sparse ] estimated hinge (y, z) " << err << " cm from the full file's\n";
  EXPECT_LT(err, 1.5);
  // open_jaw moves 2.1 down by exactly value x MNS.
  const double mns = fapuOf(m.model).unitSize(sfae::FapUnit::MNS);
  const double d = fapDisplacementDown(m, 3, 500, sfae::fpCode(2, 1));
  EXPECT_NEAR(d, 500 * mns, 0.01 * 500 * mns);
  expectOnePiecePerArea(m.model, "ICT head, 51 feature points");
}

// Mirrored points: a side's point the file lacks is its twin mirrored across the midline.
TEST(DerivedAreas, MissingSidePointIsMirroredFromItsTwin)
{
  const fs::path mesh = scratchDir("derived_areas") / "face_m.vtk";
  sfae::writeMesh(builtIn(), mesh.string());
  std::ifstream in(kSource / "examples" / "models" / "builtin-face.fp.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["feature_points"].erase("4.3");
  j["feature_points"].erase("8.7");
  const fs::path fp = scratchDir("derived_areas") / "face_m.fp.json";
  std::ofstream(fp) << j.dump(1);
  const sfae::LoadedModel m = load(mesh, fp);
  for (int c : {sfae::fpCode(4, 3), sfae::fpCode(8, 7)})
  {
    const V3 got = fpPosition(m.model, c), want = fpPosition(builtIn(), c);
    const double d = std::hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2]);
    EXPECT_LT(d, 0.05 * fapuOf(m.model).ES0) << sfae::featurePointName(c);
  }
  EXPECT_TRUE(std::any_of(m.warnings.begin(), m.warnings.end(),
                          [](const sfae::Warning& w)
                          {
                            return w.message.find("4.3 (") != std::string::npos &&
                                   w.message.find("estimated by mirroring 4.4") !=
                                       std::string::npos;
                          }));
}

// Too little to go on: without the chin and the lip corners (and nothing to estimate them from)
// the head is refused, naming the points and what is needed.
TEST(DerivedAreas, TooFewFeaturePointsAreRefusedNamingThem)
{
  const fs::path dir = scratchDir("derived_areas");
  const fs::path mesh = dir / "face_r.vtk";
  sfae::writeMesh(builtIn(), mesh.string());
  std::ifstream in(kSource / "examples" / "models" / "builtin-face.fp.json");
  nlohmann::json j = nlohmann::json::parse(in);
  for (const char* c : {"2.1", "2.4", "2.5"})
    j["feature_points"].erase(c);
  const fs::path fp = dir / "face_r.fp.json";
  std::ofstream(fp) << j.dump(1);
  const auto r =
      runSfae("export --model " + shellQuote(mesh.string()) + " --fp " + shellQuote(fp.string()) +
              " --out " + shellQuote((dir / "refused.vtp").string()));
  EXPECT_EQ(r.status, 1) << r.err;
  for (const char* s : {"missing feature points 2.1, 2.4, 2.5", "open_jaw", "give 2.1"})
    EXPECT_NE(r.err.find(s), std::string::npos) << s << " in: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "refused.vtp"));
}
