#include "sfaeDerivedRig.h"

#include "sfaeFaceBuilder.h"

#include "sfaeDataPath.h"
#include "sfaeFapu.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeRigConfig.h"
#include "sfaeRigJson.h"
#include "vtkSFAEPointNormals.h"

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
  std::vector<V3> seeds;
  double cap = std::numeric_limits<double>::infinity();
  std::function<bool(const V3&)> allowed; ///< where it may grow (empty: anywhere)
};
} // namespace

std::string mergeInfluence(const std::string& baseInfluenceFile, const std::string& overrides,
                           int smoothingIterations)
{
  json base = rigjson::loadFile(baseInfluenceFile);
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
        areas[rigjson::mirrorAreaName(a.key())] = *a;
      m["areas"] = areas;
    }
    faps[name] = m;
  }
  if (!overrides.empty())
  {
    const json o = json::parse(overrides);
    for (auto it = o.begin(); it != o.end(); ++it)
    {
      // Accept the FAP by number too, written back under its name as influence.json wants.
      const std::string name(fap(rigjson::fapNumber(it.key(), "(overrides)", it.key())).name);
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
        rigjson::fail(file, "parts." + key,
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
        rigjson::fail(file, "parts." + key,
                      "vertex " + std::to_string(r[1]) + " is beyond the mesh's " +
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
    if (tris.empty()) rigjson::fail(file, "parts.drop", "every triangle of the mesh is dropped");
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
        rigjson::fail(file, "feature_points." + name,
                      "vertex " + std::to_string(*e.vertex) + " is beyond the mesh's " +
                          std::to_string(n) + " vertices");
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
                           "them (rigid.json: reference point, hinge, fades)");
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
    if (a < 0) rigjson::fail(file, "areas." + name, "not a specific area of the model contract");
    for (long long i : ids)
    {
      if (i >= n)
        rigjson::fail(file, "areas." + name,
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

    const double es = fapu.ES0, mw = fapu.MW0, ens = fapu.ENS0;
    std::vector<AreaSeeds> seeds;
    auto seedsOf = [&](const std::string& a, std::initializer_list<int> codes, double cap)
    {
      AreaSeeds s{a, {}, cap, {}};
      for (int c : codes)
        if (has(c) && std::find(virtualFps.begin(), virtualFps.end(), c) == virtualFps.end())
          s.seeds.push_back(P3(c));
      return s;
    };
    auto ok = [&](std::initializer_list<int> codes)
    {
      for (int c : codes)
        if (!has(c) || std::find(virtualFps.begin(), virtualFps.end(), c) != virtualFps.end())
          return false;
      return true;
    };
    const double inf = std::numeric_limits<double>::infinity();
    for (int side = 0; side < 2; ++side)
    {
      const int L = side == 0 ? 1 : 0; // FP index offset: odd = left, even = right
      const std::string s = side == 0 ? "_l" : "_r";
      auto c = [&](int g, int leftIndex) { return fpCode(g, leftIndex + (L ? 0 : 1)); };
      seeds.push_back(seedsOf("brow" + s, {c(4, 1), c(4, 3), c(4, 5)}, 0.14 * es));
      seeds.push_back(seedsOf("upper_lid" + s, {c(3, 1), c(3, 13)}, 0.18 * es));
      seeds.push_back(seedsOf("lower_lid" + s, {c(3, 3), c(3, 9)}, 0.18 * es));
      // More lid seeds along the lid margins, halfway to the eye corners (inner 3.11/3.8,
      // outer 3.7/3.12), so the lids reach the corners before nose and cheek do.
      const int inner = side == 0 ? fpCode(3, 11) : fpCode(3, 8);
      const int outer = side == 0 ? fpCode(3, 7) : fpCode(3, 12);
      for (size_t k = seeds.size() - 2; k < seeds.size(); ++k)
      {
        // Lids stay between the eye corners (plus a little): beyond them is cheek and temple.
        if (ok({inner, outer}))
        {
          const double x0 = std::min(P3(inner)[0], P3(outer)[0]) - 0.03 * es;
          const double x1 = std::max(P3(inner)[0], P3(outer)[0]) + 0.03 * es;
          seeds[k].allowed = [x0, x1](const V3& p) { return p[0] >= x0 && p[0] <= x1; };
        }
        const int mid = k == seeds.size() - 2 ? c(3, 1) : c(3, 3);
        for (int corner : {inner, outer})
          if (ok({mid, corner})) seeds[k].seeds.push_back(lerp(P3(mid), P3(corner), 0.6));
      }
      seeds.push_back(seedsOf("lip_corner" + s, {c(2, 4), c(8, 3)}, 0.14 * mw));
      seeds.push_back(seedsOf("cheek" + s, {c(5, 1), c(5, 3)}, inf));
      seeds.push_back(seedsOf("jaw" + s, {c(2, 13)}, inf));
      if (ok({c(2, 11), c(2, 13)}))
        seeds.back().seeds.push_back(lerp(P3(c(2, 11)), P3(c(2, 13)), 0.5));
      // Below the cheek centre, halfway down to the chin corner: the jaw's front.
      if (ok({c(5, 1), c(2, 11)}))
        seeds.back().seeds.push_back(lerp(P3(c(5, 1)), P3(c(2, 11)), 0.5));
      seeds.push_back(seedsOf("ear" + s, {c(10, 1), c(10, 3), c(10, 5)}, 0.45 * es));
      // The nasolabial fold: from the nose wing to just outside the lip corner; its inner
      // strip lies on the mouth's side, the outer strip on the cheek's.
      if (ok({c(9, 1), c(8, 3), c(2, 4)}))
      {
        const V3 top = P3(c(9, 1));
        const V3 bottom = add(P3(c(8, 3)), mul(sub(P3(c(8, 3)), P3(c(2, 4))), 1.5));
        const V3 along = sub(bottom, top);
        V3 outward{along[1], -along[0], 0}; // perpendicular in the frontal plane
        if ((outward[0] > 0) != (side == 0)) outward = mul(outward, -1);
        outward = mul(outward, 1 / std::sqrt(dot(outward, outward)));
        AreaSeeds in{"nasolabial_inner" + s, {}, 0.08 * mw, {}},
            outS{"nasolabial_outer" + s, {}, 0.08 * mw, {}};
        for (double t : {0.3, 0.55, 0.8})
        {
          in.seeds.push_back(add(lerp(top, bottom, t), mul(outward, -0.04 * mw)));
          outS.seeds.push_back(add(lerp(top, bottom, t), mul(outward, 0.07 * mw)));
        }
        seeds.push_back(in);
        seeds.push_back(outS);
      }
    }
    seeds.push_back(seedsOf("upper_lip",
                            {fpCode(2, 2), fpCode(8, 1), fpCode(2, 6), fpCode(2, 7), fpCode(8, 5),
                             fpCode(8, 6), fpCode(8, 9), fpCode(8, 10)},
                            0.3 * mw));
    seeds.push_back(seedsOf(
        "lower_lip",
        {fpCode(2, 3), fpCode(8, 2), fpCode(2, 8), fpCode(2, 9), fpCode(8, 7), fpCode(8, 8)},
        0.3 * mw));
    seeds.push_back(seedsOf("nose",
                            {fpCode(9, 3), fpCode(9, 12), fpCode(9, 13), fpCode(9, 14),
                             fpCode(9, 6), fpCode(9, 7), fpCode(9, 15), fpCode(9, 4), fpCode(9, 5),
                             fpCode(9, 1), fpCode(9, 2)},
                            0.16 * es));
    seeds.push_back(
        seedsOf("chin", {fpCode(2, 1), fpCode(2, 10), fpCode(2, 11), fpCode(2, 12)}, inf));
    {
      // Forehead: halfway between the brows and the hairline (11.x), or one ENS0 above the
      // brows when the hairline is not given. Scalp: beyond the hairline and the skull's top.
      AreaSeeds fh{"forehead", {}, inf, {}}, scalp{"scalp", {}, inf, {}};
      const std::array<std::pair<int, int>, 3> pairs = {std::pair{fpCode(4, 3), fpCode(11, 3)},
                                                        std::pair{fpCode(4, 4), fpCode(11, 2)},
                                                        std::pair{fpCode(4, 1), fpCode(11, 1)}};
      for (const auto& [brow, hair] : pairs)
        if (ok({brow}))
        {
          V3 b = P3(brow);
          if (brow == fpCode(4, 1) && ok({fpCode(4, 2)})) b = lerp(b, P3(fpCode(4, 2)), 0.5);
          const V3 h = ok({hair}) ? P3(hair) : add(b, V3{0, 2 * ens, 0});
          fh.seeds.push_back(lerp(b, h, 0.5));
          fh.seeds.push_back(lerp(b, h, 0.85));
          scalp.seeds.push_back(add(h, mul(sub(h, b), 1.0)));
        }
      for (int c : {fpCode(11, 4), fpCode(11, 6)})
        if (ok({c})) scalp.seeds.push_back(P3(c));
      // The skin's top and back always seed the scalp, so a head without 11.x is covered.
      V3 top = centre, back = centre;
      for (int k = 0; k < numNodes; ++k)
      {
        if (nodePos[k][1] > top[1]) top = nodePos[k];
        if (nodePos[k][2] < back[2] && nodePos[k][1] > P3(fpCode(3, 5))[1]) back = nodePos[k];
      }
      scalp.seeds.push_back(top);
      scalp.seeds.push_back(back);
      seeds.push_back(fh);
      seeds.push_back(scalp);
    }
    {
      // Neck: under the chin and below the ear lobes (snapped onto the skin there).
      AreaSeeds neck{"neck", {}, inf, {}};
      const V3 chin = P3(fpCode(2, 1));
      neck.seeds.push_back(add(chin, V3{0, -0.8 * ens, -0.7 * es}));
      for (int c : {fpCode(10, 7), fpCode(10, 8)})
        neck.seeds.push_back(add(P3(c), V3{0, -1.2 * ens, -0.2 * es}));
      seeds.push_back(neck);
    }

    // Competitive Dijkstra: the first area to reach a node owns it; capped areas stop growing
    // at their cap. Already-labelled skin (from the file) seeds its own area.
    using Item = std::tuple<double, int, int>; // distance, node, seed-set index
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    std::vector<int> owner(numNodes, -1);
    std::vector<double> cap;
    std::vector<int> setArea;
    std::vector<std::function<bool(const V3&)>> allowed;
    for (const AreaSeeds& s : seeds)
    {
      const int a = areaId(s.area);
      const int idx = static_cast<int>(setArea.size());
      setArea.push_back(a);
      cap.push_back(s.cap);
      allowed.push_back(s.allowed);
      for (const V3& p : s.seeds)
      {
        const int k = nearestNode(p);
        if (k >= 0) heap.emplace(0.0, k, idx);
      }
    }
    for (vtkIdType i = 0; i < n; ++i)
      if (node[i] >= 0 && area[i] >= 0)
      {
        setArea.push_back(area[i]);
        cap.push_back(inf);
        allowed.emplace_back();
        heap.emplace(0.0, node[i], static_cast<int>(setArea.size()) - 1);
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
    for (vtkIdType i = 0; i < n; ++i)
      if (node[i] >= 0 && area[i] < 0 && owner[node[i]] <= -2)
        area[i] = -2 - owner[node[i]];
      else if (node[i] >= 0 && area[i] < 0 && owner[node[i]] >= 0)
        area[i] = setArea[owner[node[i]]];
  }

  // ---- upper and lower lids meet at the line through the eye corners (growth alone lets one
  // lid creep round a corner into the other)
  for (int side = 0; side < 2; ++side)
  {
    const int inner = side == 0 ? fpCode(3, 11) : fpCode(3, 8);
    const int outer = side == 0 ? fpCode(3, 7) : fpCode(3, 12);
    if (!has(inner) || !has(outer)) continue;
    const int up = areaId(side == 0 ? "upper_lid_l" : "upper_lid_r");
    const int down = areaId(side == 0 ? "lower_lid_l" : "lower_lid_r");
    const V3 a = P3(inner), b = P3(outer);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (part[i] != Skin || (area[i] != up && area[i] != down) || fp.areas.size()) continue;
      const double t = std::clamp((P[i][0] - a[0]) / (b[0] - a[0]), 0.0, 1.0);
      area[i] = P[i][1] >= a[1] + t * (b[1] - a[1]) ? up : down;
    }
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
  auto intArray = [&](const char* name, const std::vector<int>& v)
  {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfValues(static_cast<vtkIdType>(v.size()));
    for (size_t i = 0; i < v.size(); ++i)
      a->SetValue(static_cast<vtkIdType>(i), v[i]);
    return a;
  };
  std::vector<int> fpArray(n, -1);
  for (const auto& [code, v] : fpVertex)
    if (fpArray[v] < 0) fpArray[v] = code;
  vtkPointData* pd = model->GetPointData();
  pd->AddArray(intArray("FeaturePoint", fpArray));
  pd->AddArray(intArray("SpecificArea", area));
  pd->AddArray(intArray("Part", part));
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
  fd->AddArray(intArray("FeaturePointCodes", codes));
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

  vtkNew<vtkSFAEPointNormals> normals;
  normals->SetInputData(model);
  normals->Update();
  out.model = vtkSmartPointer<vtkPolyData>::New();
  out.model->ShallowCopy(normals->GetOutput());
  out.model->GetFieldData()->ShallowCopy(fd);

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
