#include "vtkSFAEPointNormals.h"

#include "sfaeArrayRecycler.h"
#include "sfaeFilterOutput.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkSFAEPointNormals);

// Triangles and the point -> triangle incidence in compressed rows. Only the cells and the point
// count decide it, so it survives every frame in which only the points move.
struct vtkSFAEPointNormals::Topology
{
  sfae::ArrayRecycler Arrays; // the output normals, reused once no one holds them
  vtkMTimeType PolysTime = 0;
  vtkIdType NumberOfPoints = -1;
  vtkCellArray* Polys = nullptr;
  // 32-bit ids: a frame streams these tables, and at 1M triangles 64-bit ones were 30 MB more
  // per frame to read (Build refuses meshes whose counts do not fit).
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::vector<std::int32_t> Offsets; // size NumberOfPoints + 1
  std::vector<std::int32_t> Incident;
  std::vector<float> FaceNormals; // per-frame scratch, kept to spare the allocation

  void Build(vtkPolyData* pd)
  {
    this->Polys = pd->GetPolys();
    this->PolysTime = this->Polys->GetMTime();
    this->NumberOfPoints = pd->GetNumberOfPoints();
    this->Triangles.clear();
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    for (this->Polys->InitTraversal(); this->Polys->GetNextCell(npts, ids);)
    {
      // Polygons are fanned so that any polygon contributes its area vector.
      for (vtkIdType k = 1; k + 1 < npts; ++k)
        this->Triangles.push_back({static_cast<std::int32_t>(ids[0]),
                                   static_cast<std::int32_t>(ids[k]),
                                   static_cast<std::int32_t>(ids[k + 1])});
    }
    this->Offsets.assign(this->NumberOfPoints + 1, 0);
    for (const auto& t : this->Triangles)
      for (std::int32_t p : t)
        ++this->Offsets[p + 1];
    for (vtkIdType i = 0; i < this->NumberOfPoints; ++i)
      this->Offsets[i + 1] += this->Offsets[i];
    this->Incident.resize(this->Offsets.back());
    std::vector<std::int32_t> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    for (std::int32_t t = 0; t < static_cast<std::int32_t>(this->Triangles.size()); ++t)
      for (std::int32_t p : this->Triangles[t])
        this->Incident[fill[p]++] = t;
  }

  bool Stale(vtkPolyData* pd) const
  {
    return pd->GetPolys() != this->Polys || pd->GetPolys()->GetMTime() != this->PolysTime ||
           pd->GetNumberOfPoints() != this->NumberOfPoints;
  }
};

vtkSFAEPointNormals::vtkSFAEPointNormals() : Cache(std::make_unique<Topology>()) {}

vtkSFAEPointNormals::~vtkSFAEPointNormals() = default;

int vtkSFAEPointNormals::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  sfae::passInputThrough(input, output);
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0 || !input->GetPolys()) return 1;
  if (this->Cache->Stale(input))
  {
    // The incidence tables use 32-bit ids (fanned polygons give at most 3 per connectivity id).
    if (n >= std::numeric_limits<std::int32_t>::max() / 3 ||
        input->GetPolys()->GetNumberOfConnectivityIds() >=
            std::numeric_limits<std::int32_t>::max() / 3)
    {
      vtkErrorMacro(<< "the mesh is too large for 32-bit vertex ids (" << n << " points)");
      return sfae::failRequest(output);
    }
    this->Cache->Build(input);
  }
  Topology& topo = *this->Cache;

  // Float points (what the pipeline produces) are read in place; others are converted once.
  vtkPoints* points = input->GetPoints();
  std::vector<float> converted;
  const float* xyz = nullptr;
  if (auto* f = vtkFloatArray::FastDownCast(points->GetData()))
    xyz = f->GetPointer(0);
  else
  {
    converted.resize(3 * n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      converted[3 * i] = static_cast<float>(p[0]);
      converted[3 * i + 1] = static_cast<float>(p[1]);
      converted[3 * i + 2] = static_cast<float>(p[2]);
    }
    xyz = converted.data();
  }

  // Pass 1: one area vector (twice the area, along the face normal) per triangle.
  const vtkIdType nt = static_cast<vtkIdType>(topo.Triangles.size());
  topo.FaceNormals.resize(3 * nt);
  float* faceNormals = topo.FaceNormals.data();
  vtkSMPTools::For(0, nt,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType t = begin; t < end; ++t)
                     {
                       const auto& tri = topo.Triangles[t];
                       const float* a = &xyz[3 * tri[0]];
                       const float* b = &xyz[3 * tri[1]];
                       const float* c = &xyz[3 * tri[2]];
                       const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
                       const float v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
                       faceNormals[3 * t] = u[1] * v[2] - u[2] * v[1];
                       faceNormals[3 * t + 1] = u[2] * v[0] - u[0] * v[2];
                       faceNormals[3 * t + 2] = u[0] * v[1] - u[1] * v[0];
                     }
                   });

  // Pass 2: gather per point (no write conflicts, so no atomics).
  vtkSmartPointer<vtkFloatArray> normals = topo.Arrays.floats("Normals", 3, n);
  float* out = normals->GetPointer(0);
  const float sign = this->FlipNormals ? -1.0f : 1.0f;
  vtkSMPTools::For(0, n,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType p = begin; p < end; ++p)
                     {
                       float s[3] = {0, 0, 0};
                       for (vtkIdType k = topo.Offsets[p]; k < topo.Offsets[p + 1]; ++k)
                       {
                         const float* f = &faceNormals[3 * topo.Incident[k]];
                         s[0] += f[0];
                         s[1] += f[1];
                         s[2] += f[2];
                       }
                       const float len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
                       const float inv = len > 0 ? sign / len : 0.0f;
                       out[3 * p] = s[0] * inv;
                       out[3 * p + 1] = s[1] * inv;
                       out[3 * p + 2] = len > 0 ? s[2] * inv : sign; // isolated points face forward
                     }
                   });
  output->GetPointData()->SetNormals(normals);
  return 1;
}

void vtkSFAEPointNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FlipNormals: " << (this->FlipNormals ? "On" : "Off") << "\n";
}
