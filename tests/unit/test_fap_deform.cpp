// vtkSFAEFapDeformFilter on the face model: conformance of every translational FAP, the jaw,
// symmetry, area isolation, continuity, robustness, collisions, eyes, tongue, caching, errors.
#include "fap_limits.h"
#include "sfaeMath.h"
#include "test_fap_deform_util.h"

#include "sfaeDataPath.h"
#include "sfaeMpeg4Tables.h"

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkPoints.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <random>

using namespace sfaetest;

namespace
{
vtkPolyData* face()
{
  static vtkSmartPointer<vtkPolyData> model = makeFace();
  return model;
}

P3 pointOf(vtkPolyData* pd, vtkIdType i)
{
  P3 p;
  pd->GetPoint(i, p.data());
  return p;
}

double unitOf(vtkPolyData* pd, sfae::FapUnit u)
{
  sfae::Fapu f{fapuDistance(pd, 0), fapuDistance(pd, 1), fapuDistance(pd, 2), fapuDistance(pd, 3),
               fapuDistance(pd, 4)};
  return f.unitSize(u);
}

// The rigid FAPs of rigid.json whose FP motion is not a plain translation along the table's
// direction: open_jaw moves 2.1 down by exactly v x MNS in y (checked separately).
bool isJawOpen(int n)
{
  return sfae::fap(n).name == "open_jaw";
}
// Eyelids slide over the eyeball: their FAP motion (vertical) is exact, the lid-eyeball rule
// may add a forward (z) component.
bool isEyelid(int n)
{
  return sfae::fap(n).featurePoint / 100 == 3 && sfae::fap(n).unit == sfae::FapUnit::IRISD &&
         sfae::fap(n).kind == sfae::FapKind::Translation;
}

void expectConformance(int n, double v, vtkPolyData* model = face())
{
  const sfae::FapInfo& info = sfae::fap(n);
  vtkNew<vtkSFAEFapDeformFilter> filter;
  auto out = deform(filter, model, {{n, v}});
  const P3 before = featurePointPosition(model, info.featurePoint);
  const P3 after = featurePointPosition(out, info.featurePoint);
  const double amount = v * unitOf(model, info.unit);
  const P3 d{after[0] - before[0], after[1] - before[1], after[2] - before[2]};
  if (isJawOpen(n))
  {
    EXPECT_NEAR(d[1], -amount, 0.01 * std::abs(amount)) << info.name << " v=" << v;
    return;
  }
  const P3 expected{amount * info.direction.x, amount * info.direction.y,
                    amount * info.direction.z};
  const double tol = 0.01 * std::abs(amount);
  for (int c = 0; c < 3; ++c)
  {
    if (isEyelid(n) && c == 2) continue;
    EXPECT_NEAR(d[c], expected[c], tol) << info.name << " v=" << v << " axis " << c;
  }
}
} // namespace

TEST(FapDeform, EveryTranslationalFapMovesItsFeaturePointExactly)
{
  int tested = 0;
  for (const sfae::FapInfo& f : sfae::fapTable())
  {
    if (f.kind != sfae::FapKind::Translation) continue;
    expectConformance(f.number, sfae::test::conformanceValue(f, 0.25));
    // Backwards into the teeth the lips stop at the teeth (collision rule), so the pushes are
    // tested forwards only.
    const bool intoTeeth = f.name == "push_b_lip" || f.name == "push_t_lip";
    if (f.bidirectional && !intoTeeth)
      expectConformance(f.number, sfae::test::conformanceValue(f, 0.25, -1));
    ++tested;
  }
  EXPECT_EQ(tested, 56);
}

// The filter depends on the contract's arrays only: the same holds on the synthetic test face,
// whose tongue feature points are positions only (no vertex).
TEST(FapDeform, ConformanceOnTheSyntheticFace)
{
  auto synthetic = makeSyntheticFace();
  for (const sfae::FapInfo& f : sfae::fapTable())
    if (f.kind == sfae::FapKind::Translation)
      expectConformance(f.number, sfae::test::conformanceValue(f, 0.25), synthetic);
}

TEST(FapDeform, JawOpensSoThatChinMovesDownByValueTimesMns)
{
  const double mns = unitOf(face(), sfae::FapUnit::MNS);
  for (double v : {50.0, 300.0, 700.0, 1000.0})
  {
    vtkNew<vtkSFAEFapDeformFilter> filter;
    auto out = deform(filter, face(), {{3, v}});
    const double dy = featurePointPosition(out, 201)[1] - featurePointPosition(face(), 201)[1];
    EXPECT_NEAR(dy, -v * mns, 0.01 * v * mns) << "open_jaw " << v;
    EXPECT_GT(filter->GetJawAngle(), 0.0) << "a right-hand rotation about +x opens the jaw";
    // open_jaw "does not affect mouth opening": with the lip FAPs at 0 both lips stay where
    // the neutral face has them, in contact, while the chin goes down.
    for (int lip : {202, 203, 801, 802, 204, 205})
      EXPECT_LT(distance(featurePointPosition(out, lip), featurePointPosition(face(), lip)), 1e-4)
          << "open_jaw " << v << " moved lip point " << lip;
    EXPECT_LT(featurePointPosition(out, 210)[1],
              featurePointPosition(face(), 210)[1] - 0.5 * v * mns)
        << "the chin follows the jaw";
  }
}

// The lip FAPs place the lips relative to the neutral face whatever the jaw does: a fear frame
// of a real stream (jaw 700, bottom lip -870 on every lower-lip FAP) puts 2.3 at -870 x MNS,
// not at the jaw's drop plus the lip's.
TEST(FapDeform, BottomLipFapsAreRelativeToTheNeutralFaceWhateverTheJaw)
{
  const double mns = unitOf(face(), sfae::FapUnit::MNS);
  vtkNew<vtkSFAEFapDeformFilter> filter;
  auto out =
      deform(filter, face(),
             {{3, 700}, {5, -870}, {10, -870}, {11, -870}, {52, -870}, {57, -870}, {58, -870}});
  const double dy = featurePointPosition(out, 203)[1] - featurePointPosition(face(), 203)[1];
  EXPECT_NEAR(dy, -870 * mns, 0.01 * 870 * mns);
  const double dyo = featurePointPosition(out, 802)[1] - featurePointPosition(face(), 802)[1];
  EXPECT_NEAR(dyo, -870 * mns, 0.01 * 870 * mns);
  // The lower lip stays above the chin (it used to drop 2.9 cm, below it).
  EXPECT_GT(featurePointPosition(out, 802)[1],
            featurePointPosition(out, 210)[1] + 0.5 * mns * 1024 * 0.5);
}

// Lips that would pass through each other meet instead: the one that moves alone keeps its
// exact motion and pushes the other ahead of it; two that press together meet halfway.
TEST(FapDeform, LipsThatPressTogetherMeetInsteadOfCrossing)
{
  const double mns = unitOf(face(), sfae::FapUnit::MNS);
  const double gap0 = featurePointPosition(face(), 202)[1] - featurePointPosition(face(), 203)[1];
  vtkNew<vtkSFAEFapDeformFilter> filter;
  {
    auto out = deform(filter, face(), {{4, 200}});
    const double dy = featurePointPosition(out, 202)[1] - featurePointPosition(face(), 202)[1];
    EXPECT_NEAR(dy, -200 * mns, 0.01 * 200 * mns);
    const double gap = featurePointPosition(out, 202)[1] - featurePointPosition(out, 203)[1];
    EXPECT_GE(gap, -0.01 * 200 * mns) << "the upper lip pushed the lower one down";
    EXPECT_LT(featurePointPosition(out, 203)[1],
              featurePointPosition(face(), 203)[1] - 0.5 * 200 * mns);
  }
  {
    auto out = deform(filter, face(), {{4, 200}, {5, 200}});
    const double dTop = featurePointPosition(out, 202)[1] - featurePointPosition(face(), 202)[1];
    const double dBottom = featurePointPosition(out, 203)[1] - featurePointPosition(face(), 203)[1];
    // They meet halfway across the small room between them at rest.
    EXPECT_NEAR(dTop, -0.5 * gap0, 0.01 * 200 * mns);
    EXPECT_NEAR(dBottom, 0.5 * gap0, 0.01 * 200 * mns);
  }
}

TEST(FapDeform, DisplacementArrayHoldsTheLocalPartOnly)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  auto jaw = deform(filter, face(), {{3, 400}});
  vtkDataArray* d = jaw->GetPointData()->GetArray("Displacement");
  ASSERT_NE(d, nullptr);
  double maxLen = 0;
  for (vtkIdType i = 0; i < d->GetNumberOfTuples(); ++i)
    maxLen = std::max(maxLen, vtkMath::Norm(d->GetTuple3(i)));
  EXPECT_EQ(maxLen, 0.0) << "the jaw is rigid: no eq.-3 displacement";

  auto lip = deform(filter, face(), {{4, 200}});
  d = lip->GetPointData()->GetArray("Displacement");
  vtkDataArray* fp = lip->GetPointData()->GetArray("FeaturePoint");
  for (vtkIdType i = 0; i < d->GetNumberOfTuples(); ++i)
    if (static_cast<int>(fp->GetComponent(i, 0)) == 202)
    {
      EXPECT_NEAR(d->GetComponent(i, 1), -200 * unitOf(face(), sfae::FapUnit::MNS), 1e-6);
    }
  vtkDataArray* values = lip->GetFieldData()->GetArray("FAPValues");
  ASSERT_NE(values, nullptr);
  EXPECT_EQ(values->GetNumberOfTuples(), 68);
  EXPECT_EQ(values->GetComponent(3, 0), 200.0);
  EXPECT_EQ(values->GetComponent(4, 0), 0.0);
}

// Mirror partner of each point: the point at (-x, y, z).
std::vector<vtkIdType> mirrorMap(vtkPolyData* pd, double tol)
{
  std::map<std::array<long long, 3>, vtkIdType> byPos;
  auto key = [&](const P3& p)
  {
    return std::array<long long, 3>{std::llround(p[0] / tol), std::llround(p[1] / tol),
                                    std::llround(p[2] / tol)};
  };
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    byPos[key(pointOf(pd, i))] = i;
  std::vector<vtkIdType> m(pd->GetNumberOfPoints(), -1);
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    P3 p = pointOf(pd, i);
    p[0] = -p[0];
    auto it = byPos.find(key(p));
    if (it != byPos.end()) m[i] = it->second;
  }
  return m;
}

TEST(FapDeform, MirroredFapsGiveMirroredMeshes)
{
  const auto mirror = mirrorMap(face(), 1e-4);
  const auto paired =
      std::count_if(mirror.begin(), mirror.end(), [](vtkIdType j) { return j >= 0; });
  ASSERT_GT(paired, 0.9 * face()->GetNumberOfPoints()) << "the test face must be symmetric";
  vtkNew<vtkSFAEFapDeformFilter> filter;
  int pairs = 0;
  for (const sfae::FapInfo& f : sfae::fapTable())
  {
    const int twin = sfae::mirrorFap(f.number);
    if (twin <= f.number || f.kind == sfae::FapKind::HighLevel) continue;
    ++pairs;
    const double v = 0.3 * f.maxValue;
    // A mirror turns a rotation about y (yaw) into the opposite one; translations and pitch
    // keep their sign because the table's twin directions are already mirrored.
    const double sign = f.kind == sfae::FapKind::Rotation && f.direction.y != 0 ? -1.0 : 1.0;
    auto a = deform(filter, face(), {{f.number, v}});
    auto b = deform(filter, face(), {{twin, sign * v}});
    double worst = 0;
    for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
    {
      if (mirror[i] < 0) continue;
      P3 p = pointOf(a, i), q = pointOf(b, mirror[i]);
      q[0] = -q[0];
      worst = std::max(worst, distance(p, q));
    }
    EXPECT_LT(worst, 2e-4) << f.name << " vs " << sfae::fap(twin).name;
  }
  EXPECT_EQ(pairs, 23);
}

double maxMotionInAreas(vtkPolyData* before, vtkPolyData* after,
                        const std::vector<std::string>& areas)
{
  std::vector<int> ids;
  for (const auto& a : areas)
    ids.push_back(modelAreaId(before, a));
  double worst = 0;
  for (vtkIdType i = 0; i < before->GetNumberOfPoints(); ++i)
    if (std::find(ids.begin(), ids.end(), areaOf(before, i)) != ids.end())
      worst = std::max(worst, distance(pointOf(before, i), pointOf(after, i)));
  return worst;
}

TEST(FapDeform, EyebrowFapsLeaveTheLidMarginsAndLowerLidsStill)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  for (const char* name :
       {"raise_l_i_eyebrow", "raise_r_i_eyebrow", "raise_l_m_eyebrow", "raise_r_m_eyebrow",
        "raise_l_o_eyebrow", "raise_r_o_eyebrow", "squeeze_l_eyebrow", "squeeze_r_eyebrow"})
  {
    const int n = *sfae::fapByName(name);
    for (double v : {sfae::fap(n).maxValue, sfae::fap(n).minValue})
    {
      auto out = deform(filter, face(), {{n, v}});
      const double brow = distance(featurePointPosition(out, sfae::fap(n).featurePoint),
                                   featurePointPosition(face(), sfae::fap(n).featurePoint));
      EXPECT_GT(brow, 0.1);
      // The lower lids and the lid margins stay; the skin of the upper lid just below a
      // lowered brow gives way (influence.json "spill") instead of being folded over. A raised
      // brow barely pulls it; the inner brow lowered as deep as anger lowers it (1.1 cm, FACS
      // AU 4 "pushes the eye cover fold down") pushes the lid skin above the crease down by
      // about a third of its own travel, the margin staying where it is.
      EXPECT_LT(maxMotionInAreas(face(), out, {"lower_lid_l", "lower_lid_r"}), 1e-6)
          << name << " " << v;
      const bool lowered = v < 0 && std::string(name).rfind("raise", 0) == 0;
      EXPECT_LT(maxMotionInAreas(face(), out, {"upper_lid_l", "upper_lid_r"}),
                (lowered ? 0.4 : 0.1) * brow)
          << name << " " << v;
      for (int margin = 1; margin <= 4; ++margin)
        EXPECT_LT(distance(featurePointPosition(out, sfae::fpCode(3, margin)),
                           featurePointPosition(face(), sfae::fpCode(3, margin))),
                  1e-6)
            << name << " " << v << " moved the lid margin 3." << margin;
    }
  }
}

// Area isolation, tested in the opening direction (upper lip up, lower lip down): moved towards
// each other the lips meet and push (LipsThatPressTogetherMeetInsteadOfCrossing).
TEST(FapDeform, UpperLipFapsLeaveTheLowerLipStillAndViceVersa)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  for (const char* name : {"lower_t_midlip", "lower_t_lip_lm", "lower_t_lip_rm", "push_t_lip",
                           "lower_t_midlip_o", "lower_t_lip_lm_o", "lower_t_lip_rm_o"})
  {
    const int n = *sfae::fapByName(name);
    const double v = std::string(name).rfind("push", 0) == 0 ? 0.5 * sfae::fap(n).maxValue
                                                             : 0.5 * sfae::fap(n).minValue;
    auto out = deform(filter, face(), {{n, v}});
    EXPECT_LT(maxMotionInAreas(face(), out, {"lower_lip"}), 1e-6) << name;
  }
  for (const char* name : {"raise_b_midlip", "raise_b_lip_lm", "raise_b_lip_rm", "push_b_lip",
                           "raise_b_midlip_o", "raise_b_lip_lm_o", "raise_b_lip_rm_o"})
  {
    const int n = *sfae::fapByName(name);
    const double v = std::string(name).rfind("push", 0) == 0 ? 0.3 * sfae::fap(n).maxValue
                                                             : 0.3 * sfae::fap(n).minValue;
    auto out = deform(filter, face(), {{n, v}});
    EXPECT_LT(maxMotionInAreas(face(), out, {"upper_lip"}), 1e-6) << name;
  }
  // Eyelid FAPs move their own lid only.
  auto lid = deform(filter, face(), {{19, 500}});
  EXPECT_LT(maxMotionInAreas(face(), lid, {"brow_l", "brow_r", "lower_lid_l", "upper_lid_r"}),
            1e-6);
}

TEST(FapDeform, CoincidentPointsStayTogether)
{
  // Points sharing a position in the neutral mesh (duplicated seams) must not crack apart.
  std::map<std::array<long long, 3>, std::vector<vtkIdType>> groups;
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); ++i)
  {
    const P3 p = pointOf(face(), i);
    groups[{std::llround(p[0] * 1e5), std::llround(p[1] * 1e5), std::llround(p[2] * 1e5)}]
        .push_back(i);
  }
  std::mt19937 rng(7);
  std::map<int, double> faps;
  for (const auto& f : sfae::fapTable())
    if (f.kind != sfae::FapKind::HighLevel)
      faps[f.number] = std::uniform_real_distribution<double>(f.minValue, f.maxValue)(rng) * 0.5;
  vtkNew<vtkSFAEFapDeformFilter> filter;
  auto out = deform(filter, face(), faps);
  double worst = 0;
  for (const auto& [key, ids] : groups)
    for (size_t k = 1; k < ids.size(); ++k)
      worst = std::max(worst, distance(pointOf(out, ids[0]), pointOf(out, ids[k])));
  EXPECT_LT(worst, 1e-5);
  // Neighbouring points stay neighbours: no edge of the skin stretches by more than a few times.
  vtkCellArray* polys = face()->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  double worstRatio = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    for (vtkIdType e = 0; e < npts; ++e)
    {
      const vtkIdType a = ids[e], b = ids[(e + 1) % npts];
      const double l0 = distance(pointOf(face(), a), pointOf(face(), b));
      if (l0 < 1e-4) continue;
      worstRatio = std::max(worstRatio, distance(pointOf(out, a), pointOf(out, b)) / l0);
    }
  EXPECT_LT(worstRatio, 10.0);
}

TEST(FapDeform, FiniteForExtremeValues)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  for (const auto& f : sfae::fapTable())
  {
    if (f.kind == sfae::FapKind::HighLevel) continue;
    for (double v : {f.minValue, f.maxValue, 10 * f.maxValue, 10 * f.minValue - 10})
    {
      auto out = deform(filter, face(), {{f.number, v}});
      bool finite = true;
      for (vtkIdType i = 0; i < out->GetNumberOfPoints() && finite; ++i)
      {
        const P3 p = pointOf(out, i);
        finite = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
      }
      EXPECT_TRUE(finite) << f.name << " = " << v;
    }
  }
}

TEST(FapDeform, ClosedLidsStayOutsideTheEyeballs)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  vtkDataArray* centres = face()->GetFieldData()->GetArray("EyeballCenters");
  const double r = face()->GetFieldData()->GetArray("EyeballRadius")->GetComponent(0, 0);
  // Fully closed (the upper lid travels one iris diameter), also with the eyes looking around.
  for (const std::map<int, double>& faps :
       {std::map<int, double>{{19, 1024}, {20, 1024}},
        std::map<int, double>{{19, 700}, {20, 700}, {21, 300}, {22, 300}, {25, 20000}, {26, 20000}},
        std::map<int, double>{{19, -400}, {20, -400}, {27, 20}, {28, 20}}})
  {
    auto out = deform(filter, face(), faps);
    for (int side = 0; side < 2; ++side)
    {
      P3 c;
      centres->GetTuple(side, c.data());
      const double thrust =
          faps.count(27 + side) ? faps.at(27 + side) * unitOf(face(), sfae::FapUnit::ES) : 0;
      c[2] += thrust;
      double closest = 1e9;
      for (const char* a : {"upper_lid", "lower_lid"})
      {
        const int id = modelAreaId(face(), std::string(a) + (side == 0 ? "_l" : "_r"));
        for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
          if (areaOf(face(), i) == id) closest = std::min(closest, distance(pointOf(out, i), c));
      }
      EXPECT_GE(closest, r - 1e-4) << "side " << side;
    }
  }
}

TEST(FapDeform, LipsDoNotGoThroughTheTeeth)
{
  // Independent check: the frontmost tooth vertex near a lip vertex's (x, y).
  auto teethFront = [&](vtkPolyData* pd, const char* part, double x, double y)
  {
    vtkDataArray* partArray = pd->GetPointData()->GetArray("Part");
    const int partId = std::string(part) == "teeth_upper" ? 3 : 4;
    double z = -1e9;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
      if (static_cast<int>(partArray->GetComponent(i, 0)) == partId)
      {
        const P3 p = pointOf(pd, i);
        if (std::abs(p[0] - x) < 0.1 && std::abs(p[1] - y) < 0.1) z = std::max(z, p[2]);
      }
    return z;
  };
  vtkNew<vtkSFAEFapDeformFilter> filter;
  auto out = deform(filter, face(), {{17, -600}, {16, -600}, {4, 100}, {5, 100}});
  const int upper = modelAreaId(face(), "upper_lip"), lower = modelAreaId(face(), "lower_lip");
  int checked = 0;
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); i += 3)
  {
    const int a = areaOf(face(), i);
    if (a != upper && a != lower) continue;
    const P3 p0 = pointOf(face(), i), p = pointOf(out, i);
    const char* part = a == upper ? "teeth_upper" : "teeth_lower";
    if (p0[2] < teethFront(face(), part, p0[0], p0[1])) continue; // behind the teeth at rest
    const double zt = teethFront(face(), part, p[0], p[1]);
    if (zt < -1e8) continue;
    EXPECT_GE(p[2], zt - 1e-4) << "lip point " << i;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(FapDeform, EyeballsTurnTheStandardWay)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  const P3 l0 = featurePointPosition(face(), 305), r0 = featurePointPosition(face(), 306);
  auto yaw = deform(filter, face(), {{23, 20000}, {24, 20000}});
  EXPECT_GT(featurePointPosition(yaw, 305)[0] - l0[0], 0.05) << "positive yaw: towards +x";
  EXPECT_GT(featurePointPosition(yaw, 306)[0] - r0[0], 0.05) << "both eyes the same way";
  auto pitch = deform(filter, face(), {{25, 20000}});
  EXPECT_LT(featurePointPosition(pitch, 305)[1] - l0[1], -0.05) << "positive pitch looks down";
  EXPECT_LT(distance(featurePointPosition(pitch, 306), r0), 1e-6);
  // The pupil turns by exactly the angle about the eyeball centre.
  vtkDataArray* centres = face()->GetFieldData()->GetArray("EyeballCenters");
  P3 c;
  centres->GetTuple(0, c.data());
  const P3 p1 = featurePointPosition(yaw, 305);
  const P3 u0{l0[0] - c[0], l0[1] - c[1], l0[2] - c[2]},
      u1{p1[0] - c[0], p1[1] - c[1], p1[2] - c[2]};
  const double angle = std::acos(vtkMath::Dot(u0.data(), u1.data()) /
                                 (vtkMath::Norm(u0.data()) * vtkMath::Norm(u1.data())));
  EXPECT_NEAR(angle, 0.2, 1e-5);
}

TEST(FapDeform, PupilDilationScalesThePupil)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  vtkDataArray* centres = face()->GetFieldData()->GetArray("EyeballCenters");
  P3 c;
  centres->GetTuple(0, c.data());
  const P3 axisPoint = featurePointPosition(face(), 305);
  P3 axis{axisPoint[0] - c[0], axisPoint[1] - c[1], axisPoint[2] - c[2]};
  vtkMath::Normalize(axis.data());
  const int pupil = modelAreaId(face(), "pupil_l"), iris = modelAreaId(face(), "iris_l");
  auto radius = [&](vtkPolyData* pd, int area)
  {
    double r = 0;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
      if (areaOf(face(), i) == area)
      {
        const P3 p = pointOf(pd, i);
        const P3 u{p[0] - c[0], p[1] - c[1], p[2] - c[2]};
        const double along = vtkMath::Dot(u.data(), axis.data());
        r = std::max(r, std::sqrt(std::max(0.0, vtkMath::Dot(u.data(), u.data()) - along * along)));
      }
    return r;
  };
  const double r0 = radius(face(), pupil), ri = radius(face(), iris);
  const double irisd = unitOf(face(), sfae::FapUnit::IRISD);
  auto wide = deform(filter, face(), {{29, 60}});
  EXPECT_NEAR(radius(wide, pupil) - r0, 0.5 * 60 * irisd, 0.1 * 0.5 * 60 * irisd);
  auto narrow = deform(filter, face(), {{29, -60}});
  EXPECT_LT(radius(narrow, pupil), r0);
  EXPECT_NEAR(radius(wide, iris), ri, 1e-5) << "the iris edge stays";
  auto huge = deform(filter, face(), {{29, 5000}});
  EXPECT_LT(radius(huge, pupil), ri) << "the pupil never outgrows the iris";
}

TEST(FapDeform, TongueRollCurlsTheSidesUp)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  auto out = deform(filter, face(), {{47, 30000}});
  const int tongue = modelAreaId(face(), "tongue");
  const P3 axis = featurePointPosition(face(), 602);
  const double half =
      0.5 * std::abs(featurePointPosition(face(), 603)[0] - featurePointPosition(face(), 604)[0]);
  int sides = 0;
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); ++i)
  {
    if (areaOf(face(), i) != tongue) continue;
    const P3 p0 = pointOf(face(), i), p = pointOf(out, i);
    if (std::abs(p0[0] - axis[0]) > 0.8 * half)
    {
      EXPECT_GT(p[1] - p0[1], 0.0) << "a border point rises";
      ++sides;
    }
    if (std::abs(p0[0] - axis[0]) < 1e-6)
    {
      EXPECT_NEAR(p[1], p0[1], 1e-6) << "the midline stays";
    }
  }
  EXPECT_GT(sides, 4);
}

// D8 (sfaeMpeg4Tables.cpp): tongue_roll is read in AU and its typical range ends at pi/2. At the
// top of the range the borders stand upright, curled by a right angle about the long axis and
// no further; the midline stays.
TEST(FapDeform, TongueRollAtTheTopOfItsRangeTurnsTheBordersUpright)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  const double top = sfae::fap(47).maxValue;
  auto out = deform(filter, face(), {{47, top}});
  const int tongue = modelAreaId(face(), "tongue");
  const P3 axis = featurePointPosition(face(), 602);
  const double half =
      0.5 * std::abs(featurePointPosition(face(), 603)[0] - featurePointPosition(face(), 604)[0]);
  double largest = 0;
  int upright = 0;
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); ++i)
  {
    if (areaOf(face(), i) != tongue) continue;
    const P3 p0 = pointOf(face(), i), p = pointOf(out, i);
    const double x0 = p0[0] - axis[0], y0 = p0[1] - axis[1];
    const double x = p[0] - axis[0], y = p[1] - axis[1];
    if (std::hypot(x0, y0) < 1e-3) continue;
    // The turn of the point about the long axis (z), positive for either side curling up.
    const double turn = std::abs(std::atan2(x0 * y - y0 * x, x0 * x + y0 * y));
    largest = std::max(largest, turn);
    upright += turn > 0.95 * sfae::kPi / 2;
    if (std::abs(x0) > 0.8 * half)
    {
      EXPECT_GE(x * x0, -1e-9) << "no border crosses the midline (point " << i << ")";
    }
  }
  EXPECT_NEAR(largest, sfae::kPi / 2, 0.02) << "the borders turn by the range's pi/2";
  EXPECT_GT(upright, 4);
}

TEST(FapDeform, SettersModifyOnlyOnChange)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  filter->SetFap(5, 100);
  const vtkMTimeType t = filter->GetMTime();
  filter->SetFap(5, 100);
  filter->SetViseme(1, 2, 30);
  const vtkMTimeType t2 = filter->GetMTime();
  EXPECT_GT(t2, t);
  filter->SetViseme(1, 2, 30);
  filter->SetExpression(1, 63, 0, 0);
  const vtkMTimeType t3 = filter->GetMTime();
  filter->SetExpression(1, 63, 0, 0);
  EXPECT_EQ(filter->GetMTime(), t3);
  sfae::FapFrame frame = filter->GetFrame();
  frame.frameNumber = 99; // not a change of the face
  filter->SetFrame(frame);
  EXPECT_EQ(filter->GetMTime(), t3);
  EXPECT_EQ(filter->GetFap(5), 100);
  filter->ResetFaps();
  EXPECT_GT(filter->GetMTime(), t3);
  EXPECT_EQ(filter->GetFap(5), 0);
}

TEST(FapDeform, InfluenceIsPrecomputedOnceAndExposed)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  deform(filter, face(), {{31, 100}});
  const vtkSFAEFapDeformFilter::Influence* inf = filter->GetInfluence(31);
  ASSERT_NE(inf, nullptr);
  EXPECT_EQ(inf->PointIds.size(), inf->Weights.size());
  EXPECT_GT(inf->PointIds.size(), 10u);
  const P3 fp = featurePointPosition(face(), 401);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(inf->Centre[c], fp[c], 1e-6);
  EXPECT_NEAR(*std::max_element(inf->Weights.begin(), inf->Weights.end()), 1.0, 0.05);
  for (size_t k = 0; k < inf->PointIds.size(); ++k)
  {
    P3 p = pointOf(face(), inf->PointIds[k]);
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double t =
          ((p[0] - inf->Centre[0]) * inf->Axes[a][0] + (p[1] - inf->Centre[1]) * inf->Axes[a][1] +
           (p[2] - inf->Centre[2]) * inf->Axes[a][2]) /
          inf->Radii[a];
      d2 += t * t;
    }
    ASSERT_LT(d2, 1.0) << "influenced points lie inside the ellipsoid";
  }
  EXPECT_EQ(filter->GetInfluence(3), nullptr) << "the jaw has no ellipsoid";
  // A new frame reuses the precomputation (same object), a new weight function rebuilds it.
  deform(filter, face(), {{31, -100}});
  EXPECT_EQ(filter->GetInfluence(31), inf);
  const float w0 = inf->Weights[inf->Weights.size() / 2];
  filter->SetWeightFunction(vtkSFAEFapDeformFilter::Wendland);
  filter->Update();
  const auto* rebuilt = filter->GetInfluence(31);
  ASSERT_NE(rebuilt, nullptr);
  EXPECT_NE(rebuilt->Weights[rebuilt->Weights.size() / 2], w0);
  auto jaw = filter->GetJawWeights();
  ASSERT_EQ(static_cast<vtkIdType>(jaw.size()), face()->GetNumberOfPoints());
}

// Every low-level FAP active at once, random values over 30% of the range, frame after frame:
// the geometry stays finite and every frame differs from the last. (The cost of such a frame is
// measured by the benchmarks, Deform/SFAE and Frame/SFAE, not here: a shared machine makes a
// timed test flaky.)
TEST(FapDeform, RandomFramesWithAllFapsActiveStayFinite)
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  filter->SetInputData(face());
  std::mt19937 rng(3);
  filter->Update();
  std::vector<float> previous;
  for (int frame = 0; frame < 20; ++frame)
  {
    for (const auto& f : sfae::fapTable())
      if (f.kind != sfae::FapKind::HighLevel)
        filter->SetFap(f.number,
                       std::uniform_real_distribution<double>(f.minValue, f.maxValue)(rng) * 0.3);
    filter->Update();
    vtkPoints* pts = filter->GetOutput()->GetPoints();
    ASSERT_EQ(pts->GetNumberOfPoints(), face()->GetNumberOfPoints());
    std::vector<float> now(3 * pts->GetNumberOfPoints());
    double moved = 0;
    for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
    {
      double p[3];
      pts->GetPoint(i, p);
      for (int a = 0; a < 3; ++a)
      {
        ASSERT_TRUE(std::isfinite(p[a])) << "frame " << frame << " point " << i;
        now[3 * i + a] = static_cast<float>(p[a]);
        if (!previous.empty())
          moved = std::max(moved, std::abs(double(now[3 * i + a]) - previous[3 * i + a]));
      }
    }
    if (!previous.empty()) EXPECT_GT(moved, 1e-3) << "frame " << frame << " equals the last";
    previous.swap(now);
  }
}

TEST(FapDeform, BadCalibrationNamesFileAndKey)
{
  const std::string dir = std::string(SFAE_BINARY_DIR) + "/test_fap_deform";
  std::system(("mkdir -p " + dir).c_str());
  const std::string file = dir + "/influence_bad.json";
  {
    std::ifstream in(sfae::dataFile("influence.json"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("\"brow_l\": 1");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 11, "\"brow_x\": 1");
    std::ofstream(file) << text;
  }
  vtkNew<vtkSFAEFapDeformFilter> filter;
  vtkNew<ErrorCatcher> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->SetCalibrationFile(file.c_str());
  filter->SetInputData(face());
  filter->Update();
  EXPECT_NE(errors->Messages.find("influence_bad.json"), std::string::npos) << errors->Messages;
  EXPECT_NE(errors->Messages.find("brow_x"), std::string::npos) << errors->Messages;

  const std::string broken = dir + "/rigid_broken.json";
  std::ofstream(broken) << "{\n  \"jaw\": {\n    \"open\": \"open_jaw\",,\n  }\n}\n";
  errors->Messages.clear();
  filter->SetCalibrationFile(nullptr);
  filter->SetRigidFile(broken.c_str());
  filter->Update();
  EXPECT_NE(errors->Messages.find("rigid_broken.json:3"), std::string::npos) << errors->Messages;

  const std::string missing = dir + "/rigid_missing.json";
  std::ofstream(missing) << "{\"jaw\": {}}";
  errors->Messages.clear();
  filter->SetRigidFile(missing.c_str());
  filter->Update();
  EXPECT_NE(errors->Messages.find("jaw.open"), std::string::npos) << errors->Messages;
}
