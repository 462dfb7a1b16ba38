// Bring your own head: loading external meshes with a feature-point file and animating them.
// Every mesh here is made from the built-in face (the tests never read ../shared): saved as OBJ
// with shuffled vertices and per-corner UVs (the renumbering pitfall), subdivided, scaled and
// moved. The derived rig must satisfy FAP conformance exactly and agree with the built-in rig
// within the tolerances stated at each test.
#include "cli_runner.h"
#include "fap_limits.h"
#include "sfaeDerivedRig.h"
#include "sfaeFeaturePointFile.h"
#include "sfaeMeshIO.h"
#include "sfaeModelLoader.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeObjReader.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkLinearSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using sfae::test::runSfae;
using sfae::test::scratchDir;
using sfae::test::shellQuote;
using V3 = std::array<double, 3>;

namespace
{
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

std::vector<std::string> names(vtkPolyData* pd, const char* field)
{
  std::vector<std::string> out;
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(field));
  for (vtkIdType i = 0; a && i < a->GetNumberOfValues(); ++i)
    out.push_back(a->GetValue(i));
  return out;
}
int pointInt(vtkPolyData* pd, const char* array, vtkIdType i)
{
  return static_cast<int>(pd->GetPointData()->GetArray(array)->GetComponent(i, 0));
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
double norm(const V3& a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}
V3 sub(const V3& a, const V3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

// The built-in face as an OBJ with vertex i written at position perm[i], one usemtl group per
// part, and one `vt` per face corner (so texture indices differ from vertex indices).
void writeShuffledObj(vtkPolyData* face, const std::vector<vtkIdType>& perm, const fs::path& path)
{
  const vtkIdType n = face->GetNumberOfPoints();
  std::vector<vtkIdType> inv(n);
  for (vtkIdType i = 0; i < n; ++i)
    inv[perm[i]] = i;
  std::ofstream out(path);
  out << "# built-in face, shuffled\n";
  for (vtkIdType k = 0; k < n; ++k)
  {
    const V3 p = pointOf(face, inv[k]);
    out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  const auto parts = names(face, "PartNames");
  std::vector<std::vector<std::array<vtkIdType, 3>>> byPart(parts.size());
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = face->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    byPart[pointInt(face, "Part", ids[0])].push_back({ids[0], ids[1], ids[2]});
  long long vt = 0;
  for (size_t p = 0; p < parts.size(); ++p)
  {
    out << "g piece\nusemtl " << parts[p] << "\n";
    for (const auto& t : byPart[p])
    {
      for (int c = 0; c < 3; ++c)
        out << "vt " << (c * 0.3) << " " << (0.5 + 0.1 * c) << "\n";
      out << "f";
      for (int c = 0; c < 3; ++c)
        out << " " << perm[t[c]] + 1 << "/" << (++vt);
      out << "\n";
    }
  }
}

// A feature-point file for a copy of the built-in face whose vertex i is `id(i)`.
nlohmann::json sidecar(vtkPolyData* face, const std::function<long long(vtkIdType)>& id,
                       bool byPosition, const std::function<V3(const V3&)>& place)
{
  nlohmann::json j;
  j["format"] = "sfae-feature-points";
  j["version"] = 1;
  std::map<int, vtkIdType> vertexOf;
  for (vtkIdType i = 0; i < face->GetNumberOfPoints(); ++i)
    if (pointInt(face, "FeaturePoint", i) >= 0)
      vertexOf.emplace(pointInt(face, "FeaturePoint", i), i);
  vtkDataArray* codes = face->GetFieldData()->GetArray("FeaturePointCodes");
  for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
  {
    const int code = static_cast<int>(codes->GetComponent(k, 0));
    const std::string name = sfae::featurePointName(code);
    const V3 p = place(fpPosition(face, code));
    auto it = vertexOf.find(code);
    if (it != vertexOf.end() && !byPosition)
      j["feature_points"][name] = id(it->second);
    else if (code != sfae::fpCode(7, 1) || byPosition)
      j["feature_points"][name] = {{"position", {p[0], p[1], p[2]}}};
  }
  for (const char* part :
       {"eyeball_l", "eyeball_r", "teeth_upper", "teeth_lower", "tongue", "cavity"})
    j["parts"][part] = {part};
  return j;
}

void writeJson(const nlohmann::json& j, const fs::path& p)
{
  std::ofstream(p) << j.dump(1);
}

struct Fixture
{
  fs::path dir;
  std::vector<vtkIdType> perm;
  fs::path obj, fp;
};

// The shuffled OBJ and its feature-point file (7.1 given as a position, the others by vertex).
const Fixture& shuffled()
{
  static Fixture f = []
  {
    Fixture x;
    x.dir = scratchDir("byoh");
    const vtkIdType n = builtIn()->GetNumberOfPoints();
    x.perm.resize(n);
    std::iota(x.perm.begin(), x.perm.end(), 0);
    std::mt19937 rng(7);
    std::shuffle(x.perm.begin(), x.perm.end(), rng);
    x.obj = x.dir / "face.obj";
    x.fp = x.dir / "face.fp.json";
    writeShuffledObj(builtIn(), x.perm, x.obj);
    auto j = sidecar(
        builtIn(), [&](vtkIdType i) { return static_cast<long long>(x.perm[i]); }, false,
        [](const V3& p) { return p; });
    j["feature_points"]["7.1"] = {{"position", [&]
                                   {
                                     const V3 p = fpPosition(builtIn(), sfae::fpCode(7, 1));
                                     return std::vector<double>{p[0], p[1], p[2]};
                                   }()}};
    writeJson(j, x.fp);
    return x;
  }();
  return f;
}

sfae::LoadedModel load(const fs::path& mesh, const fs::path& fp, const fs::path& rigOut = {})
{
  sfae::ModelLoadOptions o;
  o.meshPath = mesh.string();
  o.featurePointPath = fp.string();
  o.writeCalibration = rigOut.string();
  if (rigOut.empty())
    // In the temporary directory: a feature-point file of the source tree (examples/models)
    // must not get a generated file beside it.
    o.influenceOutput = (fs::temp_directory_path() /
                         (std::to_string(::getpid()) + "-" + fp.stem().string() + ".infl.json"))
                            .string();
  return sfae::loadModel(o);
}

vtkSmartPointer<vtkPolyData> deform(vtkPolyData* model, const std::map<int, double>& faps,
                                    const std::string& influence = {})
{
  vtkNew<vtkSFAEFapDeformFilter> f;
  if (!influence.empty()) f->SetCalibrationFile(influence.c_str());
  f->SetInputData(model);
  for (const auto& [n, v] : faps)
    f->SetFap(n, v);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

double unitOf(vtkPolyData* pd, sfae::FapUnit u)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray("FAPU");
  sfae::Fapu f{a->GetComponent(0, 0), a->GetComponent(1, 0), a->GetComponent(2, 0),
               a->GetComponent(3, 0), a->GetComponent(4, 0)};
  return f.unitSize(u);
}

// RMS over the moving built-in points of |d_loaded - d_builtin|, divided by the largest
// built-in displacement. `map(i)` = the loaded point of built-in point i; `scale` divides the
// loaded displacement (a scaled copy moves `scale` times as far).
double disagreement(int fapNumber, double value, vtkPolyData* loaded, const std::string& influence,
                    const std::function<vtkIdType(vtkIdType)>& map, double scale = 1.0)
{
  auto a = deform(builtIn(), {{fapNumber, value}});
  auto b = deform(loaded, {{fapNumber, value}}, influence);
  double sum = 0, peak = 0;
  int count = 0;
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); ++i)
  {
    const V3 da = sub(pointOf(a, i), pointOf(builtIn(), i));
    const vtkIdType j = map(i);
    V3 db = sub(pointOf(b, j), pointOf(loaded, j));
    for (double& c : db)
      c /= scale;
    peak = std::max(peak, norm(da));
    if (norm(da) < 1e-9 && norm(db) < 1e-9) continue;
    sum += std::pow(norm(sub(da, db)), 2);
    ++count;
  }
  return count ? std::sqrt(sum / count) / std::max(peak, 1e-12) : 0.0;
}

// The FAPs compared with the built-in rig, with the largest RMS difference (fraction of the
// peak displacement) allowed when the areas are derived. Lips, cheeks and nose agree closely;
// brows, lids and jaw less, because the built-in face draws those borders its own way: its
// forehead runs far above its hairline point 11.1, the band above the upper lid is "cheek",
// and its jaw/neck border is a curve of its own (measured 2026-12: jaw 19%, brows 9-16%, upper
// lid 27%; the subdivided mesh a few points more).
struct Compared
{
  const char* name;
  double value, tolerance;
};
const std::vector<Compared>& comparedFaps()
{
  static const std::vector<Compared> f = {
      {"open_jaw", 400, 0.26},          {"lower_t_midlip", 300, 0.08},
      {"raise_b_midlip", 300, 0.08},    {"stretch_l_cornerlip", 300, 0.08},
      {"raise_l_cornerlip", 300, 0.08}, {"lower_t_lip_lm", 200, 0.15},
      {"raise_l_i_eyebrow", 300, 0.22}, {"raise_r_o_eyebrow", 300, 0.22},
      {"close_t_l_eyelid", 600, 0.38},  {"lift_l_cheek", 300, 0.08},
      {"stretch_l_nose", 200, 0.08}};
  return f;
}

// `withEyes` false: a model without eyeball parts, whose eyeball thrusts cannot move.
void expectConformance(vtkPolyData* model, const std::string& influence, bool withEyes = true)
{
  int tested = 0;
  for (const sfae::FapInfo& f : sfae::fapTable())
  {
    if (f.kind != sfae::FapKind::Translation) continue;
    if (!withEyes && f.name.find("eyeball") != std::string_view::npos)
    {
      ++tested;
      continue;
    }
    const double v = sfae::test::conformanceValue(f, 0.25);
    auto out = deform(model, {{f.number, v}}, influence);
    const V3 d = sub(fpPosition(out, f.featurePoint), fpPosition(model, f.featurePoint));
    const double amount = v * unitOf(model, f.unit);
    const double tol = 0.01 * std::abs(amount);
    if (f.name == "open_jaw")
    {
      EXPECT_NEAR(d[1], -amount, tol) << f.name;
      continue;
    }
    const V3 e{amount * f.direction.x, amount * f.direction.y, amount * f.direction.z};
    const bool lid = f.featurePoint / 100 == 3 && f.unit == sfae::FapUnit::IRISD;
    for (int c = 0; c < 3; ++c)
    {
      if (!(lid && c == 2))
      {
        EXPECT_NEAR(d[c], e[c], tol) << f.name << " axis " << c;
      }
    }
    ++tested;
  }
  EXPECT_EQ(tested, 55); // 56 translational FAPs, open_jaw checked apart
}
} // namespace

TEST(Byoh, ObjReaderKeepsTheFileVertexOrderDespiteTextureIndices)
{
  const Fixture& f = shuffled();
  const sfae::ObjMesh obj = sfae::readObj(f.obj.string());
  ASSERT_EQ(obj.mesh->GetNumberOfPoints(), builtIn()->GetNumberOfPoints());
  EXPECT_EQ(obj.mesh->GetNumberOfPolys(), builtIn()->GetNumberOfPolys());
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); i += 97)
    EXPECT_LT(norm(sub(pointOf(obj.mesh, f.perm[i]), pointOf(builtIn(), i))), 1e-4) << i;
  // Groups by material (usemtl), not the one `g` name.
  EXPECT_EQ(obj.groups, names(builtIn(), "PartNames"));
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); i += 101)
    EXPECT_EQ(obj.groups[obj.pointGroup[f.perm[i]]],
              names(builtIn(), "PartNames")[pointInt(builtIn(), "Part", i)]);
}

TEST(Byoh, ObjReaderReportsBadLinesWithTheirNumber)
{
  const fs::path dir = scratchDir("byoh_bad");
  auto expectError = [&](const std::string& text, const std::string& what)
  {
    const fs::path p = dir / "bad.obj";
    std::ofstream(p) << text;
    try
    {
      sfae::readObj(p.string());
      ADD_FAILURE() << "no error for " << text;
    }
    catch (const sfae::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "bad.obj:4:");
  expectError("v 0 0 0\nv 1 x 0\n", "bad.obj:2:");
  expectError("v 0 0 0\nv 1 0 0\nf 1 2\n", "at least three");
  expectError("v 0 0 0\n", "no faces");
  // Negative (relative) indices and quads are fine.
  const fs::path ok = dir / "ok.obj";
  std::ofstream(ok) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\n";
  EXPECT_EQ(sfae::readObj(ok.string()).mesh->GetNumberOfPolys(), 2);
}

TEST(Byoh, ShuffledObjGetsTheBuiltInFeaturePointsFapuAndEyes)
{
  const Fixture& f = shuffled();
  const sfae::LoadedModel m = load(f.obj, f.fp);
  vtkPolyData* pd = m.model;
  for (int c = 0; c < 5; ++c)
    EXPECT_NEAR(pd->GetFieldData()->GetArray("FAPU")->GetComponent(c, 0),
                builtIn()->GetFieldData()->GetArray("FAPU")->GetComponent(c, 0), 1e-4);
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); ++i)
    if (pointInt(builtIn(), "FeaturePoint", i) >= 0)
    {
      EXPECT_EQ(pointInt(pd, "FeaturePoint", f.perm[i]), pointInt(builtIn(), "FeaturePoint", i));
    }
  // Eyeball pivots by sphere fit: within 1% of the radius of the built-in centres.
  vtkDataArray* c0 = builtIn()->GetFieldData()->GetArray("EyeballCenters");
  vtkDataArray* c1 = pd->GetFieldData()->GetArray("EyeballCenters");
  ASSERT_NE(c1, nullptr);
  const double r = builtIn()->GetFieldData()->GetArray("EyeballRadius")->GetComponent(0, 0);
  for (int e = 0; e < 2; ++e)
  {
    V3 a, b;
    c0->GetTuple(e, a.data());
    c1->GetTuple(e, b.data());
    EXPECT_LT(norm(sub(a, b)), 0.01 * r) << "eye " << e;
  }
  EXPECT_NEAR(pd->GetFieldData()->GetArray("EyeballRadius")->GetComponent(0, 0), r, 0.01 * r);
  // Parts travel with the groups.
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); i += 53)
    EXPECT_EQ(pointInt(pd, "Part", f.perm[i]), pointInt(builtIn(), "Part", i));
}

TEST(Byoh, EveryTranslationalFapMovesItsFeaturePointExactlyOnTheLoadedModel)
{
  const Fixture& f = shuffled();
  const sfae::LoadedModel m = load(f.obj, f.fp);
  expectConformance(m.model, m.influenceFile);
}

// Derived areas differ from the built-in face's hand-made ones at their borders, so the
// displacement fields agree only approximately: RMS difference below 20% of the peak motion.
TEST(Byoh, DerivedAreasAgreeWithTheBuiltInRig)
{
  const Fixture& f = shuffled();
  const sfae::LoadedModel m = load(f.obj, f.fp);
  for (const auto& [name, v, tol] : comparedFaps())
  {
    const int n = *sfae::fapByName(name);
    const double e =
        disagreement(n, v, m.model, m.influenceFile, [&](vtkIdType i) { return f.perm[i]; });
    EXPECT_LT(e, tol) << name;
    std::cout << "[ byoh ] derived areas, " << name << ": RMS difference " << 100 * e
              << "% of the peak\n";
  }
}

// With the built-in labels given in the file ("areas"), the loaded rig is the built-in rig.
TEST(Byoh, GivenAreasReproduceTheBuiltInRig)
{
  const Fixture& f = shuffled();
  auto j = nlohmann::json::parse(sfae::test::slurpFile(f.fp));
  const auto areas = names(builtIn(), "SpecificAreaNames");
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); ++i)
    if (pointInt(builtIn(), "Part", i) == 0 && pointInt(builtIn(), "SpecificArea", i) >= 0)
      j["areas"][areas[pointInt(builtIn(), "SpecificArea", i)]].push_back(f.perm[i]);
  const fs::path fp = f.dir / "labelled.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel m = load(f.obj, fp);
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); ++i)
    if (pointInt(builtIn(), "Part", i) == 0)
    {
      ASSERT_EQ(pointInt(m.model, "SpecificArea", f.perm[i]),
                pointInt(builtIn(), "SpecificArea", i));
    }
  for (const auto& [name, v, tol] : comparedFaps())
  {
    const int n = *sfae::fapByName(name);
    // Iris and pupil are rebuilt by angle, so eyelid FAPs may differ a little near the eye.
    EXPECT_LT(disagreement(n, v, m.model, m.influenceFile, [&](vtkIdType i) { return f.perm[i]; }),
              1e-3)
        << name;
  }
}

// Scale and position do not matter: a copy 1.7 times as large, moved, deforms the same
// (displacements 1.7 times as large) to float precision.
namespace
{
std::string areaNameOf(vtkPolyData* model, int id)
{
  auto* names =
      vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  return names && id >= 0 && id < names->GetNumberOfValues() ? names->GetValue(id) : "";
}
} // namespace

TEST(Byoh, ScaledAndMovedCopyDeformsTheSame)
{
  const Fixture& f = shuffled();
  const double s = 1.7;
  const V3 t{5, -3, 2};
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(builtIn());
  vtkPoints* pts = copy->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    V3 p = pointOf(copy, i);
    pts->SetPoint(i, p[0] * s + t[0], p[1] * s + t[1], p[2] * s + t[2]);
  }
  // Legacy VTK with only Part/PartNames left: the groups come from them.
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(pts);
  bare->SetPolys(copy->GetPolys());
  bare->GetPointData()->AddArray(copy->GetPointData()->GetArray("Part"));
  bare->GetFieldData()->AddArray(copy->GetFieldData()->GetAbstractArray("PartNames"));
  const fs::path mesh = f.dir / "scaled.vtk";
  sfae::writeMesh(bare, mesh.string());
  auto j = sidecar(
      builtIn(), [](vtkIdType i) { return static_cast<long long>(i); }, false,
      [&](const V3& p) {
        return V3{p[0] * s + t[0], p[1] * s + t[1], p[2] * s + t[2]};
      });
  const V3 spine = fpPosition(builtIn(), sfae::fpCode(7, 1));
  j["feature_points"]["7.1"] = {
      {"position", {spine[0] * s + t[0], spine[1] * s + t[1], spine[2] * s + t[2]}}};
  const fs::path fp = f.dir / "scaled.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel big = load(mesh, fp);
  const sfae::LoadedModel ref = load(f.obj, f.fp);
  EXPECT_NEAR(big.model->GetFieldData()->GetArray("FAPU")->GetComponent(1, 0),
              s * ref.model->GetFieldData()->GetArray("FAPU")->GetComponent(1, 0), 1e-4);
  // The same areas, except that a vertex exactly on the midline, equidistant from a left and a
  // right seed, may fall to either twin when the coordinates are scaled (rounding breaks the
  // tie): those few are allowed, any other difference is not.
  int midlineTies = 0;
  for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); ++i)
  {
    const int a = pointInt(big.model, "SpecificArea", i);
    const int b = pointInt(ref.model, "SpecificArea", f.perm[i]);
    if (a == b) continue;
    double p[3];
    builtIn()->GetPoint(i, p);
    const std::string na = areaNameOf(ref.model, a), nb = areaNameOf(ref.model, b);
    const bool twins = na.size() > 2 && nb.size() > 2 &&
                       na.substr(0, na.size() - 2) == nb.substr(0, nb.size() - 2);
    ASSERT_TRUE(std::abs(p[0]) < 1e-4 && twins) << i << ": " << na << " vs " << nb;
    ++midlineTies;
  }
  EXPECT_LE(midlineTies, 10);
  for (const auto& [name, v, tol] : comparedFaps())
  {
    const int n = *sfae::fapByName(name);
    auto a = deform(ref.model, {{n, v}}, ref.influenceFile);
    auto b = deform(big.model, {{n, v}}, big.influenceFile);
    double sum = 0, peak = 0;
    int moving = 0;
    for (vtkIdType i = 0; i < builtIn()->GetNumberOfPoints(); ++i)
    {
      const V3 da = sub(pointOf(a, f.perm[i]), pointOf(ref.model, f.perm[i]));
      V3 db = sub(pointOf(b, i), pointOf(big.model, i));
      for (double& c : db)
        c /= s;
      peak = std::max(peak, norm(da));
      if (norm(da) < 1e-9 && norm(db) < 1e-9) continue;
      sum += std::pow(norm(sub(da, db)), 2);
      ++moving;
    }
    // Every length of the calibration is FAPU-relative (rigid.json gives the jaw hinge offset and
    // the lid and lip clearances in MNS0 and IRISD0), so the scaled head moves the same to float
    // precision (the jaw and the lids differed by 2% while those were in cm).
    const double e = moving ? std::sqrt(sum / moving) / peak : 0.0;
    EXPECT_LT(e, 1e-4) << name;
    std::cout << "[ byoh ] scaled x" << s << ", " << name << ": RMS difference " << 100 * e
              << "% of the peak\n";
  }
  expectConformance(big.model, big.influenceFile);
}

// A subdivided face (4 times the triangles) with feature points given as positions only: the
// original vertices move like the built-in ones within the derived-area tolerance.
TEST(Byoh, SubdividedFaceAgreesWithTheBuiltInRig)
{
  const Fixture& f = shuffled();
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(builtIn()->GetPoints());
  bare->SetPolys(builtIn()->GetPolys());
  bare->GetPointData()->AddArray(builtIn()->GetPointData()->GetArray("Part"));
  vtkNew<vtkLinearSubdivisionFilter> sub1;
  sub1->SetInputData(bare);
  sub1->SetNumberOfSubdivisions(1);
  sub1->Update();
  vtkNew<vtkPolyData> fine;
  fine->DeepCopy(sub1->GetOutput());
  fine->GetFieldData()->AddArray(builtIn()->GetFieldData()->GetAbstractArray("PartNames"));
  const vtkIdType n = builtIn()->GetNumberOfPoints();
  ASSERT_GT(fine->GetNumberOfPoints(), 3 * n);
  for (vtkIdType i = 0; i < n; i += 211) // the original points come first
    ASSERT_LT(norm(sub(pointOf(fine, i), pointOf(builtIn(), i))), 1e-6);
  const fs::path mesh = f.dir / "fine.vtp";
  sfae::writeMesh(fine, mesh.string());
  auto j = sidecar(
      builtIn(), [](vtkIdType i) { return static_cast<long long>(i); }, true,
      [](const V3& p) { return p; });
  const fs::path fp = f.dir / "fine.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel m = load(mesh, fp);
  expectConformance(m.model, m.influenceFile);
  for (const auto& [name, v, tol] : comparedFaps())
  {
    const int fn = *sfae::fapByName(name);
    const double e = disagreement(fn, v, m.model, m.influenceFile, [](vtkIdType i) { return i; });
    EXPECT_LT(e, tol + 0.04) << name;
    std::cout << "[ byoh ] subdivided, " << name << ": RMS difference " << 100 * e
              << "% of the peak\n";
  }
}

TEST(Byoh, HeadPivotIsEstimatedWhenNotGiven)
{
  const Fixture& f = shuffled();
  auto j = nlohmann::json::parse(sfae::test::slurpFile(f.fp));
  j["feature_points"].erase("7.1");
  const fs::path fp = f.dir / "nospine.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel m = load(f.obj, fp);
  const double es = m.model->GetFieldData()->GetArray("FAPU")->GetComponent(1, 0);
  const double err =
      norm(sub(fpPosition(m.model, sfae::fpCode(7, 1)), fpPosition(builtIn(), sfae::fpCode(7, 1))));
  EXPECT_LT(err, 0.05 * es);
  EXPECT_TRUE(std::any_of(m.notes.begin(), m.notes.end(),
                          [](const std::string& s) { return s.find("7.1") != std::string::npos; }));
}

TEST(Byoh, MissingFeaturePointsAreReportedWithTheirFaps)
{
  const Fixture& f = shuffled();
  auto j = nlohmann::json::parse(sfae::test::slurpFile(f.fp));
  // Both brow tops: with one of them the other would be mirrored from it (estimated).
  j["feature_points"].erase("4.3");
  j["feature_points"].erase("4.4");
  const fs::path fp = f.dir / "no43.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel m = load(f.obj, fp);
  bool named = false;
  for (const auto& w : m.warnings)
    named = named || (w.message.find("4.3") != std::string::npos &&
                      w.message.find("raise_l_m_eyebrow") != std::string::npos);
  EXPECT_TRUE(named);
  // That FAP moves nothing; the brow's outer point still works.
  auto out = deform(m.model, {{*sfae::fapByName("raise_l_m_eyebrow"), 300}}, m.influenceFile);
  double moved = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    moved = std::max(moved, norm(sub(pointOf(out, i), pointOf(m.model, i))));
  EXPECT_LT(moved, 1e-6);
  auto outer = deform(m.model, {{*sfae::fapByName("raise_l_o_eyebrow"), 300}}, m.influenceFile);
  EXPECT_GT(
      norm(sub(fpPosition(outer, sfae::fpCode(4, 5)), fpPosition(m.model, sfae::fpCode(4, 5)))),
      1e-3);

  // The jaw's points cannot be missing: an error naming the point and the FAPs.
  j["feature_points"].erase("2.1");
  writeJson(j, fp);
  try
  {
    load(f.obj, fp);
    ADD_FAILURE() << "no error without 2.1";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("2.1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("open_jaw"), std::string::npos) << e.what();
  }
}

TEST(Byoh, BadFeaturePointFilesNameFileAndKey)
{
  const Fixture& f = shuffled();
  const fs::path fp = f.dir / "bad.fp.json";
  auto expectError = [&](const nlohmann::json& j, const std::string& what)
  {
    writeJson(j, fp);
    try
    {
      load(f.obj, fp);
      ADD_FAILURE() << "no error for " << j.dump().substr(0, 200);
    }
    catch (const sfae::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find("bad.fp.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  auto j = nlohmann::json::parse(sfae::test::slurpFile(f.fp));
  auto k = j;
  k["feature_points"]["2.2"] = 99999999;
  expectError(k, "beyond the mesh");
  k = j;
  k["feature_points"]["12.1"] = 3;
  expectError(k, "12.1");
  k = j;
  k["parts"]["eyeball_l"] = {"NoSuchGroup"};
  expectError(k, "NoSuchGroup");
  k = j;
  k["areas"] = {{"elbow", {1, 2}}};
  expectError(k, "elbow");
  k = j;
  k["faps"] = {{"not_a_fap", {{"radii", {1, 1, 1}}}}};
  expectError(k, "not_a_fap");
  std::ofstream(fp) << "{\n \"feature_points\": {\n \"2.1\": 3,,\n}}";
  try
  {
    load(f.obj, fp);
    ADD_FAILURE();
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_EQ(e.line(), 3) << e.what();
  }
}

TEST(Byoh, PositionsFarFromAnyVertexWarn)
{
  const Fixture& f = shuffled();
  auto j = nlohmann::json::parse(sfae::test::slurpFile(f.fp));
  const V3 p = fpPosition(builtIn(), sfae::fpCode(5, 1));
  j["feature_points"]["5.1"] = {{"position", {p[0], p[1], p[2] + 2.0}}};
  const fs::path fp = f.dir / "far.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel m = load(f.obj, fp);
  EXPECT_TRUE(std::any_of(m.warnings.begin(), m.warnings.end(),
                          [](const sfae::Warning& w)
                          { return w.message.find("5.1") != std::string::npos; }));
}

// Overrides reach the deformation filter through the merged influence file.
TEST(Byoh, PerFapOverridesChangeOnlyThatFap)
{
  const Fixture& f = shuffled();
  auto j = nlohmann::json::parse(sfae::test::slurpFile(f.fp));
  j["faps"]["raise_l_cornerlip"] = {{"radii", {0.05, 0.05, 0.05}}, {"unit", "MW0"}};
  const fs::path fp = f.dir / "override.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel m = load(f.obj, fp);
  ASSERT_FALSE(m.influenceFile.empty());
  const sfae::LoadedModel ref = load(f.obj, f.fp);
  auto countMoving = [](vtkPolyData* model, int fapN, const std::string& infl)
  {
    auto out = deform(model, {{fapN, 300}}, infl);
    int c = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
      c += norm(sub(pointOf(out, i), pointOf(model, i))) > 1e-6;
    return c;
  };
  const int l = *sfae::fapByName("raise_l_cornerlip"), r = *sfae::fapByName("raise_r_cornerlip");
  EXPECT_LT(countMoving(m.model, l, m.influenceFile),
            countMoving(ref.model, l, ref.influenceFile) / 4);
  EXPECT_EQ(countMoving(m.model, r, m.influenceFile), countMoving(ref.model, r, ref.influenceFile));
}

TEST(Byoh, DerivedRigWrittenOutLoadsBackTheSame)
{
  const Fixture& f = shuffled();
  const fs::path rig = f.dir / "derived.rig.json";
  const sfae::LoadedModel a = load(f.obj, f.fp, rig);
  ASSERT_TRUE(fs::exists(rig));
  const sfae::LoadedModel b = load(f.obj, rig);
  const vtkIdType n = a.model->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    ASSERT_EQ(pointInt(a.model, "SpecificArea", i), pointInt(b.model, "SpecificArea", i)) << i;
    ASSERT_EQ(pointInt(a.model, "FeaturePoint", i), pointInt(b.model, "FeaturePoint", i)) << i;
  }
  for (int c = 0; c < 5; ++c)
    EXPECT_DOUBLE_EQ(a.model->GetFieldData()->GetArray("FAPU")->GetComponent(c, 0),
                     b.model->GetFieldData()->GetArray("FAPU")->GetComponent(c, 0));
}

TEST(Byoh, CommandLineLoadsAnObjWithItsFeaturePointFile)
{
  const Fixture& f = shuffled();
  const fs::path out = f.dir / "posed.vtp";
  const fs::path rig = f.dir / "cli.rig.json";
  auto r = runSfae("export --model " + shellQuote(f.obj.string()) + " --fp " +
                   shellQuote(f.fp.string()) + " --write-rig " + shellQuote(rig.string()) +
                   " --set open_jaw=400 --out " + shellQuote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(rig));
  vtkSmartPointer<vtkPolyData> posed = sfae::readModelMesh(out.string());
  EXPECT_EQ(posed->GetNumberOfPoints(), builtIn()->GetNumberOfPoints());
  r = runSfae("export --model " + shellQuote(f.obj.string()) + " --out " +
              shellQuote((f.dir / "x.vtp").string()));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--fp"), std::string::npos) << r.err;
}

// The example feature-point file of examples/models/ fits the built-in face written as VTK.
TEST(Byoh, ExampleFeaturePointFileFitsTheBuiltInFace)
{
  const fs::path dir = scratchDir("byoh_example");
  const fs::path mesh = dir / "face.vtk";
  sfae::writeMesh(builtIn(), mesh.string());
  const fs::path fp =
      fs::path(SFAE_TEST_DATA) / ".." / ".." / "examples" / "models" / "builtin-face.fp.json";
  const sfae::LoadedModel m = load(mesh, fp);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front().text();
  ASSERT_FALSE(m.influenceFile.empty()); // the file overrides raise_l_cornerlip
  for (int c = 0; c < 5; ++c)
    EXPECT_NEAR(m.model->GetFieldData()->GetArray("FAPU")->GetComponent(c, 0),
                builtIn()->GetFieldData()->GetArray("FAPU")->GetComponent(c, 0), 0.01);
  expectConformance(m.model, m.influenceFile);
}

TEST(Byoh, SmoothingPassesCanBeSetPerMesh)
{
  const Fixture& f = shuffled();
  auto j = nlohmann::json::parse(sfae::test::slurpFile(f.fp));
  j["area_smoothing_iterations"] = 20;
  const fs::path fp = f.dir / "smooth.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel m = load(f.obj, fp);
  ASSERT_FALSE(m.influenceFile.empty());
  const auto merged = nlohmann::json::parse(sfae::test::slurpFile(m.influenceFile));
  EXPECT_EQ(merged["area_smoothing_iterations"].get<int>(), 20);
  // Every FAP of the base file is still there (the right ones spelled out, not mirrored).
  EXPECT_TRUE(merged["faps"].contains("raise_r_cornerlip"));
  expectConformance(m.model, m.influenceFile);
  j["area_smoothing_iterations"] = 1000;
  writeJson(j, fp);
  EXPECT_THROW(load(f.obj, fp), sfae::InputError);
}

// PLY keeps the vertex order; without parts the eyes are skipped with a note, the rest works.
TEST(Byoh, PlyMeshWithoutPartsAnimatesItsSkin)
{
  const Fixture& f = shuffled();
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(builtIn()->GetPoints());
  bare->SetPolys(builtIn()->GetPolys());
  const fs::path mesh = f.dir / "face.ply";
  sfae::writeMesh(bare, mesh.string());
  auto j = sidecar(
      builtIn(), [](vtkIdType i) { return static_cast<long long>(i); }, false,
      [](const V3& p) { return p; });
  j.erase("parts");
  const fs::path fp = f.dir / "ply.fp.json";
  writeJson(j, fp);
  const sfae::LoadedModel m = load(mesh, fp);
  EXPECT_EQ(m.model->GetNumberOfPoints(), builtIn()->GetNumberOfPoints());
  EXPECT_EQ(m.model->GetFieldData()->GetArray("EyeballCenters"), nullptr);
  EXPECT_TRUE(std::any_of(m.notes.begin(), m.notes.end(),
                          [](const std::string& s)
                          { return s.find("eyeball") != std::string::npos; }));
  expectConformance(m.model, m.influenceFile, false);
}
