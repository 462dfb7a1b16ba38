#include "sfaeDerivedRig.h"

#include "sfaeFaceBuilder.h"

#include "sfaeDataPath.h"
#include "sfaeFapu.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeJsonDocument.h"
#include "sfaeModelArrays.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeRigConfig.h"

#include <nlohmann/json.hpp>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <sstream>

namespace sfae
{
namespace
{
using V3 = std::array<double, 3>;
using nlohmann::json;

V3 add(const V3& a, const V3& b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
V3 sub(const V3& a, const V3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 mul(const V3& a, double s)
{
  return {a[0] * s, a[1] * s, a[2] * s};
}
double dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double dist(const V3& a, const V3& b)
{
  return std::sqrt(dot(sub(a, b), sub(a, b)));
}
V3 lerp(const V3& a, const V3& b, double t)
{
  return add(a, mul(sub(b, a), t));
}

// Top of the spine (7.1) relative to the mean of the ear contact points (10.7-10.10) when the
// file does not give it: below them by this many ENS0 and behind them by this many ES0, as in
// the built-in face (data/face.json).
constexpr double kSpineBelowEarsEns = 0.587;
constexpr double kSpineBehindEarsEs = 0.180;

// The ear contact points 10.7-10.10 (the jaw hinge) when the file does not give them, as offsets
// in ES0 measured on the built-in face (data/face.json): from the mean of the same side's ear
// points 10.1/10.3/10.5 when those are known, else from the head's proportions (x out from the
// midline, y above the chin 2.1, z behind the nose base 9.15). x is outward (left points +x);
// the right twins 10.8/10.10 mirror. Checked on the ICT head: the hinge of the ear rule lies
// 0.1 cm from the one of its full file, the proportions' 0.8 cm (the ICT ears sit lower).
struct EarContactFactors
{
  int code;
  V3 fromEar, fromProportions;
};
constexpr std::array<EarContactFactors, 2> kEarContact = {
    {{fpCode(10, 7), {-0.106, -0.448, 0.227}, {1.127, 1.189, -1.891}},
     {fpCode(10, 9), {-0.085, 0.443, 0.223}, {1.148, 2.080, -1.895}}}};

// Points MPEG-4 defines as the midpoint of two others along a lip contour: estimated as the
// middle of the shortest path over the skin between them (the contour, not the chord, which
// cuts through the mouth).
constexpr std::array<std::array<int, 3>, 8> kContourMidpoints = {
    {{fpCode(2, 6), fpCode(2, 2), fpCode(2, 4)},
     {fpCode(2, 7), fpCode(2, 2), fpCode(2, 5)},
     {fpCode(2, 8), fpCode(2, 3), fpCode(2, 4)},
     {fpCode(2, 9), fpCode(2, 3), fpCode(2, 5)},
     {fpCode(8, 5), fpCode(8, 1), fpCode(8, 3)},
     {fpCode(8, 6), fpCode(8, 1), fpCode(8, 4)},
     {fpCode(8, 7), fpCode(8, 2), fpCode(8, 3)},
     {fpCode(8, 8), fpCode(8, 2), fpCode(8, 4)}}};

// Shortest path along the edges of `adj` from a to b (both included); empty when b cannot be
// reached.
std::vector<int> shortestPath(const std::vector<std::vector<int>>& adj, const std::vector<V3>& pos,
                              int a, int b)
{
  if (a < 0 || b < 0) return {};
  std::vector<double> d(adj.size(), std::numeric_limits<double>::infinity());
  std::vector<int> from(adj.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  d[a] = 0;
  heap.emplace(0.0, a);
  while (!heap.empty())
  {
    const auto [dk, k] = heap.top();
    heap.pop();
    if (dk > d[k]) continue;
    if (k == b) break;
    for (int m : adj[k])
    {
      const double dm = dk + dist(pos[k], pos[m]);
      if (dm < d[m]) d[m] = dm, from[m] = k, heap.emplace(dm, m);
    }
  }
  if (a != b && from[b] < 0) return {};
  std::vector<int> path;
  for (int k = b; k >= 0; k = from[k])
    path.push_back(k);
  std::reverse(path.begin(), path.end());
  return path;
}

// The contract's names, in the built-in face's order (data/influence.json and rigid.json refer
// to these names; keeping the order keeps area ids comparable with the built-in face).
const std::vector<std::string>& areaNames()
{
  // Built from the face builder's table, the one place the names and their order are written.
  static const std::vector<std::string> names = []
  {
    std::vector<std::string> n;
    for (int i = 0; i < face::NumAreas; ++i)
      n.emplace_back(face::areaName(i));
    return n;
  }();
  return names;
}
const std::vector<std::string>& partNames()
{
  static const std::vector<std::string> names = []
  {
    std::vector<std::string> n;
    for (int i = 0; i < face::NumParts; ++i)
      n.emplace_back(face::partName(i));
    return n;
  }();
  return names;
}
int areaId(const std::string& name)
{
  const auto& n = areaNames();
  const auto it = std::find(n.begin(), n.end(), name);
  return it == n.end() ? -1 : static_cast<int>(it - n.begin());
}
int partId(const std::string& name)
{
  const auto& n = partNames();
  const auto it = std::find(n.begin(), n.end(), name);
  return it == n.end() ? -1 : static_cast<int>(it - n.begin());
}
enum Part
{
  Skin = 0,
  EyeL,
  EyeR,
  TeethUpper,
  TeethLower,
  Tongue,
  Cavity
};

// Least-squares sphere through points: |p|^2 = 2 c.p + k, solved by the normal equations.
bool fitSphere(const std::vector<V3>& pts, V3& centre, double& radius)
{
  if (pts.size() < 4) return false;
  // Centred first: the normal equations are then well conditioned wherever the head is.
  V3 mean{0, 0, 0};
  for (const V3& p : pts)
    mean = add(mean, p);
  mean = mul(mean, 1.0 / pts.size());
  double A[4][5] = {};
  for (const V3& q : pts)
  {
    const V3 p = sub(q, mean);
    const double row[4] = {2 * p[0], 2 * p[1], 2 * p[2], 1};
    const double rhs = dot(p, p);
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
        A[i][j] += row[i] * row[j];
      A[i][4] += row[i] * rhs;
    }
  }
  for (int c = 0; c < 4; ++c)
  {
    int piv = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
    if (std::abs(A[piv][c]) < 1e-12) return false;
    for (int k = 0; k < 5; ++k)
      std::swap(A[c][k], A[piv][k]);
    for (int r = 0; r < 4; ++r)
      if (r != c)
      {
        const double f = A[r][c] / A[c][c];
        for (int k = 0; k < 5; ++k)
          A[r][k] -= f * A[c][k];
      }
  }
  const V3 c{A[0][4] / A[0][0], A[1][4] / A[1][1], A[2][4] / A[2][2]};
  const double k = A[3][4] / A[3][3];
  const double r2 = k + dot(c, c);
  if (!(r2 > 0)) return false;
  radius = std::sqrt(r2);
  centre = add(c, mean);
  return true;
}

// Where each skin area grows from: seed positions (snapped to the skin) and the largest
// geodesic distance it may reach (infinity: bounded only by its neighbours).
struct AreaSeeds
{
  std::string area;
  /// Seed lines (a point is a line of one), followed over the surface between their points.
  std::vector<std::vector<V3>> lines;
  double cap = std::numeric_limits<double>::infinity();
  std::function<bool(const V3&)> allowed; ///< where it may grow (empty: anywhere)
  /// The area of a point it reached, when it grows two areas at once (empty: `area`).
  std::function<std::string(const V3&)> split;
};

// Passes of the mode filter over the derived skin labels: enough to straighten the zig-zag of
// growth along mesh edges, few enough not to erode a band a few edges wide (the lids).
constexpr int kLabelSmoothingPasses = 3;
} // namespace

std::string mergeInfluence(const std::string& baseInfluenceFile, const std::string& overrides,
                           int smoothingIterations)
{
  json base = JsonDocument::load(baseInfluenceFile)->json();
  json& faps = base["faps"];
  // Spell out the mirrored right-side entries first, so an override of a left FAP does not
  // silently change its right twin too.
  for (const FapInfo& f : fapTable())
  {
    const std::string name(f.name);
    if (faps.contains(name)) continue;
    const std::string twin(fap(mirrorFap(f.number)).name);
    if (twin == name || !faps.contains(twin)) continue;
    json m = faps[twin];
    if (m.contains("rotate_deg") && m["rotate_deg"].is_array() && m["rotate_deg"].size() == 3)
      m["rotate_deg"] = {m["rotate_deg"][0], -m["rotate_deg"][1].get<double>(),
                         -m["rotate_deg"][2].get<double>()};
    if (m.contains("areas") && m["areas"].is_object())
    {
      json areas = json::object();
      for (auto a = m["areas"].begin(); a != m["areas"].end(); ++a)
        areas[mirrorAreaName(a.key())] = *a;
      m["areas"] = areas;
    }
    faps[name] = m;
  }
  if (!overrides.empty())
  {
    const json o = json::parse(overrides);
    for (auto it = o.begin(); it != o.end(); ++it)
    {
      // FAP names: the feature-point file's reader checked its keys, the rig writes names.
      const auto number = fapByName(it.key());
      if (!number) throw InputError("(overrides)", 0, "'" + it.key() + "' is not a FAP name");
      const std::string name(fap(*number).name);
      for (auto k = it->begin(); k != it->end(); ++k)
        faps[name][k.key()] = *k;
    }
  }
  if (smoothingIterations >= 0) base["area_smoothing_iterations"] = smoothingIterations;
  return base.dump(1);
}

DerivedRig deriveRig(vtkPolyData* mesh, const MeshGroups& groups, const FeaturePointFile& fp)
{
  const std::string& file = fp.path;
  DerivedRig out;
  out.calibration = fp;
  auto warn = [&](const std::string& msg) { out.warnings.push_back({file, 0, msg}); };

  const vtkIdType n = mesh->GetNumberOfPoints();
  if (fp.vertexCount && *fp.vertexCount != n)
    throw InputError(file, 0,
                     "vertex_count " + std::to_string(*fp.vertexCount) + " but the mesh has " +
                         std::to_string(n) + " vertices (is this the right mesh?)");
  std::vector<V3> P(n);
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (vtkIdType i = 0; i < n; ++i)
  {
    mesh->GetPoint(i, P[i].data());
    for (int c = 0; c < 3; ++c)
      lo[c] = std::min(lo[c], P[i][c]), hi[c] = std::max(hi[c], P[i][c]);
  }
  const double diag = dist(lo, hi);
  const V3 centre = mul(add(lo, hi), 0.5);

  // ---- triangles and groups
  std::vector<std::array<vtkIdType, 3>> tris;
  {
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* polys = mesh->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
      for (vtkIdType k = 1; k + 1 < npts; ++k)
        tris.push_back({ids[0], ids[k], ids[k + 1]});
  }
  auto groupIds = [&](const std::string& key, const PartSelection& sel)
  {
    std::set<int> ids;
    for (const std::string& g : sel.groups)
    {
      const auto it = std::find(groups.names.begin(), groups.names.end(), g);
      if (it == groups.names.end())
      {
        std::string all;
        for (const auto& name : groups.names)
          all += (all.empty() ? "" : ", ") + name;
        fp.lines.fail("parts." + key,
                      "the mesh has no group '" + g + "' (its groups: " + all + ")");
      }
      ids.insert(static_cast<int>(it - groups.names.begin()));
    }
    return ids;
  };
  std::vector<int> part(n, Skin);
  std::vector<char> dropped(n, 0), splitTeeth(n, 0);
  std::set<int> dropGroups;
  for (const auto& [key, sel] : fp.parts)
  {
    const std::set<int> g = groupIds(key, sel);
    std::vector<char> in(n, 0);
    for (vtkIdType i = 0; i < n; ++i)
      if (i < static_cast<vtkIdType>(groups.pointGroup.size()) && g.count(groups.pointGroup[i]))
        in[i] = 1;
    for (const auto& r : sel.ranges)
    {
      if (r[1] >= n)
        fp.lines.fail("parts." + key, "vertex " + std::to_string(r[1]) + " is beyond the mesh's " +
                                          std::to_string(n) + " vertices");
      for (long long i = r[0]; i <= r[1]; ++i)
        in[i] = 1;
    }
    if (key == "drop") dropGroups.insert(g.begin(), g.end());
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (!in[i]) continue;
      if (key == "drop")
        dropped[i] = 1;
      else if (key == "teeth")
        part[i] = TeethUpper, splitTeeth[i] = 1;
      else
        part[i] = partId(key);
    }
  }
  // Dropped faces: by group when the mesh says which face is in which group, else by corner.
  {
    std::vector<std::array<vtkIdType, 3>> kept;
    for (size_t t = 0; t < tris.size(); ++t)
    {
      const bool drop = t < groups.triangleGroup.size()
                            ? dropGroups.count(groups.triangleGroup[t]) > 0
                            : (dropped[tris[t][0]] && dropped[tris[t][1]] && dropped[tris[t][2]]);
      if (!drop) kept.push_back(tris[t]);
    }
    if (kept.size() != tris.size())
      out.notes.push_back("dropped " + std::to_string(tris.size() - kept.size()) +
                          " triangles of the 'drop' groups");
    tris.swap(kept);
    if (tris.empty()) fp.lines.fail("parts.drop", "every triangle of the mesh is dropped");
  }
  std::vector<char> used(n, 0);
  for (const auto& t : tris)
    used[t[0]] = used[t[1]] = used[t[2]] = 1;

  // ---- feature points
  const double snapWarn = fp.snapWarningDistance ? *fp.snapWarningDistance : 0.01 * diag;
  auto partOfFp = [](int code)
  {
    if (code == fpCode(3, 5)) return static_cast<int>(EyeL);
    if (code == fpCode(3, 6)) return static_cast<int>(EyeR);
    if (fpGroup(code) == 6) return static_cast<int>(Tongue);
    if (code == fpCode(9, 8) || code == fpCode(9, 10)) return static_cast<int>(TeethUpper);
    if (code == fpCode(9, 9) || code == fpCode(9, 11)) return static_cast<int>(TeethLower);
    return static_cast<int>(Skin);
  };
  auto nearestVertex = [&](const V3& p, int wantPart)
  {
    long long best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < 2 && best < 0; ++pass)
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (!used[i] || (pass == 0 && part[i] != wantPart && !splitTeeth[i])) continue;
        if (pass == 0 && splitTeeth[i] && wantPart != TeethUpper && wantPart != TeethLower)
          continue;
        const double d = dist(P[i], p);
        if (d < bestD) bestD = d, best = i;
      }
    return best;
  };
  std::map<int, long long> fpVertex;
  std::map<int, V3> fpPos;
  for (const auto& [code, e] : fp.points)
  {
    const std::string name = featurePointName(code);
    if ((code == fpCode(7, 1) || code == fpCode(11, 5)) && !e.vertex)
    {
      // The top of the spine lies inside the neck and 11.5 above the scalp (hair): a given
      // position is used as it is.
      fpPos[code] = *e.position;
      continue;
    }
    long long v = -1;
    if (e.vertex)
    {
      if (*e.vertex >= n)
        fp.lines.fail("feature_points." + name, "vertex " + std::to_string(*e.vertex) +
                                                    " is beyond the mesh's " + std::to_string(n) +
                                                    " vertices");
      v = *e.vertex;
    }
    if (e.position)
    {
      if (v >= 0 && dist(P[v], *e.position) > snapWarn)
      {
        const long long s = nearestVertex(*e.position, partOfFp(code));
        warn("FP " + name + ": vertex " + std::to_string(v) + " lies " +
             std::to_string(dist(P[v], *e.position)) +
             " from the given position (renumbered mesh?); snapped to vertex " + std::to_string(s));
        v = s;
      }
      else if (v < 0)
      {
        v = nearestVertex(*e.position, partOfFp(code));
        const double d = dist(P[v], *e.position);
        if (d > snapWarn)
          warn("FP " + name + ": the nearest vertex (" + std::to_string(v) + ") is " +
               std::to_string(d) + " from the given position");
      }
    }
    fpVertex[code] = v;
    fpPos[code] = P[v];
  }
  auto has = [&](int code) { return fpPos.count(code) > 0; };
  auto at = [&](int code) -> std::optional<V3>
  {
    auto it = fpPos.find(code);
    if (it == fpPos.end()) return std::nullopt;
    return it->second;
  };

  // ---- feature points the file lacks, estimated from their neighbours where that is well
  // defined (examples/models/README.md, "Sparse feature-point files"): a side's point mirrored
  // from its twin across the midline, lip-contour midpoints along the contour; the ear contact
  // points once the FAPU are known (below). Each estimate is a vertex of its part and a warning.
  auto place = [&](int code, long long v, const std::string& how)
  {
    fpVertex[code] = v;
    fpPos[code] = P[v];
    std::ostringstream msg;
    msg << "feature point " << featurePointName(code) << " (" << featurePoint(code)->description
        << ") estimated " << how << ": vertex " << v << " at (" << P[v][0] << ", " << P[v][1]
        << ", " << P[v][2] << ")";
    warn(msg.str());
  };
  // The midline: mean x of the midline points and of the middles of the pairs given.
  double midX = centre[0];
  {
    double sum = 0;
    int count = 0;
    for (const auto& [code, p] : fpPos)
    {
      const FeaturePointInfo* info = featurePoint(code);
      if (!info || code == fpCode(7, 1) || code == fpCode(11, 5)) continue;
      if (info->side == 'M')
        sum += p[0], ++count;
      else if (info->side == 'L' && has(mirrorFeaturePoint(code)))
        sum += 0.5 * (p[0] + fpPos[mirrorFeaturePoint(code)][0]), ++count;
    }
    if (count > 0) midX = sum / count;
  }
  {
    std::vector<std::vector<int>> skinAdj(n);
    for (const auto& t : tris)
      for (int e = 0; e < 3; ++e)
      {
        const vtkIdType a = t[e], b = t[(e + 1) % 3];
        if (part[a] == Skin && part[b] == Skin)
          skinAdj[a].push_back(static_cast<int>(b)), skinAdj[b].push_back(static_cast<int>(a));
      }
    auto contourMidpoint = [&](int a, int b)
    {
      const std::vector<int> path =
          shortestPath(skinAdj, P, static_cast<int>(fpVertex[a]), static_cast<int>(fpVertex[b]));
      if (path.size() < 2) return nearestVertex(lerp(fpPos[a], fpPos[b], 0.5), Skin);
      double total = 0;
      for (size_t k = 1; k < path.size(); ++k)
        total += dist(P[path[k - 1]], P[path[k]]);
      double walked = 0;
      size_t k = 1;
      for (; k < path.size() && walked + dist(P[path[k - 1]], P[path[k]]) < 0.5 * total; ++k)
        walked += dist(P[path[k - 1]], P[path[k]]);
      return static_cast<long long>(path[k - 1]);
    };
    // Repeated: a mirrored point can complete a midpoint's pair and the other way round.
    for (bool changed = true; changed;)
    {
      changed = false;
      for (const FeaturePointInfo& info : featurePointTable())
      {
        const int code = info.code;
        if (has(code) || code == fpCode(7, 1) || code == fpCode(11, 5)) continue;
        const int twin = mirrorFeaturePoint(code);
        if (info.side != 'M' && fpVertex.count(twin))
        {
          const V3 t = fpPos[twin];
          std::ostringstream how;
          how << "by mirroring " << featurePointName(twin) << " across the midline x = " << midX;
          place(code, nearestVertex({2 * midX - t[0], t[1], t[2]}, partOfFp(code)), how.str());
          changed = true;
          continue;
        }
        for (const auto& [c, a, b] : kContourMidpoints)
          if (c == code && fpVertex.count(a) && fpVertex.count(b))
          {
            place(code, contourMidpoint(a, b),
                  "as the midpoint of " + featurePointName(a) + " and " + featurePointName(b) +
                      " along the lip contour");
            changed = true;
          }
      }
    }
  }

  // ---- FAPU
  Fapu fapu;
  if (fp.fapu)
    fapu = *fp.fapu;
  else
  {
    try
    {
      fapu = measureFapu(
          [&](int code) -> std::optional<Vec3>
          {
            auto p = at(code);
            if (!p) return std::nullopt;
            return Vec3{(*p)[0], (*p)[1], (*p)[2]};
          });
    }
    catch (const std::exception& e)
    {
      // measureFapu's message already says what it could not do and which points are missing.
      throw InputError(file, 0, e.what());
    }
  }
  if (!fapu.valid())
    throw InputError(file, 0,
                     "the FAPU are not all positive (" + describeFapu(fapu) +
                         "): check the frame (+x = the face's left, +y up)");
  out.calibration.fapu = fapu;

  // ---- the ear contact points 10.7-10.10, which place the jaw hinge: from the ear points, else
  // from the head's proportions (kEarContact)
  for (int side = 0; side < 2; ++side)
    for (const EarContactFactors& f : kEarContact)
    {
      const int code = side == 0 ? f.code : mirrorFeaturePoint(f.code);
      if (has(code)) continue;
      const double out = side == 0 ? 1 : -1, es = fapu.ES0;
      const int top = fpCode(10, 1 + side), back = fpCode(10, 3 + side),
                lobe = fpCode(10, 5 + side);
      V3 p;
      std::string how;
      if (has(top) && has(back) && has(lobe))
      {
        const V3 ear = mul(add(add(fpPos[top], fpPos[back]), fpPos[lobe]), 1.0 / 3);
        p = {ear[0] + out * f.fromEar[0] * es, ear[1] + f.fromEar[1] * es,
             ear[2] + f.fromEar[2] * es};
        how = "from the ear points " + featurePointName(top) + ", " + featurePointName(back) +
              ", " + featurePointName(lobe);
      }
      else if (has(fpCode(2, 1)) && has(fpCode(9, 15)))
      {
        p = {midX + out * f.fromProportions[0] * es,
             fpPos[fpCode(2, 1)][1] + f.fromProportions[1] * es,
             fpPos[fpCode(9, 15)][2] + f.fromProportions[2] * es};
        how = "from the head's proportions (no ear points 10.1-10.6: from 2.1, 9.15 and ES0, as on "
              "the built-in face)";
      }
      else
        continue;
      place(code, nearestVertex(p, Skin), how);
    }

  // ---- feature points the rig cannot do without; 7.1 estimated; the others switch FAPs off
  const RigConfig rig = loadRigConfig(dataFile("rigid.json"));
  std::set<int> hard = {rig.jaw.referenceFp};
  for (int c : rig.jaw.hingeFps)
    hard.insert(c);
  for (const auto& [name, a] : rig.jaw.areas)
    for (const auto& f : a.fades)
      hard.insert(f.featurePoint);
  {
    std::string missing;
    for (int c : hard)
      if (!has(c)) missing += (missing.empty() ? "" : ", ") + featurePointName(c);
    if (!missing.empty())
      throw InputError(file, 0,
                       "missing feature points " + missing +
                           ": the jaw (open_jaw, thrust_jaw, shift_jaw) cannot work without "
                           "them (rigid.json: reference point, hinge, fades) and nothing "
                           "estimates them: give 2.1 (bottom of the chin) and an inner lip "
                           "corner 2.4 or 2.5 (the other is mirrored); the ear contact points "
                           "10.7-10.10 follow from the ear points 10.1-10.6 or from 2.1 and 9.15");
  }
  std::vector<int> virtualFps; // positions only, no vertex
  const int spine = fpCode(7, 1);
  for (int c : {spine, fpCode(11, 5)})
    if (has(c) && !fpVertex.count(c)) virtualFps.push_back(c);
  if (!has(spine))
  {
    // Behind and below the ear contact points, on the midline: the atlanto-occipital joint.
    // The factors are those of the built-in face (face.json), in FAPU.
    V3 ears{0, 0, 0};
    for (int c : rig.jaw.hingeFps)
      ears = add(ears, *at(c));
    ears = mul(ears, 1.0 / rig.jaw.hingeFps.size());
    fpPos[spine] = {0.0, ears[1] - kSpineBelowEarsEns * fapu.ENS0,
                    ears[2] - kSpineBehindEarsEs * fapu.ES0};
    virtualFps.push_back(spine);
    out.notes.push_back("head pivot 7.1 estimated behind the ear contact points at (" +
                        std::to_string(fpPos[spine][0]) + ", " + std::to_string(fpPos[spine][1]) +
                        ", " + std::to_string(fpPos[spine][2]) + ")");
  }
  std::array<bool, 68> rigid = rig.rigidFaps;
  json off = json::object();
  {
    std::map<int, std::vector<std::string>> lost;
    for (const FapInfo& f : fapTable())
      for (int c : {f.featurePoint, f.featurePoint2})
        if (c > 0 && !has(c)) lost[c].push_back(std::string(f.name));
    for (const auto& [code, faps] : lost)
    {
      std::string list;
      for (const auto& f : faps)
        list += (list.empty() ? "" : ", ") + f;
      warn("missing feature point " + featurePointName(code) + " (" +
           std::string(featurePoint(code)->description) + "): " + list +
           " cannot work without it and will move nothing");
      // Parked inside the head with a vanishing area of influence, so the rig still builds.
      fpPos[code] = centre;
      virtualFps.push_back(code);
      for (const FapInfo& f : fapTable())
        if ((f.featurePoint == code || f.featurePoint2 == code) && f.kind == FapKind::Translation &&
            !rigid[f.number - 1])
          off[std::string(f.name)] = {{"radii", {1e-6, 1e-6, 1e-6}}, {"unit", "cm"}};
    }
  }
  if (!off.empty() || !fp.fapOverrides.empty())
  {
    json merged = off;
    if (!fp.fapOverrides.empty())
    {
      const json given = json::parse(fp.fapOverrides);
      for (auto it = given.begin(); it != given.end(); ++it)
        for (auto kt = it->begin(); kt != it->end(); ++kt)
          merged[it.key()][kt.key()] = *kt;
    }
    out.influenceOverrides = merged.dump();
  }
  if (fp.areaSmoothingIterations) out.areaSmoothingIterations = *fp.areaSmoothingIterations;
  auto P3 = [&](int code) { return fpPos.at(code); };

  // ---- teeth rows, cavity, eyeballs
  const double mouthY = 0.5 * (P3(fpCode(2, 2))[1] + P3(fpCode(2, 3))[1]);
  {
    // Teeth given as one group: split by connected piece (each tooth or row is its own piece)
    // at the line between the rows, so an overbite does not give upper teeth to the jaw.
    double splitY = mouthY;
    if (has(fpCode(9, 10)) && has(fpCode(9, 11)))
      splitY = 0.5 * (P3(fpCode(9, 10))[1] + P3(fpCode(9, 11))[1]);
    std::vector<vtkIdType> root(n);
    for (vtkIdType i = 0; i < n; ++i)
      root[i] = i;
    std::function<vtkIdType(vtkIdType)> find = [&](vtkIdType i)
    {
      while (root[i] != i)
        i = root[i] = root[root[i]];
      return i;
    };
    for (const auto& t : tris)
      if (splitTeeth[t[0]])
        for (int e = 0; e < 3; ++e)
          root[find(t[e])] = find(t[(e + 1) % 3]);
    std::map<vtkIdType, std::pair<double, int>> sumY;
    for (vtkIdType i = 0; i < n; ++i)
      if (splitTeeth[i]) sumY[find(i)].first += P[i][1], ++sumY[find(i)].second;
    for (vtkIdType i = 0; i < n; ++i)
      if (splitTeeth[i])
      {
        const auto& s = sumY[find(i)];
        part[i] = s.first / s.second >= splitY ? TeethUpper : TeethLower;
      }
  }
  std::vector<int> area(n, -1);
  std::optional<std::array<V3, 2>> eyeC;
  double eyeR = 0;
  if (fp.eyeballCenters && fp.eyeballRadius)
    eyeC = *fp.eyeballCenters, eyeR = *fp.eyeballRadius;
  else
  {
    std::array<V3, 2> c;
    double r[2];
    bool ok = true;
    for (int e = 0; e < 2; ++e)
    {
      std::vector<V3> pts;
      for (vtkIdType i = 0; i < n; ++i)
        if (used[i] && part[i] == (e == 0 ? EyeL : EyeR)) pts.push_back(P[i]);
      ok = ok && fitSphere(pts, c[e], r[e]);
    }
    if (ok)
      eyeC = c, eyeR = 0.5 * (r[0] + r[1]);
    else
      out.notes.push_back("no eyeball parts (parts.eyeball_l/_r): the eyes do not turn; "
                          "eyeball FAPs 23-30 are skipped");
  }
  if (eyeC)
  {
    out.calibration.eyeballCenters = *eyeC;
    out.calibration.eyeballRadius = eyeR;
    const double irisAngle = std::asin(std::min(1.0, 0.5 * fapu.IRISD0 / eyeR));
    for (int e = 0; e < 2; ++e)
    {
      const V3 c = (*eyeC)[e];
      V3 axis = sub(P3(e == 0 ? fpCode(3, 5) : fpCode(3, 6)), c);
      const double l = std::sqrt(dot(axis, axis));
      if (!(l > 1e-9)) throw InputError(file, 0, "a pupil FP lies at its eyeball's centre");
      axis = mul(axis, 1 / l);
      const int ball = areaId(e == 0 ? "eyeball_l" : "eyeball_r");
      for (vtkIdType i = 0; i < n; ++i)
        if (part[i] == (e == 0 ? EyeL : EyeR))
        {
          const V3 u = sub(P[i], c);
          const double ul = std::sqrt(dot(u, u));
          const double ang = ul > 0 ? std::acos(std::clamp(dot(u, axis) / ul, -1.0, 1.0)) : M_PI;
          // Pupil: 40% of the iris radius, the middle of rigid.json's dilation range.
          // The margin keeps a ring built exactly at the iris edge on the iris.
          area[i] = ang < 0.4 * irisAngle ? ball + 2 : ang < 1.001 * irisAngle ? ball + 1 : ball;
        }
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
    if (part[i] == TeethUpper)
      area[i] = areaId("teeth_upper");
    else if (part[i] == TeethLower)
      area[i] = areaId("teeth_lower");
    else if (part[i] == Tongue)
      area[i] = areaId("tongue");
    else if (part[i] == Cavity)
      area[i] = areaId(P[i][1] >= mouthY ? "cavity_upper" : "cavity_lower");

  // ---- labels given by the file win over everything derived
  for (const auto& [name, ids] : fp.areas)
  {
    const int a = areaId(name);
    if (a < 0) fp.lines.fail("areas." + name, "not a specific area of the model contract");
    for (long long i : ids)
    {
      if (i >= n)
        fp.lines.fail("areas." + name,
                      "vertex " + std::to_string(i) + " is beyond the mesh's vertices");
      area[i] = a;
    }
  }

  // ---- skin areas by geodesic growth
  {
    // Graph over the skin; coincident points (split seams) are one node.
    std::map<std::array<long long, 3>, int> byPos;
    std::vector<int> node(n, -1);
    int numNodes = 0;
    // Seams of separately modelled pieces (face and back of the head) are often a hair apart.
    const double q = 1e-4 * diag;
    for (vtkIdType i = 0; i < n; ++i)
      if (used[i] && part[i] == Skin)
      {
        std::array<long long, 3> key;
        for (int c = 0; c < 3; ++c)
          key[c] = std::llround(P[i][c] / q);
        auto [it, fresh] = byPos.emplace(key, numNodes);
        if (fresh) ++numNodes;
        node[i] = it->second;
      }
    std::vector<V3> nodePos(numNodes);
    for (vtkIdType i = 0; i < n; ++i)
      if (node[i] >= 0) nodePos[node[i]] = P[i];
    std::vector<std::vector<int>> adj(numNodes);
    for (const auto& t : tris)
      for (int e = 0; e < 3; ++e)
      {
        const int a = node[t[e]], b = node[t[(e + 1) % 3]];
        if (a >= 0 && b >= 0 && a != b) adj[a].push_back(b), adj[b].push_back(a);
      }
    auto nearestNode = [&](const V3& p)
    {
      int best = -1;
      double bestD = std::numeric_limits<double>::infinity();
      for (int k = 0; k < numNodes; ++k)
      {
        const double d = dist(nodePos[k], p);
        if (d < bestD) bestD = d, best = k;
      }
      return best;
    };

    for (auto& a : adj)
    {
      std::sort(a.begin(), a.end());
      a.erase(std::unique(a.begin(), a.end()), a.end());
    }

    const double es = fapu.ES0, mw = fapu.MW0, mns = fapu.MNS0, ens = fapu.ENS0;
    const double inf = std::numeric_limits<double>::infinity();
    auto ok = [&](std::initializer_list<int> codes)
    {
      for (int c : codes)
        if (!has(c) || std::find(virtualFps.begin(), virtualFps.end(), c) != virtualFps.end())
          return false;
      return true;
    };
    // A seed line through the known points of `codes` (missing ones are skipped).
    auto lineOf = [&](std::initializer_list<int> codes)
    {
      std::vector<V3> l;
      for (int c : codes)
        if (ok({c})) l.push_back(P3(c));
      return l;
    };
    std::vector<AreaSeeds> seeds;
    seeds.reserve(64); // addArea() hands out pointers into it
    auto addArea = [&](const std::string& a, double cap, std::vector<std::vector<V3>> lines)
    {
      seeds.push_back({a, std::move(lines), cap, {}, {}});
      return &seeds.back();
    };
    for (int side = 0; side < 2; ++side)
    {
      const int L = side == 0 ? 1 : 0; // FP index offset: odd = left, even = right
      const std::string s = side == 0 ? "_l" : "_r";
      const double out = side == 0 ? 1 : -1; // +x is the face's left
      auto c = [&](int g, int leftIndex) { return fpCode(g, leftIndex + (L ? 0 : 1)); };
      // Brows: a band along the brow ridge through inner, top and outer point.
      addArea("brow" + s, 0.08 * es, {lineOf({c(4, 1), c(4, 3), c(4, 5)})});
      // Lids: along the lid margin from corner to corner (3.11/3.8 inner, 3.7/3.12 outer) through
      // the margin's centre, and the outer lid centre; kept between the corners (plus a little):
      // beyond them is cheek and temple.
      const int inner = side == 0 ? fpCode(3, 11) : fpCode(3, 8);
      const int outer = side == 0 ? fpCode(3, 7) : fpCode(3, 12);
      for (const auto& [lid, margin, fold] :
           {std::tuple{"upper_lid", c(3, 1), c(3, 13)}, std::tuple{"lower_lid", c(3, 3), c(3, 9)}})
      {
        AreaSeeds* a =
            addArea(lid + s, 0.18 * es, {lineOf({inner, margin, outer}), lineOf({fold})});
        if (ok({inner, outer}))
        {
          const double x0 = std::min(P3(inner)[0], P3(outer)[0]) - 0.03 * es;
          const double x1 = std::max(P3(inner)[0], P3(outer)[0]) + 0.03 * es;
          a->allowed = [x0, x1](const V3& p) { return p[0] >= x0 && p[0] <= x1; };
        }
      }
      addArea("lip_corner" + s, 0.14 * mw, {lineOf({c(2, 4)}), lineOf({c(8, 3)})});
      {
        // The cheek stops at the brow's tail: the temple above it is scalp, as on the built-in
        // face.
        AreaSeeds* a = addArea("cheek" + s, inf, {lineOf({c(5, 3), c(5, 1)})});
        if (ok({c(4, 5)}))
        {
          const double top = P3(c(4, 5))[1];
          a->allowed = [top](const V3& p) { return p[1] <= top; };
        }
      }
      {
        // The jaw: its corner 2.13 and towards the chin's corner; below the cheek centre, halfway
        // down to the chin corner, its front.
        std::vector<V3> l;
        if (ok({c(5, 1), c(2, 11)})) l.push_back(lerp(P3(c(5, 1)), P3(c(2, 11)), 0.5));
        if (ok({c(2, 11), c(2, 13)})) l.push_back(lerp(P3(c(2, 11)), P3(c(2, 13)), 0.5));
        if (ok({c(2, 13)})) l.push_back(P3(c(2, 13)));
        // Below the mouth's height (plus a little, as on the built-in face): above it, the
        // side of the face is cheek.
        AreaSeeds* a = addArea("jaw" + s, inf, {l});
        if (ok({c(2, 4)}))
        {
          const double top = P3(c(2, 4))[1] + 0.42 * mns;
          a->allowed = [top](const V3& p) { return p[1] <= top; };
        }
      }
      addArea("ear" + s, 0.45 * es, {lineOf({c(10, 1), c(10, 3), c(10, 5)})});
      // The nasolabial fold: a line from the nose wing (9.1) down past the outer lip corner
      // (8.3), outside it; a band around that line, its part on the mouth's side the inner area,
      // on the cheek's side the outer one.
      if (ok({c(9, 1), c(8, 3)}) && ok({fpCode(8, 1), fpCode(8, 2)}))
      {
        const V3 corner = P3(c(8, 3));
        const std::vector<V3> fold = {add(P3(c(9, 1)), V3{out * 0.04 * mw, 0, 0}),
                                      add(corner, V3{out * 0.12 * mw, 0.35 * mns, 0}),
                                      add(corner, V3{out * 0.10 * mw, -0.7 * mns, 0})};
        const V3 mouth = lerp(P3(fpCode(8, 1)), P3(fpCode(8, 2)), 0.5);
        // Side of a point relative to the fold, in the frontal plane: the side of the nearest
        // segment.
        auto sideOf = [fold](const V3& p)
        {
          double best = std::numeric_limits<double>::infinity(), sign = 0;
          for (size_t k = 0; k + 1 < fold.size(); ++k)
          {
            const double ux = fold[k + 1][0] - fold[k][0], uy = fold[k + 1][1] - fold[k][1];
            const double px = p[0] - fold[k][0], py = p[1] - fold[k][1];
            const double t = std::clamp((px * ux + py * uy) / (ux * ux + uy * uy), 0.0, 1.0);
            const double d = std::hypot(px - t * ux, py - t * uy);
            if (d < best) best = d, sign = ux * py - uy * px;
          }
          return sign;
        };
        const bool mouthPositive = sideOf(mouth) > 0;
        AreaSeeds* a = addArea("nasolabial_outer" + s, 0.16 * mw, {fold});
        const std::string innerName = "nasolabial_inner" + s, outerName = "nasolabial_outer" + s;
        a->split = [sideOf, mouthPositive, innerName, outerName](const V3& p)
        { return (sideOf(p) > 0) == mouthPositive ? innerName : outerName; };
      }
    }
    addArea("upper_lip", 0.3 * mw,
            {lineOf({fpCode(8, 6), fpCode(8, 9), fpCode(8, 1), fpCode(8, 10), fpCode(8, 5)}),
             lineOf({fpCode(2, 7), fpCode(2, 2), fpCode(2, 6)})});
    addArea("lower_lip", 0.3 * mw,
            {lineOf({fpCode(8, 8), fpCode(8, 2), fpCode(8, 7)}),
             lineOf({fpCode(2, 9), fpCode(2, 3), fpCode(2, 8)})});
    addArea("nose", 0.16 * es,
            {lineOf({fpCode(9, 7), fpCode(9, 12), fpCode(9, 6)}),
             lineOf({fpCode(9, 12), fpCode(9, 3), fpCode(9, 15)}),
             lineOf({fpCode(9, 7), fpCode(9, 13), fpCode(9, 1)}),
             lineOf({fpCode(9, 6), fpCode(9, 14), fpCode(9, 2)}),
             lineOf({fpCode(9, 1), fpCode(9, 5), fpCode(9, 15), fpCode(9, 4), fpCode(9, 2)})});
    addArea("chin", inf,
            {lineOf({fpCode(2, 11), fpCode(2, 1), fpCode(2, 12)}),
             lineOf({fpCode(2, 10), fpCode(2, 1)})});
    {
      // Forehead: from the brows up to the hairline (11.3, 11.1, 11.2; without them 1.2 ENS0
      // above the brows), seeded along two lines between them, and never above the hairline,
      // beyond its corners or behind it: that is the scalp, seeded just above the hairline and
      // at the skull's top and back.
      std::vector<V3> brows, hair;
      const std::array<std::pair<int, int>, 3> pairs = {std::pair{fpCode(4, 3), fpCode(11, 3)},
                                                        std::pair{fpCode(4, 1), fpCode(11, 1)},
                                                        std::pair{fpCode(4, 4), fpCode(11, 2)}};
      for (const auto& [brow, h] : pairs)
        if (ok({brow}))
        {
          V3 b = P3(brow);
          if (brow == fpCode(4, 1) && ok({fpCode(4, 2)})) b = lerp(b, P3(fpCode(4, 2)), 0.5);
          brows.push_back(b);
          hair.push_back(ok({h}) ? P3(h) : add(b, V3{0, 1.2 * ens, 0}));
        }
      AreaSeeds* fh = addArea("forehead", inf, {});
      AreaSeeds* scalp = addArea("scalp", inf, {});
      if (!hair.empty())
      {
        for (double t : {0.4, 0.75})
        {
          std::vector<V3> l;
          for (size_t k = 0; k < hair.size(); ++k)
            l.push_back(lerp(brows[k], hair[k], t));
          fh->lines.push_back(l);
        }
        std::vector<V3> above;
        for (size_t k = 0; k < hair.size(); ++k)
          above.push_back(lerp(brows[k], hair[k], 1.3));
        scalp->lines.push_back(above);
        // The hairline's height by x (flat beyond its ends), its back and its width.
        std::vector<V3> h = hair;
        std::sort(h.begin(), h.end(), [](const V3& a, const V3& b) { return a[0] < b[0]; });
        double zBack = inf, halfWidth = 0;
        for (const V3& p : h)
          zBack = std::min(zBack, p[2]), halfWidth = std::max(halfWidth, std::abs(p[0] - midX));
        zBack -= 0.1 * es;
        halfWidth += 0.1 * es;
        const double x0 = midX, margin = 0.03 * es;
        // Its sides: above the brows' tails or the hairline's ends, whichever lies further out
        // (the temples beyond are scalp).
        for (int tail : {fpCode(4, 5), fpCode(4, 6)})
          if (ok({tail})) halfWidth = std::max(halfWidth, std::abs(P3(tail)[0] - midX) + 0.1 * es);
        fh->allowed = [h, zBack, halfWidth, x0, margin](const V3& p)
        {
          double y = h.front()[1];
          if (p[0] >= h.back()[0])
            y = h.back()[1];
          else
            for (size_t k = 0; k + 1 < h.size(); ++k)
              if (p[0] >= h[k][0] && p[0] <= h[k + 1][0])
                y = h[k][1] + (h[k + 1][1] - h[k][1]) * (p[0] - h[k][0]) /
                                  std::max(h[k + 1][0] - h[k][0], 1e-12);
          return p[1] <= y + margin && p[2] >= zBack && std::abs(p[0] - x0) <= halfWidth;
        };
      }
      for (int c : {fpCode(11, 4), fpCode(11, 6)})
        if (ok({c})) scalp->lines.push_back({P3(c)});
      // The skin's top and back always seed the scalp, so a head without 11.x is covered.
      V3 top = centre, back = centre;
      for (int k = 0; k < numNodes; ++k)
      {
        if (nodePos[k][1] > top[1]) top = nodePos[k];
        if (nodePos[k][2] < back[2] && nodePos[k][1] > P3(fpCode(3, 5))[1]) back = nodePos[k];
      }
      scalp->lines.push_back({top});
      scalp->lines.push_back({back});
    }
    {
      // Neck: under the chin and below the ear lobes (snapped onto the skin there).
      const V3 chin = P3(fpCode(2, 1));
      std::vector<std::vector<V3>> l = {{add(chin, V3{0, -0.8 * ens, -0.7 * es})}};
      for (int c : {fpCode(10, 7), fpCode(10, 8)})
        l.push_back({add(P3(c), V3{0, -1.2 * ens, -0.2 * es})});
      addArea("neck", inf, l);
    }

    // Competitive Dijkstra from the seed lines: the first area to reach a node owns it;
    // capped areas stop growing at their cap. Already-labelled skin (from the file) seeds its
    // own area and keeps it.
    using Item = std::tuple<double, int, int>; // distance, node, seed-set index
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    std::vector<int> owner(numNodes, -1);
    std::vector<double> cap;
    std::vector<int> setArea;
    std::vector<std::function<bool(const V3&)>> allowed;
    std::vector<std::function<std::string(const V3&)>> split;
    std::vector<int> seededBy(numNodes, -1); // area whose seed line runs through the node
    std::vector<char> fixedNode(numNodes, 0);
    for (const AreaSeeds& s : seeds)
    {
      const int a = areaId(s.area);
      const int idx = static_cast<int>(setArea.size());
      setArea.push_back(a);
      cap.push_back(s.cap);
      allowed.push_back(s.allowed);
      split.push_back(s.split);
      for (const std::vector<V3>& l : s.lines)
      {
        // Sampled densely (much closer than any cap) and each sample snapped onto the skin:
        // straight in the face's view, where edge paths zig-zag with the mesh's grid.
        for (size_t j = 0; j < l.size(); ++j)
        {
          const V3 from = l[j], to = j + 1 < l.size() ? l[j + 1] : l[j];
          const int steps = std::max(1, static_cast<int>(std::ceil(dist(from, to) / (0.02 * es))));
          for (int t = 0; t <= steps; ++t)
          {
            const int k = nearestNode(lerp(from, to, static_cast<double>(t) / steps));
            if (k < 0) continue;
            heap.emplace(0.0, k, idx);
            if (seededBy[k] < 0) seededBy[k] = a;
          }
        }
      }
    }
    for (vtkIdType i = 0; i < n; ++i)
      if (node[i] >= 0 && area[i] >= 0)
      {
        setArea.push_back(area[i]);
        cap.push_back(inf);
        allowed.emplace_back();
        split.emplace_back();
        heap.emplace(0.0, node[i], static_cast<int>(setArea.size()) - 1);
        fixedNode[node[i]] = 1;
      }
    while (!heap.empty())
    {
      const auto [d, k, s] = heap.top();
      heap.pop();
      if (owner[k] >= 0) continue;
      owner[k] = s;
      for (int m : adj[k])
        if (owner[m] < 0)
        {
          const double dm = d + dist(nodePos[k], nodePos[m]);
          if (dm <= cap[s] && (!allowed[s] || allowed[s](nodePos[m]))) heap.emplace(dm, m, s);
        }
    }
    // Skin enclosed by capped areas (the inside of the mouth behind the lips, eye sockets
    // behind the lids) continues the area around it, still along the surface.
    int enclosed = 0;
    std::vector<char> enclosedNode(numNodes, 0);
    {
      for (int k = 0; k < numNodes; ++k)
        if (owner[k] >= 0)
          for (int m : adj[k])
            if (owner[m] < 0) heap.emplace(dist(nodePos[k], nodePos[m]), m, owner[k]);
      while (!heap.empty())
      {
        const auto [d, k, s] = heap.top();
        heap.pop();
        if (owner[k] >= 0) continue;
        owner[k] = s;
        enclosedNode[k] = 1;
        ++enclosed;
        for (int m : adj[k])
          if (owner[m] < 0) heap.emplace(d + dist(nodePos[k], nodePos[m]), m, s);
      }
    }
    if (enclosed > 0)
      out.notes.push_back(std::to_string(enclosed) +
                          " skin points lie behind the lips or lids: they take the area around "
                          "them");
    // Skin not connected to any seed (separate pieces): the Euclidean-nearest owned node.
    int unreached = 0;
    for (int k = 0; k < numNodes; ++k)
      if (owner[k] < 0) ++unreached;
    if (unreached > 0)
    {
      std::vector<int> owned;
      for (int k = 0; k < numNodes; ++k)
        if (owner[k] >= 0) owned.push_back(k);
      std::vector<int> fill(numNodes, -1);
      for (int k = 0; k < numNodes; ++k)
        if (owner[k] < 0 && !owned.empty())
        {
          int best = owned[0];
          double bestD = std::numeric_limits<double>::infinity();
          for (int m : owned)
          {
            const double dd = dist(nodePos[k], nodePos[m]);
            if (dd < bestD) bestD = dd, best = m;
          }
          fill[k] = owner[best];
        }
      for (int k = 0; k < numNodes; ++k)
        if (fill[k] >= 0) owner[k] = fill[k];
      out.notes.push_back(std::to_string(unreached) +
                          " skin points are not connected to the face: labelled by proximity");
    }
    // Enclosed skin near the mouth is the mouth's inside: the cavity areas, which the lip FAPs
    // and the jaw move the way they move the built-in face's cavity (rather than the inside
    // being dragged out through the corners with the lip-corner area).
    const V3 mouthCentre = mul(add(P3(fpCode(2, 2)), P3(fpCode(2, 3))), 0.5);
    for (int k = 0; k < numNodes; ++k)
      if (enclosedNode[k] && dist(nodePos[k], mouthCentre) < mw)
        owner[k] = -2 - (nodePos[k][1] >= mouthCentre[1] ? areaId("cavity_upper")
                                                         : areaId("cavity_lower"));
    // Node labels: the owner's area (split where its seed set splits) or a cavity area.
    std::vector<int> label(numNodes, -1);
    for (int k = 0; k < numNodes; ++k)
      if (owner[k] <= -2)
        label[k] = -2 - owner[k];
      else if (owner[k] >= 0)
        label[k] = split[owner[k]] ? areaId(split[owner[k]](nodePos[k])) : setArea[owner[k]];
    // Upper and lower lids meet at the line through the eye corners (growth alone lets one lid
    // creep round a corner into the other).
    for (int side = 0; side < 2 && fp.areas.empty(); ++side)
    {
      const int inner = side == 0 ? fpCode(3, 11) : fpCode(3, 8);
      const int outer = side == 0 ? fpCode(3, 7) : fpCode(3, 12);
      if (!has(inner) || !has(outer)) continue;
      const int up = areaId(side == 0 ? "upper_lid_l" : "upper_lid_r");
      const int down = areaId(side == 0 ? "lower_lid_l" : "lower_lid_r");
      const V3 a = P3(inner), b = P3(outer);
      for (int k = 0; k < numNodes; ++k)
        if (label[k] == up || label[k] == down)
        {
          const double t = std::clamp((nodePos[k][0] - a[0]) / (b[0] - a[0]), 0.0, 1.0);
          label[k] = nodePos[k][1] >= a[1] + t * (b[1] - a[1]) ? up : down;
        }
    }
    // Growth along the edges leaves ragged borders: a mode filter smooths them (a node takes the
    // label most frequent among itself and its neighbours when that beats its own).
    for (int pass = 0; pass < kLabelSmoothingPasses; ++pass)
    {
      std::vector<int> next = label;
      for (int k = 0; k < numNodes; ++k)
      {
        if (fixedNode[k]) continue;
        std::map<int, int> count;
        ++count[label[k]];
        for (int m : adj[k])
          ++count[label[m]];
        for (const auto& [l, c] : count)
          if (c > count.at(next[k])) next[k] = l;
      }
      label.swap(next);
    }
    // Each area one connected piece: a piece other than the one holding most of the area's seed
    // line (the largest, when none holds any) joins the area it shares most edges with.
    int strays = 0;
    for (int pass = 0; pass < 8; ++pass)
    {
      std::vector<int> comp(numNodes, -1);
      std::vector<std::vector<int>> members;
      std::vector<int> compSeeds;
      std::vector<char> compFixed;
      for (int k0 = 0; k0 < numNodes; ++k0)
      {
        if (comp[k0] >= 0) continue;
        const int c = static_cast<int>(members.size());
        members.emplace_back();
        compSeeds.push_back(0);
        compFixed.push_back(0);
        std::vector<int> stack = {k0};
        comp[k0] = c;
        while (!stack.empty())
        {
          const int k = stack.back();
          stack.pop_back();
          members[c].push_back(k);
          compSeeds[c] += seededBy[k] == label[k];
          compFixed[c] |= fixedNode[k];
          for (int m : adj[k])
            if (comp[m] < 0 && label[m] == label[k]) comp[m] = c, stack.push_back(m);
        }
      }
      std::map<int, int> keep; // label -> its piece
      for (int c = 0; c < static_cast<int>(members.size()); ++c)
      {
        const int l = label[members[c][0]];
        auto it = keep.find(l);
        if (it == keep.end() || std::pair(compSeeds[c], members[c].size()) >
                                    std::pair(compSeeds[it->second], members[it->second].size()))
          keep[l] = c;
      }
      std::vector<int> next = label;
      bool changed = false;
      for (int c = 0; c < static_cast<int>(members.size()); ++c)
      {
        const int l = label[members[c][0]];
        if (keep[l] == c || compFixed[c]) continue;
        std::map<int, int> border;
        for (int k : members[c])
          for (int m : adj[k])
            if (label[m] != l) ++border[label[m]];
        if (border.empty()) continue;
        const int target =
            std::max_element(border.begin(), border.end(),
                             [](const auto& a, const auto& b) { return a.second < b.second; })
                ->first;
        for (int k : members[c])
          next[k] = target;
        strays += static_cast<int>(members[c].size());
        changed = true;
      }
      label.swap(next);
      if (!changed) break;
    }
    if (strays > 0)
      out.notes.push_back(std::to_string(strays) +
                          " skin points in stray pieces of areas joined the area around them");
    for (vtkIdType i = 0; i < n; ++i)
      if (node[i] >= 0 && area[i] < 0) area[i] = label[node[i]];
  }

  // ---- the model contract
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, P[i].data());
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(tris.size()),
                       3 * static_cast<vtkIdType>(tris.size()));
  for (const auto& t : tris)
    polys->InsertNextCell(3, t.data());
  vtkNew<vtkPolyData> model;
  model->SetPoints(points);
  model->SetPolys(polys);
  std::vector<int> fpArray(n, -1);
  for (const auto& [code, v] : fpVertex)
    if (fpArray[v] < 0) fpArray[v] = code;
  vtkPointData* pd = model->GetPointData();
  pd->AddArray(sfae::intArray("FeaturePoint", fpArray));
  pd->AddArray(sfae::intArray("SpecificArea", area));
  pd->AddArray(sfae::intArray("Part", part));
  vtkNew<vtkUnsignedCharArray> colour;
  colour->SetName("BaseColor");
  colour->SetNumberOfComponents(3);
  colour->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const std::string& a = area[i] >= 0 ? areaNames()[area[i]] : std::string();
    std::array<unsigned char, 3> c = {222, 178, 158}; // skin
    // Lips keep the skin colour: a derived lip area is wider than the red of the lips.
    if (a.rfind("eyeball", 0) == 0)
      c = {238, 236, 230};
    else if (a.rfind("iris", 0) == 0)
      c = {86, 110, 140};
    else if (a.rfind("pupil", 0) == 0)
      c = {18, 16, 16};
    else if (a.rfind("teeth", 0) == 0)
      c = {236, 230, 214};
    else if (a == "tongue")
      c = {186, 92, 96};
    else if (a.rfind("cavity", 0) == 0)
      c = {96, 36, 40};
    for (int k = 0; k < 3; ++k)
      colour->SetTypedComponent(i, k, c[k]);
  }
  pd->AddArray(colour);
  pd->SetActiveScalars("BaseColor");

  vtkFieldData* fd = model->GetFieldData();
  vtkNew<vtkStringArray> an;
  an->SetName("SpecificAreaNames");
  for (const auto& s : areaNames())
    an->InsertNextValue(s);
  fd->AddArray(an);
  vtkNew<vtkStringArray> pn;
  pn->SetName("PartNames");
  {
    // A part the mesh does not have is listed without its name, so the rig does not look for
    // it (the lips-against-teeth rule, for one, needs teeth to be there).
    std::vector<char> present(partNames().size(), 0);
    for (vtkIdType i = 0; i < n; ++i)
      if (used[i]) present[part[i]] = 1;
    for (size_t k = 0; k < partNames().size(); ++k)
      pn->InsertNextValue(present[k] || k == Skin ? partNames()[k] : std::string());
  }
  fd->AddArray(pn);
  std::vector<int> codes;
  for (const auto& [code, p] : fpPos)
    codes.push_back(code);
  fd->AddArray(sfae::intArray("FeaturePointCodes", codes));
  vtkNew<vtkFloatArray> fpP;
  fpP->SetName("FeaturePointPositions");
  fpP->SetNumberOfComponents(3);
  for (int code : codes)
    fpP->InsertNextTuple(fpPos[code].data());
  fd->AddArray(fpP);
  vtkNew<vtkDoubleArray> fa;
  fa->SetName("FAPU");
  for (double v : {fapu.IRISD0, fapu.ES0, fapu.ENS0, fapu.MNS0, fapu.MW0})
    fa->InsertNextValue(v);
  fd->AddArray(fa);
  if (eyeC)
  {
    vtkNew<vtkFloatArray> ec;
    ec->SetName("EyeballCenters");
    ec->SetNumberOfComponents(3);
    for (int e = 0; e < 2; ++e)
      ec->InsertNextTuple((*eyeC)[e].data());
    fd->AddArray(ec);
    vtkNew<vtkFloatArray> er;
    er->SetName("EyeballRadius");
    er->InsertNextValue(static_cast<float>(eyeR));
    fd->AddArray(er);
  }
  out.notes.push_back("no forehead grid (ForeheadRow/ForeheadU): forehead wrinkles are skipped");

  out.model = vtkSmartPointer<vtkPolyData>::New();
  setOutputWithNormals(model, out.model);

  // ---- the calibration written back: everything resolved, so loading it gives this rig
  FeaturePointFile& cal = out.calibration;
  cal.vertexCount = n;
  cal.points.clear();
  for (const auto& [code, v] : fpVertex)
    cal.points[code] = {v, P[v]};
  for (int c : {spine, fpCode(11, 5)})
    if (fp.points.count(c) && !fpVertex.count(c)) cal.points[c] = fp.points.at(c);
  cal.areas.clear();
  for (vtkIdType i = 0; i < n; ++i)
    if (area[i] >= 0) cal.areas[areaNames()[area[i]]].push_back(i);
  return out;
}

} // namespace sfae
