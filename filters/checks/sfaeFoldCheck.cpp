#include "sfaeFoldCheck.h"

#include "sfaeFxModel.h"
#include "sfaeMath.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkMath.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace sfae
{
namespace
{
using namespace vec3;

int nameId(vtkPolyData* pd, const char* table, const std::string& name)
{
  auto* names = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(table));
  for (vtkIdType i = 0; names && i < names->GetNumberOfValues(); ++i)
    if (names->GetValue(i) == name) return static_cast<int>(i);
  return -1;
}

vtkDataArray* requireArray(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetPointData()->GetArray(name);
  if (!a) throw std::runtime_error(std::string("fold check: the neutral model has no ") + name);
  return a;
}

// The rigid motion (R, t) with deformed ~ R * neutral + t over `ids` (Kabsch, by SVD), so the
// comparison happens in the head's own frame.
struct Pose
{
  double R[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  V3 c0{}, c1{}; ///< centroids, neutral and deformed
  /// Deformed point back into the neutral head frame: R^T (p - c1) + c0.
  V3 undo(const V3& p) const
  {
    const V3 q = sub(p, c1);
    return {R[0][0] * q[0] + R[1][0] * q[1] + R[2][0] * q[2] + c0[0],
            R[0][1] * q[0] + R[1][1] * q[1] + R[2][1] * q[2] + c0[1],
            R[0][2] * q[0] + R[1][2] * q[1] + R[2][2] * q[2] + c0[2]};
  }
};

Pose fitPose(const std::vector<V3>& a, const std::vector<V3>& b, const std::vector<vtkIdType>& ids)
{
  Pose pose;
  if (ids.size() < 4) return pose;
  for (vtkIdType i : ids)
    for (int c = 0; c < 3; ++c)
    {
      pose.c0[c] += a[i][c] / ids.size();
      pose.c1[c] += b[i][c] / ids.size();
    }
  double H[3][3] = {};
  for (vtkIdType i : ids)
  {
    const V3 p = sub(a[i], pose.c0), q = sub(b[i], pose.c1);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        H[r][c] += p[r] * q[c];
  }
  double U[3][3], w[3], VT[3][3];
  vtkMath::SingularValueDecomposition3x3(H, U, w, VT);
  // R = V U^T, with the sign fixed so R is a rotation.
  double V[3][3], UT[3][3];
  vtkMath::Transpose3x3(VT, V);
  vtkMath::Transpose3x3(U, UT);
  vtkMath::Multiply3x3(V, UT, pose.R);
  if (vtkMath::Determinant3x3(pose.R) < 0)
  {
    for (int r = 0; r < 3; ++r)
      V[r][2] = -V[r][2];
    vtkMath::Multiply3x3(V, UT, pose.R);
  }
  return pose;
}

// The front (largest z) of a set of triangles above a position (x, y): the teeth's real
// surface, interpolated inside the triangles whose projection holds the position (binned by
// their bounding boxes), so it does not depend on how the rig samples the teeth.
struct FrontSurface
{
  double cell = 1;
  std::vector<std::array<V3, 3>> tris;
  std::unordered_map<std::uint64_t, std::vector<int>> bins;
  // Both cell indices packed in one key; unsigned, since shifting a negative value is undefined.
  static std::uint64_t key(int i, int j)
  {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
           static_cast<std::uint32_t>(j);
  }
  void add(const V3& a, const V3& b, const V3& c)
  {
    const int id = static_cast<int>(tris.size());
    tris.push_back({a, b, c});
    const int i0 = static_cast<int>(std::floor(std::min({a[0], b[0], c[0]}) / cell));
    const int i1 = static_cast<int>(std::floor(std::max({a[0], b[0], c[0]}) / cell));
    const int j0 = static_cast<int>(std::floor(std::min({a[1], b[1], c[1]}) / cell));
    const int j1 = static_cast<int>(std::floor(std::max({a[1], b[1], c[1]}) / cell));
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j)
        bins[key(i, j)].push_back(id);
  }
  double at(const V3& p) const
  {
    double z = -std::numeric_limits<double>::infinity();
    auto it = bins.find(
        key(static_cast<int>(std::floor(p[0] / cell)), static_cast<int>(std::floor(p[1] / cell))));
    if (it == bins.end()) return z;
    for (int id : it->second)
    {
      const auto& t = tris[id];
      const double d =
          (t[1][1] - t[2][1]) * (t[0][0] - t[2][0]) + (t[2][0] - t[1][0]) * (t[0][1] - t[2][1]);
      if (std::abs(d) < 1e-14) continue;
      const double l0 =
          ((t[1][1] - t[2][1]) * (p[0] - t[2][0]) + (t[2][0] - t[1][0]) * (p[1] - t[2][1])) / d;
      const double l1 =
          ((t[2][1] - t[0][1]) * (p[0] - t[2][0]) + (t[0][0] - t[2][0]) * (p[1] - t[2][1])) / d;
      const double l2 = 1 - l0 - l1;
      if (l0 < 0 || l1 < 0 || l2 < 0) continue;
      z = std::max(z, l0 * t[0][2] + l1 * t[1][2] + l2 * t[2][2]);
    }
    return z;
  }
};

std::vector<V3> pointsOf(vtkPolyData* pd)
{
  std::vector<V3> p(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    pd->GetPoint(i, p[i].data());
  return p;
}

bool fpPosition(vtkPolyData* pd, int code, V3& out)
{
  vtkDataArray* codes = pd->GetFieldData()->GetArray("FeaturePointCodes");
  vtkDataArray* pos = pd->GetFieldData()->GetArray("FeaturePointPositions");
  if (!codes || !pos) return false;
  for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
    if (static_cast<int>(codes->GetComponent(k, 0)) == code)
    {
      pos->GetTuple(k, out.data());
      return true;
    }
  return false;
}
} // namespace

std::string FoldReport::summary() const
{
  if (total() == 0) return "0 folds";
  std::ostringstream s;
  s << total() << " folds: " << flippedTriangles << " flipped skin triangles (worst "
    << std::lround(worstTurnDegrees) << " deg), " << crossedLipPairs << " crossed lip pairs, "
    << lipVerticesInTeeth << " lip vertices in the teeth, " << lidVerticesInEyeballs
    << " lid vertices in the eyeballs";
  return s.str();
}

FoldReport checkFolds(vtkPolyData* neutral, vtkPolyData* deformed, const FoldCheckOptions& options)
{
  if (!neutral || !deformed || neutral->GetNumberOfPoints() != deformed->GetNumberOfPoints() ||
      neutral->GetNumberOfPolys() != deformed->GetNumberOfPolys())
    throw std::runtime_error("fold check: the deformed mesh does not match its neutral model");
  vtkDataArray* areaArray = requireArray(neutral, "SpecificArea");
  vtkDataArray* partArray = requireArray(neutral, "Part");
  const std::optional<Fapu> fapu = fx::fapuValues(neutral);
  if (!fapu) throw std::runtime_error("fold check: the neutral model has no FAPU");
  const double irisd0 = fapu->IRISD0, mns0 = fapu->MNS0;

  const vtkIdType n = neutral->GetNumberOfPoints();
  const std::vector<V3> p0 = pointsOf(neutral), p1raw = pointsOf(deformed);
  std::vector<int> area(n), part(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    area[i] = static_cast<int>(areaArray->GetComponent(i, 0));
    part[i] = static_cast<int>(partArray->GetComponent(i, 0));
  }

  // The head's own frame: the scalp moves only with the head pose.
  const int scalp = nameId(neutral, "SpecificAreaNames", "scalp");
  std::vector<vtkIdType> rigidIds;
  for (vtkIdType i = 0; i < n; ++i)
    if (area[i] == scalp) rigidIds.push_back(i);
  const Pose pose = fitPose(p0, p1raw, rigidIds);
  std::vector<V3> p1(n);
  for (vtkIdType i = 0; i < n; ++i)
    p1[i] = pose.undo(p1raw[i]);

  FoldReport report;
  // ---- flipped skin triangles
  const int skin = nameId(neutral, "PartNames", "skin");
  const double cosMax = std::cos(options.maxTurnDegrees * kPi / 180.0);
  vtkCellArray* polys = neutral->GetPolys();
  vtkIdType cellId = neutral->GetNumberOfVerts() + neutral->GetNumberOfLines();
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cellId)
  {
    if (npts != 3 || part[ids[0]] != skin || part[ids[1]] != skin || part[ids[2]] != skin) continue;
    const V3 a = cross(sub(p0[ids[1]], p0[ids[0]]), sub(p0[ids[2]], p0[ids[0]]));
    const V3 b = cross(sub(p1[ids[1]], p1[ids[0]]), sub(p1[ids[2]], p1[ids[0]]));
    const double la = norm(a), lb = norm(b);
    if (!(la > 1e-14)) continue; // degenerate at rest: no normal to compare with
    const double c = lb > 1e-14 ? dot(a, b) / (la * lb) : -1.0; // collapsed counts as folded
    const double turn = std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / kPi;
    report.worstTurnDegrees = std::max(report.worstTurnDegrees, turn);
    if (c < cosMax)
    {
      ++report.flippedTriangles;
      report.flippedIds.push_back(cellId);
    }
  }

  // ---- crossed lips, along the neutral face's up axis (+y) in the head frame
  for (const auto& [upper, lower] : {std::pair{202, 203}, {206, 208}, {207, 209}})
  {
    V3 u, l;
    if (!fpPosition(deformed, upper, u) || !fpPosition(deformed, lower, l)) continue;
    V3 u0, l0;
    if (!fpPosition(neutral, upper, u0) || !fpPosition(neutral, lower, l0)) continue;
    const double gap = pose.undo(u)[1] - pose.undo(l)[1];
    const double gap0 = u0[1] - l0[1];
    if (gap < std::min(0.0, gap0) - options.lipTolerance * mns0) ++report.crossedLipPairs;
  }

  // ---- lips through the teeth
  for (const auto& [lipName, teethName] :
       {std::pair<std::string, std::string>{"upper_lip", "teeth_upper"},
        {"lower_lip", "teeth_lower"}})
  {
    const int lip = nameId(neutral, "SpecificAreaNames", lipName);
    const int teeth = nameId(neutral, "PartNames", teethName);
    if (lip < 0 || teeth < 0) continue;
    FrontSurface rest, now;
    rest.cell = now.cell = 0.1 * mns0;
    vtkCellArray* cells = neutral->GetPolys();
    vtkIdType count = 0;
    const vtkIdType* pts = nullptr;
    for (cells->InitTraversal(); cells->GetNextCell(count, pts);)
      if (count == 3 && part[pts[0]] == teeth && part[pts[1]] == teeth && part[pts[2]] == teeth)
      {
        rest.add(p0[pts[0]], p0[pts[1]], p0[pts[2]]);
        now.add(p1[pts[0]], p1[pts[1]], p1[pts[2]]);
      }
    if (rest.tris.empty()) continue;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (area[i] != lip) continue;
      const double z0 = rest.at(p0[i]);
      if (!std::isfinite(z0) || p0[i][2] < z0) continue; // behind the teeth at rest
      const double z1 = now.at(p1[i]);
      if (std::isfinite(z1) && p1[i][2] < z1 - options.lipTolerance * mns0)
        ++report.lipVerticesInTeeth;
    }
  }

  // ---- lids through the eyeballs
  vtkDataArray* centres = neutral->GetFieldData()->GetArray("EyeballCenters");
  vtkDataArray* radius = neutral->GetFieldData()->GetArray("EyeballRadius");
  if (centres && radius && centres->GetNumberOfTuples() >= 2)
  {
    const double r = radius->GetComponent(0, 0);
    const char* sides[2][3] = {{"eyeball_l", "upper_lid_l", "lower_lid_l"},
                               {"eyeball_r", "upper_lid_r", "lower_lid_r"}};
    for (int e = 0; e < 2; ++e)
    {
      const int eyePart = nameId(neutral, "PartNames", sides[e][0]);
      const int lidA = nameId(neutral, "SpecificAreaNames", sides[e][1]);
      const int lidB = nameId(neutral, "SpecificAreaNames", sides[e][2]);
      V3 c0;
      centres->GetTuple(e, c0.data());
      // The centre goes where the eyeball's rigid motion takes it (a turn leaves it, a thrust
      // moves it): fitted over the eyeball's own points, in the head frame.
      std::vector<vtkIdType> eyeIds;
      for (vtkIdType i = 0; i < n; ++i)
        if (part[i] == eyePart) eyeIds.push_back(i);
      const Pose eye = fitPose(p0, p1, eyeIds);
      const V3 q = sub(c0, eye.c0);
      V3 c1 = c0;
      if (eyeIds.size() >= 4)
        for (int r = 0; r < 3; ++r)
          c1[r] = eye.R[r][0] * q[0] + eye.R[r][1] * q[1] + eye.R[r][2] * q[2] + eye.c1[r];
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (area[i] != lidA && area[i] != lidB) continue;
        const double d0 = norm(sub(p0[i], c0)), d1 = norm(sub(p1[i], c1));
        // A lid vertex outside its eyeball at rest must not go inside it. Those inside at rest
        // (a loaded head's lid lining running into the socket behind its fitted sphere) are
        // hidden behind the eyeball and not judged.
        if (d0 >= r && d1 < r - options.lidTolerance * irisd0) ++report.lidVerticesInEyeballs;
      }
    }
  }
  return report;
}

} // namespace sfae
