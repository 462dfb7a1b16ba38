// Wavefront OBJ reader that keeps the file's vertex numbering: point i of the output is the i-th
// `v` line (VTK's vtkOBJReader makes one point per face corner as soon as texture or normal
// indices differ from the vertex indices, which breaks feature-point vertex ids). Texture
// coordinates and normals are dropped (normals are recomputed by the pipeline). Polygons are
// triangulated as fans. Each face remembers its group: the `usemtl` material when the file has
// materials, otherwise the `g` (or `o`) name, so parts such as eyeballs and teeth survive.
#pragma once

#include "SFAEFiltersModule.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace sfae
{

struct ObjMesh
{
  vtkSmartPointer<vtkPolyData> mesh; ///< float points in `v` order, triangles
  std::vector<std::string> groups;   ///< group names, in order of first use
  std::vector<int> triangleGroup;    ///< per output triangle, index into groups
  std::vector<int> pointGroup;       ///< per point, group of the first face using it (-1: none)
};

/// Reads `path`. Throws sfae::InputError with the file and line for malformed lines (a bad
/// number, a face index out of range, a face with fewer than three corners) and when the file
/// has no faces.
SFAEFILTERS_EXPORT ObjMesh readObj(const std::string& path);

} // namespace sfae
