#include "sfaeRigModel.h"

#include "sfaeDiagnostics.h"
#include "sfaeRigJson.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace sfae
{
namespace
{
using V3 = std::array<double, 3>;
using M3 = std::array<V3, 3>; // rows

V3 sub(const V3& a, const V3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 add(const V3& a, const V3& b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
V3 scale(const V3& a, double s)
{
  return {a[0] * s, a[1] * s, a[2] * s};
}
double dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 cross(const V3& a, const V3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a)
{
  return std::sqrt(dot(a, a));
}
V3 mul(const M3& m, const V3& v)
{
  return {dot(m[0], v), dot(m[1], v), dot(m[2], v)};
}
M3 matmul(const M3& a, const M3& b)
{
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}
M3 rotX(double t)
{
  const double c = std::cos(t), s = std::sin(t);
  return M3{V3{1, 0, 0}, V3{0, c, -s}, V3{0, s, c}};
}
M3 rotY(double t)
{
  const double c = std::cos(t), s = std::sin(t);
  return M3{V3{c, 0, s}, V3{0, 1, 0}, V3{-s, 0, c}};
}
M3 rotZ(double t)
{
  const double c = std::cos(t), s = std::sin(t);
  return M3{V3{c, -s, 0}, V3{s, c, 0}, V3{0, 0, 1}};
}
// Rodrigues: rotation of v about the unit axis a by the angle whose cosine and sine are c, s.
V3 rotateAbout(const V3& v, const V3& a, double c, double s)
{
  const V3 axv = cross(a, v);
  const double adv = dot(a, v);
  return {v[0] * c + axv[0] * s + a[0] * adv * (1 - c),
          v[1] * c + axv[1] * s + a[1] * adv * (1 - c),
          v[2] * c + axv[2] * s + a[2] * adv * (1 - c)};
}
constexpr double kDegree = 3.14159265358979323846 / 180.0;

int indexOf(const std::vector<std::string>& names, const std::string& name)
{
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

// Averages the values of the non-pinned candidates with their mesh neighbours, `iterations`
// times; values of 0 are pinned so an area the table keeps still stays exactly still.
std::vector<double> smoothPinned(const std::vector<double>& raw, const std::vector<int>& candidates,
                                 const std::vector<int>& nbOffsets, const std::vector<int>& nb,
                                 int iterations)
{
  std::vector<double> cur = raw;
  std::vector<double> next(candidates.size());
  for (int it = 0; it < iterations; ++it)
  {
    for (size_t k = 0; k < candidates.size(); ++k)
    {
      const int c = candidates[k];
      if (raw[c] == 0)
      {
        next[k] = 0;
        continue;
      }
      double s = cur[c];
      int count = 1;
      for (int j = nbOffsets[c]; j < nbOffsets[c + 1]; ++j)
      {
        s += cur[nb[j]];
        ++count;
      }
      next[k] = s / count;
    }
    for (size_t k = 0; k < candidates.size(); ++k)
      cur[candidates[k]] = next[k];
  }
  return cur;
}
} // namespace

double RigModel::TeethMap::depthAt(double x, double y) const
{
  const double none = -std::numeric_limits<double>::infinity();
  if (nx == 0 || !std::isfinite(x) || !std::isfinite(y)) return none;
  const int i = static_cast<int>(std::floor((x - x0) / cell));
  const int j = static_cast<int>(std::floor((y - y0) / cell));
  double z = none;
  // The 3x3 block: conservative, so a lip vertex between two bins still sees the tooth.
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di)
    {
      const int ii = i + di, jj = j + dj;
      if (ii < 0 || jj < 0 || ii >= nx || jj >= ny) continue;
      z = std::max(z, static_cast<double>(zmax[jj * nx + ii]));
    }
  return z;
}

void RigModel::build(const RigModelInput& in, const InfluenceConfig& influence,
                     const RigConfig& rig, InfluenceWeight weightKind)
{
  *this = RigModel();
  const int n = static_cast<int>(in.points.size());
  NumPoints = n;
  if (!in.fapu.valid()) throw std::runtime_error("the model's FAPU are not all positive");
  Units = in.fapu;
  LidClearance = rig.lidClearance * rigjson::lengthUnit(rig.eyeLengthUnit, Units);
  PupilMin = rig.pupilMinFraction;
  PupilMax = rig.pupilMaxFraction;
  LipClearance = rig.lips.clearance * rigjson::lengthUnit(rig.lips.unit, Units);
  if (in.specificArea.size() != in.points.size() || in.part.size() != in.points.size() ||
      in.featurePoint.size() != in.points.size())
    throw std::runtime_error("the model's point arrays do not match its points");
  if (in.fpCodes.size() != in.fpPositions.size())
    throw std::runtime_error("FeaturePointCodes and FeaturePointPositions differ in length");

  // Samples: the mesh points, then the feature points that are no vertex.
  Neutral = in.points;
  std::vector<int> area = in.specificArea, part = in.part;
  std::vector<int> nearest(n);
  for (int i = 0; i < n; ++i)
    nearest[i] = i;
  std::unordered_map<int, int> fpVertex;
  for (int i = 0; i < n; ++i)
    if (in.featurePoint[i] >= 0 && !fpVertex.count(in.featurePoint[i]))
      fpVertex[in.featurePoint[i]] = i;
  FpSample.assign(in.fpCodes.size(), -1);
  for (size_t k = 0; k < in.fpCodes.size(); ++k)
  {
    auto it = fpVertex.find(in.fpCodes[k]);
    if (it != fpVertex.end())
    {
      FpSample[k] = it->second;
      continue;
    }
    const V3& p = in.fpPositions[k];
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
    {
      const double d = dot(sub(in.points[i], p), sub(in.points[i], p));
      if (d < bestD) bestD = d, best = i;
    }
    FpSample[k] = static_cast<int>(Neutral.size());
    Neutral.push_back(p);
    nearest.push_back(best);
    area.push_back(best >= 0 ? in.specificArea[best] : -1);
    part.push_back(best >= 0 ? in.part[best] : -1);
  }
  NumSamples = static_cast<int>(Neutral.size());
  auto fpSampleOf = [&](int code)
  {
    for (size_t k = 0; k < in.fpCodes.size(); ++k)
      if (in.fpCodes[k] == code) return FpSample[k];
    throw std::runtime_error("the model has no feature point " + featurePointName(code));
  };

  // Coincident points (duplicated seams) share one representative, so they move together.
  std::vector<int> rep(n);
  int numReps = 0;
  {
    std::map<std::array<long long, 3>, int> byPos;
    for (int i = 0; i < n; ++i)
    {
      std::array<long long, 3> key;
      for (int c = 0; c < 3; ++c)
        key[c] = std::llround(in.points[i][c] * 1e5);
      auto [it, fresh] = byPos.emplace(key, numReps);
      if (fresh) ++numReps;
      rep[i] = it->second;
    }
  }
  std::vector<int> nbOffsets(numReps + 1, 0), nb;
  {
    std::vector<std::vector<int>> adj(numReps);
    for (const auto& t : in.triangles)
      for (int e = 0; e < 3; ++e)
      {
        const int a = rep[t[e]], b = rep[t[(e + 1) % 3]];
        if (a == b) continue;
        adj[a].push_back(b);
        adj[b].push_back(a);
      }
    for (int r = 0; r < numReps; ++r)
    {
      auto& l = adj[r];
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
      nbOffsets[r + 1] = nbOffsets[r] + static_cast<int>(l.size());
      nb.insert(nb.end(), l.begin(), l.end());
    }
  }
  auto requireArea = [&](const std::string& name, const std::string& file, const std::string& key)
  {
    const int id = indexOf(in.areaNames, name);
    if (id < 0) rigjson::fail(file, key, "the model has no specific area '" + name + "'");
    return id;
  };

  // ---- eq. 3: one slot per FAP with an area of influence.
  std::vector<std::vector<std::pair<int, float>>> perSample(NumSamples);
  for (const auto& [fapNumber, spec] : influence.faps)
  {
    const FapInfo& info = fap(fapNumber);
    const std::string key = "faps." + std::string(info.name);
    const int fpS = fpSampleOf(info.featurePoint);
    RigInfluence inf;
    inf.fap = fapNumber;
    inf.centre = Neutral[fpS];
    const double unitLen = rigjson::lengthUnit(spec.radiiUnit, Units);
    for (int c = 0; c < 3; ++c)
      inf.radii[c] = spec.radii[c] * unitLen;
    const M3 rot =
        matmul(rotZ(spec.rotationDeg[2] * kDegree),
               matmul(rotY(spec.rotationDeg[1] * kDegree), rotX(spec.rotationDeg[0] * kDegree)));
    for (int a = 0; a < 3; ++a)
      inf.axes[a] = {rot[0][a], rot[1][a], rot[2][a]}; // column a = rotated axis a

    std::vector<double> areaW(in.areaNames.size(), spec.otherAreas);
    for (const auto& [name, w] : spec.areas)
      areaW[requireArea(name, influence.file, key + ".areas." + name)] = w;
    // The feature point's own area always has W'k = 1: the FP then moves by exactly v * FAPU.
    if (area[fpS] >= 0) areaW[area[fpS]] = 1.0;

    std::vector<double> raw(numReps, std::numeric_limits<double>::infinity());
    for (int i = 0; i < n; ++i)
    {
      const double a = area[i] >= 0 ? areaW[area[i]] : spec.otherAreas;
      raw[rep[i]] = std::min(raw[rep[i]], a);
    }
    std::vector<int> cand;
    std::vector<std::pair<int, double>> inside; // sample, d
    for (int s = 0; s < NumSamples; ++s)
    {
      const V3 q = sub(Neutral[s], inf.centre);
      double d2 = 0;
      for (int a = 0; a < 3; ++a)
      {
        const double t = dot(q, inf.axes[a]) / inf.radii[a];
        d2 += t * t;
      }
      if (d2 >= 1) continue;
      inside.emplace_back(s, std::sqrt(d2));
      if (s < n) cand.push_back(rep[s]);
    }
    std::sort(cand.begin(), cand.end());
    cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
    const std::vector<double> smooth =
        smoothPinned(raw, cand, nbOffsets, nb, influence.smoothingIterations);
    double normaliser = nearest[fpS] >= 0 ? smooth[rep[nearest[fpS]]] : 1.0;
    if (!(normaliser > 1e-9)) normaliser = 1.0;

    const int slot = static_cast<int>(EqFaps.size());
    for (const auto& [s, d] : inside)
    {
      const int r = nearest[s] >= 0 ? rep[nearest[s]] : -1;
      // Renormalising may lift a neighbour of the FP above its own weight; capping at the
      // larger of 1 and the area's table weight keeps the FP the peak of its area.
      const double a =
          r >= 0 ? std::min(smooth[r] / normaliser, std::max(1.0, raw[r])) : spec.otherAreas;
      const double w = s == fpS ? 1.0 : influenceWeight(weightKind, d) * a;
      if (!(w > 1e-7)) continue;
      perSample[s].emplace_back(slot, static_cast<float>(w));
      if (s < n)
      {
        inf.pointIds.push_back(s);
        inf.weights.push_back(static_cast<float>(w));
      }
    }
    EqFaps.push_back(fapNumber);
    EqDir.push_back(
        scale(V3{info.direction.x, info.direction.y, info.direction.z}, Units.unitSize(info.unit)));
    Influences.push_back(std::move(inf));
  }
  Offsets.assign(NumSamples + 1, 0);
  for (int s = 0; s < NumSamples; ++s)
    Offsets[s + 1] = Offsets[s] + static_cast<int>(perSample[s].size());
  Slot.resize(Offsets.back());
  Weight.resize(Offsets.back());
  for (int s = 0; s < NumSamples; ++s)
    for (size_t k = 0; k < perSample[s].size(); ++k)
    {
      Slot[Offsets[s] + k] = perSample[s][k].first;
      Weight[Offsets[s] + k] = perSample[s][k].second;
    }

  // ---- jaw
  {
    const RigJaw& jaw = rig.jaw;
    OpenFap = jaw.openFap;
    ThrustFap = jaw.thrustFap;
    ShiftFap = jaw.shiftFap;
    const int refS = fpSampleOf(jaw.referenceFp);
    JawReference = Neutral[refS];
    V3 h{0, 0, 0};
    for (int code : jaw.hingeFps)
      h = add(h, Neutral[fpSampleOf(code)]);
    h = scale(h, 1.0 / jaw.hingeFps.size());
    h[0] = 0; // the hinge axis crosses the midline
    Hinge = add(h, scale(jaw.hingeOffset, rigjson::lengthUnit(jaw.hingeOffsetUnit, Units)));
    HingeAxis = jaw.axis;

    struct AreaRule
    {
      double weight = 0;
      const RigJawArea* spec = nullptr;
    };
    std::vector<AreaRule> rules(in.areaNames.size());
    for (const auto& [name, a] : jaw.areas)
      rules[requireArea(name, rig.file, "jaw.areas." + name)] = {a.weight, &a};
    auto rawJaw = [&](const V3& p, int areaId)
    {
      if (areaId < 0 || !rules[areaId].spec) return 0.0;
      double w = rules[areaId].weight;
      for (const RigFade& f : rules[areaId].spec->fades)
      {
        const double u = rigjson::lengthUnit(f.unit, Units);
        const double base = Neutral[fpSampleOf(f.featurePoint)][f.axis];
        const double zero = base + f.zero * u, full = base + f.full * u;
        w *= smoothRamp((p[f.axis] - zero) / (full - zero));
      }
      return w;
    };
    std::vector<double> raw(numReps, std::numeric_limits<double>::infinity());
    for (int i = 0; i < n; ++i)
      raw[rep[i]] = std::min(raw[rep[i]], rawJaw(in.points[i], area[i]));
    std::vector<int> cand;
    for (int r = 0; r < numReps; ++r)
      if (raw[r] > 0) cand.push_back(r);
    const std::vector<double> smooth =
        smoothPinned(raw, cand, nbOffsets, nb, jaw.smoothingIterations);
    double normaliser = nearest[refS] >= 0 ? smooth[rep[nearest[refS]]] : 0.0;
    if (!(normaliser > 1e-9))
      rigjson::fail(rig.file, "jaw.areas",
                    "the reference point " + featurePointName(jaw.referenceFp) +
                        " lies in no area that follows the jaw");
    for (int s = 0; s < NumSamples; ++s)
    {
      const double w =
          s == refS ? 1.0 : std::min(1.0, std::max(0.0, smooth[rep[nearest[s]]] / normaliser));
      if (w > 1e-6)
      {
        JawSamples.push_back(s);
        JawWeight.push_back(static_cast<float>(w));
      }
    }
    std::vector<float> distinct = JawWeight;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    JawDistinct.assign(distinct.begin(), distinct.end());
    JawWeightIndex.resize(JawWeight.size());
    for (size_t k = 0; k < JawWeight.size(); ++k)
      JawWeightIndex[k] = static_cast<int>(
          std::lower_bound(distinct.begin(), distinct.end(), JawWeight[k]) - distinct.begin());
  }

  // ---- eyes
  if (in.eyeballCenters.size() >= 2 && in.eyeballRadius > 0)
  {
    for (size_t k = 0; k < rig.eyes.size(); ++k)
    {
      const RigEye& e = rig.eyes[k];
      const std::string key = "eyes.eyeballs[" + std::to_string(k) + "]";
      const int partId = indexOf(in.partNames, e.part);
      if (partId < 0)
        rigjson::fail(rig.file, key + ".part", "the model has no part '" + e.part + "'");
      const int pupilId = requireArea(e.pupilArea, rig.file, key + ".pupil_area");
      const int irisId = requireArea(e.irisArea, rig.file, key + ".iris_area");
      std::vector<int> lidIds;
      for (const auto& l : e.lidAreas)
        lidIds.push_back(requireArea(l, rig.file, key + ".lid_areas"));
      Eye eye;
      eye.centre = in.eyeballCenters[e.centreIndex];
      eye.radius = in.eyeballRadius;
      const V3 toPupil = sub(Neutral[fpSampleOf(e.pupilFp)], eye.centre);
      if (!(norm(toPupil) > 1e-9))
        throw std::runtime_error("pupil centre coincides with the eyeball centre");
      eye.axis = scale(toPupil, 1.0 / norm(toPupil));
      eye.yawFap = e.yawFap;
      eye.pitchFap = e.pitchFap;
      eye.thrustFap = e.thrustFap;
      eye.dilateFap = e.dilateFap;
      auto angleOf = [&](const V3& p)
      {
        const V3 u = sub(p, eye.centre);
        const double l = norm(u);
        return l > 0 ? std::acos(std::max(-1.0, std::min(1.0, dot(u, eye.axis) / l))) : 0.0;
      };
      for (int s = 0; s < NumSamples; ++s)
      {
        if (part[s] == partId)
        {
          eye.samples.push_back(s);
          if (area[s] == pupilId)
          {
            eye.pupil.push_back(s);
            if (s < n) eye.pupilAngle = std::max(eye.pupilAngle, angleOf(Neutral[s]));
          }
          else if (area[s] == irisId)
          {
            eye.iris.push_back(s);
            if (s < n) eye.irisAngle = std::max(eye.irisAngle, angleOf(Neutral[s]));
          }
        }
        if (s < n && std::find(lidIds.begin(), lidIds.end(), area[s]) != lidIds.end())
        {
          eye.lids.push_back(s);
          const double neutralGap = norm(sub(Neutral[s], eye.centre)) - eye.radius;
          eye.lidRadius.push_back(eye.radius + std::min(LidClearance, std::max(0.0, neutralGap)));
        }
      }
      Eyes.push_back(std::move(eye));
    }
  }

  // ---- lips against teeth
  auto buildTeeth = [&](TeethMap& map, const std::string& partName,
                        const std::vector<std::string>& lipAreas, const std::string& key)
  {
    const int partId = indexOf(in.partNames, partName);
    if (partId < 0) return; // a model without teeth has nothing to collide with
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int i = 0; i < n; ++i)
      if (part[i] == partId)
      {
        x0 = std::min(x0, in.points[i][0]), x1 = std::max(x1, in.points[i][0]);
        y0 = std::min(y0, in.points[i][1]), y1 = std::max(y1, in.points[i][1]);
      }
    if (x0 > x1) return;
    map.cell = rig.lips.cell * rigjson::lengthUnit(rig.lips.unit, Units);
    map.x0 = x0 - map.cell;
    map.y0 = y0 - map.cell;
    map.nx = static_cast<int>((x1 - map.x0) / map.cell) + 2;
    map.ny = static_cast<int>((y1 - map.y0) / map.cell) + 2;
    map.zmax.assign(static_cast<size_t>(map.nx) * map.ny, -std::numeric_limits<float>::infinity());
    for (int i = 0; i < n; ++i)
      if (part[i] == partId)
      {
        const int ci = static_cast<int>((in.points[i][0] - map.x0) / map.cell);
        const int cj = static_cast<int>((in.points[i][1] - map.y0) / map.cell);
        float& z = map.zmax[cj * map.nx + ci];
        z = std::max(z, static_cast<float>(in.points[i][2]));
      }
    std::vector<int> ids;
    for (const auto& a : lipAreas)
      ids.push_back(requireArea(a, rig.file, key));
    for (int i = 0; i < n; ++i)
      if (std::find(ids.begin(), ids.end(), area[i]) != ids.end() &&
          in.points[i][2] >= map.depthAt(in.points[i][0], in.points[i][1]))
      {
        map.lipSamples.push_back(i);
        const double neutralGap = Neutral[i][2] - map.depthAt(Neutral[i][0], Neutral[i][1]);
        map.lipGap.push_back(std::min(LipClearance, std::max(0.0, neutralGap)));
      }
  };
  buildTeeth(UpperTeeth, rig.lips.upperTeethPart, rig.lips.upperAreas, "lips.upper_areas");
  buildTeeth(LowerTeeth, rig.lips.lowerTeethPart, rig.lips.lowerAreas, "lips.lower_areas");

  // ---- tongue roll
  {
    const int tongueId = indexOf(in.areaNames, rig.tongue.area);
    TongueRollFap = rig.tongue.rollFap;
    if (tongueId >= 0)
    {
      for (int s = 0; s < NumSamples; ++s)
        if (area[s] == tongueId) TongueSamples.push_back(s);
      TongueAxisSample = fpSampleOf(rig.tongue.axisFp);
      TongueHalfWidth = 0.5 * std::abs(Neutral[fpSampleOf(rig.tongue.leftFp)][0] -
                                       Neutral[fpSampleOf(rig.tongue.rightFp)][0]);
    }
  }
}

double RigModel::jawAngleFor(double down) const
{
  // y of the reference point after a rotation t about the hinge: y0 + A(cos t - 1) + B sin t.
  const V3 r = sub(JawReference, Hinge);
  const V3 rPerp = sub(r, scale(HingeAxis, dot(r, HingeAxis)));
  const double A = rPerp[1];
  const double B = cross(HingeAxis, rPerp)[1];
  const double rho = std::hypot(A, B);
  if (!(rho > 1e-12) || down == 0) return 0.0;
  // A cos t + B sin t = A - down  <=>  rho cos(t - psi) = A - down. Of the two roots take the
  // one that is 0 for down = 0; past the lowest reachable point the angle saturates.
  const double c = std::max(-1.0, std::min(1.0, (A - down) / rho));
  const double psi = std::atan2(B, A);
  return psi >= 0 ? psi - std::acos(c) : psi + std::acos(c);
}

double RigModel::jawAngleOf(const FapVector& faps) const
{
  if (OpenFap == 0) return 0.0;
  const double open = faps[OpenFap - 1] * Units.unitSize(fap(OpenFap).unit);
  return std::isfinite(open) ? jawAngleFor(open) : 0.0;
}

void RigModel::deform(const FapVector& faps, float* points, float* displacement,
                      float* fpPositions) const
{
  const int S = NumSamples;
  Pos.resize(S);
  SlotVec.resize(EqFaps.size());
  std::vector<V3>& pos = Pos;
  const std::vector<V3>& slotVec = SlotVec;
  for (size_t k = 0; k < EqFaps.size(); ++k)
  {
    const double v = faps[EqFaps[k] - 1];
    SlotVec[k] = scale(EqDir[k], std::isfinite(v) ? v : 0.0);
  }

  // 1. eq. 3 gathered per sample: no write conflicts. The displacement output is final here.
  vtkSMPTools::For(0, S,
                   [&](int begin, int end)
                   {
                     for (int s = begin; s < end; ++s)
                     {
                       V3 d{0, 0, 0};
                       for (int k = Offsets[s]; k < Offsets[s + 1]; ++k)
                       {
                         const V3& v = slotVec[Slot[k]];
                         const double w = Weight[k];
                         d[0] += w * v[0];
                         d[1] += w * v[1];
                         d[2] += w * v[2];
                       }
                       if (s < NumPoints)
                         for (int c = 0; c < 3; ++c)
                           displacement[3 * s + c] = static_cast<float>(d[c]);
                       pos[s] = add(Neutral[s], d);
                     }
                   });

  // 2. tongue roll: the borders turn up about the long axis, the midline stays (a U).
  const double roll = faps[TongueRollFap - 1] * kAngleUnit;
  if (roll != 0 && std::isfinite(roll) && TongueHalfWidth > 0 && TongueAxisSample >= 0)
  {
    const V3 a = pos[TongueAxisSample];
    for (int s : TongueSamples)
    {
      V3& p = pos[s];
      const double dx = p[0] - a[0], dy = p[1] - a[1];
      const double phi = roll * std::max(-1.0, std::min(1.0, dx / TongueHalfWidth));
      const double c = std::cos(phi), sn = std::sin(phi);
      p[0] = a[0] + dx * c - dy * sn;
      p[1] = a[1] + dx * sn + dy * c;
    }
  }

  // 3. lips stay in front of their teeth (by the neutral gap, at most the clearance).
  for (const TeethMap* map : {&UpperTeeth, &LowerTeeth})
    for (size_t k = 0; k < map->lipSamples.size(); ++k)
    {
      V3& p = pos[map->lipSamples[k]];
      const double z = map->depthAt(p[0], p[1]);
      if (!std::isfinite(z)) continue;
      const double gap = map->lipGap[k];
      if (p[2] < z + gap) p[2] = z + gap;
    }

  // 4. eyes
  const double irisdUnit = Units.unitSize(FapUnit::IRISD);
  for (const Eye& e : Eyes)
  {
    const double dil = faps[e.dilateFap - 1] * irisdUnit; // change of the pupil diameter
    if (dil != 0 && std::isfinite(dil) && e.pupilAngle > 0 && e.irisAngle > e.pupilAngle)
    {
      const double rp = e.radius * std::sin(e.pupilAngle), ri = e.radius * std::sin(e.irisAngle);
      const double lo = std::min(PupilMin * ri, rp), hi = std::max(PupilMax * ri, rp);
      const double rp2 = std::max(lo, std::min(hi, rp + 0.5 * dil));
      const double ap2 = std::asin(std::min(1.0, rp2 / e.radius));
      auto moveTo = [&](V3& p, double scaleAngle(double a, double ap, double ap2, double ai))
      {
        const V3 u = sub(p, e.centre);
        const double l = norm(u);
        const double along = dot(u, e.axis);
        const V3 perp = sub(u, scale(e.axis, along));
        const double sLen = norm(perp);
        if (!(sLen > 1e-12) || !(l > 0)) return;
        const double a = std::atan2(sLen, along);
        const double a2 = scaleAngle(a, e.pupilAngle, ap2, e.irisAngle);
        const V3 dir = scale(perp, 1.0 / sLen);
        p = add(e.centre, add(scale(e.axis, l * std::cos(a2)), scale(dir, l * std::sin(a2))));
      };
      for (int s : e.pupil)
        moveTo(pos[s], [](double a, double ap, double ap2, double) { return a * ap2 / ap; });
      for (int s : e.iris)
        moveTo(pos[s],
               [](double a, double ap, double ap2, double ai)
               {
                 if (a >= ai) return a;
                 return ai - (ai - a) * (ai - ap2) / (ai - ap);
               });
    }
    const double yaw = faps[e.yawFap - 1] * kAngleUnit;
    const double pitch = faps[e.pitchFap - 1] * kAngleUnit;
    const FapInfo& thrustInfo = fap(e.thrustFap);
    const double thrust = faps[e.thrustFap - 1] * Units.unitSize(thrustInfo.unit);
    const V3 t = scale(V3{thrustInfo.direction.x, thrustInfo.direction.y, thrustInfo.direction.z},
                       std::isfinite(thrust) ? thrust : 0.0);
    if ((yaw != 0 || pitch != 0 || thrust != 0) && std::isfinite(yaw) && std::isfinite(pitch))
    {
      const M3 R = matmul(rotY(yaw), rotX(pitch));
      for (int s : e.samples)
        pos[s] = add(add(e.centre, t), mul(R, sub(pos[s], e.centre)));
    }
    // Lids slide over the eyeball: pushed forward (z only) out of the sphere.
    const V3 c = add(e.centre, t);
    for (size_t k = 0; k < e.lids.size(); ++k)
    {
      V3& p = pos[e.lids[k]];
      const double rs = e.lidRadius[k];
      const double dx = p[0] - c[0], dy = p[1] - c[1];
      const double h2 = dx * dx + dy * dy;
      if (h2 >= rs * rs || p[2] < c[2]) continue;
      const double zs = c[2] + std::sqrt(rs * rs - h2);
      if (p[2] < zs) p[2] = zs;
    }
  }

  // 5. jaw
  const double theta = jawAngleOf(faps);
  V3 jawT{0, 0, 0};
  for (int f : {ThrustFap, ShiftFap})
  {
    const FapInfo& info = fap(f);
    const double v = faps[f - 1] * Units.unitSize(info.unit);
    if (std::isfinite(v))
      jawT = add(jawT, scale(V3{info.direction.x, info.direction.y, info.direction.z}, v));
  }
  if (theta != 0 || jawT[0] != 0 || jawT[1] != 0 || jawT[2] != 0)
  {
    JawCosSin.resize(JawDistinct.size());
    for (size_t j = 0; j < JawDistinct.size(); ++j)
      JawCosSin[j] = {std::cos(JawDistinct[j] * theta), std::sin(JawDistinct[j] * theta)};
    const std::vector<std::array<double, 2>>& cosSin = JawCosSin;
    vtkSMPTools::For(0, static_cast<int>(JawSamples.size()),
                     [&](int begin, int end)
                     {
                       for (int k = begin; k < end; ++k)
                       {
                         const double w = JawWeight[k];
                         const auto& [c, sn] = cosSin[JawWeightIndex[k]];
                         V3& p = pos[JawSamples[k]];
                         p = add(add(Hinge, rotateAbout(sub(p, Hinge), HingeAxis, c, sn)),
                                 scale(jawT, w));
                       }
                     });
  }

  vtkSMPTools::For(0, NumPoints,
                   [&](int begin, int end)
                   {
                     for (int i = begin; i < end; ++i)
                       for (int c = 0; c < 3; ++c)
                         points[3 * i + c] = static_cast<float>(pos[i][c]);
                   });
  for (size_t k = 0; k < FpSample.size(); ++k)
    for (int c = 0; c < 3; ++c)
      fpPositions[3 * k + c] = static_cast<float>(pos[FpSample[k]][c]);
}

const RigInfluence* RigModel::influence(int fapNumber) const
{
  for (const RigInfluence& inf : Influences)
    if (inf.fap == fapNumber) return &inf;
  return nullptr;
}

std::vector<float> RigModel::jawWeights() const
{
  std::vector<float> w(NumPoints, 0.0f);
  for (size_t k = 0; k < JawSamples.size(); ++k)
    if (JawSamples[k] < NumPoints) w[JawSamples[k]] = JawWeight[k];
  return w;
}

} // namespace sfae
