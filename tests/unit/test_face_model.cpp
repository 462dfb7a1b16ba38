// The built-in neutral face (vtkSFAEFaceSource): mesh quality, topology, labels, feature points
// and FAPU, determinism, parameter errors.
#include "sfaeDataPath.h"
#include "sfaeFaceBuilder.h"
#include "sfaeFaceParams.h"
#include "sfaeMath.h"
#include "sfaeMpeg4Tables.h"
#include "vtkSFAEFaceSource.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkIntersectionPolyDataFilter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include "contract_names.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

namespace
{
// Stated quality: no triangle of the model has an angle below this.
constexpr double kMinAngleDegrees = 5.0; // achieved: 5.08 (neck rows); see data/face.md
// Left/right feature points mirror each other within this (cm).
constexpr double kSymmetryTolerance = 1e-3;

struct V3
{
  double x, y, z;
};
V3 sub(V3 a, V3 b)
{
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
double dot(V3 a, V3 b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
double norm(V3 a)
{
  return std::sqrt(dot(a, a));
}

class FaceModel : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Source = vtkSmartPointer<vtkSFAEFaceSource>::New();
    const auto t0 = std::chrono::steady_clock::now();
    Source->Update();
    Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Mesh = Source->GetOutput();
  }
  static void TearDownTestSuite()
  {
    Source = nullptr;
    Mesh = nullptr;
  }

  static V3 point(vtkIdType i)
  {
    double p[3];
    Mesh->GetPoint(i, p);
    return {p[0], p[1], p[2]};
  }
  static vtkIntArray* ints(const char* name)
  {
    return vtkIntArray::SafeDownCast(Mesh->GetPointData()->GetArray(name));
  }
  static std::vector<std::array<vtkIdType, 3>> triangles()
  {
    std::vector<std::array<vtkIdType, 3>> t;
    vtkIdType n;
    const vtkIdType* ids;
    auto* polys = Mesh->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      EXPECT_EQ(n, 3);
      t.push_back({ids[0], ids[1], ids[2]});
    }
    return t;
  }
  static int areaId(const std::string& name)
  {
    auto* names =
        vtkStringArray::SafeDownCast(Mesh->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
    for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
      if (names->GetValue(i) == name) return static_cast<int>(i);
    ADD_FAILURE() << "no specific area " << name;
    return -1;
  }
  static V3 fp(int code)
  {
    auto* codes = vtkIntArray::SafeDownCast(Mesh->GetFieldData()->GetArray("FeaturePointCodes"));
    auto* pos =
        vtkFloatArray::SafeDownCast(Mesh->GetFieldData()->GetArray("FeaturePointPositions"));
    for (vtkIdType i = 0; i < codes->GetNumberOfValues(); ++i)
      if (codes->GetValue(i) == code)
        return {pos->GetComponent(i, 0), pos->GetComponent(i, 1), pos->GetComponent(i, 2)};
    ADD_FAILURE() << "feature point " << sfae::featurePointName(code) << " not located";
    return {0, 0, 0};
  }
  static vtkIdType fpVertex(int code)
  {
    auto* a = ints("FeaturePoint");
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      if (a->GetValue(i) == code) return i;
    return -1;
  }

  static vtkSmartPointer<vtkSFAEFaceSource> Source;
  static vtkPolyData* Mesh;
  static double Seconds;
};
vtkSmartPointer<vtkSFAEFaceSource> FaceModel::Source;
vtkPolyData* FaceModel::Mesh = nullptr;
double FaceModel::Seconds = 0;

TEST_F(FaceModel, TriangleCount)
{
  const vtkIdType n = Mesh->GetNumberOfPolys();
  EXPECT_GE(n, 12000);
  EXPECT_LE(n, 20000);
  EXPECT_EQ(Mesh->GetPoints()->GetDataType(), VTK_FLOAT);
  std::cout << "[ face     ] " << Mesh->GetNumberOfPoints() << " vertices, " << n
            << " triangles, generated in " << Seconds * 1000 << " ms\n";
}

TEST_F(FaceModel, NoDegenerateOrNeedleTriangles)
{
  double worst = 180;
  vtkIdType worstId = -1;
  const auto tris = triangles();
  for (size_t t = 0; t < tris.size(); ++t)
  {
    const V3 p[3] = {point(tris[t][0]), point(tris[t][1]), point(tris[t][2])};
    for (int k = 0; k < 3; ++k)
    {
      const V3 u = sub(p[(k + 1) % 3], p[k]), v = sub(p[(k + 2) % 3], p[k]);
      const double c = dot(u, v) / (norm(u) * norm(v));
      const double ang = std::acos(std::clamp(c, -1.0, 1.0)) * 180 / sfae::kPi;
      if (ang < worst)
      {
        worst = ang;
        worstId = static_cast<vtkIdType>(t);
      }
    }
  }
  const V3 c = point(tris[worstId][0]);
  EXPECT_GE(worst, kMinAngleDegrees)
      << "triangle " << worstId << " near (" << c.x << ", " << c.y << ", " << c.z << ")";
  std::cout << "[ face     ] smallest triangle angle " << worst << " degrees\n";
}

TEST_F(FaceModel, ConsistentOrientationPerPart)
{
  auto* part = ints("Part");
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  for (const auto& t : triangles())
  {
    EXPECT_EQ(part->GetValue(t[0]), part->GetValue(t[1]));
    EXPECT_EQ(part->GetValue(t[0]), part->GetValue(t[2]));
    EXPECT_NE(t[0], t[1]);
    EXPECT_NE(t[1], t[2]);
    EXPECT_NE(t[0], t[2]);
    for (int k = 0; k < 3; ++k)
      ++directed[{t[k], t[(k + 1) % 3]}];
  }
  int twice = 0;
  for (const auto& [e, n] : directed)
    if (n > 1) ++twice;
  EXPECT_EQ(twice, 0) << "edges used twice in the same direction (flipped or non-manifold)";
}

TEST_F(FaceModel, SkinIsClosedExceptMouthEyesAndNeck)
{
  auto* part = ints("Part");
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (const auto& t : triangles())
    if (part->GetValue(t[0]) == 0)
      for (int k = 0; k < 3; ++k)
        edges.insert({t[k], t[(k + 1) % 3]});
  // boundary edges: no opposite twin; chain them into loops
  std::map<vtkIdType, vtkIdType> next;
  for (const auto& [a, b] : edges)
    if (!edges.count({b, a}))
    {
      EXPECT_FALSE(next.count(a)) << "boundary vertex " << a << " starts two boundary edges";
      next[a] = b;
    }
  std::vector<std::vector<vtkIdType>> loops;
  std::set<vtkIdType> seen;
  for (const auto& [start, unused] : next)
  {
    if (seen.count(start)) continue;
    std::vector<vtkIdType> loop;
    for (vtkIdType v = start; !seen.count(v); v = next.at(v))
    {
      seen.insert(v);
      loop.push_back(v);
      ASSERT_TRUE(next.count(v)) << "open boundary chain";
    }
    loops.push_back(loop);
  }
  ASSERT_EQ(loops.size(), 4u) << "expected the mouth seam, two eye openings and the neck cut";
  // identify them: the neck loop is the lowest; the mouth loop contains 2.2 and 2.3; the eye
  // loops contain 3.1 and 3.2
  int found = 0;
  for (const auto& loop : loops)
  {
    std::set<vtkIdType> s(loop.begin(), loop.end());
    if (s.count(fpVertex(202)) && s.count(fpVertex(203))) found |= 1;
    if (s.count(fpVertex(301)) && s.count(fpVertex(303))) found |= 2;
    if (s.count(fpVertex(302)) && s.count(fpVertex(304))) found |= 4;
    double ymax = -1e9;
    for (vtkIdType v : loop)
      ymax = std::max(ymax, point(v).y);
    if (ymax < fp(201).y - 3) found |= 8;
  }
  EXPECT_EQ(found, 15);
}

TEST_F(FaceModel, LipSeamIsSplitAndClosed)
{
  const vtkIdType up = fpVertex(202), lo = fpVertex(203);
  ASSERT_GE(up, 0);
  ASSERT_GE(lo, 0);
  EXPECT_NE(up, lo);
  const V3 a = point(up), b = point(lo);
  EXPECT_EQ(a.x, 0.0);
  EXPECT_EQ(b.x, 0.0);
  EXPECT_GT(a.y - b.y, 0.01);
  EXPECT_LT(a.y - b.y, 0.05);
  EXPECT_NEAR(a.z, b.z, 0.01);
  // no triangle joins the two lips across the seam: 2.2 and 2.3 share no triangle
  for (const auto& t : triangles())
  {
    const bool hasUp = t[0] == up || t[1] == up || t[2] == up;
    const bool hasLo = t[0] == lo || t[1] == lo || t[2] == lo;
    EXPECT_FALSE(hasUp && hasLo);
  }
  auto* area = ints("SpecificArea");
  EXPECT_EQ(area->GetValue(up), areaId("upper_lip"));
  EXPECT_EQ(area->GetValue(lo), areaId("lower_lip"));
}

TEST_F(FaceModel, LidsStayOutsideTheEyeballs)
{
  auto* centres = vtkFloatArray::SafeDownCast(Mesh->GetFieldData()->GetArray("EyeballCenters"));
  const double R = Mesh->GetFieldData()->GetArray("EyeballRadius")->GetTuple1(0);
  ASSERT_GT(R, 0.8);
  auto* area = ints("SpecificArea");
  const int lids[2][2] = {{areaId("upper_lid_l"), areaId("lower_lid_l")},
                          {areaId("upper_lid_r"), areaId("lower_lid_r")}};
  int counted = 0;
  for (vtkIdType i = 0; i < Mesh->GetNumberOfPoints(); ++i)
    for (int e = 0; e < 2; ++e)
      if (area->GetValue(i) == lids[e][0] || area->GetValue(i) == lids[e][1])
      {
        const V3 c{centres->GetComponent(e, 0), centres->GetComponent(e, 1),
                   centres->GetComponent(e, 2)};
        EXPECT_GT(norm(sub(point(i), c)), R) << "lid vertex " << i;
        ++counted;
      }
  EXPECT_GT(counted, 200);
  // the eyeball's front pole is the pupil centre and sits in the opening
  const V3 p35 = fp(305);
  EXPECT_NEAR(p35.z - centres->GetComponent(0, 2), R, 1e-4);
  EXPECT_EQ(area->GetValue(fpVertex(305)), areaId("pupil_l"));
  EXPECT_GT(fp(301).y, p35.y);
  EXPECT_LT(fp(303).y, p35.y);
}

TEST_F(FaceModel, NoSelfIntersectionsOfTheSkin)
{
  auto* part = ints("Part");
  std::vector<std::array<vtkIdType, 3>> skin;
  for (const auto& t : triangles())
    if (part->GetValue(t[0]) == 0) skin.push_back(t);
  // bin the triangles by their bounding boxes, test pairs that share no vertex
  const double cell = 0.8;
  std::map<std::array<int, 3>, std::vector<size_t>> bins;
  for (size_t t = 0; t < skin.size(); ++t)
  {
    double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
    for (vtkIdType v : skin[t])
    {
      double p[3];
      Mesh->GetPoint(v, p);
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], p[c]);
        hi[c] = std::max(hi[c], p[c]);
      }
    }
    for (int i = int(std::floor(lo[0] / cell)); i <= int(std::floor(hi[0] / cell)); ++i)
      for (int j = int(std::floor(lo[1] / cell)); j <= int(std::floor(hi[1] / cell)); ++j)
        for (int k = int(std::floor(lo[2] / cell)); k <= int(std::floor(hi[2] / cell)); ++k)
          bins[{i, j, k}].push_back(t);
  }
  std::set<std::pair<size_t, size_t>> tested;
  int hits = 0;
  for (const auto& [key, list] : bins)
    for (size_t a = 0; a < list.size(); ++a)
      for (size_t b = a + 1; b < list.size(); ++b)
      {
        const size_t ta = list[a], tb = list[b];
        bool shared = false;
        for (vtkIdType u : skin[ta])
          for (vtkIdType w : skin[tb])
            shared |= u == w;
        if (shared || !tested.insert({ta, tb}).second) continue;
        double p[3][3], q[3][3], x1[3], x2[3];
        for (int k = 0; k < 3; ++k)
        {
          Mesh->GetPoint(skin[ta][k], p[k]);
          Mesh->GetPoint(skin[tb][k], q[k]);
        }
        int coplanar = 0;
        double surf[2];
        if (vtkIntersectionPolyDataFilter::TriangleTriangleIntersection(
                p[0], p[1], p[2], q[0], q[1], q[2], coplanar, x1, x2, surf, 1e-9))
        {
          if (hits < 5)
            ADD_FAILURE() << "skin triangles " << ta << " and " << tb << " intersect near ("
                          << x1[0] << ", " << x1[1] << ", " << x1[2] << ")";
          ++hits;
        }
      }
  EXPECT_EQ(hits, 0) << "skin triangle pairs that intersect";
  EXPECT_GT(tested.size(), skin.size()); // the sampling did compare neighbours
}

TEST_F(FaceModel, AreasPartsAndColours)
{
  const auto& expected = sfae::test::contractAreaNames();
  auto* names =
      vtkStringArray::SafeDownCast(Mesh->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  ASSERT_EQ(names->GetNumberOfValues(), 36);
  for (int i = 0; i < 36; ++i)
    EXPECT_EQ(names->GetValue(i), expected[i]);
  auto* parts = vtkStringArray::SafeDownCast(Mesh->GetFieldData()->GetAbstractArray("PartNames"));
  const auto& partNames = sfae::test::contractPartNames();
  ASSERT_EQ(parts->GetNumberOfValues(), 7);
  for (int i = 0; i < 7; ++i)
    EXPECT_EQ(parts->GetValue(i), partNames[i]);

  auto* area = ints("SpecificArea");
  auto* part = ints("Part");
  std::map<int, int> count;
  for (vtkIdType i = 0; i < Mesh->GetNumberOfPoints(); ++i)
  {
    ++count[area->GetValue(i)];
    const V3 p = point(i);
    const std::string a = names->GetValue(area->GetValue(i));
    // sided areas are on their side of the face
    if (a.size() > 2 && a.substr(a.size() - 2) == "_l")
    {
      EXPECT_GT(p.x, -1e-6) << a;
    }
    if (a.size() > 2 && a.substr(a.size() - 2) == "_r")
    {
      EXPECT_LT(p.x, 1e-6) << a;
    }
    if (part->GetValue(i) == 6)
    {
      EXPECT_TRUE(a == "cavity_upper" || a == "cavity_lower");
    }
  }
  for (int i = 0; i < 36; ++i)
    EXPECT_GT(count[i], 0) << expected[i];

  // albedo: lips redder than skin, pupil black, sclera light
  auto* col = vtkUnsignedCharArray::SafeDownCast(Mesh->GetPointData()->GetArray("BaseColor"));
  ASSERT_NE(col, nullptr);
  ASSERT_EQ(col->GetNumberOfComponents(), 3);
  auto red = [&](vtkIdType v) { return col->GetComponent(v, 0) - col->GetComponent(v, 1); };
  EXPECT_GT(red(fpVertex(202)), red(fpVertex(1104)) + 20); // lip vs crown skin
  EXPECT_LT(col->GetComponent(fpVertex(305), 0), 30);
  auto* normals = Mesh->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  EXPECT_STREQ(normals->GetName(), "Normals");
  EXPECT_GT(normals->GetComponent(fpVertex(903), 2), 0.5);  // nose tip normal looks forward
  EXPECT_GT(normals->GetComponent(fpVertex(1104), 1), 0.9); // crown normal looks up
}

TEST_F(FaceModel, FeaturePointsWhereTheStandardPutsThem)
{
  auto* codes = vtkIntArray::SafeDownCast(Mesh->GetFieldData()->GetArray("FeaturePointCodes"));
  ASSERT_EQ(codes->GetNumberOfValues(), sfae::kNumFeaturePoints);
  int onVertex = 0;
  for (const auto& f : sfae::featurePointTable())
  {
    const V3 p = fp(f.code);
    const vtkIdType v = fpVertex(f.code);
    if (v >= 0)
    {
      ++onVertex;
      EXPECT_LT(norm(sub(point(v), p)), 1e-5) << sfae::featurePointName(f.code);
    }
    // mirror symmetry
    const int m = sfae::mirrorFeaturePoint(f.code);
    const V3 q = fp(m);
    EXPECT_NEAR(p.x, -q.x, kSymmetryTolerance)
        << sfae::featurePointName(f.code) << " vs " << sfae::featurePointName(m);
    EXPECT_NEAR(p.y, q.y, kSymmetryTolerance)
        << sfae::featurePointName(f.code) << " vs " << sfae::featurePointName(m);
    EXPECT_NEAR(p.z, q.z, kSymmetryTolerance)
        << sfae::featurePointName(f.code) << " vs " << sfae::featurePointName(m);
    if (f.side == 'L')
    {
      EXPECT_GT(p.x, 0) << sfae::featurePointName(f.code);
    }
    if (f.side == 'M')
    {
      EXPECT_NEAR(p.x, 0, 1e-6) << sfae::featurePointName(f.code);
    }
  }
  EXPECT_GE(onVertex, 82);
  EXPECT_LT(fpVertex(701), 0); // top of spine: inside the neck
  EXPECT_LT(fpVertex(1105), 0);

  EXPECT_GT(fp(202).y - fp(203).y, 0.01);
  EXPECT_GT(fp(803).x, fp(204).x);
  EXPECT_GT(fp(801).y, fp(202).y);
  EXPECT_LT(fp(802).y, fp(203).y);
  EXPECT_GT(fp(810).y, fp(801).y); // Cupid's bow peaks above its dip
  EXPECT_GT(fp(915).y, fp(801).y);
  EXPECT_GT(fp(903).y, fp(915).y);
  EXPECT_GT(fp(201).y + 0.5, -100);
  EXPECT_LT(fp(201).y, fp(210).y);
  EXPECT_GT(fp(1001).y, fp(1005).y);
  EXPECT_GT(fp(1104).y, fp(1101).y);
  EXPECT_GT(fp(1101).y, fp(403).y);
  EXPECT_GT(fp(403).y, fp(301).y);
  EXPECT_GT(fp(307).x, fp(311).x); // left eye: outer corner lateral of the inner one
  // 9.3 is the most forward skin point
  auto* part = ints("Part");
  for (vtkIdType i = 0; i < Mesh->GetNumberOfPoints(); ++i)
    if (part->GetValue(i) == 0)
    {
      EXPECT_LE(point(i).z, fp(903).z);
    }
  // 3.5 is inside the iris: closer to the eyeball axis than the iris radius
  auto* area = ints("SpecificArea");
  double irisR = 0;
  for (vtkIdType i = 0; i < Mesh->GetNumberOfPoints(); ++i)
    if (area->GetValue(i) == areaId("iris_l"))
      irisR = std::max(irisR, std::hypot(point(i).x - fp(305).x, point(i).y - fp(305).y));
  EXPECT_GT(irisR, 0.4);
  // At rest the lids reach over the iris as data/face.json says (upper_lid_cover 0.5,
  // lower_lid_cover 0.25 of its radius): the opening between 3.1 and 3.3 is the iris less that.
  EXPECT_NEAR(fp(301).y - fp(303).y, (2 - 0.5 - 0.25) * irisR, 0.05);
  EXPECT_LT(fp(301).y, fp(305).y + irisR - 0.1) << "the upper lid covers the top of the iris";
}

// Along the front midline the albedo turns from forehead skin to hair once, at the hairline,
// which lies between the brows and the crown; and the hair has volume (the crown stands over
// the bare skull's top).
TEST_F(FaceModel, HairlineAndHairVolume)
{
  auto* col = vtkUnsignedCharArray::SafeDownCast(Mesh->GetPointData()->GetArray("BaseColor"));
  auto* part = ints("Part");
  ASSERT_NE(col, nullptr);
  auto lum = [&](vtkIdType v)
  { return col->GetComponent(v, 0) + col->GetComponent(v, 1) + col->GetComponent(v, 2); };
  const double hairLum = lum(fpVertex(1104)), skinLum = lum(fpVertex(503));
  ASSERT_GT(skinLum, hairLum + 150); // the crown is hair-coloured, the cheek skin-coloured
  const double mid = 0.5 * (hairLum + skinLum);
  std::vector<std::pair<double, double>> line; // (y, luminance) of the front midline
  for (vtkIdType i = 0; i < Mesh->GetNumberOfPoints(); ++i)
  {
    double x[3];
    Mesh->GetPoint(i, x);
    if (part->GetValue(i) == 0 && std::abs(x[0]) < 1e-6 && x[2] > 0 && x[1] > fp(403).y + 0.5)
      line.push_back({x[1], lum(i)});
  }
  std::sort(line.begin(), line.end());
  ASSERT_GT(line.size(), 10u);
  int crossings = 0;
  double hairline = 0;
  for (size_t k = 1; k < line.size(); ++k)
    if ((line[k - 1].second - mid) * (line[k].second - mid) <= 0)
    {
      ++crossings;
      hairline = line[k].first;
    }
  EXPECT_EQ(crossings, 1) << "the midline should turn from skin to hair once";
  EXPECT_GT(hairline, fp(403).y + 3.0);
  EXPECT_LT(hairline, fp(1104).y - 3.0);
  // 11.1 is the middle border between hair and forehead (MPEG-4): on that hairline. The colour
  // blends over about 1.5 cm (a soft hairline) and 11.1 sits where the blend begins.
  EXPECT_NEAR(fp(1101).y, hairline, 1.0);
  EXPECT_LE(fp(1101).y, hairline);
  // the crown rises with the hair: at least 0.5 cm over the bare skull's top (face.json crown_y)
  std::ifstream in(sfae::dataFile("face.json"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("\"crown_y\":");
  ASSERT_NE(at, std::string::npos);
  const double crownY = std::stod(text.substr(at + 10));
  EXPECT_GT(fp(1104).y, crownY + 0.5);
}

TEST_F(FaceModel, FapuWithinHumanRanges)
{
  vtkDataArray* f = Mesh->GetFieldData()->GetArray("FAPU");
  ASSERT_EQ(f->GetNumberOfTuples(), 5);
  const double irisd = f->GetTuple1(0), es = f->GetTuple1(1), ens = f->GetTuple1(2),
               mns = f->GetTuple1(3), mw = f->GetTuple1(4);
  std::cout << "[ face     ] FAPU cm: IRISD0 " << irisd << " ES0 " << es << " ENS0 " << ens
            << " MNS0 " << mns << " MW0 " << mw << "\n";
  // adult interpupillary distance 5.5-7 cm
  EXPECT_GT(es, 5.5);
  EXPECT_LT(es, 7.0);
  // ratios to ES0: Candide-3 (fact sheet section 2) ENS .689, MNS .320, MW .803; the
  // reference head measures .77, .34, .81; accept 20 % around the mean of the two
  EXPECT_NEAR(ens / es, 0.73, 0.15);
  EXPECT_NEAR(mns / es, 0.33, 0.07);
  EXPECT_NEAR(mw / es, 0.80, 0.16);
  // IRISD0 is the lid opening (3.1 to 3.3), the lids resting over the iris: adults' palpebral
  // fissure is about 0.7-1.1 cm high; the ICT head measures 0.80, Candide-3 0.134 ES0 (0.84)
  EXPECT_GT(irisd, 0.65);
  EXPECT_LT(irisd, 1.15);
}

TEST_F(FaceModel, ForeheadRowsAndNasolabialLines)
{
  auto* row = ints("ForeheadRow");
  auto* u = vtkFloatArray::SafeDownCast(Mesh->GetPointData()->GetArray("ForeheadU"));
  ASSERT_NE(row, nullptr);
  ASSERT_NE(u, nullptr);
  std::map<int, std::vector<vtkIdType>> rows;
  for (vtkIdType i = 0; i < Mesh->GetNumberOfPoints(); ++i)
    if (row->GetValue(i) >= 0)
    {
      rows[row->GetValue(i)].push_back(i);
      EXPECT_GE(u->GetValue(i), -1.0f);
      EXPECT_LE(u->GetValue(i), 1.0f);
    }
  ASSERT_GE(rows.size(), 12u);
  double prevY = -1e9;
  for (const auto& [r, ids] : rows)
  {
    // a row is a level line; rows are at most 4 mm apart
    double y0 = point(ids.front()).y;
    for (vtkIdType v : ids)
      EXPECT_NEAR(point(v).y, y0, 1e-4) << "row " << r;
    if (prevY > -1e9)
    {
      EXPECT_LT(y0 - prevY, 0.4);
    }
    EXPECT_GT(y0, prevY);
    prevY = y0;
    EXPECT_GE(ids.size(), 20u);
  }
  EXPECT_EQ(rows.begin()->first, 0);

  // furrow lines: chains of mesh edges, with the inner and outer areas on their two sides
  auto* area = ints("SpecificArea");
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> opposite;
  for (const auto& t : triangles())
    for (int k = 0; k < 3; ++k)
    {
      edges.insert({t[k], t[(k + 1) % 3]});
      opposite[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
    }
  for (const char* name : {"NasolabialLineL", "NasolabialLineR"})
  {
    auto* line = vtkIdTypeArray::SafeDownCast(Mesh->GetFieldData()->GetArray(name));
    ASSERT_NE(line, nullptr) << name;
    ASSERT_GE(line->GetNumberOfValues(), 10) << name;
    const bool left = name[std::strlen(name) - 1] == 'L';
    const int inner = areaId(left ? "nasolabial_inner_l" : "nasolabial_inner_r");
    const int outer = areaId(left ? "nasolabial_outer_l" : "nasolabial_outer_r");
    std::set<int> sides;
    for (vtkIdType k = 0; k + 1 < line->GetNumberOfValues(); ++k)
    {
      const vtkIdType a = line->GetValue(k), b = line->GetValue(k + 1);
      ASSERT_TRUE(edges.count({a, b}) || edges.count({b, a})) << name << " is not an edge chain";
      if (opposite.count({a, b})) sides.insert(area->GetValue(opposite[{a, b}]));
      if (opposite.count({b, a})) sides.insert(area->GetValue(opposite[{b, a}]));
    }
    EXPECT_TRUE(sides.count(inner)) << name;
    EXPECT_TRUE(sides.count(outer)) << name;
    // from the nose wing down past the mouth corner
    const V3 top = point(line->GetValue(line->GetNumberOfValues() - 1)),
             bottom = point(line->GetValue(0));
    EXPECT_GT(std::max(top.y, bottom.y), fp(204).y + 1.2);
    EXPECT_LT(std::min(top.y, bottom.y), fp(204).y - 0.5);
  }
}

TEST_F(FaceModel, Deterministic)
{
  vtkNew<vtkSFAEFaceSource> again;
  again->Update();
  vtkPolyData* b = again->GetOutput();
  ASSERT_EQ(b->GetNumberOfPoints(), Mesh->GetNumberOfPoints());
  ASSERT_EQ(b->GetNumberOfPolys(), Mesh->GetNumberOfPolys());
  auto* pa = vtkFloatArray::SafeDownCast(Mesh->GetPoints()->GetData());
  auto* pb = vtkFloatArray::SafeDownCast(b->GetPoints()->GetData());
  EXPECT_EQ(std::memcmp(pa->GetPointer(0), pb->GetPointer(0),
                        sizeof(float) * 3 * Mesh->GetNumberOfPoints()),
            0);
  auto* ca = Mesh->GetPolys()->GetConnectivityArray();
  auto* cb = b->GetPolys()->GetConnectivityArray();
  ASSERT_EQ(ca->GetNumberOfValues(), cb->GetNumberOfValues());
  for (vtkIdType i = 0; i < ca->GetNumberOfValues(); ++i)
    ASSERT_EQ(ca->GetTuple1(i), cb->GetTuple1(i));
  for (int k = 0; k < Mesh->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = Mesh->GetPointData()->GetArray(k);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << x->GetName();
    for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
        ASSERT_EQ(x->GetComponent(i, c), y->GetComponent(i, c)) << x->GetName();
  }
}

// Runs a source on a parameter file and returns (success, captured error text).
std::pair<bool, std::string> runWith(const std::string& file)
{
  vtkNew<vtkSFAEFaceSource> s;
  s->SetParameterFile(file.c_str());
  std::string error;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&error);
  cb->SetCallback([](vtkObject*, unsigned long, void* c, void* d)
                  { *static_cast<std::string*>(c) += static_cast<const char*>(d); });
  s->AddObserver(vtkCommand::ErrorEvent, cb);
  vtkNew<vtkCallbackCommand> quiet;
  quiet->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  s->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  s->Update();
  return {s->GetOutput()->GetNumberOfPoints() > 0 && error.empty(), error};
}

TEST(FaceModelParameters, BadFilesAreReportedWithFileAndKey)
{
  const auto dir = std::filesystem::path(SFAE_BINARY_DIR) / "face_params_test";
  std::filesystem::create_directories(dir);
  std::ifstream in(sfae::dataFile("face.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string good = ss.str();

  const auto syntax = (dir / "syntax.json").string();
  std::ofstream(syntax) << "{\n  \"mesh\": {\n    oops\n}\n";
  auto [ok1, err1] = runWith(syntax);
  EXPECT_FALSE(ok1);
  EXPECT_NE(err1.find(syntax), std::string::npos) << err1;
  EXPECT_NE(err1.find(":3:"), std::string::npos) << err1; // line of the error

  const auto missing = (dir / "missing.json").string();
  std::string m = good;
  const auto p = m.find("\"crown_y\"");
  ASSERT_NE(p, std::string::npos);
  m.replace(p, 9, "\"crown_yy\"");
  std::ofstream(missing) << m;
  auto [ok2, err2] = runWith(missing);
  EXPECT_FALSE(ok2);
  EXPECT_NE(err2.find("head.crown_y"), std::string::npos) << err2;
  EXPECT_NE(err2.find(missing), std::string::npos) << err2;

  auto [ok3, err3] = runWith((dir / "does_not_exist.json").string());
  EXPECT_FALSE(ok3);
  EXPECT_NE(err3.find("does_not_exist.json"), std::string::npos);

  // the shipped file works when named explicitly
  auto [ok4, err4] = runWith(sfae::dataFile("face.json"));
  EXPECT_TRUE(ok4) << err4;
}

// The builder's size budget (BuildLimits): a grid beyond it is refused with the counts, before
// anything of that size is made; the built-in face fits the budget fuzz_face_build gives it.
TEST(FaceBuilder, RefusesAGridBeyondItsBudget)
{
  const sfae::face::Params params = sfae::face::loadParams(sfae::dataFile("face.json"));
  sfae::face::BuildLimits tiny;
  tiny.maxGridVertices = 1000;
  try
  {
    sfae::face::buildFace(params, tiny);
    FAIL() << "a 1000-vertex budget built the face";
  }
  catch (const std::runtime_error& e)
  {
    const std::string why = e.what();
    EXPECT_EQ(why.rfind("face builder: the parameters ask for a grid of ", 0), 0u) << why;
    EXPECT_NE(why.find("(at most 1000 vertices)"), std::string::npos) << why;
  }
  sfae::face::BuildLimits fuzzBudget;
  fuzzBudget.maxGridVertices = 40000;
  const sfae::face::FaceMesh m = sfae::face::buildFace(params, fuzzBudget);
  EXPECT_EQ(m.points.size(), sfae::face::buildFace(params).points.size());
}
} // namespace
