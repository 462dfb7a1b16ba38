// The steps of RigModel::build, deform and relaxFolds (sfaeRigModelSteps.h) one by one, on the
// built-in face and on small hand-made inputs: each test checks what its step promises.
#include "sfaeDataPath.h"
#include "sfaeFaceBuilder.h"
#include "sfaeFaceParams.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeJsonDocument.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeRigConfig.h"
#include "sfaeRigModelSteps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace rm = sfae::rigmodel;
using rm::V3;

namespace
{
// The built-in face as the rig reads it.
const sfae::RigModelInput& face()
{
  static const sfae::RigModelInput in = []
  {
    const sfae::face::FaceMesh m =
        sfae::face::buildFace(sfae::face::loadParams(sfae::dataFile("face.json")));
    sfae::RigModelInput in;
    for (const auto& p : m.points)
      in.points.push_back({p.x, p.y, p.z});
    for (const auto& t : m.triangles)
      in.triangles.push_back({t[0], t[1], t[2]});
    in.specificArea = m.area;
    in.part = m.part;
    in.featurePoint = m.featurePoint;
    for (int a = 0; a < sfae::face::NumAreas; ++a)
      in.areaNames.emplace_back(sfae::face::areaName(a));
    for (int p = 0; p < sfae::face::NumParts; ++p)
      in.partNames.emplace_back(sfae::face::partName(p));
    in.fpCodes = m.fpCodes;
    for (const auto& p : m.fpPositions)
      in.fpPositions.push_back({p.x, p.y, p.z});
    in.fapu = m.fapu;
    for (const auto& c : m.eyeCentre)
      in.eyeballCenters.push_back({c.x, c.y, c.z});
    in.eyeballRadius = m.eyeRadius;
    return in;
  }();
  return in;
}
const sfae::RigConfig& rig()
{
  static const sfae::RigConfig r = sfae::loadRigConfig(sfae::dataFile("rigid.json"));
  return r;
}
const sfae::InfluenceConfig& influence()
{
  static const sfae::InfluenceConfig c =
      sfae::loadInfluenceConfig(sfae::dataFile("influence.json"), rig().rigidFaps);
  return c;
}
const rm::Samples& samples()
{
  static const rm::Samples s = rm::sampleFeaturePoints(face());
  return s;
}
const rm::Classes& classes()
{
  static const rm::Classes c = rm::coincidenceClasses(face());
  return c;
}
int sampleOf(int code)
{
  return rm::fpSampleOf(face(), samples().fpSample, code);
}
double dist(const V3& a, const V3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}
// A path of five classes a-b-c-d-e along x, one point each.
rm::Classes pathClasses()
{
  rm::Classes c;
  c.count = 5;
  c.rep = {0, 1, 2, 3, 4};
  c.nbOffsets = {0, 1, 3, 5, 7, 8};
  c.nb = {1, 0, 2, 1, 3, 2, 4, 3};
  c.pointStart = {0, 1, 2, 3, 4, 5};
  c.point = {0, 1, 2, 3, 4};
  return c;
}
} // namespace

TEST(RigModelSteps, SamplesAreTheMeshPointsThenTheVirtualFeaturePoints)
{
  const sfae::RigModelInput& in = face();
  const rm::Samples& s = samples();
  const int n = static_cast<int>(in.points.size());
  ASSERT_GT(static_cast<int>(s.neutral.size()), n); // 7.1 and 11.5 are positions
  for (int i = 0; i < n; ++i)
  {
    ASSERT_EQ(s.nearest[i], i);
  }
  for (size_t k = 0; k < in.fpCodes.size(); ++k)
  {
    const int smp = s.fpSample[k];
    EXPECT_EQ(s.neutral[smp], in.fpPositions[k]) << in.fpCodes[k];
    if (smp < n)
    {
      EXPECT_EQ(in.featurePoint[smp], in.fpCodes[k]);
      continue;
    }
    // a virtual sample takes its nearest vertex's area and part
    const int v = s.nearest[smp];
    for (int i = 0; i < n; ++i)
    {
      ASSERT_GE(dist(in.points[i], s.neutral[smp]), dist(in.points[v], s.neutral[smp]));
    }
    EXPECT_EQ(s.area[smp], in.specificArea[v]);
    EXPECT_EQ(s.part[smp], in.part[v]);
  }
  EXPECT_GE(sampleOf(sfae::fpCode(7, 1)), n);
  EXPECT_THROW(rm::fpSampleOf(face(), samples().fpSample, sfae::fpCode(99, 1)), std::runtime_error);
}

TEST(RigModelSteps, CoincidentPointsShareAClass)
{
  const sfae::RigModelInput& in = face();
  const rm::Classes& c = classes();
  const int n = static_cast<int>(in.points.size());
  EXPECT_LE(c.count, n);
  // Two triangles of a seam split in the mesh (points 2 and 3 coincide): one class.
  sfae::RigModelInput seam;
  seam.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  seam.triangles = {{0, 1, 2}, {1, 4, 3}};
  const rm::Classes sc = rm::coincidenceClasses(seam);
  EXPECT_EQ(sc.count, 4);
  EXPECT_EQ(sc.rep[2], sc.rep[3]);
  EXPECT_EQ(sc.pointStart[sc.rep[2] + 1] - sc.pointStart[sc.rep[2]], 2);
  // pointStart/point list each class's points, every point once
  std::vector<int> seen(n, 0);
  for (int r = 0; r < c.count; ++r)
  {
    ASSERT_LT(c.pointStart[r], c.pointStart[r + 1]) << r;
    for (int k = c.pointStart[r]; k < c.pointStart[r + 1]; ++k)
    {
      const int i = c.point[k];
      EXPECT_EQ(c.rep[i], r);
      EXPECT_LT(dist(in.points[i], in.points[c.point[c.pointStart[r]]]), 2e-5);
      ++seen[i];
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }));
  for (int r = 0; r < c.count; ++r)
    for (int j = c.nbOffsets[r]; j < c.nbOffsets[r + 1]; ++j)
    {
      const int q = c.nb[j];
      EXPECT_NE(q, r);
      EXPECT_TRUE(
          std::binary_search(c.nb.begin() + c.nbOffsets[q], c.nb.begin() + c.nbOffsets[q + 1], r));
    }
}

TEST(RigModelSteps, SkinSurfaceHoldsOnlySkinTrianglesWithUnitNormals)
{
  const sfae::RigModelInput& in = face();
  const rm::SkinSurface s = rm::skinSurface(in, classes());
  ASSERT_FALSE(s.triangles.empty());
  ASSERT_EQ(s.triangles.size(), s.normal0.size());
  for (size_t t = 0; t < s.triangles.size(); ++t)
  {
    for (int v : s.triangles[t])
    {
      ASSERT_EQ(in.part[v], sfae::face::PartSkin);
    }
    EXPECT_NEAR(std::hypot(s.normal0[t][0], s.normal0[t][1], s.normal0[t][2]), 1, 1e-12);
  }
  EXPECT_EQ(s.triStart.back(), static_cast<int>(3 * s.triangles.size()));
  // the skin graph is a part of the full graph
  EXPECT_LT(s.nb.size(), classes().nb.size());
}

TEST(RigModelSteps, RequireAreaNamesTheKey)
{
  const sfae::JsonLines lines("f.json", {{"faps.x.areas.snout", 12}});
  EXPECT_EQ(rm::requireArea(face(), "nose", lines, "k"), sfae::face::Nose);
  try
  {
    rm::requireArea(face(), "snout", lines, "faps.x.areas.snout");
    FAIL() << "no error";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("f.json:12: key 'faps.x.areas.snout'"), std::string::npos)
        << e.what();
  }
}

TEST(RigModelSteps, SmoothingAveragesAndKeepsZerosPinned)
{
  const rm::Classes c = pathClasses();
  const std::vector<double> s =
      rm::smoothPinned({1, 1, 4, 0, 1}, {0, 1, 2, 3, 4}, c.nbOffsets, c.nb, 1);
  EXPECT_EQ(s[0], 1.0);
  EXPECT_EQ(s[1], 2.0); // (1 + 1 + 4) / 3
  EXPECT_EQ(s[3], 0.0); // pinned
  EXPECT_EQ(s[4], 0.5);
  // a value not among the candidates stays
  EXPECT_EQ(rm::smoothPinned({1, 1, 4, 0, 1}, {1}, c.nbOffsets, c.nb, 3)[2], 4.0);
}

TEST(RigModelSteps, SpilledWeightFadesIntoTheSpillArea)
{
  const rm::Classes c = pathClasses();
  const std::vector<V3> neutral = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  // area 0 weighted, area 1 pinned at 0 and allowed to take spill
  std::vector<double> raw = {1, 1, 0, 0, 0};
  rm::spillWeights(raw, {0, 1, 2, 3, 4}, c.rep, {0, 0, 1, 1, 1}, {0, 1}, 2.5, c.nbOffsets, c.nb,
                   neutral, c);
  EXPECT_EQ(raw[1], 1.0);
  EXPECT_GT(raw[2], raw[3]); // fading with the distance
  EXPECT_GT(raw[3], 0);
  EXPECT_EQ(raw[4], 0); // beyond the width
  std::vector<double> none = {1, 1, 0, 0, 0};
  rm::spillWeights(none, {0, 1, 2, 3, 4}, c.rep, {0, 0, 1, 1, 1}, {0, 0}, 2.5, c.nbOffsets, c.nb,
                   neutral, c);
  EXPECT_EQ(none, (std::vector<double>{1, 1, 0, 0, 0})); // no spill area: nothing moves
}

TEST(RigModelSteps, EllipsoidAxesAreOrthonormalAndRadiiInModelUnits)
{
  sfae::InfluenceSpec spec;
  spec.radii = {1, 2, 3};
  spec.radiiUnit = sfae::LengthUnit::ES0;
  spec.rotationDeg = {10, 20, 30};
  const sfae::Fapu units{1, 6, 4, 3, 5};
  const sfae::RigInfluence inf = rm::ellipsoidOf(3, spec, {1, 2, 3}, units);
  EXPECT_EQ(inf.fap, 3);
  EXPECT_EQ(inf.centre, (V3{1, 2, 3}));
  EXPECT_NEAR(inf.radii[2] / inf.radii[0], 3, 1e-12);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
    {
      const double d = inf.axes[a][0] * inf.axes[b][0] + inf.axes[a][1] * inf.axes[b][1] +
                       inf.axes[a][2] * inf.axes[b][2];
      EXPECT_NEAR(d, a == b ? 1 : 0, 1e-12);
    }
  // a point on an axis at its radius lies on the unit sphere of the frame
  const rm::M3 toUnit = rm::toUnitFrame(inf);
  const V3 x = {inf.radii[1] * inf.axes[1][0], inf.radii[1] * inf.axes[1][1],
                inf.radii[1] * inf.axes[1][2]};
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(toUnit[a][0] * x[0] + toUnit[a][1] * x[1] + toUnit[a][2] * x[2], a == 1 ? 1 : 0,
                1e-12);
  }
}

TEST(RigModelSteps, AreaWeightsGiveTheFeaturePointsAreaOne)
{
  sfae::InfluenceSpec spec;
  spec.otherAreas = 0.25;
  spec.areas = {{"nose", 0.5}, {"chin", 0.0}};
  const std::vector<double> w =
      rm::areaWeights(face(), spec, sfae::face::Chin, sfae::JsonLines(), "faps.x");
  EXPECT_EQ(w[sfae::face::Nose], 0.5);
  EXPECT_EQ(w[sfae::face::Chin], 1.0); // the feature point's own area
  EXPECT_EQ(w[sfae::face::Scalp], 0.25);
  spec.areas = {{"snout", 1.0}};
  EXPECT_ANY_THROW(rm::areaWeights(face(), spec, -1, sfae::JsonLines(), "faps.x"));
}

TEST(RigModelSteps, ClassWeightIsTheSmallestOfItsPoints)
{
  rm::Classes c;
  c.count = 3;
  c.rep = {0, 0, 1, 2};
  const std::vector<double> w = rm::classWeights({0, 1, -1, 1}, c, 4, {0.75, 0.5}, 0.125);
  EXPECT_EQ(w, (std::vector<double>{0.5, 0.125, 0.5}));
}

TEST(RigModelSteps, EveryFapsSlotHoldsItsFeaturePointAtWeightOne)
{
  const sfae::RigModelInput& in = face();
  const int n = static_cast<int>(in.points.size());
  int checked = 0;
  for (const auto& [fapNumber, spec] : influence().faps)
  {
    const rm::InfluenceSlot s =
        rm::influenceSlot(in, samples(), classes(), fapNumber, spec, influence(), rig(), in.fapu,
                          sfae::InfluenceWeight::RaisedCosine);
    const int fpS = sampleOf(sfae::fap(fapNumber).featurePoint);
    EXPECT_EQ(s.fpSample, fpS);
    bool own = false;
    for (const auto& e : s.entries)
    {
      if (e.sample == fpS)
      {
        own = true;
        EXPECT_EQ(e.weight, 1.0f);
        EXPECT_EQ(e.area, -1.0f);
      }
      else
      {
        EXPECT_GE(e.weight, 0.0f);
        EXPECT_LE(e.weight, 1.0f + 1e-6f);
      }
    }
    EXPECT_TRUE(own) << sfae::fap(fapNumber).name;
    EXPECT_EQ(s.influence.pointIds.size(), s.influence.weights.size());
    if (fpS < n)
    {
      EXPECT_TRUE(std::binary_search(s.pins.begin(), s.pins.end(), classes().rep[fpS]));
    }
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

TEST(RigModelSteps, ReachIsTheEllipsoidSweptAlongTheFap)
{
  const sfae::RigModelInput& in = face();
  const int n = static_cast<int>(in.points.size());
  const int fapNumber = 4; // lower_t_midlip
  const auto& spec = influence().faps.at(fapNumber);
  const int fpS = sampleOf(sfae::fap(fapNumber).featurePoint);
  const sfae::RigInfluence inf = rm::ellipsoidOf(fapNumber, spec, samples().neutral[fpS], in.fapu);
  const rm::M3 toUnit = rm::toUnitFrame(inf);
  const rm::Reach r =
      rm::reachOf(inf, toUnit, sfae::fap(fapNumber), in.fapu, samples().neutral, n, classes().rep);
  bool fp = false, swept = false;
  for (const auto& [s, d] : r.inside)
  {
    fp |= s == fpS && d == 0;
    swept |= d >= 1;
  }
  EXPECT_TRUE(fp);
  EXPECT_TRUE(swept); // the flow carries the area: points beyond the rest ellipsoid
  EXPECT_TRUE(std::is_sorted(r.candidates.begin(), r.candidates.end()));
  EXPECT_EQ(std::adjacent_find(r.candidates.begin(), r.candidates.end()), r.candidates.end());
}

TEST(RigModelSteps, CouplingHasOnesOnItsDiagonal)
{
  const std::vector<int> faps = {4, 5};
  const std::vector<int> fpSample = {0, 1};
  const std::vector<V3> dir = {{0, -1, 0}, {0, 1, 0}};
  // sample 0 is in both slots (weight 0.5 of slot 1), sample 1 in its own only
  const std::vector<int> offsets = {0, 2, 3};
  const std::vector<int> slot = {0, 1, 1};
  const std::vector<float> weight = {1, 0.5f, 1};
  sfae::InfluenceConfig cfg;
  const std::vector<double> c = rm::slotCoupling(faps, fpSample, dir, offsets, slot, weight, cfg);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[3], 1.0);
  EXPECT_EQ(c[1], -0.5); // slot 1 moves slot 0's point against its direction
  EXPECT_EQ(c[2], 0.0);
}

TEST(RigModelSteps, JawHingeCrossesTheMidline)
{
  const sfae::RigJaw& jaw = rig().jaw;
  const V3 h = rm::jawHinge(face(), samples(), jaw, face().fapu);
  const double unit = face().fapu.unitLength(jaw.hingeOffsetUnit);
  double y = 0;
  for (int c : jaw.hingeFps)
    y += samples().neutral[sampleOf(c)][1];
  y /= jaw.hingeFps.size();
  EXPECT_EQ(h[0], 0 + jaw.hingeOffset[0] * unit);
  EXPECT_NEAR(h[1], y + jaw.hingeOffset[1] * unit, 1e-12);
  EXPECT_LT(h[1], samples().neutral[sampleOf(sfae::fpCode(3, 5))][1]); // below the eyes
}

TEST(RigModelSteps, JawCarriesTheChinFullyAndTheForeheadNot)
{
  const rm::JawRig j = rm::jawRig(face(), samples(), classes(), rig(), face().fapu);
  EXPECT_EQ(j.referenceSample, sampleOf(rig().jaw.referenceFp));
  EXPECT_EQ(j.reference, samples().neutral[j.referenceSample]);
  ASSERT_EQ(j.samples.size(), j.weight.size());
  std::set<int> carried(j.samples.begin(), j.samples.end());
  const auto ref = std::find(j.samples.begin(), j.samples.end(), j.referenceSample);
  ASSERT_NE(ref, j.samples.end());
  EXPECT_EQ(j.weight[ref - j.samples.begin()], 1.0f);
  for (float w : j.weight)
  {
    EXPECT_GT(w, 1e-6f);
    EXPECT_LE(w, 1.0f);
  }
  for (size_t i = 0; i < face().points.size(); ++i)
    if (face().specificArea[i] == sfae::face::Forehead)
    {
      EXPECT_FALSE(carried.count(int(i)));
    }
  const auto [distinct, index] = rm::distinctWeights(j.weight);
  EXPECT_TRUE(std::is_sorted(distinct.begin(), distinct.end()));
  EXPECT_LT(distinct.size(), j.weight.size()); // the rigid chin and teeth share weight 1
  for (size_t k = 0; k < j.weight.size(); ++k)
  {
    ASSERT_EQ(distinct[index[k]], static_cast<double>(j.weight[k]));
  }
}

TEST(RigModelSteps, EyesTurnTheirEyeballsAndKeepTheLidsOutside)
{
  const std::vector<rm::Eye> eyes = rm::eyeRigs(face(), samples(), rig(), 0.05);
  ASSERT_EQ(eyes.size(), 2u);
  for (const rm::Eye& e : eyes)
  {
    EXPECT_NEAR(std::hypot(e.axis[0], e.axis[1], e.axis[2]), 1, 1e-12);
    EXPECT_GT(e.axis[2], 0.9); // looking forward
    EXPECT_FALSE(e.pupil.empty());
    EXPECT_FALSE(e.iris.empty());
    EXPECT_LT(e.pupilAngle, e.irisAngle);
    EXPECT_GT(e.samples.size(), e.pupil.size() + e.iris.size());
    ASSERT_EQ(e.lids.size(), e.lidRadius.size());
    EXPECT_FALSE(e.lids.empty());
    for (double r : e.lidRadius)
    {
      EXPECT_GE(r, 0);
      EXPECT_LE(r, e.radius + 0.05);
    }
  }
  sfae::RigModelInput noEyes = face();
  noEyes.eyeballCenters.clear();
  EXPECT_TRUE(rm::eyeRigs(noEyes, samples(), rig(), 0.05).empty());
}

TEST(RigModelSteps, TeethHoldTheLipsInFront)
{
  const sfae::RigModelInput& in = face();
  const sfae::RigLips& lips = rig().lips;
  const rm::TeethMap upper = rm::teethMap(in, samples(), rig(), lips.upperTeethPart,
                                          lips.upperAreas, "lips.upper_areas", in.fapu, 0.02);
  ASSERT_GT(upper.nx, 0);
  ASSERT_FALSE(upper.lipSamples.empty());
  ASSERT_EQ(upper.lipSamples.size(), upper.lipGap.size());
  for (size_t k = 0; k < upper.lipSamples.size(); ++k)
  {
    const V3& p = in.points[upper.lipSamples[k]];
    EXPECT_TRUE(std::isfinite(upper.depthAt(p[0], p[1])));
    EXPECT_LE(upper.lipGap[k], 0.02);
  }
  // under every tooth vertex the map is at least that deep
  const int teeth = std::find(in.partNames.begin(), in.partNames.end(), lips.upperTeethPart) -
                    in.partNames.begin();
  for (size_t i = 0; i < in.points.size(); ++i)
    if (in.part[i] == teeth)
    {
      EXPECT_GE(upper.depthAt(in.points[i][0], in.points[i][1]), in.points[i][2] - 1e-6);
    }
  EXPECT_EQ(
      rm::teethMap(in, samples(), rig(), "no_such_part", lips.upperAreas, "k", in.fapu, 0.02).nx,
      0);
}

TEST(RigModelSteps, LipClassesAndContactPairs)
{
  const std::vector<char> isLip = rm::lipClasses(face(), samples(), classes(), rig());
  ASSERT_EQ(static_cast<int>(isLip.size()), classes().count);
  for (size_t i = 0; i < face().points.size(); ++i)
  {
    const int a = face().specificArea[i];
    if (a == sfae::face::UpperLip || a == sfae::face::LowerLip)
    {
      EXPECT_TRUE(isLip[classes().rep[i]]);
    }
    if (a == sfae::face::Forehead)
    {
      EXPECT_FALSE(isLip[classes().rep[i]]);
    }
  }
  const std::vector<rm::LipPair> pairs = rm::lipContactPairs(face(), samples(), rig(), face().fapu);
  ASSERT_EQ(pairs.size(), rig().lips.contactPairs.size());
  for (const rm::LipPair& p : pairs)
  {
    EXPECT_GE(p.room, 0);
  }
}

TEST(RigModelSteps, TongueRollsAboutItsAxis)
{
  const rm::TongueRig t = rm::tongueRig(face(), samples(), rig());
  ASSERT_FALSE(t.samples.empty());
  for (int s : t.samples)
  {
    EXPECT_EQ(samples().area[s], sfae::face::Tongue);
  }
  EXPECT_EQ(t.axisSample, sampleOf(rig().tongue.axisFp));
  EXPECT_GT(t.halfWidth, 0);
  sfae::RigConfig noTongue = rig();
  noTongue.tongue.area = "no_such_area";
  const rm::TongueRig none = rm::tongueRig(face(), samples(), noTongue);
  EXPECT_TRUE(none.samples.empty());
  EXPECT_EQ(none.axisSample, -1);
}

TEST(RigModelSteps, TongueRollTurnsTheBordersUpAndKeepsTheMidline)
{
  std::vector<V3> pos = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 0.5, 0}};
  const double roll = 0.3;
  rm::rollTongue(pos, {1, 2, 3}, 0, 1.0, roll);
  EXPECT_NEAR(pos[1][0], std::cos(roll), 1e-15);
  EXPECT_NEAR(pos[1][1], std::sin(roll), 1e-15); // the left border up
  EXPECT_NEAR(pos[2][1], std::sin(roll), 1e-15); // and the right one
  EXPECT_EQ(pos[3], (V3{0, 0.5, 0}));            // on the midline: no turn
}

TEST(RigModelSteps, LipsArePushedOutOfTheTeethOnly)
{
  rm::TeethMap teeth;
  teeth.x0 = -1, teeth.y0 = -1, teeth.cell = 1, teeth.nx = 2, teeth.ny = 2;
  teeth.zmax = {0, 0, 0, 0}; // the teeth's front at z = 0
  teeth.lipSamples = {0, 1};
  teeth.lipGap = {0.1, 0.1};
  std::vector<V3> pos = {{0, 0, -0.5}, {0, 0, 2}};
  rm::upperLipContact(teeth, pos);
  EXPECT_EQ(pos[0][2], 0.1); // pushed to the gap
  EXPECT_EQ(pos[1][2], 2.0); // in front already
  // The lower lip: the same in the teeth's frame, here moved by the jaw.
  std::vector<V3> low = {{0, 0, -0.5 + 3}};
  rm::TeethMap lower = teeth;
  lower.lipSamples = {0};
  lower.lipGap = {0.1};
  rm::lowerLipContact(lower, {0, 0, 0}, {1, 0, 0}, 1, 0, {0, 0, 3}, low);
  EXPECT_NEAR(low[0][2], 3.1, 1e-12);
}

TEST(RigModelSteps, EyesTurnDilateAndHoldTheLids)
{
  rm::Eye e;
  e.centre = {0, 0, 0};
  e.axis = {0, 0, 1};
  e.radius = 1;
  e.pupilAngle = 0.2;
  e.irisAngle = 0.5;
  e.yawFap = 23;
  e.pitchFap = 25;
  e.thrustFap = 27;
  e.dilateFap = 29;
  e.samples = {0, 1};
  e.pupil = {0};
  e.iris = {1};
  std::vector<V3> pos = {{std::sin(0.1), 0, std::cos(0.1)}, {std::sin(0.5), 0, std::cos(0.5)}};
  // Dilating moves the pupil's point outward in angle; the iris edge stays.
  std::vector<V3> dilated = pos;
  rm::dilatePupil(e, 0.1, 0.2, 0.8, dilated);
  EXPECT_GT(std::atan2(dilated[0][0], dilated[0][2]), 0.1);
  EXPECT_NEAR(std::atan2(dilated[1][0], dilated[1][2]), 0.5, 1e-12);
  // Turning with no FAPs leaves it; yaw turns it about y.
  sfae::FapVector faps{};
  const sfae::Fapu units{1, 6, 4, 3, 5};
  std::vector<V3> turned = pos;
  EXPECT_EQ(rm::turnEye(e, faps, units, turned), e.centre);
  EXPECT_EQ(turned, pos);
  faps[e.yawFap - 1] = 1e4;
  rm::turnEye(e, faps, units, turned);
  EXPECT_NEAR(std::hypot(turned[0][0], turned[0][1], turned[0][2]), 1, 1e-12);
  EXPECT_NE(turned[0], pos[0]);
  // A lid inside the sphere is pushed forward onto it.
  e.lids = {0};
  e.lidRadius = {1.2};
  std::vector<V3> lid = {{0, 0, 0.5}};
  rm::lidContact({e}, {V3{0, 0, 0}, V3{0, 0, 0}}, lid);
  EXPECT_NEAR(lid[0][2], 1.2, 1e-12);
}

TEST(RigModelSteps, JawTranslationFollowsThrustAndShift)
{
  sfae::FapVector faps{};
  const sfae::Fapu units{1, 6, 4, 3, 5};
  EXPECT_EQ(rm::jawTranslation(faps, 14, 15, units), (V3{0, 0, 0}));
  faps[14 - 1] = 1024; // thrust_jaw by one MNS0 forward
  const V3 t = rm::jawTranslation(faps, 14, 15, units);
  EXPECT_NEAR(std::hypot(t[0], t[1], t[2]), 1024 * units.unitSize(sfae::fap(14).unit), 1e-12);
  EXPECT_GT(t[2], 0);
}

namespace
{
// A flat 5 x 5 grid of skin facing +z, each point its own class, as the relaxation reads it.
struct Grid
{
  std::vector<V3> neutral;
  std::vector<std::array<int, 3>> triangles;
  std::vector<V3> normal0;
  std::vector<int> repOf, pointStart, point, nbOffsets, nb, triStart, tri;
  rm::FoldMesh mesh() const
  {
    return {neutral,
            triangles,
            normal0,
            repOf,
            pointStart,
            point,
            nbOffsets,
            nb,
            triStart,
            tri,
            static_cast<int>(neutral.size())};
  }
};
Grid grid()
{
  Grid g;
  const int N = 5;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i)
      g.neutral.push_back({double(i), double(j), 0});
  for (int j = 0; j + 1 < N; ++j)
    for (int i = 0; i + 1 < N; ++i)
    {
      const int a = j * N + i, b = a + 1, c = a + N + 1, d = a + N;
      g.triangles.push_back({a, b, c});
      g.triangles.push_back({a, c, d});
    }
  g.normal0.assign(g.triangles.size(), V3{0, 0, 1});
  const int n = N * N;
  std::vector<std::set<int>> adj(n);
  std::vector<std::vector<int>> tris(n);
  for (size_t t = 0; t < g.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
    {
      adj[g.triangles[t][c]].insert(g.triangles[t][(c + 1) % 3]);
      adj[g.triangles[t][(c + 1) % 3]].insert(g.triangles[t][c]);
      tris[g.triangles[t][c]].push_back(static_cast<int>(t));
    }
  g.nbOffsets.push_back(0);
  g.triStart.push_back(0);
  for (int r = 0; r < n; ++r)
  {
    g.repOf.push_back(r);
    g.pointStart.push_back(r);
    g.point.push_back(r);
    g.nb.insert(g.nb.end(), adj[r].begin(), adj[r].end());
    g.nbOffsets.push_back(static_cast<int>(g.nb.size()));
    g.tri.insert(g.tri.end(), tris[r].begin(), tris[r].end());
    g.triStart.push_back(static_cast<int>(g.tri.size()));
  }
  g.pointStart.push_back(n);
  return g;
}
} // namespace

TEST(RigModelSteps, FoldRelaxationFindsSmoothsAndUntanglesAFold)
{
  const Grid g = grid();
  const rm::FoldMesh mesh = g.mesh();
  sfae::RigRelaxation relax;
  relax.enabled = true;
  relax.untangleIterations = 50;
  const int centre = 12;
  std::vector<V3> pos = g.neutral;
  pos[centre][0] = 3.5; // past its right neighbour: the triangles round it turn over
  rm::FoldRelaxation fold(mesh, relax, pos);
  ASSERT_TRUE(fold.addTurned());
  EXPECT_GT(fold.lastFound(), 0);
  const auto& region = fold.region();
  EXPECT_NE(std::find(region.begin(), region.end(), centre), region.end());
  EXPECT_GT(fold.countFoldedOver(pos), 0);
  const std::vector<V3> before = pos;
  // Only the moved centre is free; everything the frame left stays.
  fold.pin(std::vector<char>(25, 0), {}, 25, std::vector<char>(25, 0));
  for (int r = 0; r < 25; ++r)
  {
    EXPECT_EQ(fold.pinned()[r] != 0, r != centre) << r;
  }
  fold.smooth();
  EXPECT_EQ(fold.countFoldedOver(pos), 0);
  for (int r = 0; r < 25; ++r)
    if (r != centre)
    {
      EXPECT_EQ(pos[r], g.neutral[r]);
    }
  // The untangling alone mends it too; the best way out is not the frame as it was.
  std::vector<V3> direct = before, mended = pos;
  const auto noContacts = [](std::vector<V3>&) {};
  fold.untangle(direct, relax.untangleIterations, noContacts);
  EXPECT_EQ(fold.countFoldedOver(direct), 0);
  EXPECT_NE(fold.best(before, pos, mended, direct), &before);
}
