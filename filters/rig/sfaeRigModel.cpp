#include "sfaeRigModel.h"
#include "sfaeRigModelSteps.h"

#include "sfaeDiagnostics.h"
#include "sfaeMath.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

namespace sfae
{
namespace
{
using namespace vec3;
using M3 = std::array<V3, 3>; // rows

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
constexpr double kDegree = kPi / 180.0;

int indexOf(const std::vector<std::string>& names, const std::string& name)
{
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

// The neighbours of every coincidence class over the edges of the triangles `keep` accepts, as
// offsets into a sorted, duplicate-free list (the smoothing's graph, the relaxation's graph).
void classGraph(const std::vector<std::array<int64_t, 3>>& triangles, const std::vector<int>& rep,
                int numReps, const std::function<bool(const std::array<int64_t, 3>&)>& keep,
                std::vector<int>& offsets, std::vector<int>& nb)
{
  std::vector<std::vector<int>> adj(numReps);
  for (const auto& t : triangles)
  {
    if (!keep(t)) continue;
    for (int e = 0; e < 3; ++e)
    {
      const int a = rep[t[e]], b = rep[t[(e + 1) % 3]];
      if (a != b) adj[a].push_back(b), adj[b].push_back(a);
    }
  }
  offsets.assign(numReps + 1, 0);
  nb.clear();
  for (int r = 0; r < numReps; ++r)
  {
    auto& l = adj[r];
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    offsets[r + 1] = offsets[r] + static_cast<int>(l.size());
    nb.insert(nb.end(), l.begin(), l.end());
  }
}

} // namespace

namespace rigmodel
{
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

void spillWeights(std::vector<double>& raw, const std::vector<int>& candidates,
                  const std::vector<int>& rep, const std::vector<int>& area,
                  const std::vector<char>& spillArea, double width,
                  const std::vector<int>& nbOffsets, const std::vector<int>& nb,
                  const std::vector<V3>& neutral, const Classes& classes)
{
  // A class may take spilled weight only when every labelled point of it lies in a spill area
  // (a class shared with an area the table pins at 0 stays pinned).
  std::vector<signed char> spillable(raw.size(), -1);
  for (size_t i = 0; i < rep.size(); ++i)
    if (area[i] >= 0)
    {
      signed char& c = spillable[rep[i]];
      const signed char ok = spillArea[area[i]] ? 1 : 0;
      c = c < 0 ? ok : static_cast<signed char>(c & ok);
    }
  std::vector<char> inCand(raw.size(), 0);
  for (int r : candidates)
    inCand[r] = 1;
  auto position = [&](int r) { return neutral[classes.point[classes.pointStart[r]]]; };
  // Dijkstra from the weighted classes into the spill areas: each spill class gets the weight
  // of the border class it is nearest to (along the surface), faded by a smoothstep of the
  // distance so the weight field stays continuous.
  std::vector<double> dist(raw.size(), std::numeric_limits<double>::infinity());
  std::vector<double> source(raw.size(), 0.0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int r : candidates)
    if (raw[r] > 0 && std::isfinite(raw[r]) && spillable[r] != 1)
    {
      dist[r] = 0;
      source[r] = raw[r];
      queue.push({0.0, r});
    }
  while (!queue.empty())
  {
    const auto [d, r] = queue.top();
    queue.pop();
    if (d > dist[r]) continue;
    for (int j = nbOffsets[r]; j < nbOffsets[r + 1]; ++j)
    {
      const int q = nb[j];
      if (!inCand[q] || spillable[q] != 1 || raw[q] != 0) continue;
      const double nd = d + norm(sub(position(q), position(r)));
      if (nd < width && nd < dist[q])
      {
        dist[q] = nd;
        source[q] = source[r];
        queue.push({nd, q});
      }
    }
  }
  for (int r : candidates)
    if (spillable[r] == 1 && raw[r] == 0 && dist[r] < width)
      raw[r] = source[r] * (1 - smoothstep(0.0, width, dist[r]));
}

double TeethMap::depthAt(double x, double y) const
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

Samples sampleFeaturePoints(const RigModelInput& in)
{
  const int n = static_cast<int>(in.points.size());
  Samples out;
  out.neutral = in.points;
  out.area = in.specificArea;
  out.part = in.part;
  out.nearest.resize(n);
  for (int i = 0; i < n; ++i)
    out.nearest[i] = i;
  std::unordered_map<int, int> fpVertex;
  for (int i = 0; i < n; ++i)
    if (in.featurePoint[i] >= 0 && !fpVertex.count(in.featurePoint[i]))
      fpVertex[in.featurePoint[i]] = i;
  out.fpSample.assign(in.fpCodes.size(), -1);
  for (size_t k = 0; k < in.fpCodes.size(); ++k)
  {
    auto it = fpVertex.find(in.fpCodes[k]);
    if (it != fpVertex.end())
    {
      out.fpSample[k] = it->second;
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
    out.fpSample[k] = static_cast<int>(out.neutral.size());
    out.neutral.push_back(p);
    out.nearest.push_back(best);
    out.area.push_back(best >= 0 ? in.specificArea[best] : -1);
    out.part.push_back(best >= 0 ? in.part[best] : -1);
  }
  return out;
}

int fpSampleOf(const RigModelInput& in, const std::vector<int>& fpSample, int code)
{
  for (size_t k = 0; k < in.fpCodes.size(); ++k)
    if (in.fpCodes[k] == code) return fpSample[k];
  throw std::runtime_error("the model has no feature point " + featurePointName(code));
}

Classes coincidenceClasses(const RigModelInput& in)
{
  const int n = static_cast<int>(in.points.size());
  Classes c;
  c.rep.resize(n);
  std::map<std::array<long long, 3>, int> byPos;
  for (int i = 0; i < n; ++i)
  {
    std::array<long long, 3> key;
    for (int k = 0; k < 3; ++k)
      key[k] = std::llround(in.points[i][k] * 1e5);
    auto [it, fresh] = byPos.emplace(key, c.count);
    if (fresh) ++c.count;
    c.rep[i] = it->second;
  }
  classGraph(
      in.triangles, c.rep, c.count, [](const std::array<int64_t, 3>&) { return true; }, c.nbOffsets,
      c.nb);
  c.pointStart.assign(c.count + 1, 0);
  for (int i = 0; i < n; ++i)
    ++c.pointStart[c.rep[i] + 1];
  for (int r = 0; r < c.count; ++r)
    c.pointStart[r + 1] += c.pointStart[r];
  c.point.assign(n, 0);
  std::vector<int> fill(c.pointStart.begin(), c.pointStart.end() - 1);
  for (int i = 0; i < n; ++i)
    c.point[fill[c.rep[i]]++] = i;
  return c;
}

SkinSurface skinSurface(const RigModelInput& in, const Classes& classes)
{
  const std::vector<int>& rep = classes.rep;
  const int numReps = classes.count;
  SkinSurface s;
  const int skin = indexOf(in.partNames, "skin");
  for (const auto& t : in.triangles)
  {
    if (skin < 0 || in.part[t[0]] != skin || in.part[t[1]] != skin || in.part[t[2]] != skin)
      continue;
    const std::array<int, 3> tri{static_cast<int>(t[0]), static_cast<int>(t[1]),
                                 static_cast<int>(t[2])};
    const V3 nrm =
        cross(sub(in.points[tri[1]], in.points[tri[0]]), sub(in.points[tri[2]], in.points[tri[0]]));
    const double l = norm(nrm);
    if (!(l > 1e-14)) continue; // degenerate at rest: no normal to keep
    s.triangles.push_back(tri);
    s.normal0.push_back(scale(nrm, 1.0 / l));
  }
  s.triStart.assign(numReps + 1, 0);
  for (const auto& tri : s.triangles)
    for (int c = 0; c < 3; ++c)
      ++s.triStart[rep[tri[c]] + 1];
  for (int r = 0; r < numReps; ++r)
    s.triStart[r + 1] += s.triStart[r];
  s.tri.assign(s.triStart.back(), 0);
  {
    std::vector<int> fill(s.triStart.begin(), s.triStart.end() - 1);
    for (size_t t = 0; t < s.triangles.size(); ++t)
      for (int c = 0; c < 3; ++c)
        s.tri[fill[rep[s.triangles[t][c]]]++] = static_cast<int>(t);
  }
  // The relaxation's graph: edges of skin triangles only, so skin never averages with the
  // teeth, the mouth cavity or the eyeballs it touches.
  classGraph(
      in.triangles, rep, numReps,
      [&](const std::array<int64_t, 3>& t) {
        return skin >= 0 && in.part[t[0]] == skin && in.part[t[1]] == skin && in.part[t[2]] == skin;
      },
      s.nbOffsets, s.nb);
  return s;
}

int requireArea(const RigModelInput& in, const std::string& name, const JsonLines& lines,
                const std::string& key)
{
  const int id = indexOf(in.areaNames, name);
  if (id < 0) lines.fail(key, "the model has no specific area '" + name + "'");
  return id;
}

RigInfluence ellipsoidOf(int fapNumber, const InfluenceSpec& spec, const V3& centre,
                         const Fapu& units)
{
  RigInfluence inf;
  inf.fap = fapNumber;
  inf.centre = centre;
  const double unitLen = units.unitLength(spec.radiiUnit);
  for (int c = 0; c < 3; ++c)
    inf.radii[c] = spec.radii[c] * unitLen;
  const M3 rot =
      matmul(rotZ(spec.rotationDeg[2] * kDegree),
             matmul(rotY(spec.rotationDeg[1] * kDegree), rotX(spec.rotationDeg[0] * kDegree)));
  for (int a = 0; a < 3; ++a)
    inf.axes[a] = {rot[0][a], rot[1][a], rot[2][a]}; // column a = rotated axis a
  return inf;
}

M3 toUnitFrame(const RigInfluence& inf)
{
  M3 toUnit{};
  for (int a = 0; a < 3; ++a)
    toUnit[a] = scale(inf.axes[a], 1.0 / inf.radii[a]);
  return toUnit;
}

std::vector<double> areaWeights(const RigModelInput& in, const InfluenceSpec& spec, int fpArea,
                                const JsonLines& lines, const std::string& key)
{
  std::vector<double> areaW(in.areaNames.size(), spec.otherAreas);
  for (const auto& [name, w] : spec.areas)
    areaW[requireArea(in, name, lines, key + ".areas." + name)] = w;
  // The feature point's own area always has W'k = 1: the FP then moves by exactly v * FAPU.
  if (fpArea >= 0) areaW[fpArea] = 1.0;
  return areaW;
}

std::vector<double> classWeights(const std::vector<int>& area, const Classes& classes, int n,
                                 const std::vector<double>& areaW, double otherAreas)
{
  // Points in no area (a loaded head's dropped lashes and shells lying on its lid margins) do
  // not hold the skin they touch still.
  const std::vector<int>& rep = classes.rep;
  std::vector<double> raw(classes.count, std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i)
    if (area[i] >= 0) raw[rep[i]] = std::min(raw[rep[i]], areaW[area[i]]);
  for (int i = 0; i < n; ++i)
    if (area[i] < 0 && !std::isfinite(raw[rep[i]])) raw[rep[i]] = otherAreas;
  return raw;
}

Reach reachOf(const RigInfluence& inf, const M3& toUnit, const FapInfo& info, const Fapu& units,
              const std::vector<V3>& neutral, int n, const std::vector<int>& rep)
{
  const V3 dirUnit =
      scale(V3{info.direction.x, info.direction.y, info.direction.z}, units.unitSize(info.unit));
  const double reach = std::max(std::abs(info.minValue), std::abs(info.maxValue));
  const V3 sweep = mul(toUnit, scale(dirUnit, reach));
  const double sweep2 = dot(sweep, sweep);
  Reach out;
  const int numSamples = static_cast<int>(neutral.size());
  for (int s = 0; s < numSamples; ++s)
  {
    const V3 q = mul(toUnit, sub(neutral[s], inf.centre));
    const double d2 = dot(q, q);
    double far2 = d2;
    if (d2 >= 1 && sweep2 > 0)
    {
      const double t = std::max(-1.0, std::min(1.0, dot(q, sweep) / sweep2));
      const V3 r = sub(q, scale(sweep, t));
      far2 = dot(r, r);
    }
    if (far2 >= 1) continue;
    out.inside.emplace_back(s, std::sqrt(d2));
    if (s < n) out.candidates.push_back(rep[s]);
  }
  std::sort(out.candidates.begin(), out.candidates.end());
  out.candidates.erase(std::unique(out.candidates.begin(), out.candidates.end()),
                       out.candidates.end());
  return out;
}

std::vector<int> pinnedClasses(const Reach& reach, const RigInfluence& inf, int fpS,
                               const std::vector<V3>& neutral, int n, const std::vector<int>& rep,
                               double pinFraction)
{
  const double pinRadius = pinFraction * std::min({inf.radii[0], inf.radii[1], inf.radii[2]});
  std::vector<int> pins;
  for (const auto& [ps, d] : reach.inside)
    if (ps < n && (ps == fpS || norm(sub(neutral[ps], inf.centre)) < pinRadius))
      pins.push_back(rep[ps]);
  std::sort(pins.begin(), pins.end());
  pins.erase(std::unique(pins.begin(), pins.end()), pins.end());
  return pins;
}

InfluenceSlot influenceSlot(const RigModelInput& in, const Samples& samples, const Classes& classes,
                            int fapNumber, const InfluenceSpec& spec,
                            const InfluenceConfig& influence, const RigConfig& rig,
                            const Fapu& units, InfluenceWeight weightKind)
{
  const int n = static_cast<int>(in.points.size());
  const std::vector<int>& rep = classes.rep;
  const std::vector<int>& nearest = samples.nearest;
  const FapInfo& info = fap(fapNumber);
  const std::string key = "faps." + std::string(info.name);
  const int fpS = fpSampleOf(in, samples.fpSample, info.featurePoint);
  InfluenceSlot slot;
  slot.fpSample = fpS;
  slot.influence = ellipsoidOf(fapNumber, spec, samples.neutral[fpS], units);
  RigInfluence& inf = slot.influence;
  const double unitLen = units.unitLength(spec.radiiUnit);
  const std::vector<double> areaW = areaWeights(in, spec, samples.area[fpS], influence.lines, key);
  // Coincident points share the smallest weight of their areas.
  std::vector<double> raw = classWeights(samples.area, classes, n, areaW, spec.otherAreas);
  slot.toUnit = toUnitFrame(inf);
  const Reach reach = reachOf(inf, slot.toUnit, info, units, samples.neutral, n, rep);
  const std::vector<int>& cand = reach.candidates;
  if (!spec.spillAreas.empty() && spec.spillWidth > 0)
  {
    std::vector<char> spillArea(in.areaNames.size(), 0);
    for (const std::string& name : spec.spillAreas)
    {
      const int id = requireArea(in, name, influence.lines, key + ".spill.areas");
      if (areaW[id] == 0) spillArea[id] = 1;
    }
    spillWeights(raw, cand, rep, samples.area, spillArea, spec.spillWidth * unitLen,
                 classes.nbOffsets, classes.nb, samples.neutral, classes);
  }
  const std::vector<double> smooth =
      smoothPinned(raw, cand, classes.nbOffsets, classes.nb, influence.smoothingIterations);
  double normaliser = nearest[fpS] >= 0 ? smooth[rep[nearest[fpS]]] : 1.0;
  if (!(normaliser > 1e-9)) normaliser = 1.0;

  for (const auto& [s, d] : reach.inside)
  {
    const int r = nearest[s] >= 0 ? rep[nearest[s]] : -1;
    // Renormalising may lift a neighbour of the FP above its own weight; capping at the
    // larger of 1 and the area's table weight keeps the FP the peak of its area.
    const double a =
        r >= 0 ? std::min(smooth[r] / normaliser, std::max(1.0, raw[r])) : spec.otherAreas;
    const double w =
        s == fpS ? 1.0 : blendedWeight(influenceWeight(weightKind, d), a, influence.fpAreaBlend);
    if (s != fpS && !(a > 1e-7)) continue;
    // The feature point's own entry has area factor -1: weight 1 whatever the flow does.
    slot.entries.push_back({s, static_cast<float>(w), s == fpS ? -1.0f : static_cast<float>(a)});
    if (s < n && w > 1e-7)
    {
      inf.pointIds.push_back(s);
      inf.weights.push_back(static_cast<float>(w));
    }
  }
  slot.pins = pinnedClasses(reach, inf, fpS, samples.neutral, n, rep, rig.relaxation.pinFraction);
  return slot;
}

std::vector<double> slotCoupling(const std::vector<int>& eqFaps, const std::vector<int>& eqFpSample,
                                 const std::vector<V3>& eqDir, const std::vector<int>& offsets,
                                 const std::vector<int>& slotOf, const std::vector<float>& weight,
                                 const InfluenceConfig& influence)
{
  // Only FAPs of one feature are solved together (influence.json "overlap_groups"): a small
  // puff must not hold its cheek point against the stretched lip corners' pull, which would
  // pull the cheek back hard.
  const size_t m = eqFaps.size();
  auto featureOf = [&](size_t slot)
  {
    const int group = fap(eqFaps[slot]).featurePoint / 100;
    for (size_t k = 0; k < influence.overlapGroups.size(); ++k)
      for (int g : influence.overlapGroups[k])
        if (g == group) return 100 + static_cast<int>(k); // merged groups
    return group;
  };
  const bool everyPair = influence.overlapGroups.empty();
  std::vector<double> coupling(m * m, 0.0);
  for (size_t f = 0; f < m; ++f)
  {
    const int fpS = eqFpSample[f];
    const double lenF = norm(eqDir[f]);
    for (int e = offsets[fpS]; e < offsets[fpS + 1]; ++e)
    {
      const size_t g = static_cast<size_t>(slotOf[e]);
      if (g != f && !everyPair && featureOf(g) != featureOf(f)) continue;
      coupling[f * m + g] = g == f ? 1.0 : weight[e] * dot(eqDir[g], eqDir[f]) / (lenF * lenF);
    }
  }
  return coupling;
}

V3 jawHinge(const RigModelInput& in, const Samples& samples, const RigJaw& jaw, const Fapu& units)
{
  V3 h{0, 0, 0};
  for (int code : jaw.hingeFps)
    h = add(h, samples.neutral[fpSampleOf(in, samples.fpSample, code)]);
  h = scale(h, 1.0 / jaw.hingeFps.size());
  h[0] = 0; // the hinge axis crosses the midline
  return add(h, scale(jaw.hingeOffset, units.unitLength(jaw.hingeOffsetUnit)));
}

JawRig jawRig(const RigModelInput& in, const Samples& samples, const Classes& classes,
              const RigConfig& rig, const Fapu& units)
{
  const RigJaw& jaw = rig.jaw;
  const int n = static_cast<int>(in.points.size());
  const int numSamples = static_cast<int>(samples.neutral.size());
  const std::vector<int>& rep = classes.rep;
  const std::vector<int>& nearest = samples.nearest;
  auto fpSample = [&](int code) { return fpSampleOf(in, samples.fpSample, code); };
  JawRig out;
  const int refS = fpSample(jaw.referenceFp);
  out.reference = samples.neutral[refS];
  out.referenceSample = refS;
  out.hinge = jawHinge(in, samples, jaw, units);

  struct AreaRule
  {
    double weight = 0;
    const RigJawArea* spec = nullptr;
  };
  std::vector<AreaRule> rules(in.areaNames.size());
  for (const auto& [name, a] : jaw.areas)
    rules[requireArea(in, name, rig.lines, "jaw.areas." + name)] = {a.weight, &a};
  auto rawJaw = [&](const V3& p, int areaId)
  {
    if (areaId < 0 || !rules[areaId].spec) return 0.0;
    double w = rules[areaId].weight;
    for (const RigFade& f : rules[areaId].spec->fades)
    {
      const double u = units.unitLength(f.unit);
      const double base = samples.neutral[fpSample(f.featurePoint)][f.axis];
      const double zero = base + f.zero * u, full = base + f.full * u;
      w *= smoothstep(zero, full, p[f.axis]);
    }
    return w;
  };
  std::vector<double> raw(classes.count, std::numeric_limits<double>::infinity());
  for (int i = 0; i < n; ++i)
    if (samples.area[i] >= 0)
      raw[rep[i]] = std::min(raw[rep[i]], rawJaw(in.points[i], samples.area[i]));
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(raw[rep[i]])) raw[rep[i]] = 0.0;
  std::vector<int> cand;
  for (int r = 0; r < classes.count; ++r)
    if (raw[r] > 0) cand.push_back(r);
  const std::vector<double> smooth =
      smoothPinned(raw, cand, classes.nbOffsets, classes.nb, jaw.smoothingIterations);
  double normaliser = nearest[refS] >= 0 ? smooth[rep[nearest[refS]]] : 0.0;
  // No jaw areas at all is a model without a jaw (the test lattice): the jaw moves nothing.
  const bool noJaw = jaw.areas.empty();
  if (!(normaliser > 1e-9) && !noJaw)
    rig.lines.fail("jaw.areas", "the reference point " + featurePointName(jaw.referenceFp) +
                                    " lies in no area that follows the jaw");
  for (int s = 0; s < numSamples && !noJaw; ++s)
  {
    const double w =
        s == refS ? 1.0 : std::min(1.0, std::max(0.0, smooth[rep[nearest[s]]] / normaliser));
    if (w > 1e-6)
    {
      out.samples.push_back(s);
      out.weight.push_back(static_cast<float>(w));
    }
  }
  return out;
}

std::pair<std::vector<double>, std::vector<int>> distinctWeights(const std::vector<float>& weights)
{
  // Many jaw samples share a weight (the rigid chin and teeth all have 1): a frame evaluates
  // cos and sin of w * theta once per distinct weight.
  std::vector<float> distinct = weights;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<int> index(weights.size());
  for (size_t k = 0; k < weights.size(); ++k)
    index[k] = static_cast<int>(std::lower_bound(distinct.begin(), distinct.end(), weights[k]) -
                                distinct.begin());
  return {std::vector<double>(distinct.begin(), distinct.end()), index};
}

std::vector<Eye> eyeRigs(const RigModelInput& in, const Samples& samples, const RigConfig& rig,
                         double lidClearance)
{
  std::vector<Eye> eyes;
  if (!(in.eyeballCenters.size() >= 2 && in.eyeballRadius > 0)) return eyes;
  const int n = static_cast<int>(in.points.size());
  const int numSamples = static_cast<int>(samples.neutral.size());
  const std::vector<V3>& Neutral = samples.neutral;
  for (size_t k = 0; k < rig.eyes.size(); ++k)
  {
    const RigEye& e = rig.eyes[k];
    const std::string key = "eyes.eyeballs[" + std::to_string(k) + "]";
    const int partId = indexOf(in.partNames, e.part);
    if (partId < 0) rig.lines.fail(key + ".part", "the model has no part '" + e.part + "'");
    const int pupilId = requireArea(in, e.pupilArea, rig.lines, key + ".pupil_area");
    const int irisId = requireArea(in, e.irisArea, rig.lines, key + ".iris_area");
    std::vector<int> lidIds;
    for (const auto& l : e.lidAreas)
      lidIds.push_back(requireArea(in, l, rig.lines, key + ".lid_areas"));
    Eye eye;
    eye.centre = in.eyeballCenters[e.centreIndex];
    eye.radius = in.eyeballRadius;
    const V3 toPupil = sub(Neutral[fpSampleOf(in, samples.fpSample, e.pupilFp)], eye.centre);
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
    for (int s = 0; s < numSamples; ++s)
    {
      if (samples.part[s] == partId)
      {
        eye.samples.push_back(s);
        if (samples.area[s] == pupilId)
        {
          eye.pupil.push_back(s);
          if (s < n) eye.pupilAngle = std::max(eye.pupilAngle, angleOf(Neutral[s]));
        }
        else if (samples.area[s] == irisId)
        {
          eye.iris.push_back(s);
          if (s < n) eye.irisAngle = std::max(eye.irisAngle, angleOf(Neutral[s]));
        }
      }
      if (s < n && std::find(lidIds.begin(), lidIds.end(), samples.area[s]) != lidIds.end())
      {
        eye.lids.push_back(s);
        // A lid keeps the clearance, or its own neutral distance when that is smaller: a
        // loaded head's lids may lie inside the fitted sphere at rest, and pushing them out
        // would move them with every FAP at zero (neutral in, neutral out).
        const double neutralGap = norm(sub(Neutral[s], eye.centre)) - eye.radius;
        eye.lidRadius.push_back(std::max(0.0, eye.radius + std::min(lidClearance, neutralGap)));
      }
    }
    eyes.push_back(std::move(eye));
  }
  return eyes;
}

TeethMap teethMap(const RigModelInput& in, const Samples& samples, const RigConfig& rig,
                  const std::string& partName, const std::vector<std::string>& lipAreas,
                  const std::string& key, const Fapu& units, double lipClearance)
{
  TeethMap map;
  const int n = static_cast<int>(in.points.size());
  const std::vector<int>& part = samples.part;
  const int partId = indexOf(in.partNames, partName);
  if (partId < 0) return map; // a model without teeth has nothing to collide with
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (int i = 0; i < n; ++i)
    if (part[i] == partId)
    {
      x0 = std::min(x0, in.points[i][0]), x1 = std::max(x1, in.points[i][0]);
      y0 = std::min(y0, in.points[i][1]), y1 = std::max(y1, in.points[i][1]);
    }
  if (x0 > x1) return map;
  map.cell = rig.lips.cell * units.unitLength(rig.lips.unit);
  map.x0 = x0 - map.cell;
  map.y0 = y0 - map.cell;
  map.nx = static_cast<int>((x1 - map.x0) / map.cell) + 2;
  map.ny = static_cast<int>((y1 - map.y0) / map.cell) + 2;
  map.zmax.assign(static_cast<size_t>(map.nx) * map.ny, -std::numeric_limits<float>::infinity());
  auto raise = [&](double x, double y, double zNew)
  {
    const int ci = static_cast<int>((x - map.x0) / map.cell);
    const int cj = static_cast<int>((y - map.y0) / map.cell);
    if (ci < 0 || cj < 0 || ci >= map.nx || cj >= map.ny) return;
    float& z = map.zmax[cj * map.nx + ci];
    z = std::max(z, static_cast<float>(zNew));
  };
  for (int i = 0; i < n; ++i)
    if (part[i] == partId) raise(in.points[i][0], in.points[i][1], in.points[i][2]);
  // The teeth's triangles too, at the cell centres they cover: a tooth whose triangles are
  // larger than a cell leaves no cell under its face empty (a lip there would not be held).
  for (const auto& t : in.triangles)
  {
    if (part[t[0]] != partId || part[t[1]] != partId || part[t[2]] != partId) continue;
    const V3& a = in.points[t[0]];
    const V3& b = in.points[t[1]];
    const V3& c = in.points[t[2]];
    const double d = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1]);
    if (std::abs(d) < 1e-14) continue;
    const int i0 = static_cast<int>((std::min({a[0], b[0], c[0]}) - map.x0) / map.cell);
    const int i1 = static_cast<int>((std::max({a[0], b[0], c[0]}) - map.x0) / map.cell);
    const int j0 = static_cast<int>((std::min({a[1], b[1], c[1]}) - map.y0) / map.cell);
    const int j1 = static_cast<int>((std::max({a[1], b[1], c[1]}) - map.y0) / map.cell);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
      {
        const double x = map.x0 + (i + 0.5) * map.cell, y = map.y0 + (j + 0.5) * map.cell;
        const double l0 = ((b[1] - c[1]) * (x - c[0]) + (c[0] - b[0]) * (y - c[1])) / d;
        const double l1 = ((c[1] - a[1]) * (x - c[0]) + (a[0] - c[0]) * (y - c[1])) / d;
        const double l2 = 1 - l0 - l1;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        raise(x, y, l0 * a[2] + l1 * b[2] + l2 * c[2]);
      }
  }
  std::vector<int> ids;
  for (const auto& a : lipAreas)
    ids.push_back(requireArea(in, a, rig.lines, key));
  // A lip vertex keeps at least its neutral depth relative to the teeth (at most the clearance
  // in front of them). The map is conservative (the largest z of a 3 x 3 block of cells), so a
  // lip vertex just in front of the teeth may read a little behind them: those within three
  // cells are kept at that (negative) offset, so the teeth moving forward push them too, and at
  // rest nothing moves.
  const double behind = 3 * map.cell;
  for (int i = 0; i < n; ++i)
  {
    if (std::find(ids.begin(), ids.end(), samples.area[i]) == ids.end()) continue;
    const double z = map.depthAt(in.points[i][0], in.points[i][1]);
    if (!std::isfinite(z) || in.points[i][2] < z - behind) continue;
    map.lipSamples.push_back(i);
    map.lipGap.push_back(std::min(lipClearance, samples.neutral[i][2] - z));
  }
  return map;
}

std::vector<char> lipClasses(const RigModelInput& in, const Samples& samples,
                             const Classes& classes, const RigConfig& rig)
{
  // A lip the frame does not move is not dragged by the other when folds are untangled.
  const int n = static_cast<int>(in.points.size());
  std::vector<char> isLip(classes.count, 0);
  for (const auto* names : {&rig.lips.upperAreas, &rig.lips.lowerAreas})
    for (const std::string& a : *names)
      if (const int id = indexOf(in.areaNames, a); id >= 0)
        for (int i = 0; i < n; ++i)
          if (samples.area[i] == id) isLip[classes.rep[i]] = 1;
  return isLip;
}

std::vector<LipPair> lipContactPairs(const RigModelInput& in, const Samples& samples,
                                     const RigConfig& rig, const Fapu& units)
{
  // The room each pair has at rest (lips in contact: about 0).
  std::vector<LipPair> pairs;
  for (const auto& [top, bottom] : rig.lips.contactPairs)
  {
    const double gap =
        samples.neutral[fpSampleOf(in, samples.fpSample, fap(top).featurePoint)][1] -
        samples.neutral[fpSampleOf(in, samples.fpSample, fap(bottom).featurePoint)][1];
    pairs.push_back({top, bottom, std::max(0.0, gap) / units.unitSize(fap(top).unit)});
  }
  return pairs;
}

TongueRig tongueRig(const RigModelInput& in, const Samples& samples, const RigConfig& rig)
{
  TongueRig t;
  const int tongueId = indexOf(in.areaNames, rig.tongue.area);
  if (tongueId < 0) return t;
  for (int s = 0; s < static_cast<int>(samples.neutral.size()); ++s)
    if (samples.area[s] == tongueId) t.samples.push_back(s);
  t.axisSample = fpSampleOf(in, samples.fpSample, rig.tongue.axisFp);
  t.halfWidth =
      0.5 * std::abs(samples.neutral[fpSampleOf(in, samples.fpSample, rig.tongue.leftFp)][0] -
                     samples.neutral[fpSampleOf(in, samples.fpSample, rig.tongue.rightFp)][0]);
  return t;
}
} // namespace rigmodel

void RigModel::build(const RigModelInput& in, const InfluenceConfig& influence,
                     const RigConfig& rig, InfluenceWeight weightKind)
{
  using namespace rigmodel;
  *this = RigModel();
  const int n = static_cast<int>(in.points.size());
  NumPoints = n;
  if (!in.fapu.valid()) throw std::runtime_error("the model's FAPU are not all positive");
  Units = in.fapu;
  LidClearance = rig.lidClearance * Units.unitLength(rig.eyeLengthUnit);
  PupilMin = rig.pupilMinFraction;
  PupilMax = rig.pupilMaxFraction;
  LipClearance = rig.lips.clearance * Units.unitLength(rig.lips.unit);
  if (in.specificArea.size() != in.points.size() || in.part.size() != in.points.size() ||
      in.featurePoint.size() != in.points.size())
    throw std::runtime_error("the model's point arrays do not match its points");
  if (in.fpCodes.size() != in.fpPositions.size())
    throw std::runtime_error("FeaturePointCodes and FeaturePointPositions differ in length");

  // The samples and the classes of coincident points; the skin's triangles for the relaxation
  // of folds (step 7 of a frame).
  const Samples samples = sampleFeaturePoints(in);
  Neutral = samples.neutral;
  FpSample = samples.fpSample;
  NumSamples = static_cast<int>(Neutral.size());
  const Classes classes = coincidenceClasses(in);
  RepCount = classes.count;
  RepOf = classes.rep;
  RepPointStart = classes.pointStart;
  RepPoint = classes.point;
  Relax = rig.relaxation.enabled ? rig.relaxation : RigRelaxation{};
  if (!rig.relaxation.enabled) Relax.maxIterations = 0;
  SkinSurface skin = skinSurface(in, classes);
  SkinTriangles = std::move(skin.triangles);
  SkinNormal0 = std::move(skin.normal0);
  RepTriStart = std::move(skin.triStart);
  RepTri = std::move(skin.tri);
  RepNbOffsets = std::move(skin.nbOffsets);
  RepNb = std::move(skin.nb);

  // eq. 3: one slot per FAP with an area of influence, then per sample its slots' entries.
  WeightKind = weightKind;
  SlotOfFap.fill(-1);
  FpAreaBlend = influence.fpAreaBlend;
  for (auto& l : Limit)
    l = {0.0, 0.0};
  for (const auto& [fapNumber, l] : influence.limits)
    Limit[fapNumber - 1] = l;
  LimitKnee = influence.limitKnee;
  CoupledLimits = influence.coupledLimits;
  FlowStep = influence.flowStep;
  FlowMaxSteps = influence.flowMaxSteps;
  struct Entry
  {
    int slot;
    float weight, area;
  };
  std::vector<std::vector<Entry>> perSample(NumSamples);
  for (const auto& [fapNumber, spec] : influence.faps)
  {
    InfluenceSlot s =
        influenceSlot(in, samples, classes, fapNumber, spec, influence, rig, Units, weightKind);
    const int slot = static_cast<int>(EqFaps.size());
    for (const InfluenceSlot::Entry& e : s.entries)
      perSample[e.sample].push_back({slot, e.weight, e.area});
    const FapInfo& info = fap(fapNumber);
    EqCentre.push_back(s.influence.centre);
    EqFpSample.push_back(s.fpSample);
    if (EqPinStart.empty()) EqPinStart.push_back(0);
    EqPin.insert(EqPin.end(), s.pins.begin(), s.pins.end());
    EqPinStart.push_back(static_cast<int>(EqPin.size()));
    EqToUnit.push_back(s.toUnit);
    const auto& radii = s.influence.radii;
    EqMinRadius.push_back(std::min({radii[0], radii[1], radii[2]}));
    SlotOfFap[fapNumber - 1] = slot;
    EqFaps.push_back(fapNumber);
    EqDir.push_back(
        scale(V3{info.direction.x, info.direction.y, info.direction.z}, Units.unitSize(info.unit)));
    EqNeutralRelative.push_back(rig.jaw.neutralRelative[fapNumber - 1] ? 1 : 0);
    Influences.push_back(std::move(s.influence));
  }
  Offsets.assign(NumSamples + 1, 0);
  for (int s = 0; s < NumSamples; ++s)
    Offsets[s + 1] = Offsets[s] + static_cast<int>(perSample[s].size());
  Slot.resize(Offsets.back());
  Weight.resize(Offsets.back());
  AreaFactor.resize(Offsets.back());
  for (int s = 0; s < NumSamples; ++s)
    for (size_t k = 0; k < perSample[s].size(); ++k)
    {
      Slot[Offsets[s] + k] = perSample[s][k].slot;
      Weight[Offsets[s] + k] = perSample[s][k].weight;
      AreaFactor[Offsets[s] + k] = perSample[s][k].area;
    }
  Coupling = slotCoupling(EqFaps, EqFpSample, EqDir, Offsets, Slot, Weight, influence);

  // The jaw, the eyes, the lips against the teeth, the tongue.
  OpenFap = rig.jaw.openFap;
  ThrustFap = rig.jaw.thrustFap;
  ShiftFap = rig.jaw.shiftFap;
  const JawRig jaw = jawRig(in, samples, classes, rig, Units);
  JawReference = jaw.reference;
  JawReferenceSample = jaw.referenceSample;
  Hinge = jaw.hinge;
  HingeAxis = rig.jaw.axis;
  JawSamples = jaw.samples;
  JawWeight = jaw.weight;
  SampleJawWeight.assign(NumSamples, 0.0f);
  for (size_t k = 0; k < JawSamples.size(); ++k)
    SampleJawWeight[JawSamples[k]] = JawWeight[k];
  std::tie(JawDistinct, JawWeightIndex) = distinctWeights(JawWeight);
  Eyes = eyeRigs(in, samples, rig, LidClearance);
  UpperTeeth = teethMap(in, samples, rig, rig.lips.upperTeethPart, rig.lips.upperAreas,
                        "lips.upper_areas", Units, LipClearance);
  LowerTeeth = teethMap(in, samples, rig, rig.lips.lowerTeethPart, rig.lips.lowerAreas,
                        "lips.lower_areas", Units, LipClearance);
  RepIsLip = lipClasses(in, samples, classes, rig);
  LipContactPairs = lipContactPairs(in, samples, rig, Units);
  TongueRollFap = rig.tongue.rollFap;
  const TongueRig tongue = tongueRig(in, samples, rig);
  TongueSamples = tongue.samples;
  TongueAxisSample = tongue.axisSample;
  TongueHalfWidth = tongue.halfWidth;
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

double RigModel::softLimit(double v, double lo, double hi, double knee)
{
  const double limit = v > 0 ? hi : lo;
  if (!(std::abs(limit) > 0) || !std::isfinite(limit) || !std::isfinite(v)) return v;
  const double u = v / limit; // > 0
  if (u <= knee) return v;
  // Slope 1 at the knee, towards the limit beyond it.
  return limit * (knee + (1 - knee) * std::tanh((u - knee) / (1 - knee)));
}

double RigModel::linearRange(int fapNumber, int sign) const
{
  double range = std::numeric_limits<double>::infinity();
  const auto& l = Limit[fapNumber - 1];
  const double limit = std::abs(sign > 0 ? l[1] : l[0]);
  if ((l[0] != 0 || l[1] != 0) && ApplyLimits) range = LimitKnee * limit;
  const int slot = SlotOfFap[fapNumber - 1];
  if (slot >= 0 && FlowStep > 0)
    range = std::min(range, 0.999 * FlowStep * EqMinRadius[slot] / norm(EqDir[slot]));
  return range;
}

void RigModel::applyLimits(FapVector& faps) const
{
  if (!ApplyLimits) return;
  // A coupled limit narrows with the other FAP's limited value; the saturation of the narrowed
  // FAP still starts from its value as sent, so it stays continuous and monotonic in both.
  auto limit = Limit;
  for (const auto& c : CoupledLimits)
  {
    const auto& byLimit = Limit[c.by - 1];
    const double coupled = c.at(softLimit(faps[c.by - 1], byLimit[0], byLimit[1], LimitKnee));
    auto& l = limit[c.fap - 1];
    l[c.side] = c.side == 0 ? std::max(l[0], coupled) : std::min(l[1], coupled);
  }
  for (int i = 0; i < kNumFaps; ++i)
    if (limit[i][0] != 0 || limit[i][1] != 0)
      faps[i] = softLimit(faps[i], limit[i][0], limit[i][1], LimitKnee);
}

FapVector RigModel::withLipContact(const FapVector& in, std::vector<double>* amplitudes) const
{
  return lipContact(in, amplitudes, {});
}

FapVector RigModel::lipContact(const FapVector& in, std::vector<double>* amplitudes,
                               const std::vector<double>& slack) const
{
  FapVector faps = in;
  // The contact rule works on where the lip feature points go, which the neighbouring lip
  // FAPs move too (an outer-lip FAP lowers the inner lip): the predicted motion of each pair's
  // points through the overlap coupling. A pair whose points would cross is then sent with
  // the adjusted values, and the overlap solve makes them exact.
  std::vector<double> amp;
  auto predicted = [&](int fapNumber)
  {
    const int slot = SlotOfFap[fapNumber - 1];
    if (slot < 0) return faps[fapNumber - 1];
    const size_t m = EqFaps.size();
    double sum = 0;
    for (size_t g = 0; g < m; ++g)
      sum += Coupling[slot * m + g] * amp[g];
    return sum;
  };
  auto done = [&](const FapVector& out)
  {
    if (amplitudes) *amplitudes = overlapAmplitudes(out);
    return out;
  };
  if (!LipContact || LipContactPairs.empty()) return done(faps);
  amp = overlapAmplitudes(faps);
  // Of the pairs whose points would pass each other, the smallest share of the pressing that
  // leaves them just touching.
  double keep = 1;
  bool adjusted = false;
  for (size_t i = 0; i < LipContactPairs.size(); ++i)
  {
    const LipPair& pair = LipContactPairs[i];
    const double room = pair.room - (i < slack.size() ? slack[i] : 0.0);
    double& t = faps[pair.top - 1];
    double& b = faps[pair.bottom - 1];
    const double sum = predicted(pair.top) + predicted(pair.bottom);
    if (std::isfinite(t) && std::isfinite(b) && sum > room)
    {
      t = predicted(pair.top);
      b = predicted(pair.bottom);
      keep = std::min(keep, std::max(0.0, room) / sum);
      adjusted = true;
    }
    if (!std::isfinite(t) || !std::isfinite(b) || t + b <= room) continue;
    // t moves the upper lip down, b the lower lip up: t + b beyond the room between them at
    // rest would pass one through the other. A lip that moves alone pushes the other ahead of
    // it (its own FP stays exact); two that press together meet halfway.
    if (t > 0.5 * room && b > 0.5 * room)
    {
      const double meet = 0.5 * (t - b);
      t = meet + 0.5 * room;
      b = -meet + 0.5 * room;
    }
    else if (t > b)
      b = room - t;
    else
      t = room - b;
  }
  if (!adjusted) return done(faps);
  bool solved = true;
  std::vector<double> solvedAmp = overlapAmplitudes(faps, &solved);
  if (solved)
  {
    if (amplitudes) *amplitudes = std::move(solvedAmp);
    return faps;
  }
  // The values that make the pairs meet need amplitudes so far apart that the overlap solve
  // keeps the plain sum (the outer lips pressed: their fields carry the inner lips 0.8 of the
  // way, and holding those apart would swing the thin lip between them). The lips then meet
  // the other way: every FAP that presses the lips together is scaled back, as sent, until no
  // pair's points pass each other.
  faps = in;
  for (const LipPair& pair : LipContactPairs)
    for (int n : {pair.top, pair.bottom})
      if (faps[n - 1] > 0) faps[n - 1] *= keep;
  return done(faps);
}

std::vector<double> RigModel::overlapAmplitudes(const FapVector& faps, bool* solved) const
{
  if (solved) *solved = true;
  const int m = static_cast<int>(EqFaps.size());
  std::vector<double> c(m, 0.0);
  std::vector<int> active;
  for (int k = 0; k < m; ++k)
  {
    const double v = faps[EqFaps[k] - 1];
    if (v != 0 && std::isfinite(v))
    {
      c[k] = v;
      active.push_back(k);
    }
  }
  // Areas of influence overlap (inner and outer lip, the three points of a brow): summed as
  // they are, three lower-lip FAPs at -870 would move 2.3 by far more than -870 x MNS. The sent
  // FAPs' amplitudes solve  sum_g Coupling[f][g] c_g = v_f  over the sent FAPs, so every sent
  // feature point moves by exactly its own value; a FAP sent alone keeps c = v (eq. 3 itself).
  const int k = static_cast<int>(active.size());
  if (k < 2) return c;
  bool coupled = false;
  std::vector<double> a(static_cast<size_t>(k) * k), b(k);
  for (int i = 0; i < k; ++i)
  {
    b[i] = c[active[i]];
    for (int j = 0; j < k; ++j)
    {
      a[i * k + j] = Coupling[static_cast<size_t>(active[i]) * m + active[j]];
      if (i != j && a[i * k + j] != 0) coupled = true;
    }
  }
  if (!coupled) return c;
  // Gaussian elimination with partial pivoting (k is a handful of FAPs).
  std::vector<double> x = b;
  bool ok = true;
  for (int col = 0; col < k && ok; ++col)
  {
    int piv = col;
    for (int r = col + 1; r < k; ++r)
      if (std::abs(a[r * k + col]) > std::abs(a[piv * k + col])) piv = r;
    if (!(std::abs(a[piv * k + col]) > 0.05))
    {
      ok = false;
      break;
    }
    if (piv != col)
    {
      for (int j = 0; j < k; ++j)
        std::swap(a[col * k + j], a[piv * k + j]);
      std::swap(x[col], x[piv]);
    }
    for (int r = col + 1; r < k; ++r)
    {
      const double f = a[r * k + col] / a[col * k + col];
      if (f == 0) continue;
      for (int j = col; j < k; ++j)
        a[r * k + j] -= f * a[col * k + j];
      x[r] -= f * x[col];
    }
  }
  double largest = 0;
  for (double v : b)
    largest = std::max(largest, std::abs(v));
  if (ok)
    for (int r = k - 1; r >= 0; --r)
    {
      double sum = x[r];
      for (int j = r + 1; j < k; ++j)
        sum -= a[r * k + j] * x[j];
      x[r] = sum / a[r * k + r];
      // An ill-conditioned set (two feature points almost on top of each other with different
      // values) would swing the skin between them: keep the plain sum then.
      if (!std::isfinite(x[r]) || std::abs(x[r]) > 2 * largest) ok = false;
    }
  if (!ok)
  {
    if (solved) *solved = false;
    return c;
  }
  for (int i = 0; i < k; ++i)
    c[active[i]] = x[i];
  return c;
}

namespace rigmodel
{
void rollTongue(std::vector<V3>& pos, const std::vector<int>& samples, int axisSample,
                double halfWidth, double roll)
{
  const V3 a = pos[axisSample];
  for (int s : samples)
  {
    V3& p = pos[s];
    const double dx = p[0] - a[0], dy = p[1] - a[1];
    const double phi = roll * std::max(-1.0, std::min(1.0, dx / halfWidth));
    const double c = std::cos(phi), sn = std::sin(phi);
    p[0] = a[0] + dx * c - dy * sn;
    p[1] = a[1] + dx * sn + dy * c;
  }
}

void upperLipContact(const TeethMap& teeth, std::vector<V3>& pos)
{
  for (size_t k = 0; k < teeth.lipSamples.size(); ++k)
  {
    V3& p = pos[teeth.lipSamples[k]];
    const double z = teeth.depthAt(p[0], p[1]);
    if (!std::isfinite(z)) continue;
    const double gap = teeth.lipGap[k];
    if (p[2] < z + gap) p[2] = z + gap;
  }
}

void dilatePupil(const Eye& e, double dil, double pupilMin, double pupilMax, std::vector<V3>& pos)
{
  const double rp = e.radius * std::sin(e.pupilAngle), ri = e.radius * std::sin(e.irisAngle);
  const double lo = std::min(pupilMin * ri, rp), hi = std::max(pupilMax * ri, rp);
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

V3 turnEye(const Eye& e, const FapVector& faps, const Fapu& units, std::vector<V3>& pos)
{
  const double yaw = faps[e.yawFap - 1] * kAngleUnit;
  const double pitch = faps[e.pitchFap - 1] * kAngleUnit;
  const FapInfo& thrustInfo = fap(e.thrustFap);
  const double thrust = faps[e.thrustFap - 1] * units.unitSize(thrustInfo.unit);
  const V3 t = scale(V3{thrustInfo.direction.x, thrustInfo.direction.y, thrustInfo.direction.z},
                     std::isfinite(thrust) ? thrust : 0.0);
  if ((yaw != 0 || pitch != 0 || thrust != 0) && std::isfinite(yaw) && std::isfinite(pitch))
  {
    const M3 R = matmul(rotY(yaw), rotX(pitch));
    for (int s : e.samples)
      pos[s] = add(add(e.centre, t), mul(R, sub(pos[s], e.centre)));
  }
  return add(e.centre, t);
}

void lidContact(const std::vector<Eye>& eyes, const std::array<V3, 2>& centres,
                std::vector<V3>& pos)
{
  for (size_t i = 0; i < eyes.size(); ++i)
  {
    const Eye& e = eyes[i];
    const V3& c = centres[i];
    for (size_t k = 0; k < e.lids.size(); ++k)
    {
      V3& p = pos[e.lids[k]];
      const double rs = e.lidRadius[k];
      const double dx = p[0] - c[0], dy = p[1] - c[1];
      const double h2 = dx * dx + dy * dy;
      if (h2 >= rs * rs || p[2] < c[2]) continue;
      const double zs = c[2] + std::sqrt(rs * rs - h2);
      // The tolerance keeps a lid at rest exactly where it is (zs is its own z, up to
      // rounding).
      if (p[2] < zs - 1e-9 * rs) p[2] = zs;
    }
    // Behind the centre plane (the corners of a lid that wraps round the eyeball) a push along
    // z cannot get out: out along the radius there.
    for (size_t k = 0; k < e.lids.size(); ++k)
    {
      V3& p = pos[e.lids[k]];
      if (p[2] >= c[2]) continue;
      const double rs = e.lidRadius[k];
      const V3 u = sub(p, c);
      const double l = norm(u);
      if (l > 0 && l < rs * (1 - 1e-9)) p = add(c, scale(u, rs / l));
    }
  }
}

V3 jawTranslation(const FapVector& faps, int thrustFap, int shiftFap, const Fapu& units)
{
  V3 jawT{0, 0, 0};
  for (int f : {thrustFap, shiftFap})
  {
    const FapInfo& info = fap(f);
    const double v = faps[f - 1] * units.unitSize(info.unit);
    if (std::isfinite(v))
      jawT = add(jawT, scale(V3{info.direction.x, info.direction.y, info.direction.z}, v));
  }
  return jawT;
}

void lowerLipContact(const TeethMap& teeth, const V3& hinge, const V3& axis, double jc, double js,
                     const V3& jawT, std::vector<V3>& pos)
{
  for (size_t k = 0; k < teeth.lipSamples.size(); ++k)
  {
    V3& p = pos[teeth.lipSamples[k]];
    V3 q = add(hinge, rotateAbout(sub(sub(p, jawT), hinge), axis, jc, -js));
    const double z = teeth.depthAt(q[0], q[1]);
    if (!std::isfinite(z)) continue;
    const double gap = teeth.lipGap[k];
    if (q[2] >= z + gap) continue;
    q[2] = z + gap;
    p = add(add(hinge, rotateAbout(sub(q, hinge), axis, jc, js)), jawT);
  }
}
} // namespace rigmodel

int RigModel::flowSteps() const
{
  // A value small against its area of influence is one step; a larger one as many as keep each
  // step below FlowStep of the smallest semi-axis.
  int steps = 1;
  for (size_t k = 0; k < EqFaps.size(); ++k)
    if (FlowStep > 0)
      steps = std::max(
          steps, static_cast<int>(std::ceil(std::max(norm(SlotVec[k]), norm(SlotCentreVec[k])) /
                                            (FlowStep * EqMinRadius[k]))));
  return std::min(steps, std::max(1, FlowMaxSteps));
}

V3 RigModel::eq3Increment(int s, const V3& p, const V3* centres) const
{
  const double free = 1.0 - SampleJawWeight[s];
  V3 d{0, 0, 0};
  for (int k = Offsets[s]; k < Offsets[s + 1]; ++k)
  {
    const int slot = Slot[k];
    const V3& v = SlotVec[slot];
    if (v[0] == 0 && v[1] == 0 && v[2] == 0) continue;
    double w = Weight[k];
    if (centres && AreaFactor[k] >= 0)
    {
      const V3& c = centres[slot];
      const V3 q = mul(EqToUnit[slot], V3{p[0] - c[0], p[1] - c[1], p[2] - c[2]});
      w = blendedWeight(influenceWeight(WeightKind, norm(q)), AreaFactor[k]);
    }
    if (EqNeutralRelative[slot]) w *= free;
    d[0] += w * v[0];
    d[1] += w * v[1];
    d[2] += w * v[2];
  }
  return d;
}

void RigModel::flowFeaturePoints(int steps) const
{
  // The feature points' own paths first (a few dozen samples): every step of every other
  // sample is then evaluated about where the feature points are at that step. (An area that ran
  // ahead of its feature point, as a centre moved by the sent value while the solved amplitude
  // moves the point less, gave the point weight 1 and its neighbours much less: the skin right
  // ahead of a stretched lip corner was overtaken and folded.)
  const size_t slots = EqFaps.size();
  const double inv = 1.0 / steps;
  FlowCentres.resize(steps * slots);
  FlowEnd.resize(slots);
  if (steps <= 1) return;
  std::vector<V3>& fp = FlowEnd;
  for (size_t k = 0; k < slots; ++k)
    fp[k] = Neutral[EqFpSample[k]];
  for (int step = 0; step < steps; ++step)
  {
    std::copy(fp.begin(), fp.end(), FlowCentres.begin() + step * slots);
    const V3* centres = step > 0 ? &FlowCentres[step * slots] : nullptr;
    std::vector<V3> next = fp;
    for (size_t k = 0; k < slots; ++k)
    {
      const V3 d = eq3Increment(EqFpSample[k], fp[k], centres);
      for (int c = 0; c < 3; ++c)
        next[k][c] += d[c] * inv;
    }
    fp.swap(next);
  }
}

void RigModel::flowSamples(int steps, std::vector<V3>& pos, float* displacement) const
{
  // Each sample follows its own path: no write conflicts.
  const size_t slots = EqFaps.size();
  const double inv = 1.0 / steps;
  vtkSMPTools::For(0, NumSamples,
                   [&](int begin, int end)
                   {
                     for (int s = begin; s < end; ++s)
                     {
                       V3 p = Neutral[s];
                       for (int step = 0; step < steps; ++step)
                       {
                         const V3 d =
                             eq3Increment(s, p, step > 0 ? &FlowCentres[step * slots] : nullptr);
                         for (int c = 0; c < 3; ++c)
                           p[c] += d[c] * inv;
                       }
                       if (s < NumPoints)
                         for (int c = 0; c < 3; ++c)
                           displacement[3 * s + c] = static_cast<float>(p[c] - Neutral[s][c]);
                       pos[s] = p;
                     }
                   });
}

void RigModel::moveJaw(std::vector<V3>& pos, double theta, const V3& jawT) const
{
  // Blended rotation about the hinge by w * theta plus translation w * t.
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

void RigModel::deform(const FapVector& sent, float* points, float* displacement,
                      float* fpPositions) const
{
  using namespace rigmodel;
  std::vector<double> amplitude;
  FapVector faps = withLipContact(sent, &amplitude);
  Pos.resize(NumSamples);
  SlotVec.resize(EqFaps.size());
  std::vector<V3>& pos = Pos;
  SlotCentreVec.resize(EqFaps.size());
  auto loadSlots = [&]
  {
    for (size_t k = 0; k < EqFaps.size(); ++k)
    {
      const double v = faps[EqFaps[k] - 1];
      SlotVec[k] = scale(EqDir[k], amplitude[k]);
      SlotCentreVec[k] = scale(EqDir[k], std::isfinite(v) ? v : 0.0);
    }
  };
  loadSlots();

  // 1. eq. 3. A value small against its area of influence is one step of eq. 3 from the neutral
  // face (the paper's formula exactly). A larger one is applied as a flow: `steps` increments of
  // eq. 3, each evaluated where the points are and with the area of influence moved along with
  // its feature point, so the displacement field never folds the skin over itself (a smooth
  // flow is one-to-one) while every feature point still moves by exactly value x FAPU (its own
  // weight stays 1).
  int steps = flowSteps();
  flowFeaturePoints(steps);
  // The lip contact rule predicts where the lip feature points go from the fields at rest, exact
  // for one step of eq. 3. In a flow the fields move with their feature points, and lips pressed
  // closed while pushed forward (an m before u) move through fields that have moved on less far:
  // the predicted meeting misses by a fraction of a millimetre, enough to cross them. Where the
  // flowed points pass each other, the pair's room is narrowed by what the flow overshot and the
  // rule applied again, until they meet.
  if (steps > 1 && LipContact && !LipContactPairs.empty())
  {
    std::vector<double> slack(LipContactPairs.size(), 0.0);
    for (int pass = 0; pass < kLipFlowPasses && steps > 1; ++pass)
    {
      bool crossed = false;
      for (size_t i = 0; i < LipContactPairs.size(); ++i)
      {
        const LipPair& pair = LipContactPairs[i];
        const int top = SlotOfFap[pair.top - 1], bottom = SlotOfFap[pair.bottom - 1];
        if (top < 0 || bottom < 0) continue;
        const double unit = Units.unitSize(fap(pair.top).unit);
        // Where the rule lets the lips go: their rest gap less the room, in FAP units.
        const double gap0 = (Neutral[EqFpSample[top]][1] - Neutral[EqFpSample[bottom]][1]) / unit;
        const double gap = (FlowEnd[top][1] - FlowEnd[bottom][1]) / unit;
        const double over = gap0 - pair.room - gap;
        if (over > kLipFlowTolerance)
        {
          slack[i] += over;
          crossed = true;
        }
      }
      if (!crossed) break;
      faps = lipContact(sent, &amplitude, slack);
      loadSlots();
      steps = flowSteps();
      flowFeaturePoints(steps);
    }
  }
  Applied = faps;
  for (size_t k = 0; k < EqFaps.size(); ++k)
    Applied[EqFaps[k] - 1] = amplitude[k];
  flowSamples(steps, pos, displacement);

  // 2. tongue roll: the borders turn up about the long axis, the midline stays (a U).
  const double roll = faps[TongueRollFap - 1] * kAngleUnit;
  if (roll != 0 && std::isfinite(roll) && TongueHalfWidth > 0 && TongueAxisSample >= 0)
    rollTongue(pos, TongueSamples, TongueAxisSample, TongueHalfWidth, roll);

  // 3. the upper lip stays in front of the upper teeth (by the neutral gap, at most the
  // clearance).
  upperLipContact(UpperTeeth, pos);

  // 4. eyes: pupils, then the eyeballs turn; the lids slide over them, pushed forward (z only)
  // out of the (thrust-moved) sphere.
  std::array<V3, 2> eyeCentres{};
  const double irisdUnit = Units.unitSize(FapUnit::IRISD);
  for (const Eye& e : Eyes)
  {
    const double dil = faps[e.dilateFap - 1] * irisdUnit; // change of the pupil diameter
    if (dil != 0 && std::isfinite(dil) && e.pupilAngle > 0 && e.irisAngle > e.pupilAngle)
      dilatePupil(e, dil, PupilMin, PupilMax, pos);
    eyeCentres[&e - Eyes.data()] = turnEye(e, faps, Units, pos);
  }
  lidContact(Eyes, eyeCentres, pos);

  // 5. jaw
  const double theta = jawAngleOf(faps);
  const V3 jawT = jawTranslation(faps, ThrustFap, ShiftFap, Units);
  if (theta != 0 || jawT[0] != 0 || jawT[1] != 0 || jawT[2] != 0) moveJaw(pos, theta, jawT);

  // 6. the lower lip stays in front of the lower teeth where the jaw has taken them: tested in
  // the teeth's own frame (the jaw's motion undone), pushed forward there, moved back.
  const double jc = std::cos(theta), js = std::sin(theta);
  lowerLipContact(LowerTeeth, Hinge, HingeAxis, jc, js, jawT, pos);

  // 7. skin about to fold is relaxed; the contact rules hold in what it returns.
  relaxFolds(pos,
             [&](std::vector<V3>& at)
             {
               upperLipContact(UpperTeeth, at);
               lidContact(Eyes, eyeCentres, at);
               lowerLipContact(LowerTeeth, Hinge, HingeAxis, jc, js, jawT, at);
             });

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

namespace rigmodel
{
FoldRelaxation::FoldRelaxation(const FoldMesh& mesh, const RigRelaxation& relax,
                               std::vector<V3>& pos)
    : M(mesh), Relax(relax), Pos(pos), CosLimit(std::cos(relax.maxTurnDegrees * kDegree)),
      InRegion(mesh.classes, 0), Hit(mesh.triangles.size(), 0)
{
}

bool FoldRelaxation::turned(size_t t) const
{
  const auto& tri = M.triangles[t];
  const V3& a = Pos[tri[0]];
  const V3 nrm = cross(sub(Pos[tri[1]], a), sub(Pos[tri[2]], a));
  const double l = norm(nrm);
  return !(l > 0) || dot(nrm, M.normal0[t]) < CosLimit * l;
}

bool FoldRelaxation::moved(int i) const
{
  return Pos[i] != M.neutral[i];
}

void FoldRelaxation::regionTriangles()
{
  Candidates.clear();
  for (int r : Region)
    for (int j = M.triStart[r]; j < M.triStart[r + 1]; ++j)
      if (!Hit[M.tri[j]]) Hit[M.tri[j]] = 2, Candidates.push_back(M.tri[j]);
  for (int t : Candidates)
    Hit[t] = 0;
}

bool FoldRelaxation::addTurned()
{
  // The first search looks at every skin triangle where something moved; later ones only at
  // the triangles of the region (nothing else moves while it relaxes).
  std::vector<int> found;
  if (First)
  {
    vtkSMPTools::For(0, static_cast<int>(M.triangles.size()),
                     [&](int begin, int end)
                     {
                       for (int t = begin; t < end; ++t)
                       {
                         const auto& tri = M.triangles[t];
                         Hit[t] = (moved(tri[0]) || moved(tri[1]) || moved(tri[2])) && turned(t);
                       }
                     });
    for (size_t t = 0; t < Hit.size(); ++t)
      if (Hit[t]) found.push_back(static_cast<int>(t));
    First = false;
  }
  else
  {
    regionTriangles();
    for (int t : Candidates)
    {
      if (turned(t)) found.push_back(t);
    }
  }
  std::vector<int> fresh;
  for (int t : found)
    for (int c = 0; c < 3; ++c)
    {
      const int r = M.repOf[M.triangles[t][c]];
      if (!InRegion[r]) InRegion[r] = 1, Region.push_back(r), fresh.push_back(r);
    }
  LastFound = static_cast<int>(found.size());
  const bool any = !found.empty();
  if (any)
    for (int t : found)
      Hit[t] = 0;
  // Grow by `rings` rings around what was added.
  for (int ring = 0; ring < Relax.rings; ++ring)
  {
    std::vector<int> next;
    for (int r : fresh)
      for (int j = M.nbOffsets[r]; j < M.nbOffsets[r + 1]; ++j)
      {
        const int q = M.nb[j];
        if (!InRegion[q]) InRegion[q] = 1, Region.push_back(q), next.push_back(q);
      }
    fresh.swap(next);
  }
  return any;
}

void FoldRelaxation::pin(const std::vector<char>& sent, const std::vector<int>& fpSamples,
                         int numPoints, const std::vector<char>& isLip)
{
  // A feature point is pinned with the small disc around it where eq. 3 is nearly a
  // translation: a single pinned vertex would pull a spike out of the relaxed skin.
  Pinned = sent;
  // Every feature point keeps where the frame's FAPs put it (sent or not: lips the frame does
  // not move stay where the neutral face has them).
  for (int s : fpSamples)
    if (s >= 0 && s < numPoints) Pinned[M.repOf[s]] = 1;
  // Skin the frame has not moved stays still while the region is smoothed (areas a FAP does not
  // weigh stay at rest, as the tables say): the smoothing reshapes the moving skin only. The
  // untangling keeps the feature points and a still lip only.
  Anchored = Pinned;
  for (int i = 0; i < numPoints; ++i)
    if (!moved(i))
    {
      Pinned[M.repOf[i]] = 1;
      if (isLip[M.repOf[i]]) Anchored[M.repOf[i]] = 1;
    }
}

void FoldRelaxation::smooth()
{
  Disp.resize(M.classes);
  std::vector<V3> next;
  for (int r = 0; r < M.classes; ++r)
    Disp[r] = sub(Pos[M.point[M.pointStart[r]]], M.neutral[M.point[M.pointStart[r]]]);
  int iterations = 0, grown = 0;
  while (iterations < Relax.maxIterations)
  {
    // Jacobi passes over the region: each free vertex halfway to its neighbours' mean.
    for (int pass = 0; pass < 4 && iterations < Relax.maxIterations; ++pass, ++iterations)
    {
      next.assign(Region.size(), V3{0, 0, 0});
      for (size_t k = 0; k < Region.size(); ++k)
      {
        const int r = Region[k];
        if (Pinned[r] || M.nbOffsets[r] == M.nbOffsets[r + 1])
        {
          next[k] = Disp[r];
          continue;
        }
        V3 m{0, 0, 0};
        for (int j = M.nbOffsets[r]; j < M.nbOffsets[r + 1]; ++j)
          m = add(m, Disp[M.nb[j]]);
        m = scale(m, 1.0 / (M.nbOffsets[r + 1] - M.nbOffsets[r]));
        next[k] = scale(add(Disp[r], m), 0.5);
      }
      for (size_t k = 0; k < Region.size(); ++k)
        Disp[Region[k]] = next[k];
    }
    for (int r : Region)
      for (int j = M.pointStart[r]; j < M.pointStart[r + 1]; ++j)
        Pos[M.point[j]] = add(M.neutral[M.point[j]], Disp[r]);
    const bool more = addTurned();
    if (more && ++grown > Relax.maxExtraRings) break; // the fold is not a local one
    if (more)
    {
      // Still folded: the fold reaches further than the region; let one more ring give way.
      const size_t before = Region.size();
      for (size_t k = 0; k < before; ++k)
        for (int j = M.nbOffsets[Region[k]]; j < M.nbOffsets[Region[k] + 1]; ++j)
        {
          const int q = M.nb[j];
          if (!InRegion[q]) InRegion[q] = 1, Region.push_back(q);
        }
    }
    if (!more) break;
  }
}

void FoldRelaxation::untangle(std::vector<V3>& at, int maxIt,
                              const std::function<void(std::vector<V3>&)>& contacts)
{
  for (int r : Region)
    Disp[r] = sub(at[M.point[M.pointStart[r]]], M.neutral[M.point[M.pointStart[r]]]);
  auto isTurned = [&](int t)
  {
    const auto& tri = M.triangles[t];
    const V3& a = at[tri[0]];
    return dot(cross(sub(at[tri[1]], a), sub(at[tri[2]], a)), M.normal0[t]) < 0;
  };
  // The turned triangles, all of the region's rescanned after the contact rules (which may
  // move any lip or lid vertex); between them only the triangles around moved vertices.
  std::vector<int> turnedList;
  auto rescan = [&]()
  {
    turnedList.clear();
    regionTriangles();
    for (int t : Candidates)
    {
      if (isTurned(t)) turnedList.push_back(t);
    }
  };
  rescan();
  std::vector<V3> acc(M.classes, V3{0, 0, 0});
  std::vector<int> cnt(M.classes, 0);
  std::vector<int> touched;
  size_t fewest = turnedList.size();
  int sinceFewer = 0;
  bool held = true; // the contact rules hold at `at`
  // The contact rules every few steps (each is a pass over the lips and lids); an untangling
  // that has not reduced the turned triangles for kPatience steps is stuck.
  constexpr int kContactEvery = 4, kPatience = 100;
  // The turned list again after `moved` representatives moved: only the triangles around them
  // can have turned or come back.
  std::vector<int> next;
  auto recheck = [&](const std::vector<int>& moved)
  {
    next.clear();
    for (int t : turnedList)
      Hit[t] = 3;
    for (int r : moved)
      for (int j = M.triStart[r]; j < M.triStart[r + 1]; ++j)
        if (!Hit[M.tri[j]]) Hit[M.tri[j]] = 2;
    for (int t : turnedList)
    {
      Hit[t] = 0;
      if (isTurned(t)) next.push_back(t);
    }
    for (int r : moved)
      for (int j = M.triStart[r]; j < M.triStart[r + 1]; ++j)
      {
        const int t = M.tri[j];
        if (Hit[t] != 2) continue;
        Hit[t] = 0;
        if (isTurned(t)) next.push_back(t);
      }
    turnedList.swap(next);
  };
  std::vector<int> changed;
  auto holdContacts = [&]()
  {
    contacts(at);
    changed.clear();
    for (int r : Region)
    {
      const V3 d = sub(at[M.point[M.pointStart[r]]], M.neutral[M.point[M.pointStart[r]]]);
      if (d != Disp[r]) Disp[r] = d, changed.push_back(r);
    }
    recheck(changed);
    held = true;
  };
  for (int it = 1; it <= maxIt; ++it)
  {
    if (turnedList.empty())
    {
      if (held) break;
      holdContacts(); // mended; does it stay mended with the lips and lids held?
      if (turnedList.empty()) break;
    }
    touched.clear();
    for (int t : turnedList)
    {
      const auto& tri = M.triangles[t];
      const int rr[3] = {M.repOf[tri[0]], M.repOf[tri[1]], M.repOf[tri[2]]};
      for (int c = 0; c < 3; ++c)
      {
        if (Anchored[rr[c]]) continue;
        if (!InRegion[rr[c]])
        {
          InRegion[rr[c]] = 1, Region.push_back(rr[c]);
          Disp[rr[c]] =
              sub(at[M.point[M.pointStart[rr[c]]]], M.neutral[M.point[M.pointStart[rr[c]]]]);
        }
        if (!cnt[rr[c]]) touched.push_back(rr[c]);
        acc[rr[c]] = add(acc[rr[c]], add(Disp[rr[(c + 1) % 3]], Disp[rr[(c + 2) % 3]]));
        cnt[rr[c]] += 2;
      }
    }
    if (touched.empty()) break; // every turned triangle is held by feature points
    for (int r : touched)
    {
      Disp[r] = scale(add(Disp[r], scale(acc[r], 1.0 / cnt[r])), 0.5);
      acc[r] = V3{0, 0, 0};
      cnt[r] = 0;
      for (int j = M.pointStart[r]; j < M.pointStart[r + 1]; ++j)
        at[M.point[j]] = add(M.neutral[M.point[j]], Disp[r]);
    }
    held = false;
    // The contact rules hold along the way (and at the end), so what is mended stays mended
    // after them.
    recheck(touched);
    if (it % kContactEvery == 0) holdContacts();
    if (turnedList.size() < fewest)
      fewest = turnedList.size(), sinceFewer = 0;
    else if (++sinceFewer >= kPatience)
      break; // stuck
  }
  if (!held) contacts(at);
}

int FoldRelaxation::countFoldedOver(const std::vector<V3>& at)
{
  int count = 0;
  regionTriangles();
  for (int t : Candidates)
  {
    const auto& tri = M.triangles[t];
    const V3& a = at[tri[0]];
    const V3 nrm = cross(sub(at[tri[1]], a), sub(at[tri[2]], a));
    const double l = norm(nrm);
    const double c = l > 0 ? dot(nrm, M.normal0[t]) / l : -1.0;
    if (c < 0) ++count;
  }
  return count;
}

const std::vector<V3>* FoldRelaxation::best(const std::vector<V3>& before,
                                            const std::vector<V3>& smoothed,
                                            const std::vector<V3>& mended,
                                            const std::vector<V3>& direct)
{
  // Judged over the triangles of the final region (only they can differ): fewest triangles
  // turned over first; among equals the least stretched (the largest stretch of an edge against
  // its neutral length: an untangling that mends a fold by pulling a vertex far, skin torn into
  // a long thin sliver, is not taken), then the least turned. One pass per candidate; the
  // region and the neutral edge lengths are the same for all four.
  regionTriangles();
  std::vector<std::array<double, 3>> neutralEdge(Candidates.size());
  for (size_t k = 0; k < Candidates.size(); ++k)
  {
    const auto& tri = M.triangles[Candidates[k]];
    for (int c = 0; c < 3; ++c)
      neutralEdge[k][c] = norm(sub(M.neutral[tri[c]], M.neutral[tri[(c + 1) % 3]]));
  }
  auto score = [&](const std::vector<V3>& at)
  {
    int count = 0;
    double worst = 1, stretched = 0;
    for (size_t k = 0; k < Candidates.size(); ++k)
    {
      const auto& tri = M.triangles[Candidates[k]];
      const V3& a = at[tri[0]];
      const V3 nrm = cross(sub(at[tri[1]], a), sub(at[tri[2]], a));
      const double l = norm(nrm);
      const double c = l > 0 ? dot(nrm, M.normal0[Candidates[k]]) / l : -1.0;
      if (c < 0) ++count;
      worst = std::min(worst, c);
      for (int e = 0; e < 3; ++e)
        if (neutralEdge[k][e] > 0)
          stretched =
              std::max(stretched, norm(sub(at[tri[e]], at[tri[(e + 1) % 3]])) / neutralEdge[k][e]);
    }
    return std::make_tuple(count, stretched, -worst);
  };
  auto bestScore = score(before);
  const double stretchLimit = std::max(Relax.maxStretch, std::get<1>(bestScore));
  const std::vector<V3>* chosen = &before;
  for (const std::vector<V3>* c : {&smoothed, &mended, &direct})
    if (const auto k = score(*c);
        k < bestScore && (c == &smoothed || std::get<1>(k) <= stretchLimit))
      bestScore = k, chosen = c;
  return chosen;
}
} // namespace rigmodel

bool RigModel::relaxFolds(std::vector<V3>& pos,
                          const std::function<void(std::vector<V3>&)>& contacts) const
{
  using namespace rigmodel;
  if (Relax.maxIterations <= 0 || SkinTriangles.empty()) return false;
  const FoldMesh mesh{Neutral,      SkinTriangles, SkinNormal0, RepOf,  RepPointStart, RepPoint,
                      RepNbOffsets, RepNb,         RepTriStart, RepTri, RepCount};
  // The region: the turned triangles where something moved, and rings round them.
  FoldRelaxation fold(mesh, Relax, pos);
  if (!fold.addTurned()) return false;
  // Relaxation mends local folds; a frame that turns skin everywhere (every FAP at the end of
  // its range at once) is not one, and would only cost time.
  if (fold.lastFound() > Relax.maxTriangles) return false;
  const std::vector<V3> before = pos; // a relaxation that does not help is taken back
  // Pinned: the feature points of the FAPs this frame sends (they must move exactly); the
  // others may give way.
  std::vector<char> sent(RepCount, 0);
  for (size_t k = 0; k < EqFaps.size(); ++k)
    if (SlotCentreVec[k][0] != 0 || SlotCentreVec[k][1] != 0 || SlotCentreVec[k][2] != 0)
      for (int j = EqPinStart[k]; j < EqPinStart[k + 1]; ++j)
        sent[EqPin[j]] = 1;
  fold.pin(sent, FpSample, NumPoints, RepIsLip);
  fold.smooth();
  // Untangling, where the smoothing leaves a fold (a spike at a pinned feature point, skin
  // pressed against still skin). Three ways out, the best kept: the smoothing alone, the
  // smoothing then the untangling, the untangling alone (from the frame as eq. 3 left it); if
  // none folds less, the frame stays.
  contacts(pos);
  std::vector<V3> mended = pos, direct = before;
  fold.untangle(mended, Relax.untangleIterations, contacts);
  if (fold.countFoldedOver(mended) > 0) fold.untangle(direct, Relax.untangleIterations, contacts);
  const std::vector<V3>* chosen = fold.best(before, pos, mended, direct);
  if (chosen == &before)
  {
    pos = before;
    return false;
  }
  if (chosen != &pos) pos = *chosen;
  return true;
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
