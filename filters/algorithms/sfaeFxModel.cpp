#include "sfaeFxModel.h"

#include "sfaeMath.h"

#include "vtkAbstractArray.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <cmath>

namespace sfae
{
namespace fx
{

std::optional<int> areaId(vtkPolyData* model, const std::string& name)
{
  auto* names =
      vtkStringArray::SafeDownCast(model->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  if (!names) return std::nullopt;
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
    if (names->GetValue(i) == name) return static_cast<int>(i);
  return std::nullopt;
}

bool readFapValues(vtkPolyData* model, std::array<double, kNumFaps>& values)
{
  vtkDataArray* a = model->GetFieldData()->GetArray("FAPValues");
  if (!a || a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() < kNumFaps) return false;
  for (int i = 0; i < kNumFaps; ++i)
  {
    const double v = a->GetComponent(i, 0);
    // A non-finite value would poison every vertex it touches; treat it as "not sent".
    values[i] = std::isfinite(v) ? v : 0.0;
  }
  return true;
}

std::optional<Fapu> fapuValues(vtkPolyData* model)
{
  vtkDataArray* a = model->GetFieldData()->GetArray("FAPU");
  if (!a || a->GetNumberOfComponents() * a->GetNumberOfTuples() < 5) return std::nullopt;
  auto c = [&](int i)
  { return a->GetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents()); };
  Fapu f;
  f.IRISD0 = c(0);
  f.ES0 = c(1);
  f.ENS0 = c(2);
  f.MNS0 = c(3);
  f.MW0 = c(4);
  return f;
}

std::optional<Fapu> readFapu(vtkPolyData* model)
{
  const std::optional<Fapu> f = fapuValues(model);
  if (!f || !f->valid()) return std::nullopt;
  return f;
}

vtkDataArray* vectorArray(vtkPolyData* model, const char* name)
{
  vtkDataArray* a = model->GetPointData()->GetArray(name);
  if (!a || a->GetNumberOfComponents() != 3 || a->GetNumberOfTuples() != model->GetNumberOfPoints())
    return nullptr;
  return a;
}

std::vector<std::array<double, 3>> neutralPositions(vtkPolyData* model)
{
  const vtkIdType n = model->GetNumberOfPoints();
  std::vector<std::array<double, 3>> out(n);
  // Exact when the deformation filter published the model's points; otherwise undo the eq.-3
  // displacement (which leaves the jaw, eye and tongue motion in).
  if (vtkDataArray* neutral = vectorArray(model, "NeutralPoints"))
  {
    for (vtkIdType i = 0; i < n; ++i)
      neutral->GetTuple(i, out[i].data());
    return out;
  }
  vtkDataArray* disp = vectorArray(model, "Displacement");
  for (vtkIdType i = 0; i < n; ++i)
  {
    model->GetPoint(i, out[i].data());
    if (disp)
    {
      double d[3];
      disp->GetTuple(i, d);
      for (int k = 0; k < 3; ++k)
        out[i][k] -= d[k];
    }
  }
  return out;
}

std::optional<std::array<double, 3>> featurePointPosition(vtkPolyData* model, int code)
{
  vtkDataArray* codes = model->GetFieldData()->GetArray("FeaturePointCodes");
  vtkDataArray* pos = model->GetFieldData()->GetArray("FeaturePointPositions");
  if (codes && pos && pos->GetNumberOfComponents() == 3)
  {
    for (vtkIdType i = 0; i < codes->GetNumberOfTuples() && i < pos->GetNumberOfTuples(); ++i)
      if (static_cast<int>(codes->GetComponent(i, 0)) == code)
      {
        std::array<double, 3> p;
        pos->GetTuple(i, p.data());
        return p;
      }
  }
  return std::nullopt;
}

std::optional<std::array<double, 3>>
neutralFeaturePoint(vtkPolyData* model, int code, const std::vector<std::array<double, 3>>& neutral)
{
  if (vtkDataArray* fp = model->GetPointData()->GetArray("FeaturePoint"))
  {
    for (vtkIdType i = 0; i < fp->GetNumberOfTuples(); ++i)
      if (static_cast<int>(fp->GetComponent(i, 0)) == code) return neutral[i];
  }
  return featurePointPosition(model, code);
}

ModelKey ModelKey::of(vtkPolyData* model, vtkMTimeType calibrationTime)
{
  ModelKey k;
  k.points = model->GetNumberOfPoints();
  if (vtkDataArray* a = model->GetPointData()->GetArray("SpecificArea"))
  {
    k.areas = a;
    k.areasTime = a->GetMTime();
  }
  if (vtkCellArray* polys = model->GetPolys())
  {
    k.polys = polys;
    k.polysTime = polys->GetMTime();
  }
  k.calibrationTime = calibrationTime;
  return k;
}

bool ModelKey::operator==(const ModelKey& o) const
{
  return points == o.points && areas == o.areas && areasTime == o.areasTime && polys == o.polys &&
         polysTime == o.polysTime && calibrationTime == o.calibrationTime;
}

std::vector<std::array<double, 3>> neutralNormals(vtkPolyData* model,
                                                  const std::vector<std::array<double, 3>>& neutral)
{
  using namespace vec3;
  const vtkIdType n = model->GetNumberOfPoints();
  std::vector<V3> out(n, {0.0, 0.0, 0.0});
  if (vtkDataArray* normals = vectorArray(model, "Normals"))
  {
    for (vtkIdType i = 0; i < n; ++i)
      normals->GetTuple(i, out[i].data());
    return out;
  }
  if (vtkCellArray* polys = model->GetPolys())
  {
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        const V3& a = neutral[ids[0]];
        const V3 f = cross(sub(neutral[ids[k]], a), sub(neutral[ids[k + 1]], a));
        for (vtkIdType p : {ids[0], ids[k], ids[k + 1]})
          for (int j = 0; j < 3; ++j)
            out[p][j] += f[j];
      }
  }
  for (V3& v : out)
  {
    const double len = norm(v);
    if (len > 0)
      for (double& c : v)
        c /= len;
  }
  return out;
}

void addDisplacement(const std::vector<vtkIdType>& ids, const double* delta, float* points,
                     float* displacement)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(ids.size()),
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType k = begin; k < end; ++k)
                     {
                       const vtkIdType i = ids[k];
                       for (int c = 0; c < 3; ++c)
                       {
                         points[3 * i + c] =
                             static_cast<float>(points[3 * i + c] + delta[3 * k + c]);
                         displacement[3 * i + c] =
                             static_cast<float>(displacement[3 * i + c] + delta[3 * k + c]);
                       }
                     }
                   });
}

} // namespace fx
} // namespace sfae
