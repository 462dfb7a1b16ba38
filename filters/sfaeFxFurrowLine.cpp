#include "sfaeFxFurrowLine.h"

#include "vtkCellArray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sfae
{
namespace fx
{

std::vector<Segment> polylineSegments(const std::vector<vtkIdType>& ids,
                                      const std::vector<Point3>& points)
{
  std::vector<Segment> out;
  for (size_t i = 0; i + 1 < ids.size(); ++i)
    out.push_back({points[ids[i]], points[ids[i + 1]]});
  if (ids.size() == 1) out.push_back({points[ids[0]], points[ids[0]]});
  return out;
}

std::vector<Segment> areaBoundarySegments(vtkCellArray* polys, const std::vector<int>& area,
                                          int inner, int outer, const std::vector<Point3>& points)
{
  std::vector<Segment> out;
  if (!polys) return out;
  auto midpoint = [&](vtkIdType a, vtkIdType b)
  {
    return Point3{0.5 * (points[a][0] + points[b][0]), 0.5 * (points[a][1] + points[b][1]),
                  0.5 * (points[a][2] + points[b][2])};
  };
  auto crosses = [&](vtkIdType a, vtkIdType b)
  { return (area[a] == inner && area[b] == outer) || (area[a] == outer && area[b] == inner); };
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      const vtkIdType t[3] = {ids[0], ids[k], ids[k + 1]};
      std::vector<Point3> mids;
      for (int e = 0; e < 3; ++e)
        if (crosses(t[e], t[(e + 1) % 3])) mids.push_back(midpoint(t[e], t[(e + 1) % 3]));
      if (mids.size() == 2)
        out.push_back({mids[0], mids[1]});
      else if (mids.size() == 1)
        out.push_back({mids[0], mids[0]});
    }
  }
  return out;
}

double distanceToSegments(const Point3& p, const std::vector<Segment>& segments)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments)
  {
    double ab[3], ap[3], len2 = 0, dot = 0;
    for (int k = 0; k < 3; ++k)
    {
      ab[k] = s.b[k] - s.a[k];
      ap[k] = p[k] - s.a[k];
      len2 += ab[k] * ab[k];
      dot += ab[k] * ap[k];
    }
    const double t = len2 > 0 ? std::clamp(dot / len2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double c = ap[k] - t * ab[k];
      d2 += c * c;
    }
    best = std::min(best, d2);
  }
  return std::sqrt(best);
}

} // namespace fx
} // namespace sfae
