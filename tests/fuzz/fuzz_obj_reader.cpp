// libFuzzer target: the project's own Wavefront OBJ reader (filters/sfaeObjReader.cpp), which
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

namespace
{
void check(bool ok, const char* what)
{
  if (!ok)
  {
    std::fprintf(stderr, "fuzz_obj_reader: %s\n", what);
    std::abort();
  }
}
} // namespace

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
  check(mesh && mesh->GetPolys(), "accepted without a mesh");
  const vtkIdType n = mesh->GetNumberOfPoints();
  check(static_cast<vtkIdType>(obj.pointGroup.size()) == n, "pointGroup size");
  check(static_cast<vtkIdType>(obj.triangleGroup.size()) == mesh->GetNumberOfPolys(),
        "triangleGroup size");
  const int groups = static_cast<int>(obj.groups.size());
  for (int g : obj.triangleGroup)
    check(g >= 0 && g < groups, "triangle group out of range");
  for (int g : obj.pointGroup)
    check(g >= -1 && g < groups, "point group out of range");
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    check(npts == 3, "not a triangle");
    for (vtkIdType k = 0; k < npts; ++k)
      check(ids[k] >= 0 && ids[k] < n, "vertex id out of range");
  }
  double p[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    mesh->GetPoint(i, p);
    check(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]),
          "non-finite coordinate");
  }
  return 0;
}
