// The steps of deriveRig (sfaeDerivedRigSteps.h) one by one, on the ICT head of
// ../shared/reference (skipped without it) and on small hand-made inputs: each test checks what
// its step promises to the next one.
#include "reference_head.h"
#include "sfaeDataPath.h"
#include "sfaeDerivedRigSteps.h"
#include "sfaeFeaturePointFile.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeObjReader.h"
#include "sfaeRigConfig.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace dr = sfae::derivedrig;
using dr::V3;
using sfae::fpCode;

namespace
{
double dist(const V3& a, const V3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// The ICT head carried through the steps up to the skin growth, each result kept for the tests.
struct Ict
{
  sfae::ObjMesh obj;
  sfae::MeshGroups groups;
  sfae::FeaturePointFile fp;
  dr::Messages log;
  dr::Surface surface;
  dr::PartLabels parts;
  std::vector<dr::Triangle> tris;
  std::vector<char> used;
  dr::FeaturePoints snapped; ///< the file's points only
  dr::FeaturePoints fps;     ///< after every estimate and the parking
  double midX = 0;
  sfae::Fapu fapu;
  sfae::RigConfig rig;
  std::vector<int> virtualFps;
  std::vector<std::string> switchedOff;
  double mouthY = 0;
  dr::Eyeballs eyes;
  std::vector<int> area; ///< inner parts and file labels, before the skin
  dr::SnapMesh snap() const { return {surface.points, used, parts}; }
  dr::SeedPoints seedPoints() const { return {fps, virtualFps}; }
};

const Ict* ict()
{
  static const std::optional<Ict> head = []() -> std::optional<Ict>
  {
    const auto ref = sfae::test::referenceHead();
    if (!ref) return std::nullopt;
    Ict h;
    h.obj = sfae::readObj(ref->mesh);
    h.groups = {h.obj.groups, h.obj.pointGroup, h.obj.triangleGroup};
    h.fp = sfae::readFeaturePointFile(ref->featurePoints);
    h.log.file = h.fp.path;
    h.surface = dr::readSurface(h.obj.mesh, h.fp);
    const vtkIdType n = static_cast<vtkIdType>(h.surface.points.size());
    h.parts = dr::assignParts(n, h.groups, h.fp);
    h.tris = dr::dropTriangles(h.surface.triangles, h.groups, h.parts, h.log);
    h.used = dr::usedVertices(n, h.tris);
    h.snapped = dr::snapFeaturePoints(h.fp, h.snap(), h.surface.diagonal, h.log);
    h.fps = h.snapped;
    h.midX = dr::midlineX(h.fps, h.surface.centre[0]);
    dr::estimateMirroredAndContourPoints(h.fps, h.snap(), h.tris, h.midX, h.log);
    h.fapu = dr::resolveFapu(h.fp, h.fps);
    dr::estimateEarContacts(h.fps, h.snap(), h.fapu, h.midX, h.log);
    h.rig = sfae::loadRigConfig(sfae::dataFile("rigid.json"));
    h.virtualFps = dr::positionOnlyPoints(h.fps);
    dr::estimateSpine(h.fps, h.rig, h.fapu, h.virtualFps, h.log);
    h.switchedOff = dr::parkMissingPoints(h.fps, h.rig, h.surface.centre, h.virtualFps, h.log);
    h.mouthY = 0.5 * (h.fps.position.at(fpCode(2, 2))[1] + h.fps.position.at(fpCode(2, 3))[1]);
    dr::splitTeethRows(h.parts, h.tris, h.surface.points, h.fps, h.mouthY);
    h.eyes = dr::fitEyeballs(h.fp, h.surface.points, h.used, h.parts.part, h.log);
    h.area = dr::innerPartAreas(h.surface.points, h.parts.part, h.eyes, h.fps, h.fapu, h.mouthY,
                                h.fp.path);
    dr::applyFileAreas(h.area, h.fp);
    return h;
  }();
  return head ? &*head : nullptr;
}

#define NEED_ICT()                                                                                 \
  if (!ict()) GTEST_SKIP() << "skipped: no ICT head in ../shared/reference"

// Two triangles: a unit square in the z = 0 plane.
vtkSmartPointer<vtkPolyData> square()
{
  vtkNew<vtkPoints> pts;
  for (const V3& p : {V3{0, 0, 0}, V3{1, 0, 0}, V3{1, 1, 0}, V3{0, 1, 0}})
    pts->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, quad);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}

// The number of connected pieces each label has over the graph.
std::map<int, int> piecesPerLabel(const std::vector<int>& label, const dr::SkinGraph& g)
{
  std::vector<char> seen(g.size(), 0);
  std::map<int, int> pieces;
  for (int k0 = 0; k0 < g.size(); ++k0)
  {
    if (seen[k0]) continue;
    ++pieces[label[k0]];
    std::vector<int> stack = {k0};
    seen[k0] = 1;
    while (!stack.empty())
    {
      const int k = stack.back();
      stack.pop_back();
      for (int m : g.adjacent[k])
        if (!seen[m] && label[m] == label[k]) seen[m] = 1, stack.push_back(m);
    }
  }
  return pieces;
}
} // namespace

TEST(DerivedRigSteps, ReadSurfaceFansPolygonsAndMeasuresTheBox)
{
  sfae::FeaturePointFile fp;
  const dr::Surface s = dr::readSurface(square(), fp);
  ASSERT_EQ(s.points.size(), 4u);
  ASSERT_EQ(s.triangles.size(), 2u); // the quad fanned from its first corner
  EXPECT_EQ(s.triangles[0], (dr::Triangle{0, 1, 2}));
  EXPECT_EQ(s.triangles[1], (dr::Triangle{0, 2, 3}));
  EXPECT_DOUBLE_EQ(s.diagonal, std::sqrt(2.0));
  EXPECT_EQ(s.centre, (V3{0.5, 0.5, 0}));
  fp.vertexCount = 5;
  EXPECT_THROW(dr::readSurface(square(), fp), sfae::InputError);
}

TEST(DerivedRigSteps, AssignPartsFindsTheTwoEyeballMeshes)
{
  NEED_ICT();
  const Ict& h = *ict();
  // Every vertex of the groups named for an eyeball is of that eyeball's part, and only those.
  for (const auto& [key, part] :
       {std::pair{"eyeball_l", dr::EyeL}, std::pair{"eyeball_r", dr::EyeR}})
  {
    std::set<int> groupIds;
    for (const std::string& g : h.fp.parts.at(key).groups)
      groupIds.insert(static_cast<int>(std::find(h.groups.names.begin(), h.groups.names.end(), g) -
                                       h.groups.names.begin()));
    int count = 0;
    for (size_t i = 0; i < h.parts.part.size(); ++i)
    {
      const bool inGroup = groupIds.count(h.groups.pointGroup[i]) > 0;
      EXPECT_EQ(inGroup, h.parts.part[i] == part) << key << " vertex " << i;
      count += inGroup;
    }
    EXPECT_GT(count, 100) << key;
  }
  EXPECT_GT(std::count(h.parts.splitTeeth.begin(), h.parts.splitTeeth.end(), 1), 0);
  EXPECT_EQ(h.parts.dropGroups.size(), h.fp.parts.at("drop").groups.size());
}

TEST(DerivedRigSteps, AssignPartsRefusesAGroupTheMeshDoesNotHave)
{
  sfae::MeshGroups groups{{"face"}, {0, 0, 0, 0}, {}};
  sfae::FeaturePointFile fp;
  fp.parts["eyeball_l"].groups = {"eye"};
  EXPECT_THROW(dr::assignParts(4, groups, fp), sfae::InputError);
}

TEST(DerivedRigSteps, DropTrianglesRemovesTheDropGroupsWithANote)
{
  NEED_ICT();
  const Ict& h = *ict();
  EXPECT_LT(h.tris.size(), h.surface.triangles.size());
  for (size_t t = 0, kept = 0; t < h.surface.triangles.size(); ++t)
    if (!h.parts.dropGroups.count(h.obj.triangleGroup[t]))
    {
      EXPECT_EQ(h.tris[kept++], h.surface.triangles[t]);
    }
  EXPECT_NE(std::find_if(h.log.notes.begin(), h.log.notes.end(),
                         [](const std::string& s) { return s.rfind("dropped ", 0) == 0; }),
            h.log.notes.end());
}

TEST(DerivedRigSteps, DropTrianglesRefusesToDropEverything)
{
  dr::PartLabels parts;
  parts.dropped = {1, 1, 1, 1};
  dr::Messages log;
  EXPECT_THROW(dr::dropTriangles({{0, 1, 2}, {0, 2, 3}}, {}, parts, log), sfae::InputError);
  parts.dropped = {1, 1, 1, 0};
  dr::Messages kept;
  EXPECT_EQ(dr::dropTriangles({{0, 1, 2}, {0, 2, 3}}, {}, parts, kept).size(), 1u);
  EXPECT_EQ(kept.notes.size(), 1u);
}

TEST(DerivedRigSteps, UsedVerticesAreTheTrianglesCorners)
{
  EXPECT_EQ(dr::usedVertices(5, {{0, 1, 2}, {2, 1, 3}}), (std::vector<char>{1, 1, 1, 1, 0}));
}

TEST(DerivedRigSteps, SnappedFeaturePointsLieOnTheirParts)
{
  NEED_ICT();
  const Ict& h = *ict();
  ASSERT_FALSE(h.snapped.vertex.empty());
  for (const auto& [code, v] : h.snapped.vertex)
  {
    EXPECT_TRUE(h.used[v]) << sfae::featurePointName(code);
    EXPECT_EQ(h.snapped.position.at(code), h.surface.points[v]);
    const int want = dr::partOfFeaturePoint(code);
    const int got = h.parts.part[v];
    if (want == dr::TeethUpper || want == dr::TeethLower)
    {
      EXPECT_TRUE(h.parts.splitTeeth[v]) << sfae::featurePointName(code);
    }
    else if (h.fp.points.at(code).position) // given by position: snapped onto its part
    {
      EXPECT_EQ(got, want) << sfae::featurePointName(code);
    }
  }
  EXPECT_EQ(dr::partOfFeaturePoint(fpCode(3, 5)), dr::EyeL);
  EXPECT_EQ(dr::partOfFeaturePoint(fpCode(6, 1)), dr::Tongue);
  EXPECT_EQ(dr::partOfFeaturePoint(fpCode(2, 1)), dr::Skin);
}

TEST(DerivedRigSteps, MidlineLiesBetweenTheTwins)
{
  NEED_ICT();
  const Ict& h = *ict();
  const double pupils =
      0.5 * (h.fps.position.at(fpCode(3, 5))[0] + h.fps.position.at(fpCode(3, 6))[0]);
  EXPECT_NEAR(h.midX, pupils, 0.05 * h.fapu.ES0);
  EXPECT_EQ(dr::midlineX({}, 7.0), 7.0); // nothing to measure: the fallback
}

TEST(DerivedRigSteps, MirroredPointLandsNearTheOneItReplaces)
{
  NEED_ICT();
  const Ict& h = *ict();
  dr::FeaturePoints all = h.snapped;
  dr::Messages before;
  dr::estimateMirroredAndContourPoints(all, h.snap(), h.tris, h.midX, before);
  for (int code : {fpCode(3, 7), fpCode(4, 5), fpCode(2, 6)})
  {
    dr::FeaturePoints fps = h.snapped;
    fps.vertex.erase(code);
    fps.position.erase(code);
    dr::Messages log;
    dr::estimateMirroredAndContourPoints(fps, h.snap(), h.tris, h.midX, log);
    ASSERT_TRUE(fps.vertex.count(code)) << sfae::featurePointName(code);
    EXPECT_EQ(h.parts.part[fps.vertex.at(code)], dr::Skin);
    EXPECT_LT(dist(fps.position.at(code), h.snapped.position.at(code)), 0.15 * h.fapu.ES0)
        << sfae::featurePointName(code);
    // one warning more than without the erasure, naming the point
    ASSERT_EQ(log.warnings.size(), before.warnings.size() + 1);
    EXPECT_TRUE(std::any_of(log.warnings.begin(), log.warnings.end(),
                            [&](const sfae::Warning& w)
                            {
                              return w.message.find("feature point " +
                                                    sfae::featurePointName(code) + " ") !=
                                     std::string::npos;
                            }));
  }
}

TEST(DerivedRigSteps, FapuOfTheIctHeadAreInTheHumanRange)
{
  NEED_ICT();
  const sfae::Fapu& f = ict()->fapu;
  // The ICT head is in cm: eyes about 6 cm apart, an iris about 1.2 cm across.
  EXPECT_GT(f.ES0, 5.0);
  EXPECT_LT(f.ES0, 8.0);
  EXPECT_GT(f.IRISD0, 0.8);
  EXPECT_LT(f.IRISD0, 1.6);
  EXPECT_GT(f.MW0 / f.ES0, 0.6);
  EXPECT_LT(f.MW0 / f.ES0, 1.2);
  EXPECT_GT(f.ENS0 / f.ES0, 0.5);
  EXPECT_LT(f.ENS0 / f.ES0, 1.5);
  EXPECT_GT(f.MNS0 / f.ES0, 0.2);
  EXPECT_LT(f.MNS0 / f.ES0, 0.8);
}

TEST(DerivedRigSteps, ResolveFapuTakesTheFilesAndRefusesNonPositiveOnes)
{
  sfae::FeaturePointFile fp;
  fp.fapu = sfae::Fapu{1, 6, 4, 3, 5};
  EXPECT_EQ(dr::resolveFapu(fp, {}).ES0, 6);
  fp.fapu->ES0 = -1;
  EXPECT_THROW(dr::resolveFapu(fp, {}), sfae::InputError);
}

TEST(DerivedRigSteps, EarContactsFromTheEarPointsLieNearTheGivenOnes)
{
  NEED_ICT();
  const Ict& h = *ict();
  dr::FeaturePoints fps = h.fps;
  const std::vector<int> contacts = {fpCode(10, 7), fpCode(10, 8), fpCode(10, 9), fpCode(10, 10)};
  for (int c : contacts)
    fps.vertex.erase(c), fps.position.erase(c);
  dr::Messages log;
  dr::estimateEarContacts(fps, h.snap(), h.fapu, h.midX, log);
  EXPECT_EQ(log.warnings.size(), 4u);
  for (int c : contacts)
  {
    ASSERT_TRUE(fps.vertex.count(c)) << sfae::featurePointName(c);
    EXPECT_EQ(h.parts.part[fps.vertex.at(c)], dr::Skin);
    // on its own side of the face, near one of the file's contact points (the file numbers
    // the pairs its own way)
    EXPECT_EQ(fps.position.at(c)[0] > h.midX, sfae::featurePoint(c)->side == 'L')
        << sfae::featurePointName(c);
    double nearest = std::numeric_limits<double>::infinity();
    for (int given : contacts)
      nearest = std::min(nearest, dist(fps.position.at(c), h.fps.position.at(given)));
    EXPECT_LT(nearest, 0.3 * h.fapu.ES0) << sfae::featurePointName(c);
  }
}

TEST(DerivedRigSteps, RequireJawPointsNamesTheMissingOnes)
{
  NEED_ICT();
  const Ict& h = *ict();
  EXPECT_NO_THROW(dr::requireJawPoints(h.rig, h.fps, "x"));
  dr::FeaturePoints fps = h.fps;
  fps.position.erase(fpCode(2, 1));
  try
  {
    dr::requireJawPoints(h.rig, fps, "x");
    FAIL() << "no error";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("2.1"), std::string::npos) << e.what();
  }
}

TEST(DerivedRigSteps, SpineIsEstimatedOnTheMidlineBehindAndBelowTheEars)
{
  NEED_ICT();
  const Ict& h = *ict();
  dr::FeaturePoints fps = h.fps;
  fps.position.erase(fpCode(7, 1));
  fps.vertex.erase(fpCode(7, 1));
  std::vector<int> virtualFps;
  dr::Messages log;
  dr::estimateSpine(fps, h.rig, h.fapu, virtualFps, log);
  ASSERT_TRUE(fps.has(fpCode(7, 1)));
  EXPECT_EQ(virtualFps, std::vector<int>{fpCode(7, 1)});
  EXPECT_EQ(log.notes.size(), 1u);
  const V3 spine = fps.position.at(fpCode(7, 1));
  EXPECT_EQ(spine[0], 0.0);
  for (int c : h.rig.jaw.hingeFps)
  {
    EXPECT_LT(spine[1], fps.position.at(c)[1]);
    EXPECT_LT(spine[2], fps.position.at(c)[2]);
  }
  // Given, it stays as it is.
  dr::estimateSpine(fps, h.rig, h.fapu, virtualFps, log);
  EXPECT_EQ(virtualFps.size(), 1u);
}

TEST(DerivedRigSteps, MissingPointsAreParkedAndTheirFapsSwitchedOff)
{
  NEED_ICT();
  const Ict& h = *ict();
  dr::FeaturePoints fps = h.fps;
  for (int c : {fpCode(4, 1), fpCode(4, 2)})
    fps.position.erase(c), fps.vertex.erase(c);
  std::vector<int> virtualFps;
  dr::Messages log;
  const std::vector<std::string> off =
      dr::parkMissingPoints(fps, h.rig, h.surface.centre, virtualFps, log);
  EXPECT_EQ(virtualFps, (std::vector<int>{fpCode(4, 1), fpCode(4, 2)}));
  EXPECT_EQ(fps.position.at(fpCode(4, 1)), h.surface.centre);
  EXPECT_EQ(log.warnings.size(), 2u);
  for (const char* fap : {"raise_l_i_eyebrow", "raise_r_i_eyebrow", "squeeze_l_eyebrow"})
  {
    EXPECT_NE(std::find(off.begin(), off.end(), fap), off.end()) << fap;
  }
  const nlohmann::json j = nlohmann::json::parse(dr::influenceOverrides(off, ""));
  EXPECT_EQ(j["raise_l_i_eyebrow"]["unit"], "cm");
}

TEST(DerivedRigSteps, InfluenceOverridesMergeTheFilesFapsOverTheSwitchedOff)
{
  EXPECT_EQ(dr::influenceOverrides({}, ""), "");
  const nlohmann::json j = nlohmann::json::parse(dr::influenceOverrides(
      {"open_jaw"}, R"({"open_jaw": {"unit": "ES0"}, "lower_t_midlip": {"radii": [1, 2, 3]}})"));
  EXPECT_EQ(j["open_jaw"]["unit"], "ES0");
  EXPECT_EQ(j["open_jaw"]["radii"].size(), 3u); // the switch-off's radii stay
  EXPECT_EQ(j["lower_t_midlip"]["radii"][2], 3);
}

TEST(DerivedRigSteps, TeethSplitIntoAnUpperAndALowerRow)
{
  NEED_ICT();
  const Ict& h = *ict();
  double sum[2] = {0, 0};
  int count[2] = {0, 0};
  for (size_t i = 0; i < h.parts.part.size(); ++i)
  {
    const int p = h.parts.part[i];
    if (!h.parts.splitTeeth[i])
    {
      EXPECT_TRUE(p != dr::TeethUpper && p != dr::TeethLower) << i;
      continue;
    }
    ASSERT_TRUE(p == dr::TeethUpper || p == dr::TeethLower) << i;
    sum[p == dr::TeethLower] += h.surface.points[i][1];
    ++count[p == dr::TeethLower];
  }
  ASSERT_GT(count[0], 0);
  ASSERT_GT(count[1], 0);
  EXPECT_GT(sum[0] / count[0], sum[1] / count[1]);
}

TEST(DerivedRigSteps, FitSphereRecoversASphere)
{
  std::vector<V3> pts;
  for (int i = 0; i < 40; ++i)
  {
    const double a = 0.37 * i, b = 0.11 * i - 2;
    pts.push_back({3 + 2 * std::cos(a) * std::cos(b), -1 + 2 * std::sin(a) * std::cos(b),
                   5 + 2 * std::sin(b)});
  }
  V3 c;
  double r = 0;
  ASSERT_TRUE(dr::fitSphere(pts, c, r));
  EXPECT_NEAR(r, 2, 1e-9);
  EXPECT_NEAR(dist(c, {3, -1, 5}), 0, 1e-9);
  EXPECT_FALSE(dr::fitSphere({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, c, r));
}

TEST(DerivedRigSteps, EyeballsAreTwoMirroredSpheresBehindThePupils)
{
  NEED_ICT();
  const Ict& h = *ict();
  ASSERT_TRUE(h.eyes.centres);
  const auto& c = *h.eyes.centres;
  EXPECT_GT(c[0][0], h.midX);
  EXPECT_LT(c[1][0], h.midX);
  EXPECT_NEAR(c[0][0] - h.midX, h.midX - c[1][0], 0.05 * h.fapu.ES0);
  EXPECT_GT(h.eyes.radius, 0.9);
  EXPECT_LT(h.eyes.radius, 1.6);
  for (int e = 0; e < 2; ++e)
  {
    const V3 pupil = h.fps.position.at(e == 0 ? fpCode(3, 5) : fpCode(3, 6));
    EXPECT_NEAR(dist(pupil, c[e]), h.eyes.radius, 0.15 * h.eyes.radius);
    EXPECT_GT(pupil[2], c[e][2]); // in front of the centre
  }
  // Without eyeball parts: none, and a note says the eyes do not turn.
  dr::Messages log;
  const std::vector<int> allSkin(h.parts.part.size(), dr::Skin);
  EXPECT_FALSE(dr::fitEyeballs({}, h.surface.points, h.used, allSkin, log).centres);
  EXPECT_EQ(log.notes.size(), 1u);
}

TEST(DerivedRigSteps, InnerPartAreasLabelEveryPartButTheSkin)
{
  NEED_ICT();
  const Ict& h = *ict();
  const std::vector<int> area = dr::innerPartAreas(h.surface.points, h.parts.part, h.eyes, h.fps,
                                                   h.fapu, h.mouthY, h.fp.path);
  std::map<int, int> pupils;
  for (size_t i = 0; i < area.size(); ++i)
  {
    const int p = h.parts.part[i];
    if (p == dr::Skin)
    {
      EXPECT_EQ(area[i], -1);
    }
    else if (p == dr::EyeL)
    {
      EXPECT_TRUE(area[i] >= dr::areaId("eyeball_l") && area[i] <= dr::areaId("pupil_l"));
    }
    else if (p == dr::EyeR)
    {
      EXPECT_TRUE(area[i] >= dr::areaId("eyeball_r") && area[i] <= dr::areaId("pupil_r"));
    }
    else if (p == dr::TeethUpper)
    {
      EXPECT_EQ(area[i], dr::areaId("teeth_upper"));
    }
    else if (p == dr::TeethLower)
    {
      EXPECT_EQ(area[i], dr::areaId("teeth_lower"));
    }
    if (area[i] == dr::areaId("pupil_l") || area[i] == dr::areaId("pupil_r")) ++pupils[area[i]];
  }
  EXPECT_EQ(pupils.size(), 2u);
}

TEST(DerivedRigSteps, FileAreasWinAndAreChecked)
{
  sfae::FeaturePointFile fp;
  fp.areas["nose"] = {1, 2};
  std::vector<int> area = {-1, 5, -1};
  dr::applyFileAreas(area, fp);
  EXPECT_EQ(area, (std::vector<int>{-1, dr::areaId("nose"), dr::areaId("nose")}));
  fp.areas["nose"] = {3};
  EXPECT_THROW(dr::applyFileAreas(area, fp), sfae::InputError);
  fp.areas = {{"no_such_area", {0}}};
  EXPECT_THROW(dr::applyFileAreas(area, fp), sfae::InputError);
}

TEST(DerivedRigSteps, SkinGraphIsTheSkinWithSeamsClosed)
{
  NEED_ICT();
  const Ict& h = *ict();
  const dr::SkinGraph g = dr::buildSkinGraph(h.surface, h.tris, h.used, h.parts.part);
  int skin = 0;
  for (size_t i = 0; i < g.node.size(); ++i)
  {
    const bool isSkin = h.used[i] && h.parts.part[i] == dr::Skin;
    EXPECT_EQ(g.node[i] >= 0, isSkin) << i;
    skin += isSkin;
    if (g.node[i] >= 0)
    {
      EXPECT_LT(dist(g.position[g.node[i]], h.surface.points[i]), 1e-3 * h.surface.diagonal);
    }
  }
  EXPECT_GT(g.size(), 1000);
  EXPECT_LE(g.size(), skin);
  for (int k = 0; k < g.size(); ++k)
  {
    const auto& a = g.adjacent[k];
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
    EXPECT_EQ(std::adjacent_find(a.begin(), a.end()), a.end());
    for (int m : a)
    {
      EXPECT_TRUE(std::binary_search(g.adjacent[m].begin(), g.adjacent[m].end(), k));
    }
  }
  EXPECT_EQ(g.nearest(g.position[17]), 17);
}

TEST(DerivedRigSteps, SeedsCoverEverySkinAreaOfTheContract)
{
  NEED_ICT();
  const Ict& h = *ict();
  const dr::SkinGraph g = dr::buildSkinGraph(h.surface, h.tris, h.used, h.parts.part);
  const std::vector<dr::AreaSeeds> seeds =
      dr::seedAreas(h.seedPoints(), h.fapu, h.midX, h.surface.centre, g);
  std::set<std::string> areas;
  for (const dr::AreaSeeds& s : seeds)
  {
    EXPECT_GE(dr::areaId(s.area), 0) << s.area;
    EXPECT_FALSE(s.lines.empty()) << s.area;
    areas.insert(s.area);
    if (s.split) areas.insert("nasolabial_inner" + s.area.substr(s.area.size() - 2));
  }
  // Every area of the skin (the contract lists them before the eyeballs) grows from a seed.
  for (int a = 0; a < dr::areaId("eyeball_l"); ++a)
  {
    EXPECT_TRUE(areas.count(dr::areaNames()[a])) << dr::areaNames()[a];
  }
}

TEST(DerivedRigSteps, SideSeedsAreOneSidesAreas)
{
  NEED_ICT();
  const Ict& h = *ict();
  for (int side = 0; side < 2; ++side)
  {
    std::vector<dr::AreaSeeds> seeds;
    dr::addSideSeeds(seeds, h.seedPoints(), h.fapu, side);
    ASSERT_EQ(seeds.size(), 8u); // brow, two lids, lip corner, cheek, jaw, ear, nasolabial
    for (const dr::AreaSeeds& s : seeds)
    {
      EXPECT_EQ(s.area.substr(s.area.size() - 2), side == 0 ? "_l" : "_r") << s.area;
      for (const auto& l : s.lines)
        for (const V3& p : l)
        {
          EXPECT_EQ(p[0] > h.midX, side == 0) << s.area;
        }
    }
  }
}

TEST(DerivedRigSteps, NasolabialFoldRunsFromTheNoseWingPastTheLipCorner)
{
  NEED_ICT();
  const Ict& h = *ict();
  for (int side = 0; side < 2; ++side)
  {
    const std::vector<V3> fold = dr::nasolabialFold(h.seedPoints(), h.fapu, side);
    ASSERT_EQ(fold.size(), 3u);
    const V3 wing = h.fps.position.at(side == 0 ? fpCode(9, 1) : fpCode(9, 2));
    const V3 corner = h.fps.position.at(side == 0 ? fpCode(8, 3) : fpCode(8, 4));
    EXPECT_GT(fold[0][1], fold[1][1]);
    EXPECT_GT(fold[1][1], fold[2][1]);
    EXPECT_LT(fold[2][1], corner[1]);
    EXPECT_GT(std::abs(fold[0][0] - h.midX), std::abs(wing[0] - h.midX)); // outside the wing
    // the mouth and the far cheek lie on opposite sides of the fold
    const V3 mouth = h.fps.position.at(fpCode(8, 1));
    const V3 cheek = h.fps.position.at(side == 0 ? fpCode(5, 3) : fpCode(5, 4));
    EXPECT_LT(dr::sideOfFold(fold, mouth) * dr::sideOfFold(fold, cheek), 0);
  }
  dr::FeaturePoints none;
  const std::vector<int> noVirtual;
  EXPECT_TRUE(dr::nasolabialFold({none, noVirtual}, h.fapu, 0).empty());
}

TEST(DerivedRigSteps, MidlineSeedsAreLipsNoseAndChin)
{
  NEED_ICT();
  const Ict& h = *ict();
  std::vector<dr::AreaSeeds> seeds;
  dr::addMidlineSeeds(seeds, h.seedPoints(), h.fapu);
  std::vector<std::string> names;
  for (const auto& s : seeds)
    names.push_back(s.area);
  EXPECT_EQ(names, (std::vector<std::string>{"upper_lip", "lower_lip", "nose", "chin"}));
}

TEST(DerivedRigSteps, ForeheadStaysBelowTheHairlineAndTheScalpIsSeededAboveIt)
{
  NEED_ICT();
  const Ict& h = *ict();
  const dr::SkinGraph g = dr::buildSkinGraph(h.surface, h.tris, h.used, h.parts.part);
  std::vector<dr::AreaSeeds> seeds;
  dr::addForeheadAndScalpSeeds(seeds, h.seedPoints(), h.fapu, h.midX, h.surface.centre, g);
  ASSERT_EQ(seeds.size(), 2u);
  const dr::AreaSeeds &fh = seeds[0], &scalp = seeds[1];
  EXPECT_EQ(fh.area, "forehead");
  EXPECT_EQ(scalp.area, "scalp");
  ASSERT_TRUE(fh.allowed);
  const V3 brow = h.fps.position.at(fpCode(4, 1));
  for (const auto& l : fh.lines)
    for (const V3& p : l)
    {
      EXPECT_GT(p[1], brow[1] - 0.5 * h.fapu.ENS0);
      EXPECT_TRUE(fh.allowed(p));
    }
  // the skin's top seeds the scalp, and the forehead may not grow there
  const V3 top = scalp.lines[scalp.lines.size() - 2][0];
  EXPECT_FALSE(fh.allowed(top));
}

TEST(DerivedRigSteps, NeckIsSeededBelowTheChinAndTheEars)
{
  NEED_ICT();
  const Ict& h = *ict();
  std::vector<dr::AreaSeeds> seeds;
  dr::addNeckSeeds(seeds, h.seedPoints(), h.fapu);
  ASSERT_EQ(seeds.size(), 1u);
  ASSERT_EQ(seeds[0].lines.size(), 3u);
  EXPECT_LT(seeds[0].lines[0][0][1], h.fps.position.at(fpCode(2, 1))[1]);
}

// The growth's steps, carried out in order as labelSkinAreas does.
struct GrownIct
{
  dr::SkinGraph graph;
  dr::Growth growth;
  std::vector<char> enclosed;
  std::vector<int> label; ///< after the lids are separated
};
const GrownIct& grown()
{
  static const GrownIct g = []
  {
    const Ict& h = *ict();
    GrownIct out;
    out.graph = dr::buildSkinGraph(h.surface, h.tris, h.used, h.parts.part);
    const auto seeds = dr::seedAreas(h.seedPoints(), h.fapu, h.midX, h.surface.centre, out.graph);
    out.growth = dr::growAreas(out.graph, seeds, h.area, h.fapu.ES0);
    out.enclosed = dr::fillEnclosed(out.graph, out.growth.owner);
    dr::fillUnreached(out.graph, out.growth.owner);
    const V3 mouth = {
        0.5 * (h.fps.position.at(fpCode(2, 2))[0] + h.fps.position.at(fpCode(2, 3))[0]),
        0.5 * (h.fps.position.at(fpCode(2, 2))[1] + h.fps.position.at(fpCode(2, 3))[1]),
        0.5 * (h.fps.position.at(fpCode(2, 2))[2] + h.fps.position.at(fpCode(2, 3))[2])};
    dr::mouthInsideToCavity(out.graph, out.growth.owner, out.enclosed, mouth, h.fapu.MW0);
    out.label = dr::nodeLabels(out.graph, out.growth);
    dr::separateLids(out.label, out.graph, h.fps);
    return out;
  }();
  return g;
}

TEST(DerivedRigSteps, GrowthGivesTheSeedLinesToTheirAreas)
{
  NEED_ICT();
  const GrownIct& g = grown();
  int seeded = 0;
  for (int k = 0; k < g.graph.size(); ++k)
    if (g.growth.seededBy[k] >= 0)
    {
      ++seeded;
      EXPECT_GE(g.growth.owner[k], 0);
    }
  EXPECT_GT(seeded, 100);
  EXPECT_EQ(g.growth.setArea.size(), g.growth.split.size());
  EXPECT_EQ(std::count(g.growth.fixedNode.begin(), g.growth.fixedNode.end(), 1),
            0); // no file areas
}

TEST(DerivedRigSteps, EnclosedAndUnreachedSkinEndsUpOwned)
{
  NEED_ICT();
  const GrownIct& g = grown();
  EXPECT_GT(std::count(g.enclosed.begin(), g.enclosed.end(), 1), 0); // behind the lips and lids
  for (int k = 0; k < g.graph.size(); ++k)
  {
    EXPECT_NE(g.growth.owner[k], -1) << k;
  }
  // A piece of skin apart from the rest: labelled by proximity.
  dr::SkinGraph two;
  two.position = {{0, 0, 0}, {1, 0, 0}, {10, 0, 0}};
  two.adjacent = {{1}, {0}, {}};
  std::vector<int> owner = {0, 0, -1};
  EXPECT_EQ(dr::fillUnreached(two, owner), 1);
  EXPECT_EQ(owner[2], 0);
}

TEST(DerivedRigSteps, MouthInsideBecomesTheCavity)
{
  NEED_ICT();
  const Ict& h = *ict();
  const GrownIct& g = grown();
  int cavity = 0;
  for (int k = 0; k < g.graph.size(); ++k)
    if (g.label[k] == dr::areaId("cavity_upper") || g.label[k] == dr::areaId("cavity_lower"))
    {
      ++cavity;
      EXPECT_TRUE(g.enclosed[k]);
      EXPECT_LT(std::abs(g.graph.position[k][0] - h.midX), h.fapu.MW0);
    }
  EXPECT_GT(cavity, 0);
}

TEST(DerivedRigSteps, NodeLabelsAreSkinAreas)
{
  NEED_ICT();
  const GrownIct& g = grown();
  std::set<int> seen;
  for (int l : g.label)
  {
    ASSERT_GE(l, 0);
    ASSERT_LT(l, static_cast<int>(dr::areaNames().size()));
    seen.insert(l);
  }
  EXPECT_TRUE(seen.count(dr::areaId("nasolabial_inner_l")));
  EXPECT_TRUE(seen.count(dr::areaId("nasolabial_outer_r")));
}

TEST(DerivedRigSteps, LidsMeetAtTheLineThroughTheEyeCorners)
{
  NEED_ICT();
  const Ict& h = *ict();
  const GrownIct& g = grown();
  const V3 a = h.fps.position.at(fpCode(3, 11)), b = h.fps.position.at(fpCode(3, 7));
  int lids = 0;
  for (int k = 0; k < g.graph.size(); ++k)
  {
    const V3& p = g.graph.position[k];
    const double t = std::clamp((p[0] - a[0]) / (b[0] - a[0]), 0.0, 1.0);
    const double line = a[1] + t * (b[1] - a[1]);
    if (g.label[k] == dr::areaId("upper_lid_l"))
    {
      EXPECT_GE(p[1], line);
      ++lids;
    }
    if (g.label[k] == dr::areaId("lower_lid_l"))
    {
      EXPECT_LT(p[1], line);
      ++lids;
    }
  }
  EXPECT_GT(lids, 0);
}

TEST(DerivedRigSteps, SmoothingLeavesTheFilesLabels)
{
  // A path a-b-c-d-e: the lone label in the middle goes, unless the file gave it.
  dr::SkinGraph g;
  g.position.assign(5, {0, 0, 0});
  g.adjacent = {{1}, {0, 2}, {1, 3}, {2, 4}, {3}};
  std::vector<int> label = {1, 1, 2, 1, 1};
  dr::smoothLabels(label, g, {0, 0, 0, 0, 0});
  EXPECT_EQ(label, (std::vector<int>{1, 1, 1, 1, 1}));
  label = {1, 1, 2, 1, 1};
  dr::smoothLabels(label, g, {0, 0, 1, 0, 0});
  EXPECT_EQ(label[2], 2);
}

TEST(DerivedRigSteps, StrayPiecesJoinSoEachAreaIsOnePiece)
{
  NEED_ICT();
  const GrownIct& g = grown();
  std::vector<int> label = g.label;
  dr::smoothLabels(label, g.graph, g.growth.fixedNode);
  dr::joinStrayPieces(label, g.graph, g.growth.seededBy, g.growth.fixedNode);
  for (const auto& [l, pieces] : piecesPerLabel(label, g.graph))
  {
    EXPECT_EQ(pieces, 1) << dr::areaNames()[l];
  }
  // On a path, the piece without the seed joins its neighbour.
  dr::SkinGraph path;
  path.position.assign(5, {0, 0, 0});
  path.adjacent = {{1}, {0, 2}, {1, 3}, {2, 4}, {3}};
  std::vector<int> l = {1, 1, 2, 2, 1};
  EXPECT_EQ(dr::joinStrayPieces(l, path, {1, -1, -1, -1, -1}, {0, 0, 0, 0, 0}), 1);
  EXPECT_EQ(l, (std::vector<int>{1, 1, 2, 2, 2}));
}

TEST(DerivedRigSteps, EverySkinVertexGetsAnArea)
{
  NEED_ICT();
  const Ict& h = *ict();
  std::vector<int> area = h.area;
  dr::Messages log;
  dr::labelSkinAreas(area, h.surface, h.tris, h.used, h.parts.part, h.seedPoints(), h.fapu, h.midX,
                     false, log);
  for (size_t i = 0; i < area.size(); ++i)
    if (h.used[i])
    {
      EXPECT_GE(area[i], 0) << i;
    }
  EXPECT_FALSE(log.notes.empty()); // the skin behind lips and lids
}

TEST(DerivedRigSteps, BaseColoursTellThePartsApart)
{
  const auto skin = dr::baseColour("cheek_l");
  EXPECT_EQ(skin, dr::baseColour(""));
  EXPECT_EQ(skin, dr::baseColour("upper_lip")); // a derived lip is wider than the red
  std::set<std::array<unsigned char, 3>> colours;
  for (const char* a :
       {"cheek_l", "eyeball_l", "iris_r", "pupil_l", "teeth_upper", "tongue", "cavity_lower"})
    colours.insert(dr::baseColour(a));
  EXPECT_EQ(colours.size(), 7u);
}

TEST(DerivedRigSteps, ContractModelCarriesThePointAndFieldArrays)
{
  dr::FeaturePoints fps;
  fps.vertex[fpCode(2, 1)] = 1;
  fps.position[fpCode(2, 1)] = {1, 0, 0};
  fps.position[fpCode(7, 1)] = {0, -1, 0};
  const std::vector<V3> P = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  const auto model = dr::contractModel(P, {{0, 1, 2}}, {1, 1, 1}, {0, 0, 0},
                                       {dr::areaId("chin"), -1, dr::areaId("neck")}, fps,
                                       sfae::Fapu{1, 6, 4, 3, 5}, {});
  ASSERT_EQ(model->GetNumberOfPoints(), 3);
  ASSERT_EQ(model->GetNumberOfCells(), 1);
  vtkPointData* pd = model->GetPointData();
  EXPECT_EQ(pd->GetArray("FeaturePoint")->GetComponent(1, 0), fpCode(2, 1));
  EXPECT_EQ(pd->GetArray("FeaturePoint")->GetComponent(0, 0), -1);
  EXPECT_EQ(pd->GetArray("SpecificArea")->GetComponent(2, 0), dr::areaId("neck"));
  EXPECT_EQ(pd->GetArray("BaseColor")->GetNumberOfComponents(), 3);
  vtkFieldData* fd = model->GetFieldData();
  EXPECT_EQ(fd->GetArray("FeaturePointCodes")->GetNumberOfTuples(), 2);
  EXPECT_EQ(fd->GetArray("FAPU")->GetComponent(1, 0), 6);
  EXPECT_EQ(fd->GetAbstractArray("EyeballCenters"), nullptr); // no eyeballs
}

TEST(DerivedRigSteps, CalibrationWrittenBackNamesEveryVertexAndArea)
{
  sfae::FeaturePointFile given, cal;
  given.points[fpCode(7, 1)] = {std::nullopt, V3{0, -5, 0}};
  dr::FeaturePoints fps;
  fps.vertex[fpCode(2, 1)] = 2;
  fps.position[fpCode(7, 1)] = {0, -5, 0};
  const std::vector<V3> P = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  dr::writeBackCalibration(cal, given, P, fps, {0, 0, dr::areaId("chin")});
  ASSERT_TRUE(cal.vertexCount);
  EXPECT_EQ(*cal.vertexCount, 3);
  ASSERT_EQ(cal.points.size(), 2u);
  EXPECT_EQ(*cal.points[fpCode(2, 1)].vertex, 2);
  EXPECT_EQ(*cal.points[fpCode(2, 1)].position, P[2]);
  EXPECT_FALSE(cal.points[fpCode(7, 1)].vertex);
  EXPECT_EQ(cal.areas["scalp"], (std::vector<long long>{0, 1}));
  EXPECT_EQ(cal.areas["chin"], (std::vector<long long>{2}));
}
