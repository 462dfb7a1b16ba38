#include "sfaeDerivedRig.h"
#include "sfaeDerivedRigSteps.h"

#include "sfaeFaceBuilder.h"

#include "sfaeDataPath.h"
#include "sfaeFapu.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeJsonDocument.h"
#include "sfaeMath.h"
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
namespace derivedrig
{
namespace
{
using namespace vec3;
using nlohmann::json;

// Top of the spine (7.1) relative to the mean of the ear contact points
// (10.7-10.10) when the file does not give it: below them by this many ENS0 and
// behind them by this many ES0, as in the built-in face (data/face.json).
constexpr double kSpineBelowEarsEns = 0.587;
constexpr double kSpineBehindEarsEs = 0.180;

// The ear contact points 10.7-10.10 (the jaw hinge) when the file does not give
// them, as offsets in ES0 measured on the built-in face (data/face.json): from
// the mean of the same side's ear points 10.1/10.3/10.5 when those are known,
// else from the head's proportions (x out from the midline, y above the
// chin 2.1, z behind the nose base 9.15). x is outward (left points +x); the
// right twins 10.8/10.10 mirror. Checked on the ICT head: the hinge of the ear
// rule lies 0.1 cm from the one of its full file, the proportions' 0.8 cm (the
// ICT ears sit lower).
struct EarContactFactors
{
  int code;
  V3 fromEar, fromProportions;
};
constexpr std::array<EarContactFactors, 2> kEarContact = {
    {{fpCode(10, 7), {-0.106, -0.448, 0.227}, {1.127, 1.189, -1.891}},
     {fpCode(10, 9), {-0.085, 0.443, 0.223}, {1.148, 2.080, -1.895}}}};

// Points MPEG-4 defines as the midpoint of two others along a lip contour:
// estimated as the middle of the shortest path over the skin between them (the
// contour, not the chord, which cuts through the mouth).
constexpr std::array<std::array<int, 3>, 8> kContourMidpoints = {
    {{fpCode(2, 6), fpCode(2, 2), fpCode(2, 4)},
     {fpCode(2, 7), fpCode(2, 2), fpCode(2, 5)},
     {fpCode(2, 8), fpCode(2, 3), fpCode(2, 4)},
     {fpCode(2, 9), fpCode(2, 3), fpCode(2, 5)},
     {fpCode(8, 5), fpCode(8, 1), fpCode(8, 3)},
     {fpCode(8, 6), fpCode(8, 1), fpCode(8, 4)},
     {fpCode(8, 7), fpCode(8, 2), fpCode(8, 3)},
     {fpCode(8, 8), fpCode(8, 2), fpCode(8, 4)}}};

// Shortest path along the edges of `adj` from a to b (both included); empty
// when b cannot be reached.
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
      const double dm = dk + distance(pos[k], pos[m]);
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

// Passes of the mode filter over the derived skin labels: enough to straighten
// the zig-zag of growth along mesh edges, few enough not to erode a band a few
// edges wide (the lids).
constexpr int kLabelSmoothingPasses = 3;

// The position-only points: the top of the spine lies inside the neck and 11.5
// above the scalp (hair), so neither is snapped onto the mesh nor estimated
// like the others.
bool isPositionPoint(int code)
{
  return code == fpCode(7, 1) || code == fpCode(11, 5);
}

// The feature point's vertex v, with a warning that says how it was estimated.
void placeEstimate(FeaturePoints& fps, const std::vector<V3>& P, int code, long long v,
                   const std::string& how, Messages& log)
{
  fps.vertex[code] = v;
  fps.position[code] = P[v];
  std::ostringstream msg;
  msg << "feature point " << featurePointName(code) << " (" << featurePoint(code)->description
      << ") estimated " << how << ": vertex " << v << " at (" << P[v][0] << ", " << P[v][1] << ", "
      << P[v][2] << ")";
  log.warn(msg.str());
}

// The edges between skin vertices, per vertex (repeats kept).
std::vector<std::vector<int>> skinEdges(size_t n, const std::vector<Triangle>& tris,
                                        const std::vector<int>& part)
{
  std::vector<std::vector<int>> skinAdj(n);
  for (const auto& t : tris)
    for (int e = 0; e < 3; ++e)
    {
      const vtkIdType a = t[e], b = t[(e + 1) % 3];
      if (part[a] == Skin && part[b] == Skin)
        skinAdj[a].push_back(static_cast<int>(b)), skinAdj[b].push_back(static_cast<int>(a));
    }
  return skinAdj;
}

// The middle of the shortest skin path from a to b (the chord's middle,
// snapped, when there is no path).
long long contourMidpoint(const std::vector<std::vector<int>>& skinAdj, const SnapMesh& mesh,
                          const FeaturePoints& fps, int a, int b)
{
  const std::vector<V3>& P = mesh.points;
  const std::vector<int> path = shortestPath(skinAdj, P, static_cast<int>(fps.vertex.at(a)),
                                             static_cast<int>(fps.vertex.at(b)));
  if (path.size() < 2) return mesh.nearest(lerp(fps.position.at(a), fps.position.at(b), 0.5), Skin);
  double total = 0;
  for (size_t k = 1; k < path.size(); ++k)
    total += distance(P[path[k - 1]], P[path[k]]);
  double walked = 0;
  size_t k = 1;
  for (; k < path.size() && walked + distance(P[path[k - 1]], P[path[k]]) < 0.5 * total; ++k)
    walked += distance(P[path[k - 1]], P[path[k]]);
  return static_cast<long long>(path[k - 1]);
}
} // namespace

const std::vector<std::string>& areaNames()
{
  // Built from the face builder's table, the one place the names and their
  // order are written.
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

// Least-squares sphere through points: |p|^2 = 2 c.p + k, solved by the normal
// equations.
bool fitSphere(const std::vector<V3>& pts, V3& centre, double& radius)
{
  if (pts.size() < 4) return false;
  // Centred first: the normal equations are then well conditioned wherever the
  // head is.
  V3 mean{0, 0, 0};
  for (const V3& p : pts)
    mean = add(mean, p);
  mean = scale(mean, 1.0 / pts.size());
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

Surface readSurface(vtkPolyData* mesh, const FeaturePointFile& fp)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  if (fp.vertexCount && *fp.vertexCount != n)
    throw InputError(fp.path, 0,
                     "vertex_count " + std::to_string(*fp.vertexCount) + " but the mesh has " +
                         std::to_string(n) + " vertices (is this the right mesh?)");
  Surface s;
  std::vector<V3>& P = s.points;
  P.resize(n);
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (vtkIdType i = 0; i < n; ++i)
  {
    mesh->GetPoint(i, P[i].data());
    for (int c = 0; c < 3; ++c)
      lo[c] = std::min(lo[c], P[i][c]), hi[c] = std::max(hi[c], P[i][c]);
  }
  s.diagonal = distance(lo, hi);
  s.centre = scale(add(lo, hi), 0.5);
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    for (vtkIdType k = 1; k + 1 < npts; ++k)
      s.triangles.push_back({ids[0], ids[k], ids[k + 1]});
  return s;
}

PartLabels assignParts(vtkIdType n, const MeshGroups& groups, const FeaturePointFile& fp)
{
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
  PartLabels out;
  out.part.assign(n, Skin);
  out.dropped.assign(n, 0);
  out.splitTeeth.assign(n, 0);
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
    if (key == "drop") out.dropGroups.insert(g.begin(), g.end());
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (!in[i]) continue;
      if (key == "drop")
        out.dropped[i] = 1;
      else if (key == "teeth")
        out.part[i] = TeethUpper, out.splitTeeth[i] = 1;
      else
        out.part[i] = partId(key);
    }
  }
  return out;
}

std::vector<Triangle> dropTriangles(const std::vector<Triangle>& tris, const MeshGroups& groups,
                                    const PartLabels& parts, Messages& log)
{
  // By group when the mesh says which face is in which group, else by corner.
  const std::vector<char>& dropped = parts.dropped;
  std::vector<Triangle> kept;
  for (size_t t = 0; t < tris.size(); ++t)
  {
    const bool drop = t < groups.triangleGroup.size()
                          ? parts.dropGroups.count(groups.triangleGroup[t]) > 0
                          : (dropped[tris[t][0]] && dropped[tris[t][1]] && dropped[tris[t][2]]);
    if (!drop) kept.push_back(tris[t]);
  }
  if (kept.size() != tris.size())
    log.notes.push_back("dropped " + std::to_string(tris.size() - kept.size()) +
                        " triangles of the 'drop' groups");
  if (kept.empty()) log.lines.fail("parts.drop", "every triangle of the mesh is dropped");
  return kept;
}

std::vector<char> usedVertices(vtkIdType n, const std::vector<Triangle>& tris)
{
  std::vector<char> used(n, 0);
  for (const auto& t : tris)
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  return used;
}

long long SnapMesh::nearest(const V3& p, int wantPart) const
{
  const std::vector<int>& part = parts.part;
  const std::vector<char>& splitTeeth = parts.splitTeeth;
  const vtkIdType n = static_cast<vtkIdType>(points.size());
  long long best = -1;
  double bestD = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2 && best < 0; ++pass)
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (!used[i] || (pass == 0 && part[i] != wantPart && !splitTeeth[i])) continue;
      if (pass == 0 && splitTeeth[i] && wantPart != TeethUpper && wantPart != TeethLower) continue;
      const double d = distance(points[i], p);
      if (d < bestD) bestD = d, best = i;
    }
  return best;
}

int partOfFeaturePoint(int code)
{
  if (code == fpCode(3, 5)) return static_cast<int>(EyeL);
  if (code == fpCode(3, 6)) return static_cast<int>(EyeR);
  if (fpGroup(code) == 6) return static_cast<int>(Tongue);
  if (code == fpCode(9, 8) || code == fpCode(9, 10)) return static_cast<int>(TeethUpper);
  if (code == fpCode(9, 9) || code == fpCode(9, 11)) return static_cast<int>(TeethLower);
  return static_cast<int>(Skin);
}

std::optional<V3> FeaturePoints::at(int code) const
{
  auto it = position.find(code);
  if (it == position.end()) return std::nullopt;
  return it->second;
}

FeaturePoints snapFeaturePoints(const FeaturePointFile& fp, const SnapMesh& mesh, double diagonal,
                                Messages& log)
{
  const std::vector<V3>& P = mesh.points;
  const long long n = static_cast<long long>(P.size());
  const double snapWarn = fp.snapWarningDistance ? *fp.snapWarningDistance : 0.01 * diagonal;
  FeaturePoints out;
  for (const auto& [code, e] : fp.points)
  {
    const std::string name = featurePointName(code);
    if (isPositionPoint(code) && !e.vertex)
    {
      // A given position is used as it is.
      out.position[code] = *e.position;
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
      if (v >= 0 && distance(P[v], *e.position) > snapWarn)
      {
        const long long s = mesh.nearest(*e.position, partOfFeaturePoint(code));
        log.warn("FP " + name + ": vertex " + std::to_string(v) + " lies " +
                 std::to_string(distance(P[v], *e.position)) +
                 " from the given position (renumbered mesh?); snapped to vertex " +
                 std::to_string(s));
        v = s;
      }
      else if (v < 0)
      {
        v = mesh.nearest(*e.position, partOfFeaturePoint(code));
        const double d = distance(P[v], *e.position);
        if (d > snapWarn)
          log.warn("FP " + name + ": the nearest vertex (" + std::to_string(v) + ") is " +
                   std::to_string(d) + " from the given position");
      }
    }
    out.vertex[code] = v;
    out.position[code] = P[v];
  }
  return out;
}

double midlineX(const FeaturePoints& fps, double fallback)
{
  double sum = 0;
  int count = 0;
  for (const auto& [code, p] : fps.position)
  {
    const FeaturePointInfo* info = featurePoint(code);
    if (!info || isPositionPoint(code)) continue;
    if (info->side == 'M')
      sum += p[0], ++count;
    else if (info->side == 'L' && fps.has(mirrorFeaturePoint(code)))
      sum += 0.5 * (p[0] + fps.position.at(mirrorFeaturePoint(code))[0]), ++count;
  }
  return count > 0 ? sum / count : fallback;
}

void estimateMirroredAndContourPoints(FeaturePoints& fps, const SnapMesh& mesh,
                                      const std::vector<Triangle>& triangles, double midX,
                                      Messages& log)
{
  const std::vector<std::vector<int>> skinAdj =
      skinEdges(mesh.points.size(), triangles, mesh.parts.part);
  // Repeated: a mirrored point can complete a midpoint's pair and the other way
  // round.
  for (bool changed = true; changed;)
  {
    changed = false;
    for (const FeaturePointInfo& info : featurePointTable())
    {
      const int code = info.code;
      if (fps.has(code) || isPositionPoint(code)) continue;
      const int twin = mirrorFeaturePoint(code);
      if (info.side != 'M' && fps.vertex.count(twin))
      {
        const V3 t = fps.position[twin];
        std::ostringstream how;
        how << "by mirroring " << featurePointName(twin) << " across the midline x = " << midX;
        placeEstimate(fps, mesh.points, code,
                      mesh.nearest({2 * midX - t[0], t[1], t[2]}, partOfFeaturePoint(code)),
                      how.str(), log);
        changed = true;
        continue;
      }
      for (const auto& [c, a, b] : kContourMidpoints)
        if (c == code && fps.vertex.count(a) && fps.vertex.count(b))
        {
          placeEstimate(fps, mesh.points, code, contourMidpoint(skinAdj, mesh, fps, a, b),
                        "as the midpoint of " + featurePointName(a) + " and " +
                            featurePointName(b) + " along the lip contour",
                        log);
          changed = true;
        }
    }
  }
}

Fapu resolveFapu(const FeaturePointFile& fp, const FeaturePoints& fps)
{
  const std::string& file = fp.path;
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
            auto p = fps.at(code);
            if (!p) return std::nullopt;
            return Vec3{(*p)[0], (*p)[1], (*p)[2]};
          });
    }
    catch (const std::exception& e)
    {
      // measureFapu's message already says what it could not do and which
      // points are missing.
      throw InputError(file, 0, e.what());
    }
  }
  if (!fapu.valid())
    throw InputError(file, 0,
                     "the FAPU are not all positive (" + describeFapu(fapu) +
                         "): check the frame (+x = the face's left, +y up)");
  return fapu;
}

void estimateEarContacts(FeaturePoints& fps, const SnapMesh& mesh, const Fapu& fapu, double midX,
                         Messages& log)
{
  auto& fpPos = fps.position;
  for (int side = 0; side < 2; ++side)
    for (const EarContactFactors& f : kEarContact)
    {
      const int code = side == 0 ? f.code : mirrorFeaturePoint(f.code);
      if (fps.has(code)) continue;
      const double out = side == 0 ? 1 : -1, es = fapu.ES0;
      const int top = fpCode(10, 1 + side), back = fpCode(10, 3 + side),
                lobe = fpCode(10, 5 + side);
      V3 p;
      std::string how;
      if (fps.has(top) && fps.has(back) && fps.has(lobe))
      {
        const V3 ear = scale(add(add(fpPos[top], fpPos[back]), fpPos[lobe]), 1.0 / 3);
        p = {ear[0] + out * f.fromEar[0] * es, ear[1] + f.fromEar[1] * es,
             ear[2] + f.fromEar[2] * es};
        how = "from the ear points " + featurePointName(top) + ", " + featurePointName(back) +
              ", " + featurePointName(lobe);
      }
      else if (fps.has(fpCode(2, 1)) && fps.has(fpCode(9, 15)))
      {
        p = {midX + out * f.fromProportions[0] * es,
             fpPos[fpCode(2, 1)][1] + f.fromProportions[1] * es,
             fpPos[fpCode(9, 15)][2] + f.fromProportions[2] * es};
        how = "from the head's proportions (no ear points 10.1-10.6: from 2.1, "
              "9.15 and ES0, as on "
              "the built-in face)";
      }
      else
        continue;
      placeEstimate(fps, mesh.points, code, mesh.nearest(p, Skin), how, log);
    }
}

void requireJawPoints(const RigConfig& rig, const FeaturePoints& fps, const std::string& file)
{
  std::set<int> hard = {rig.jaw.referenceFp};
  for (int c : rig.jaw.hingeFps)
    hard.insert(c);
  for (const auto& [name, a] : rig.jaw.areas)
    for (const auto& f : a.fades)
      hard.insert(f.featurePoint);
  std::string missing;
  for (int c : hard)
    if (!fps.has(c)) missing += (missing.empty() ? "" : ", ") + featurePointName(c);
  if (!missing.empty())
    throw InputError(file, 0,
                     "missing feature points " + missing +
                         ": the jaw (open_jaw, thrust_jaw, shift_jaw) cannot work without "
                         "them (rigid.json: reference point, hinge, fades) and nothing "
                         "estimates them: give 2.1 (bottom of the chin) and an inner lip "
                         "corner 2.4 or 2.5 (the other is mirrored); the ear contact points "
                         "10.7-10.10 follow from the ear points 10.1-10.6 or from 2.1 and "
                         "9.15");
}

std::vector<int> positionOnlyPoints(const FeaturePoints& fps)
{
  std::vector<int> virtualFps;
  for (int c : {fpCode(7, 1), fpCode(11, 5)})
    if (fps.has(c) && !fps.vertex.count(c)) virtualFps.push_back(c);
  return virtualFps;
}

void estimateSpine(FeaturePoints& fps, const RigConfig& rig, const Fapu& fapu,
                   std::vector<int>& virtualFps, Messages& log)
{
  const int spine = fpCode(7, 1);
  if (fps.has(spine)) return;
  // Behind and below the ear contact points, on the midline: the
  // atlanto-occipital joint. The factors are those of the built-in face
  // (face.json), in FAPU.
  auto& fpPos = fps.position;
  V3 ears{0, 0, 0};
  for (int c : rig.jaw.hingeFps)
    ears = add(ears, *fps.at(c));
  ears = scale(ears, 1.0 / rig.jaw.hingeFps.size());
  fpPos[spine] = {0.0, ears[1] - kSpineBelowEarsEns * fapu.ENS0,
                  ears[2] - kSpineBehindEarsEs * fapu.ES0};
  virtualFps.push_back(spine);
  log.notes.push_back("head pivot 7.1 estimated behind the ear contact points at (" +
                      std::to_string(fpPos[spine][0]) + ", " + std::to_string(fpPos[spine][1]) +
                      ", " + std::to_string(fpPos[spine][2]) + ")");
}

std::vector<std::string> parkMissingPoints(FeaturePoints& fps, const RigConfig& rig,
                                           const V3& centre, std::vector<int>& virtualFps,
                                           Messages& log)
{
  const std::array<bool, 68>& rigid = rig.rigidFaps;
  std::vector<std::string> off;
  std::map<int, std::vector<std::string>> lost;
  for (const FapInfo& f : fapTable())
    for (int c : {f.featurePoint, f.featurePoint2})
      if (c > 0 && !fps.has(c)) lost[c].push_back(std::string(f.name));
  for (const auto& [code, faps] : lost)
  {
    std::string list;
    for (const auto& f : faps)
      list += (list.empty() ? "" : ", ") + f;
    log.warn("missing feature point " + featurePointName(code) + " (" +
             std::string(featurePoint(code)->description) + "): " + list +
             " cannot work without it and will move nothing");
    // Parked inside the head with a vanishing area of influence, so the rig
    // still builds.
    fps.position[code] = centre;
    virtualFps.push_back(code);
    for (const FapInfo& f : fapTable())
      if ((f.featurePoint == code || f.featurePoint2 == code) && f.kind == FapKind::Translation &&
          !rigid[f.number - 1])
        off.push_back(std::string(f.name));
  }
  return off;
}

std::string influenceOverrides(const std::vector<std::string>& switchedOff,
                               const std::string& fapOverrides)
{
  if (switchedOff.empty() && fapOverrides.empty()) return {};
  json merged = json::object();
  for (const std::string& name : switchedOff)
    merged[name] = {{"radii", {1e-6, 1e-6, 1e-6}}, {"unit", "cm"}};
  if (!fapOverrides.empty())
  {
    const json given = json::parse(fapOverrides);
    for (auto it = given.begin(); it != given.end(); ++it)
      for (auto kt = it->begin(); kt != it->end(); ++kt)
        merged[it.key()][kt.key()] = *kt;
  }
  return merged.dump();
}

void splitTeethRows(PartLabels& parts, const std::vector<Triangle>& tris, const std::vector<V3>& P,
                    const FeaturePoints& fps, double mouthY)
{
  // Split by connected piece (each tooth or row is its own piece) at the line
  // between the rows, so an overbite does not give upper teeth to the jaw.
  const std::vector<char>& splitTeeth = parts.splitTeeth;
  const vtkIdType n = static_cast<vtkIdType>(P.size());
  double splitY = mouthY;
  if (fps.has(fpCode(9, 10)) && fps.has(fpCode(9, 11)))
    splitY = 0.5 * (fps.position.at(fpCode(9, 10))[1] + fps.position.at(fpCode(9, 11))[1]);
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
      parts.part[i] = s.first / s.second >= splitY ? TeethUpper : TeethLower;
    }
}

Eyeballs fitEyeballs(const FeaturePointFile& fp, const std::vector<V3>& P,
                     const std::vector<char>& used, const std::vector<int>& part, Messages& log)
{
  Eyeballs out;
  if (fp.eyeballCenters && fp.eyeballRadius)
  {
    out.centres = *fp.eyeballCenters, out.radius = *fp.eyeballRadius;
    return out;
  }
  const vtkIdType n = static_cast<vtkIdType>(P.size());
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
    out.centres = c, out.radius = 0.5 * (r[0] + r[1]);
  else
    log.notes.push_back("no eyeball parts (parts.eyeball_l/_r): the eyes do not turn; "
                        "eyeball FAPs 23-30 are skipped");
  return out;
}

std::vector<int> innerPartAreas(const std::vector<V3>& P, const std::vector<int>& part,
                                const Eyeballs& eyes, const FeaturePoints& fps, const Fapu& fapu,
                                double mouthY, const std::string& file)
{
  const vtkIdType n = static_cast<vtkIdType>(P.size());
  std::vector<int> area(n, -1);
  if (eyes.centres)
  {
    const double eyeR = eyes.radius;
    const double irisAngle = std::asin(std::min(1.0, 0.5 * fapu.IRISD0 / eyeR));
    for (int e = 0; e < 2; ++e)
    {
      const V3 c = (*eyes.centres)[e];
      V3 axis = sub(fps.position.at(e == 0 ? fpCode(3, 5) : fpCode(3, 6)), c);
      const double l = norm(axis);
      if (!(l > 1e-9)) throw InputError(file, 0, "a pupil FP lies at its eyeball's centre");
      axis = scale(axis, 1 / l);
      const int ball = areaId(e == 0 ? "eyeball_l" : "eyeball_r");
      for (vtkIdType i = 0; i < n; ++i)
        if (part[i] == (e == 0 ? EyeL : EyeR))
        {
          const V3 u = sub(P[i], c);
          const double ul = norm(u);
          const double ang = ul > 0 ? std::acos(std::clamp(dot(u, axis) / ul, -1.0, 1.0)) : kPi;
          // Pupil: 40% of the iris radius, the middle of rigid.json's dilation
          // range. The margin keeps a ring built exactly at the iris edge on
          // the iris.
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
  return area;
}

void applyFileAreas(std::vector<int>& area, const FeaturePointFile& fp)
{
  const long long n = static_cast<long long>(area.size());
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
}

int SkinGraph::nearest(const V3& p) const
{
  int best = -1;
  double bestD = std::numeric_limits<double>::infinity();
  for (int k = 0; k < size(); ++k)
  {
    const double d = distance(position[k], p);
    if (d < bestD) bestD = d, best = k;
  }
  return best;
}

SkinGraph buildSkinGraph(const Surface& surface, const std::vector<Triangle>& tris,
                         const std::vector<char>& used, const std::vector<int>& part)
{
  const std::vector<V3>& P = surface.points;
  const vtkIdType n = static_cast<vtkIdType>(P.size());
  SkinGraph g;
  std::map<std::array<long long, 3>, int> byPos;
  g.node.assign(n, -1);
  int numNodes = 0;
  // Seams of separately modelled pieces (face and back of the head) are often a
  // hair apart.
  const double q = 1e-4 * surface.diagonal;
  for (vtkIdType i = 0; i < n; ++i)
    if (used[i] && part[i] == Skin)
    {
      std::array<long long, 3> key;
      for (int c = 0; c < 3; ++c)
        key[c] = std::llround(P[i][c] / q);
      auto [it, fresh] = byPos.emplace(key, numNodes);
      if (fresh) ++numNodes;
      g.node[i] = it->second;
    }
  g.position.resize(numNodes);
  for (vtkIdType i = 0; i < n; ++i)
    if (g.node[i] >= 0) g.position[g.node[i]] = P[i];
  g.adjacent.resize(numNodes);
  for (const auto& t : tris)
    for (int e = 0; e < 3; ++e)
    {
      const int a = g.node[t[e]], b = g.node[t[(e + 1) % 3]];
      if (a >= 0 && b >= 0 && a != b) g.adjacent[a].push_back(b), g.adjacent[b].push_back(a);
    }
  for (auto& a : g.adjacent)
  {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return g;
}

bool SeedPoints::ok(std::initializer_list<int> codes) const
{
  for (int c : codes)
    if (!fps.has(c) || std::find(virtualFps.begin(), virtualFps.end(), c) != virtualFps.end())
      return false;
  return true;
}

std::vector<V3> SeedPoints::lineOf(std::initializer_list<int> codes) const
{
  std::vector<V3> l;
  for (int c : codes)
    if (ok({c})) l.push_back(at(c));
  return l;
}

std::vector<V3> nasolabialFold(const SeedPoints& pts, const Fapu& fapu, int side)
{
  const int L = side == 0 ? 1 : 0;
  const double out = side == 0 ? 1 : -1; // +x is the face's left
  auto c = [&](int g, int leftIndex) { return fpCode(g, leftIndex + (L ? 0 : 1)); };
  if (!(pts.ok({c(9, 1), c(8, 3)}) && pts.ok({fpCode(8, 1), fpCode(8, 2)}))) return {};
  const double mw = fapu.MW0, mns = fapu.MNS0;
  const V3 corner = pts.at(c(8, 3));
  return {add(pts.at(c(9, 1)), V3{out * 0.04 * mw, 0, 0}),
          add(corner, V3{out * 0.12 * mw, 0.35 * mns, 0}),
          add(corner, V3{out * 0.10 * mw, -0.7 * mns, 0})};
}

double sideOfFold(const std::vector<V3>& fold, const V3& p)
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
}

void addSideSeeds(std::vector<AreaSeeds>& seeds, const SeedPoints& pts, const Fapu& fapu, int side)
{
  const double es = fapu.ES0, mw = fapu.MW0, mns = fapu.MNS0;
  const double inf = std::numeric_limits<double>::infinity();
  const int L = side == 0 ? 1 : 0; // FP index offset: odd = left, even = right
  const std::string s = side == 0 ? "_l" : "_r";
  auto c = [&](int g, int leftIndex) { return fpCode(g, leftIndex + (L ? 0 : 1)); };
  auto ok = [&](std::initializer_list<int> codes) { return pts.ok(codes); };
  auto lineOf = [&](std::initializer_list<int> codes) { return pts.lineOf(codes); };
  auto P3 = [&](int code) { return pts.at(code); };
  // Brows: a band along the brow ridge through inner, top and outer point.
  seeds.push_back({"brow" + s, {lineOf({c(4, 1), c(4, 3), c(4, 5)})}, 0.08 * es, {}, {}});
  // Lids: along the lid margin from corner to corner (3.11/3.8 inner, 3.7/3.12
  // outer) through the margin's centre, and the outer lid centre; kept between
  // the corners (plus a little): beyond them is cheek and temple.
  const int inner = side == 0 ? fpCode(3, 11) : fpCode(3, 8);
  const int outer = side == 0 ? fpCode(3, 7) : fpCode(3, 12);
  for (const auto& [lid, margin, fold] :
       {std::tuple{"upper_lid", c(3, 1), c(3, 13)}, std::tuple{"lower_lid", c(3, 3), c(3, 9)}})
  {
    AreaSeeds a{lid + s, {lineOf({inner, margin, outer}), lineOf({fold})}, 0.18 * es, {}, {}};
    if (ok({inner, outer}))
    {
      const double x0 = std::min(P3(inner)[0], P3(outer)[0]) - 0.03 * es;
      const double x1 = std::max(P3(inner)[0], P3(outer)[0]) + 0.03 * es;
      a.allowed = [x0, x1](const V3& p) { return p[0] >= x0 && p[0] <= x1; };
    }
    seeds.push_back(std::move(a));
  }
  seeds.push_back({"lip_corner" + s, {lineOf({c(2, 4)}), lineOf({c(8, 3)})}, 0.14 * mw, {}, {}});
  {
    // The cheek stops at the brow's tail: the temple above it is scalp, as on
    // the built-in face.
    AreaSeeds a{"cheek" + s, {lineOf({c(5, 3), c(5, 1)})}, inf, {}, {}};
    if (ok({c(4, 5)}))
    {
      const double top = P3(c(4, 5))[1];
      a.allowed = [top](const V3& p) { return p[1] <= top; };
    }
    seeds.push_back(std::move(a));
  }
  {
    // The jaw: its corner 2.13 and towards the chin's corner; below the cheek
    // centre, halfway down to the chin corner, its front.
    std::vector<V3> l;
    if (ok({c(5, 1), c(2, 11)})) l.push_back(lerp(P3(c(5, 1)), P3(c(2, 11)), 0.5));
    if (ok({c(2, 11), c(2, 13)})) l.push_back(lerp(P3(c(2, 11)), P3(c(2, 13)), 0.5));
    if (ok({c(2, 13)})) l.push_back(P3(c(2, 13)));
    // Below the mouth's height (plus a little, as on the built-in face): above
    // it, the side of the face is cheek.
    AreaSeeds a{"jaw" + s, {l}, inf, {}, {}};
    if (ok({c(2, 4)}))
    {
      const double top = P3(c(2, 4))[1] + 0.42 * mns;
      a.allowed = [top](const V3& p) { return p[1] <= top; };
    }
    seeds.push_back(std::move(a));
  }
  seeds.push_back({"ear" + s, {lineOf({c(10, 1), c(10, 3), c(10, 5)})}, 0.45 * es, {}, {}});
  // The nasolabial fold: a band around its line, its part on the mouth's side
  // the inner area, on the cheek's side the outer one.
  const std::vector<V3> fold = nasolabialFold(pts, fapu, side);
  if (!fold.empty())
  {
    const V3 mouth = lerp(P3(fpCode(8, 1)), P3(fpCode(8, 2)), 0.5);
    auto sideOf = [fold](const V3& p) { return sideOfFold(fold, p); };
    const bool mouthPositive = sideOf(mouth) > 0;
    AreaSeeds a{"nasolabial_outer" + s, {fold}, 0.16 * mw, {}, {}};
    const std::string innerName = "nasolabial_inner" + s, outerName = "nasolabial_outer" + s;
    a.split = [sideOf, mouthPositive, innerName, outerName](const V3& p)
    { return (sideOf(p) > 0) == mouthPositive ? innerName : outerName; };
    seeds.push_back(std::move(a));
  }
}

void addMidlineSeeds(std::vector<AreaSeeds>& seeds, const SeedPoints& pts, const Fapu& fapu)
{
  const double es = fapu.ES0, mw = fapu.MW0;
  const double inf = std::numeric_limits<double>::infinity();
  auto lineOf = [&](std::initializer_list<int> codes) { return pts.lineOf(codes); };
  seeds.push_back({"upper_lip",
                   {lineOf({fpCode(8, 6), fpCode(8, 9), fpCode(8, 1), fpCode(8, 10), fpCode(8, 5)}),
                    lineOf({fpCode(2, 7), fpCode(2, 2), fpCode(2, 6)})},
                   0.3 * mw,
                   {},
                   {}});
  seeds.push_back({"lower_lip",
                   {lineOf({fpCode(8, 8), fpCode(8, 2), fpCode(8, 7)}),
                    lineOf({fpCode(2, 9), fpCode(2, 3), fpCode(2, 8)})},
                   0.3 * mw,
                   {},
                   {}});
  seeds.push_back(
      {"nose",
       {lineOf({fpCode(9, 7), fpCode(9, 12), fpCode(9, 6)}),
        lineOf({fpCode(9, 12), fpCode(9, 3), fpCode(9, 15)}),
        lineOf({fpCode(9, 7), fpCode(9, 13), fpCode(9, 1)}),
        lineOf({fpCode(9, 6), fpCode(9, 14), fpCode(9, 2)}),
        lineOf({fpCode(9, 1), fpCode(9, 5), fpCode(9, 15), fpCode(9, 4), fpCode(9, 2)})},
       0.16 * es,
       {},
       {}});
  seeds.push_back({"chin",
                   {lineOf({fpCode(2, 11), fpCode(2, 1), fpCode(2, 12)}),
                    lineOf({fpCode(2, 10), fpCode(2, 1)})},
                   inf,
                   {},
                   {}});
}

void addForeheadAndScalpSeeds(std::vector<AreaSeeds>& seeds, const SeedPoints& pts,
                              const Fapu& fapu, double midX, const V3& centre,
                              const SkinGraph& graph)
{
  // Forehead: from the brows up to the hairline (11.3, 11.1, 11.2; without
  // them 1.2 ENS0 above the brows), seeded along two lines between them, and
  // never above the hairline, beyond its corners or behind it: that is the
  // scalp, seeded just above the hairline and at the skull's top and back.
  const double es = fapu.ES0, ens = fapu.ENS0;
  const double inf = std::numeric_limits<double>::infinity();
  auto ok = [&](std::initializer_list<int> codes) { return pts.ok(codes); };
  auto P3 = [&](int code) { return pts.at(code); };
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
  AreaSeeds fh{"forehead", {}, inf, {}, {}};
  AreaSeeds scalp{"scalp", {}, inf, {}, {}};
  if (!hair.empty())
  {
    for (double t : {0.4, 0.75})
    {
      std::vector<V3> l;
      for (size_t k = 0; k < hair.size(); ++k)
        l.push_back(lerp(brows[k], hair[k], t));
      fh.lines.push_back(l);
    }
    std::vector<V3> above;
    for (size_t k = 0; k < hair.size(); ++k)
      above.push_back(lerp(brows[k], hair[k], 1.3));
    scalp.lines.push_back(above);
    // The hairline's height by x (flat beyond its ends), its back and its
    // width.
    std::vector<V3> h = hair;
    std::sort(h.begin(), h.end(), [](const V3& a, const V3& b) { return a[0] < b[0]; });
    double zBack = inf, halfWidth = 0;
    for (const V3& p : h)
      zBack = std::min(zBack, p[2]), halfWidth = std::max(halfWidth, std::abs(p[0] - midX));
    zBack -= 0.1 * es;
    halfWidth += 0.1 * es;
    const double x0 = midX, margin = 0.03 * es;
    // Its sides: above the brows' tails or the hairline's ends, whichever lies
    // further out (the temples beyond are scalp).
    for (int tail : {fpCode(4, 5), fpCode(4, 6)})
      if (ok({tail})) halfWidth = std::max(halfWidth, std::abs(P3(tail)[0] - midX) + 0.1 * es);
    fh.allowed = [h, zBack, halfWidth, x0, margin](const V3& p)
    {
      double y = h.front()[1];
      if (p[0] >= h.back()[0])
        y = h.back()[1];
      else
        for (size_t k = 0; k + 1 < h.size(); ++k)
          if (p[0] >= h[k][0] && p[0] <= h[k + 1][0])
            y = h[k][1] +
                (h[k + 1][1] - h[k][1]) * (p[0] - h[k][0]) / std::max(h[k + 1][0] - h[k][0], 1e-12);
      return p[1] <= y + margin && p[2] >= zBack && std::abs(p[0] - x0) <= halfWidth;
    };
  }
  for (int c : {fpCode(11, 4), fpCode(11, 6)})
    if (ok({c})) scalp.lines.push_back({P3(c)});
  // The skin's top and back always seed the scalp, so a head without 11.x is
  // covered.
  V3 top = centre, back = centre;
  for (int k = 0; k < graph.size(); ++k)
  {
    const V3& p = graph.position[k];
    if (p[1] > top[1]) top = p;
    if (p[2] < back[2] && p[1] > P3(fpCode(3, 5))[1]) back = p;
  }
  scalp.lines.push_back({top});
  scalp.lines.push_back({back});
  seeds.push_back(std::move(fh));
  seeds.push_back(std::move(scalp));
}

void addNeckSeeds(std::vector<AreaSeeds>& seeds, const SeedPoints& pts, const Fapu& fapu)
{
  // Under the chin and below the ear lobes (snapped onto the skin there).
  const double es = fapu.ES0, ens = fapu.ENS0;
  const V3 chin = pts.at(fpCode(2, 1));
  std::vector<std::vector<V3>> l = {{add(chin, V3{0, -0.8 * ens, -0.7 * es})}};
  for (int c : {fpCode(10, 7), fpCode(10, 8)})
    l.push_back({add(pts.at(c), V3{0, -1.2 * ens, -0.2 * es})});
  seeds.push_back({"neck", l, std::numeric_limits<double>::infinity(), {}, {}});
}

std::vector<AreaSeeds> seedAreas(const SeedPoints& pts, const Fapu& fapu, double midX,
                                 const V3& centre, const SkinGraph& graph)
{
  std::vector<AreaSeeds> seeds;
  for (int side = 0; side < 2; ++side)
    addSideSeeds(seeds, pts, fapu, side);
  addMidlineSeeds(seeds, pts, fapu);
  addForeheadAndScalpSeeds(seeds, pts, fapu, midX, centre, graph);
  addNeckSeeds(seeds, pts, fapu);
  return seeds;
}

namespace
{
using GrowthItem = std::tuple<double, int, int>; // distance, node, seed-set index
using GrowthHeap =
    std::priority_queue<GrowthItem, std::vector<GrowthItem>, std::greater<GrowthItem>>;
} // namespace

Growth growAreas(const SkinGraph& graph, const std::vector<AreaSeeds>& seeds,
                 const std::vector<int>& area, double es)
{
  const int numNodes = graph.size();
  const std::vector<V3>& nodePos = graph.position;
  const double inf = std::numeric_limits<double>::infinity();
  GrowthHeap heap;
  Growth g;
  g.owner.assign(numNodes, -1);
  std::vector<double> cap;
  std::vector<std::function<bool(const V3&)>> allowed;
  g.seededBy.assign(numNodes, -1);
  g.fixedNode.assign(numNodes, 0);
  for (const AreaSeeds& s : seeds)
  {
    const int a = areaId(s.area);
    const int idx = static_cast<int>(g.setArea.size());
    g.setArea.push_back(a);
    cap.push_back(s.cap);
    allowed.push_back(s.allowed);
    g.split.push_back(s.split);
    for (const std::vector<V3>& l : s.lines)
    {
      // Sampled densely (much closer than any cap) and each sample snapped onto
      // the skin: straight in the face's view, where edge paths zig-zag with
      // the mesh's grid.
      for (size_t j = 0; j < l.size(); ++j)
      {
        const V3 from = l[j], to = j + 1 < l.size() ? l[j + 1] : l[j];
        const int steps =
            std::max(1, static_cast<int>(std::ceil(distance(from, to) / (0.02 * es))));
        for (int t = 0; t <= steps; ++t)
        {
          const int k = graph.nearest(lerp(from, to, static_cast<double>(t) / steps));
          if (k < 0) continue;
          heap.emplace(0.0, k, idx);
          if (g.seededBy[k] < 0) g.seededBy[k] = a;
        }
      }
    }
  }
  const vtkIdType n = static_cast<vtkIdType>(graph.node.size());
  for (vtkIdType i = 0; i < n; ++i)
    if (graph.node[i] >= 0 && area[i] >= 0)
    {
      g.setArea.push_back(area[i]);
      cap.push_back(inf);
      allowed.emplace_back();
      g.split.emplace_back();
      heap.emplace(0.0, graph.node[i], static_cast<int>(g.setArea.size()) - 1);
      g.fixedNode[graph.node[i]] = 1;
    }
  std::vector<int>& owner = g.owner;
  while (!heap.empty())
  {
    const auto [d, k, s] = heap.top();
    heap.pop();
    if (owner[k] >= 0) continue;
    owner[k] = s;
    for (int m : graph.adjacent[k])
      if (owner[m] < 0)
      {
        const double dm = d + distance(nodePos[k], nodePos[m]);
        if (dm <= cap[s] && (!allowed[s] || allowed[s](nodePos[m]))) heap.emplace(dm, m, s);
      }
  }
  return g;
}

std::vector<char> fillEnclosed(const SkinGraph& graph, std::vector<int>& owner)
{
  // The inside of the mouth behind the lips and the eye sockets behind the lids
  // continue the area around them, still along the surface.
  const int numNodes = graph.size();
  const std::vector<V3>& nodePos = graph.position;
  GrowthHeap heap;
  std::vector<char> enclosedNode(numNodes, 0);
  for (int k = 0; k < numNodes; ++k)
    if (owner[k] >= 0)
      for (int m : graph.adjacent[k])
        if (owner[m] < 0) heap.emplace(distance(nodePos[k], nodePos[m]), m, owner[k]);
  while (!heap.empty())
  {
    const auto [d, k, s] = heap.top();
    heap.pop();
    if (owner[k] >= 0) continue;
    owner[k] = s;
    enclosedNode[k] = 1;
    for (int m : graph.adjacent[k])
      if (owner[m] < 0) heap.emplace(d + distance(nodePos[k], nodePos[m]), m, s);
  }
  return enclosedNode;
}

int fillUnreached(const SkinGraph& graph, std::vector<int>& owner)
{
  // Separate pieces of skin have no seed of their own.
  const int numNodes = graph.size();
  const std::vector<V3>& nodePos = graph.position;
  int unreached = 0;
  for (int k = 0; k < numNodes; ++k)
    if (owner[k] < 0) ++unreached;
  if (unreached == 0) return 0;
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
        const double dd = distance(nodePos[k], nodePos[m]);
        if (dd < bestD) bestD = dd, best = m;
      }
      fill[k] = owner[best];
    }
  for (int k = 0; k < numNodes; ++k)
    if (fill[k] >= 0) owner[k] = fill[k];
  return unreached;
}

void mouthInsideToCavity(const SkinGraph& graph, std::vector<int>& owner,
                         const std::vector<char>& enclosed, const V3& mouthCentre, double mw)
{
  // The lip FAPs and the jaw move the cavity areas the way they move the
  // built-in face's cavity (rather than the inside being dragged out through
  // the corners with the lip-corner area).
  const std::vector<V3>& nodePos = graph.position;
  for (int k = 0; k < graph.size(); ++k)
    if (enclosed[k] && distance(nodePos[k], mouthCentre) < mw)
      owner[k] =
          -2 - (nodePos[k][1] >= mouthCentre[1] ? areaId("cavity_upper") : areaId("cavity_lower"));
}

std::vector<int> nodeLabels(const SkinGraph& graph, const Growth& growth)
{
  const std::vector<int>& owner = growth.owner;
  std::vector<int> label(graph.size(), -1);
  for (int k = 0; k < graph.size(); ++k)
    if (owner[k] <= -2)
      label[k] = -2 - owner[k];
    else if (owner[k] >= 0)
      label[k] = growth.split[owner[k]] ? areaId(growth.split[owner[k]](graph.position[k]))
                                        : growth.setArea[owner[k]];
  return label;
}

void separateLids(std::vector<int>& label, const SkinGraph& graph, const FeaturePoints& fps)
{
  // Growth alone lets one lid creep round a corner into the other.
  const std::vector<V3>& nodePos = graph.position;
  for (int side = 0; side < 2; ++side)
  {
    const int inner = side == 0 ? fpCode(3, 11) : fpCode(3, 8);
    const int outer = side == 0 ? fpCode(3, 7) : fpCode(3, 12);
    if (!fps.has(inner) || !fps.has(outer)) continue;
    const int up = areaId(side == 0 ? "upper_lid_l" : "upper_lid_r");
    const int down = areaId(side == 0 ? "lower_lid_l" : "lower_lid_r");
    const V3 a = fps.position.at(inner), b = fps.position.at(outer);
    for (int k = 0; k < graph.size(); ++k)
      if (label[k] == up || label[k] == down)
      {
        const double t = std::clamp((nodePos[k][0] - a[0]) / (b[0] - a[0]), 0.0, 1.0);
        label[k] = nodePos[k][1] >= a[1] + t * (b[1] - a[1]) ? up : down;
      }
  }
}

void smoothLabels(std::vector<int>& label, const SkinGraph& graph,
                  const std::vector<char>& fixedNode)
{
  // Growth along the edges leaves ragged borders: a node takes the label most
  // frequent among itself and its neighbours when that beats its own.
  for (int pass = 0; pass < kLabelSmoothingPasses; ++pass)
  {
    std::vector<int> next = label;
    for (int k = 0; k < graph.size(); ++k)
    {
      if (fixedNode[k]) continue;
      std::map<int, int> count;
      ++count[label[k]];
      for (int m : graph.adjacent[k])
        ++count[label[m]];
      for (const auto& [l, c] : count)
        if (c > count.at(next[k])) next[k] = l;
    }
    label.swap(next);
  }
}

int joinStrayPieces(std::vector<int>& label, const SkinGraph& graph,
                    const std::vector<int>& seededBy, const std::vector<char>& fixedNode)
{
  // The piece that stays is the one holding most of the area's seed line (the
  // largest, when none holds any); the others join the area they share most
  // edges with.
  const int numNodes = graph.size();
  const std::vector<std::vector<int>>& adj = graph.adjacent;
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
  return strays;
}

void labelSkinAreas(std::vector<int>& area, const Surface& surface,
                    const std::vector<Triangle>& triangles, const std::vector<char>& used,
                    const std::vector<int>& part, const SeedPoints& pts, const Fapu& fapu,
                    double midX, bool fileHasAreas, Messages& log)
{
  const SkinGraph graph = buildSkinGraph(surface, triangles, used, part);
  const std::vector<AreaSeeds> seeds = seedAreas(pts, fapu, midX, surface.centre, graph);
  Growth growth = growAreas(graph, seeds, area, fapu.ES0);
  const std::vector<char> enclosed = fillEnclosed(graph, growth.owner);
  const int numEnclosed = static_cast<int>(std::count(enclosed.begin(), enclosed.end(), 1));
  if (numEnclosed > 0)
    log.notes.push_back(std::to_string(numEnclosed) +
                        " skin points lie behind the lips or lids: they take the area around "
                        "them");
  if (const int unreached = fillUnreached(graph, growth.owner); unreached > 0)
    log.notes.push_back(std::to_string(unreached) +
                        " skin points are not connected to the face: labelled by proximity");
  const V3 mouthCentre = scale(add(pts.at(fpCode(2, 2)), pts.at(fpCode(2, 3))), 0.5);
  mouthInsideToCavity(graph, growth.owner, enclosed, mouthCentre, fapu.MW0);
  std::vector<int> label = nodeLabels(graph, growth);
  if (!fileHasAreas) separateLids(label, graph, pts.fps);
  smoothLabels(label, graph, growth.fixedNode);
  const int strays = joinStrayPieces(label, graph, growth.seededBy, growth.fixedNode);
  if (strays > 0)
    log.notes.push_back(std::to_string(strays) +
                        " skin points in stray pieces of areas joined the area around them");
  for (size_t i = 0; i < area.size(); ++i)
    if (graph.node[i] >= 0 && area[i] < 0) area[i] = label[graph.node[i]];
}

std::array<unsigned char, 3> baseColour(const std::string& a)
{
  // Lips keep the skin colour: a derived lip area is wider than the red of the
  // lips.
  if (a.rfind("eyeball", 0) == 0) return {238, 236, 230};
  if (a.rfind("iris", 0) == 0) return {86, 110, 140};
  if (a.rfind("pupil", 0) == 0) return {18, 16, 16};
  if (a.rfind("teeth", 0) == 0) return {236, 230, 214};
  if (a == "tongue") return {186, 92, 96};
  if (a.rfind("cavity", 0) == 0) return {96, 36, 40};
  return {222, 178, 158}; // skin
}

vtkSmartPointer<vtkPolyData> contractModel(const std::vector<V3>& P,
                                           const std::vector<Triangle>& tris,
                                           const std::vector<char>& used,
                                           const std::vector<int>& part,
                                           const std::vector<int>& area, const FeaturePoints& fps,
                                           const Fapu& fapu, const Eyeballs& eyes)
{
  const vtkIdType n = static_cast<vtkIdType>(P.size());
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
  auto model = vtkSmartPointer<vtkPolyData>::New();
  model->SetPoints(points);
  model->SetPolys(polys);
  std::vector<int> fpArray(n, -1);
  for (const auto& [code, v] : fps.vertex)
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
    const std::array<unsigned char, 3> c =
        baseColour(area[i] >= 0 ? areaNames()[area[i]] : std::string());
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
    // A part the mesh does not have is listed without its name, so the rig does
    // not look for it (the lips-against-teeth rule, for one, needs teeth to be
    // there).
    std::vector<char> present(partNames().size(), 0);
    for (vtkIdType i = 0; i < n; ++i)
      if (used[i]) present[part[i]] = 1;
    for (size_t k = 0; k < partNames().size(); ++k)
      pn->InsertNextValue(present[k] || k == Skin ? partNames()[k] : std::string());
  }
  fd->AddArray(pn);
  std::vector<int> codes;
  for (const auto& [code, p] : fps.position)
    codes.push_back(code);
  fd->AddArray(sfae::intArray("FeaturePointCodes", codes));
  vtkNew<vtkFloatArray> fpP;
  fpP->SetName("FeaturePointPositions");
  fpP->SetNumberOfComponents(3);
  for (int code : codes)
    fpP->InsertNextTuple(fps.position.at(code).data());
  fd->AddArray(fpP);
  vtkNew<vtkDoubleArray> fa;
  fa->SetName("FAPU");
  for (double v : {fapu.IRISD0, fapu.ES0, fapu.ENS0, fapu.MNS0, fapu.MW0})
    fa->InsertNextValue(v);
  fd->AddArray(fa);
  if (eyes.centres)
  {
    vtkNew<vtkFloatArray> ec;
    ec->SetName("EyeballCenters");
    ec->SetNumberOfComponents(3);
    for (int e = 0; e < 2; ++e)
      ec->InsertNextTuple((*eyes.centres)[e].data());
    fd->AddArray(ec);
    vtkNew<vtkFloatArray> er;
    er->SetName("EyeballRadius");
    er->InsertNextValue(static_cast<float>(eyes.radius));
    fd->AddArray(er);
  }
  return model;
}

void writeBackCalibration(FeaturePointFile& cal, const FeaturePointFile& given,
                          const std::vector<V3>& P, const FeaturePoints& fps,
                          const std::vector<int>& area)
{
  const vtkIdType n = static_cast<vtkIdType>(P.size());
  cal.vertexCount = n;
  cal.points.clear();
  for (const auto& [code, v] : fps.vertex)
    cal.points[code] = {v, P[v]};
  for (int c : {fpCode(7, 1), fpCode(11, 5)})
    if (given.points.count(c) && !fps.vertex.count(c)) cal.points[c] = given.points.at(c);
  cal.areas.clear();
  for (vtkIdType i = 0; i < n; ++i)
    if (area[i] >= 0) cal.areas[areaNames()[area[i]]].push_back(i);
}

} // namespace derivedrig

namespace
{
using nlohmann::json;
} // namespace

std::string mergeInfluence(const std::string& baseInfluenceFile, const std::string& overrides,
                           int smoothingIterations)
{
  json base = JsonDocument::load(baseInfluenceFile)->json();
  json& faps = base["faps"];
  // Spell out the mirrored right-side entries first, so an override of a left
  // FAP does not silently change its right twin too.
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
  using namespace derivedrig;
  DerivedRig out;
  out.calibration = fp;
  Messages log{fp.path, fp.lines, {}, {}};

  // The mesh and its parts; the file's "drop" parts leave the mesh.
  const Surface surface = readSurface(mesh, fp);
  const std::vector<V3>& P = surface.points;
  const vtkIdType n = static_cast<vtkIdType>(P.size());
  PartLabels parts = assignParts(n, groups, fp);
  const std::vector<Triangle> tris = dropTriangles(surface.triangles, groups, parts, log);
  const std::vector<char> used = usedVertices(n, tris);

  // The feature points: the file's on the mesh, then those that follow from
  // them, the FAPU, and the jaw hinge's points the FAPU place.
  const SnapMesh snap{P, used, parts};
  FeaturePoints fps = snapFeaturePoints(fp, snap, surface.diagonal, log);
  const double midX = midlineX(fps, surface.centre[0]);
  estimateMirroredAndContourPoints(fps, snap, tris, midX, log);
  const Fapu fapu = resolveFapu(fp, fps);
  out.calibration.fapu = fapu;
  estimateEarContacts(fps, snap, fapu, midX, log);

  // The points the rig cannot do without, 7.1 estimated; the others switch FAPs
  // off.
  const RigConfig rig = loadRigConfig(dataFile("rigid.json"));
  requireJawPoints(rig, fps, fp.path);
  std::vector<int> virtualFps = positionOnlyPoints(fps); // positions only, no vertex
  estimateSpine(fps, rig, fapu, virtualFps, log);
  const std::vector<std::string> switchedOff =
      parkMissingPoints(fps, rig, surface.centre, virtualFps, log);
  out.influenceOverrides = influenceOverrides(switchedOff, fp.fapOverrides);
  if (fp.areaSmoothingIterations) out.areaSmoothingIterations = *fp.areaSmoothingIterations;

  // The areas: inner parts, then the file's labels (which win), then the skin's
  // by growth.
  const double mouthY = 0.5 * (fps.position.at(fpCode(2, 2))[1] + fps.position.at(fpCode(2, 3))[1]);
  splitTeethRows(parts, tris, P, fps, mouthY);
  const Eyeballs eyes = fitEyeballs(fp, P, used, parts.part, log);
  if (eyes.centres)
  {
    out.calibration.eyeballCenters = *eyes.centres;
    out.calibration.eyeballRadius = eyes.radius;
  }
  std::vector<int> area = innerPartAreas(P, parts.part, eyes, fps, fapu, mouthY, fp.path);
  applyFileAreas(area, fp);
  labelSkinAreas(area, surface, tris, used, parts.part, SeedPoints{fps, virtualFps}, fapu, midX,
                 !fp.areas.empty(), log);

  // The model contract, and the calibration that reproduces it.
  const vtkSmartPointer<vtkPolyData> model =
      contractModel(P, tris, used, parts.part, area, fps, fapu, eyes);
  log.notes.push_back("no forehead grid (ForeheadRow/ForeheadU): forehead "
                      "wrinkles are skipped");
  out.model = vtkSmartPointer<vtkPolyData>::New();
  setOutputWithNormals(model, out.model);
  writeBackCalibration(out.calibration, fp, P, fps, area);
  out.warnings = std::move(log.warnings);
  out.notes = std::move(log.notes);
  return out;
}

} // namespace sfae
