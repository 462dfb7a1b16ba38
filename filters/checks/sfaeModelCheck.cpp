#include "sfaeModelCheck.h"

#include "sfaeMpeg4Tables.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

namespace sfae
{
namespace
{

/// Coordinates beyond this (cm) are a unit mistake or garbage, and squared lengths of them
/// would overflow the float points the filters write.
constexpr double kMaxCoordinate = 1e6;

[[noreturn]] void fail(const std::string& file, const std::string& message)
{
  throw InputError(file, 0, message);
}

/// 0.5, 1e+30, nan: as short as the value allows (std::to_string prints 0.500000).
std::string number(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string count(long long n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// Every value of a one-component array as an integer in [lo, hi]. NaN, fractions and
/// out-of-range values are refused before any cast to int.
std::vector<int> integers(vtkDataArray* a, const std::string& file, const std::string& what,
                          double lo, double hi)
{
  std::vector<int> out(static_cast<size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const double v = a->GetComponent(i, 0);
    if (!(v >= lo && v <= hi) || v != std::floor(v))
      fail(file, what + " entry " + std::to_string(i) + " is " + number(v) +
                     ", expected an integer in " + std::to_string(static_cast<long long>(lo)) +
                     ".." + std::to_string(static_cast<long long>(hi)));
    out[static_cast<size_t>(i)] = static_cast<int>(v);
  }
  return out;
}

vtkDataArray* pointArray(vtkPolyData* mesh, const char* name, const std::string& file,
                         bool required)
{
  vtkDataArray* a = mesh->GetPointData()->GetArray(name);
  if (!a)
  {
    if (required)
      fail(file, std::string("the model has no point array ") + name +
                     " (not a face model written by sfae export, or its arrays were dropped)");
    return nullptr;
  }
  if (a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() != mesh->GetNumberOfPoints())
    fail(file, std::string("point array ") + name + " has " +
                   count(a->GetNumberOfTuples(), "tuple", "tuples") + " of " +
                   count(a->GetNumberOfComponents(), "component", "components") + ", expected " +
                   count(mesh->GetNumberOfPoints(), "tuple", "tuples") + " (one per vertex) of 1");
  return a;
}

vtkIdType nameCount(vtkPolyData* mesh, const char* name, const std::string& file)
{
  auto* names = vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray(name));
  if (!names || names->GetNumberOfValues() == 0)
    fail(file, std::string("the model has no field array ") + name + " (a list of names)");
  return names->GetNumberOfValues();
}

void checkPoints(vtkPolyData* mesh, const std::string& file)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  if (n == 0) fail(file, "the mesh has no points");
  double p[3];
  for (vtkIdType i = 0; i < n; ++i)
  {
    mesh->GetPoint(i, p);
    for (double c : p)
      if (!(std::fabs(c) <= kMaxCoordinate))
        fail(file, "vertex " + std::to_string(i) + " has the coordinate " + number(c) +
                       ", expected a finite number within +-1e6 cm");
  }
}

/// Every cell of `cells` (the mesh's `what`: "polygon", "triangle strip", ...) names vertices
/// 0..n-1, and at least `minSize` of them.
void checkCellIds(vtkCellArray* cells, vtkIdType n, const std::string& file, const char* what,
                  vtkIdType minSize)
{
  if (!cells) return;
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  for (cells->InitTraversal(); cells->GetNextCell(npts, ids); ++cell)
  {
    if (npts < minSize)
      fail(file, std::string(what) + " " + std::to_string(cell) + " has " +
                     count(npts, "vertex", "vertices") + ", expected at least " +
                     std::to_string(minSize));
    for (vtkIdType k = 0; k < npts; ++k)
      if (ids[k] < 0 || ids[k] >= n)
        fail(file, std::string(what) + " " + std::to_string(cell) + " names vertex " +
                       std::to_string(ids[k]) + ", but the mesh has " +
                       count(n, "vertex", "vertices") + " (0.." + std::to_string(n - 1) + ")");
  }
}

/// Returns the number of non-manifold edges among the polygons and one of them.
long long countNonManifoldEdges(vtkCellArray* polys, vtkIdType& edgeA, vtkIdType& edgeB)
{
  std::unordered_map<unsigned long long, int> edges;
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    for (vtkIdType k = 0; k < npts; ++k)
    {
      auto a = static_cast<unsigned long long>(ids[k]);
      auto b = static_cast<unsigned long long>(ids[(k + 1) % npts]);
      if (a > b) std::swap(a, b);
      ++edges[(a << 32) ^ b];
    }
  long long nonManifold = 0;
  for (const auto& [key, uses] : edges)
    if (uses > 2)
    {
      if (nonManifold++ == 0)
      {
        edgeA = static_cast<vtkIdType>(key >> 32);
        edgeB = static_cast<vtkIdType>(key & 0xffffffffull);
      }
    }
  return nonManifold;
}

bool hasCells(vtkCellArray* cells)
{
  return cells && cells->GetNumberOfCells() > 0;
}

void checkFeaturePoints(vtkPolyData* mesh, const std::string& file)
{
  vtkFieldData* fd = mesh->GetFieldData();
  vtkDataArray* codes = fd->GetArray("FeaturePointCodes");
  vtkDataArray* positions = fd->GetArray("FeaturePointPositions");
  if (!codes || !positions)
    fail(file, "the model has no field arrays FeaturePointCodes and FeaturePointPositions (the "
               "MPEG-4 feature points)");
  if (positions->GetNumberOfComponents() != 3 ||
      positions->GetNumberOfTuples() != codes->GetNumberOfTuples())
    fail(file, "FeaturePointPositions has " +
                   count(positions->GetNumberOfTuples(), "tuple", "tuples") + " of " +
                   count(positions->GetNumberOfComponents(), "component", "components") +
                   ", expected one 3-component position per FeaturePointCodes entry (" +
                   std::to_string(codes->GetNumberOfTuples()) + ")");
  const std::vector<int> list = integers(codes, file, "FeaturePointCodes", 0, 1e6);
  std::map<int, size_t> seen;
  for (size_t k = 0; k < list.size(); ++k)
  {
    if (!featurePoint(list[k]))
      fail(file, "FeaturePointCodes entry " + std::to_string(k) + " is " + std::to_string(list[k]) +
                     ", not an MPEG-4 feature point code (group*100 + "
                     "index, e.g. 210 for 2.10)");
    const auto [it, inserted] = seen.emplace(list[k], k);
    if (!inserted)
      fail(file, "feature point " + featurePointName(list[k]) +
                     " is given twice (FeaturePointCodes entries " + std::to_string(it->second) +
                     " and " + std::to_string(k) + ")");
    double p[3];
    positions->GetTuple(static_cast<vtkIdType>(k), p);
    for (double c : p)
      if (!(std::fabs(c) <= kMaxCoordinate))
        fail(file, "feature point " + featurePointName(list[k]) +
                       " has a position that is not finite or beyond +-1e6 cm");
  }

  if (vtkDataArray* fp = pointArray(mesh, "FeaturePoint", file, false))
  {
    // Per vertex: the code of the feature point it is (0 or -1 for most vertices).
    const std::vector<int> perVertex = integers(fp, file, "point array FeaturePoint", -1, 1e6);
    std::map<int, size_t> vertexOf;
    for (size_t i = 0; i < perVertex.size(); ++i)
    {
      const int c = perVertex[i];
      if (c <= 0) continue;
      if (!featurePoint(c))
        fail(file, "point array FeaturePoint: vertex " + std::to_string(i) + " has " +
                       std::to_string(c) + ", not an MPEG-4 feature point code");
      const auto [it, inserted] = vertexOf.emplace(c, i);
      if (!inserted)
        fail(file, "feature point " + featurePointName(c) + " is given twice (vertices " +
                       std::to_string(it->second) + " and " + std::to_string(i) + ")");
    }
  }
}

void checkFapu(vtkPolyData* mesh, const std::string& file)
{
  vtkDataArray* fapu = mesh->GetFieldData()->GetArray("FAPU");
  if (!fapu || fapu->GetNumberOfValues() != 5)
    fail(file, "the model has no field array FAPU of 5 values (IRISD0 ES0 ENS0 MNS0 MW0)");
  for (vtkIdType i = 0; i < 5; ++i)
  {
    const double v = fapu->GetComponent(i / fapu->GetNumberOfComponents(),
                                        int(i % fapu->GetNumberOfComponents()));
    if (!(v > 0 && v <= kMaxCoordinate))
      fail(file, "FAPU value " + std::to_string(i + 1) + " is " + number(v) +
                     ", expected a finite length > 0");
  }
}

void checkEyes(vtkPolyData* mesh, const std::string& file)
{
  vtkFieldData* fd = mesh->GetFieldData();
  for (const char* name : {"EyeballCenters", "EyeballRadius"})
    if (vtkDataArray* a = fd->GetArray(name))
      for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      {
        const double v =
            a->GetComponent(i / a->GetNumberOfComponents(), int(i % a->GetNumberOfComponents()));
        if (!(std::fabs(v) <= kMaxCoordinate))
          fail(file, std::string("field array ") + name + " holds a value that is not finite");
      }
}

} // namespace

void checkMeshGeometry(vtkPolyData* mesh, const std::string& file, std::vector<Warning>* warnings)
{
  if (!mesh) fail(file, "no mesh");
  checkPoints(mesh, file);
  if (!hasCells(mesh->GetPolys()) && !hasCells(mesh->GetStrips()))
    fail(file, "the mesh has no triangles");
  const vtkIdType n = mesh->GetNumberOfPoints();
  checkCellIds(mesh->GetPolys(), n, file, "polygon", 3);
  checkCellIds(mesh->GetStrips(), n, file, "triangle strip", 3);
  checkCellIds(mesh->GetLines(), n, file, "line", 1);
  checkCellIds(mesh->GetVerts(), n, file, "vertex cell", 1);
  vtkIdType a = 0, b = 0;
  const long long nonManifold =
      mesh->GetPolys() ? countNonManifoldEdges(mesh->GetPolys(), a, b) : 0;
  if (vtkDataArray* part = pointArray(mesh, "Part", file, false))
    integers(part, file, "point array Part", -1, double(nameCount(mesh, "PartNames", file) - 1));
  if (nonManifold > 0 && warnings)
    warnings->push_back({file, 0,
                         count(nonManifold, "non-manifold edge", "non-manifold edges") +
                             " (edges of more than two triangles, e.g. between vertices " +
                             std::to_string(a) + " and " + std::to_string(b) +
                             "): the shading may crease there"});
}

void checkFaceModel(vtkPolyData* mesh, const std::string& file, std::vector<Warning>* warnings)
{
  checkMeshGeometry(mesh, file, warnings);
  // The filters deform and shade polygons: a model's surface is its polygons alone.
  if (!hasCells(mesh->GetPolys())) fail(file, "the mesh has no triangles");
  const vtkIdType areas = nameCount(mesh, "SpecificAreaNames", file);
  integers(pointArray(mesh, "SpecificArea", file, true), file, "point array SpecificArea", -1,
           double(areas - 1));
  // The forehead grid of the wrinkle filter, when the model has one (rows are cast to int).
  if (vtkDataArray* rows = pointArray(mesh, "ForeheadRow", file, false))
    integers(rows, file, "point array ForeheadRow", -1, 1e6);
  if (vtkDataArray* u = pointArray(mesh, "ForeheadU", file, false))
    for (vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i)
      if (!std::isfinite(u->GetComponent(i, 0)))
        fail(file, "point array ForeheadU entry " + std::to_string(i) + " is not finite");
  checkFeaturePoints(mesh, file);
  checkFapu(mesh, file);
  checkEyes(mesh, file);
}

} // namespace sfae
