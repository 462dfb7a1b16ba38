// libFuzzer target: the project's own Wavefront OBJ reader (filters/io/sfaeObjReader.cpp), which
// keeps the file's vertex numbering for feature-point files. Malformed input must end in
// sfae::InputError; what it accepts must be a mesh the filters can index: every triangle names
// existing vertices, the group tables have one entry per triangle and per point, every group
// index is valid, every coordinate is finite.
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeObjReader.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string path = sfae::fuzz::scratchFile(".obj");
  sfae::fuzz::writeInput(path, data, size);
  sfae::ObjMesh obj;
  try
  {
    obj = sfae::readObj(path);
  }
  catch (const sfae::InputError&)
  {
    return 0;
  }
  vtkPolyData* mesh = obj.mesh;
  sfae::fuzz::require(mesh && mesh->GetPolys(), "accepted without a mesh");
  const vtkIdType n = mesh->GetNumberOfPoints();
  sfae::fuzz::require(static_cast<vtkIdType>(obj.pointGroup.size()) == n, "pointGroup size");
  sfae::fuzz::require(static_cast<vtkIdType>(obj.triangleGroup.size()) == mesh->GetNumberOfPolys(),
                      "triangleGroup size");
  const int groups = static_cast<int>(obj.groups.size());
  for (int g : obj.triangleGroup)
    sfae::fuzz::require(g >= 0 && g < groups, "triangle group out of range");
  for (int g : obj.pointGroup)
    sfae::fuzz::require(g >= -1 && g < groups, "point group out of range");
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    sfae::fuzz::require(npts == 3, "not a triangle");
    for (vtkIdType k = 0; k < npts; ++k)
      sfae::fuzz::require(ids[k] >= 0 && ids[k] < n, "vertex id out of range");
  }
  double p[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    mesh->GetPoint(i, p);
    sfae::fuzz::require(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]),
                        "non-finite coordinate");
  }
  return 0;
}
