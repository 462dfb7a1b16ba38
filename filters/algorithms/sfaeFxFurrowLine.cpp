#include "sfaeFxFurrowLine.h"

#include "vtkCellArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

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
                                          int inner, int outer, const std::vector<Point3>& points,
                                          int smoothing)
{
  std::vector<Segment> out;
  if (!polys) return out;
  // Nodes: the midpoints of the inner-outer edges, one per edge (keyed by its sorted vertex ids,
  // so the two triangles beside an edge share it); links: the triangles joining two of them.
  std::map<std::pair<vtkIdType, vtkIdType>, int> nodeOfEdge;
  std::vector<Point3> node;
  std::vector<std::vector<int>> links;
  auto nodeFor = [&](vtkIdType a, vtkIdType b)
  {
    const auto key = std::minmax(a, b);
    auto it = nodeOfEdge.find(key);
    if (it != nodeOfEdge.end()) return it->second;
    node.push_back({0.5 * (points[a][0] + points[b][0]), 0.5 * (points[a][1] + points[b][1]),
                    0.5 * (points[a][2] + points[b][2])});
    links.emplace_back();
    nodeOfEdge.emplace(key, static_cast<int>(node.size()) - 1);
    return static_cast<int>(node.size()) - 1;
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
      std::vector<int> crossing;
      for (int e = 0; e < 3; ++e)
        if (crosses(t[e], t[(e + 1) % 3])) crossing.push_back(nodeFor(t[e], t[(e + 1) % 3]));
      if (crossing.size() == 2)
      {
        links[crossing[0]].push_back(crossing[1]);
        links[crossing[1]].push_back(crossing[0]);
      }
    }
  }
  // A boundary that follows vertex areas on a grid is a staircase; Laplacian steps on the
  // chain's inner nodes (degree 2; ends and branch points stay) turn it into the smooth line the
  // areas stand for, so the crease does not zig-zag.
  for (int it = 0; it < smoothing; ++it)
  {
    std::vector<Point3> next = node;
    for (size_t i = 0; i < node.size(); ++i)
    {
      if (links[i].size() != 2) continue;
      const Point3& a = node[links[i][0]];
      const Point3& b = node[links[i][1]];
      for (int c = 0; c < 3; ++c)
        next[i][c] = 0.5 * node[i][c] + 0.25 * (a[c] + b[c]);
    }
    node.swap(next);
  }
  for (size_t i = 0; i < node.size(); ++i)
  {
    if (links[i].empty()) out.push_back({node[i], node[i]});
    for (int j : links[i])
      if (j > static_cast<int>(i)) out.push_back({node[i], node[j]});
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
