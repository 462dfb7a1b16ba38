// The geometry of a furrow line: a set of segments (a polyline from vertex ids, or the boundary
// between two areas of a triangle mesh) and the distance of a point to it.
#pragma once

#include "vtkType.h"

#include <array>
#include <vector>

class vtkCellArray;

namespace sfae
{
namespace fx
{

using Point3 = std::array<double, 3>;

struct Segment
{
  Point3 a, b;
};

/// Segments joining consecutive vertices of `ids` (positions from `points`).
std::vector<Segment> polylineSegments(const std::vector<vtkIdType>& ids,
                                      const std::vector<Point3>& points);

/// The boundary between the vertices with area `inner` and those with area `outer`: in every
/// triangle (polygons are fanned) with vertices of both, the segment joining the midpoints of its
/// two inner-outer edges (an edge crossed alone leaves its midpoint as a point). The chain of
/// midpoints is then smoothed by `smoothing` Laplacian steps (x <- x/2 + mean of neighbours/2),
/// ends fixed, since vertex areas make a staircase.
std::vector<Segment> areaBoundarySegments(vtkCellArray* polys, const std::vector<int>& area,
                                          int inner, int outer, const std::vector<Point3>& points,
                                          int smoothing = 8);

/// Euclidean distance from p to the nearest segment (infinity when there is none).
double distanceToSegments(const Point3& p, const std::vector<Segment>& segments);

} // namespace fx
} // namespace sfae
