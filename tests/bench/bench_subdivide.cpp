#include "bench_subdivide.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace sfaebench
{
namespace
{

vtkSmartPointer<vtkPolyData> subdivideOnce(vtkPolyData* in)
{
  const vtkIdType n = in->GetNumberOfPoints();
  std::vector<std::array<vtkIdType, 3>> tris;
  std::vector<vtkIdType> parent; // input cell of each triangle, for the cell data
  {
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* polys = in->GetPolys();
    // Cell ids of polys follow verts and lines in vtkPolyData's numbering.
    vtkIdType cell = in->GetNumberOfVerts() + in->GetNumberOfLines();
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cell)
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        tris.push_back({ids[0], ids[k], ids[k + 1]});
        parent.push_back(cell);
      }
  }

  // One new vertex per undirected edge.
  std::unordered_map<uint64_t, vtkIdType> edgeVertex;
  edgeVertex.reserve(tris.size() * 2);
  std::vector<std::array<vtkIdType, 2>> edges; // ends of new vertex n + k, lower id first
  auto midpoint = [&](vtkIdType a, vtkIdType b)
  {
    if (a > b) std::swap(a, b);
    const uint64_t key = (static_cast<uint64_t>(a) << 32) | static_cast<uint64_t>(b);
    auto [it, fresh] = edgeVertex.emplace(key, n + static_cast<vtkIdType>(edges.size()));
    if (fresh) edges.push_back({a, b});
    return it->second;
  };
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(4 * tris.size(), 12 * tris.size());
  std::vector<vtkIdType> childParent;
  childParent.reserve(4 * tris.size());
  for (size_t t = 0; t < tris.size(); ++t)
  {
    const auto [a, b, c] = tris[t];
    const vtkIdType ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    const vtkIdType children[4][3] = {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}};
    for (const auto& child : children)
    {
      polys->InsertNextCell(3, child);
      childParent.push_back(parent[t]);
    }
  }
  const vtkIdType total = n + static_cast<vtkIdType>(edges.size());

  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(in->GetPoints()->GetDataType());
  points->SetNumberOfPoints(total);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, in->GetPoint(i));
  for (size_t k = 0; k < edges.size(); ++k)
  {
    double p[3], q[3];
    in->GetPoint(edges[k][0], p);
    in->GetPoint(edges[k][1], q);
    points->SetPoint(
        n + static_cast<vtkIdType>(k),
        std::array<double, 3>{0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])}
            .data());
  }
  out->SetPoints(points);
  out->SetPolys(polys);

  vtkPointData* inPd = in->GetPointData();
  for (int a = 0; a < inPd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* src = inPd->GetArray(a);
    if (!src) continue; // string arrays are not part of the contract
    const int nc = src->GetNumberOfComponents();
    vtkSmartPointer<vtkDataArray> dst = vtk::TakeSmartPointer(src->NewInstance());
    dst->SetName(src->GetName());
    dst->SetNumberOfComponents(nc);
    dst->SetNumberOfTuples(total);
    for (vtkIdType i = 0; i < n; ++i)
      dst->SetTuple(i, i, src);
    const bool floating = src->GetDataType() == VTK_FLOAT || src->GetDataType() == VTK_DOUBLE;
    const bool featurePoint = src->GetName() && std::strcmp(src->GetName(), "FeaturePoint") == 0;
    const bool normals = src == inPd->GetNormals();
    std::vector<double> ta(nc), tb(nc);
    for (size_t k = 0; k < edges.size(); ++k)
    {
      const vtkIdType id = n + static_cast<vtkIdType>(k);
      src->GetTuple(edges[k][0], ta.data());
      src->GetTuple(edges[k][1], tb.data());
      if (featurePoint)
        std::fill(ta.begin(), ta.end(), -1.0);
      else if (floating)
      {
        double len = 0;
        for (int c = 0; c < nc; ++c)
        {
          ta[c] = 0.5 * (ta[c] + tb[c]);
          len += ta[c] * ta[c];
        }
        if (normals && len > 0)
          for (int c = 0; c < nc; ++c)
            ta[c] /= std::sqrt(len);
      }
      // integer labels: keep ta (the lower id's value, equal to tb where both ends agree)
      dst->SetTuple(id, ta.data());
    }
    out->GetPointData()->AddArray(dst);
    if (normals) out->GetPointData()->SetNormals(dst);
    if (src == inPd->GetTCoords()) out->GetPointData()->SetTCoords(dst);
  }

  vtkCellData* inCd = in->GetCellData();
  for (int a = 0; a < inCd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* src = inCd->GetArray(a);
    if (!src) continue;
    vtkSmartPointer<vtkDataArray> dst = vtk::TakeSmartPointer(src->NewInstance());
    dst->SetName(src->GetName());
    dst->SetNumberOfComponents(src->GetNumberOfComponents());
    dst->SetNumberOfTuples(static_cast<vtkIdType>(childParent.size()));
    for (size_t c = 0; c < childParent.size(); ++c)
      dst->SetTuple(static_cast<vtkIdType>(c), childParent[c], src);
    out->GetCellData()->AddArray(dst);
  }
  out->GetFieldData()->ShallowCopy(in->GetFieldData());
  return out;
}

} // namespace

vtkSmartPointer<vtkPolyData> subdivide(vtkPolyData* in, int levels)
{
  vtkSmartPointer<vtkPolyData> cur = in;
  for (int l = 0; l < levels; ++l)
    cur = subdivideOnce(cur);
  return cur;
}

} // namespace sfaebench
