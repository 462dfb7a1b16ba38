// Midpoint subdivision that keeps the face model contract, for the scale benchmark: every
// triangle becomes four, every edge gets one new vertex at its midpoint. The original vertices
// keep their ids (so field data holding vertex ids, like NasolabialLineL/R, stays valid).
// Point arrays are carried along: floating-point arrays are averaged (Normals renormalised);
// integer arrays (SpecificArea, Part, ForeheadRow, colours) take the value both ends share, else
// the value of the end with the lower id (the nearest vertex is either end, and a label must stay
// a label, never a blend); FeaturePoint is -1 on new vertices, so every feature point remains
// exactly one vertex. Cell arrays are copied to the four children; field data is shared.
// vtkLoopSubdivisionFilter is not used because it interpolates the integer labels.
#pragma once

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace sfaebench
{

/// `levels` midpoint subdivisions of `in` (4^levels times the triangles). Polygons with more
/// than three corners are fanned into triangles first; vertices, lines and strips are dropped.
vtkSmartPointer<vtkPolyData> subdivide(vtkPolyData* in, int levels);

} // namespace sfaebench
