// A small synthetic face patch for the effects filters' tests (furrow, wrinkle, auxiliary): a
// curved grid in cm carrying the arrays of the model contract (SpecificArea + names, FeaturePoint,
// FeaturePointCodes/Positions, FAPU, Normals, ForeheadRow/U) plus the two arrays the FAP deform
// filter writes (Displacement, FAPValues), which the tests set themselves. The filters depend on
// these arrays only, so the tests need neither the face source nor the FAP deform filter.
//
// Layout (x = the face's own left): forehead y >= 3 (a grid row every 0.25 cm, ForeheadU = x / 7),
// brows 2 <= y < 3; on each side a nasolabial line from (1.5, -1) to (3.2, -5) with the inner area
// 1 cm on the midline side and the outer area 1.2 cm on the cheek side, the cheek beyond; the lip
// corner 8.3 at (2, -3.75), inside the inner area.
#pragma once

#include <unistd.h>

#include "sfaeMath.h"
#include "vtkSFAEPointNormals.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include "contract_names.h"
#include <array>
#include <cmath>

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace fxtest
{

inline const std::vector<std::string>& areaNames()
{
  return sfae::test::contractAreaNames();
}

inline int area(const std::string& name)
{
  const auto& n = areaNames();
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<int>(i);
  return -1;
}

constexpr double kStep = 0.25;
constexpr double kXMin = -7, kXMax = 7, kYMin = -7, kYMax = 9;
constexpr double kForeheadY = 3;
constexpr int kCols = static_cast<int>((kXMax - kXMin) / kStep) + 1;
constexpr int kRows = static_cast<int>((kYMax - kYMin) / kStep) + 1;

inline double surfaceZ(double x, double y)
{
  return 9.0 - x * x / 18.0 - y * y / 40.0;
}

/// x of the nasolabial line on the face's left at height y (valid for -5 <= y <= -1).
inline double lineX(double y)
{
  return 1.5 + (-1.0 - y) * (1.7 / 4.0);
}

inline vtkIdType vertexAt(int col, int row)
{
  return static_cast<vtkIdType>(row) * kCols + col;
}

/// The vertex nearest to (x, y) on the grid.
inline vtkIdType vertexNear(double x, double y)
{
  const int c = static_cast<int>(std::lround((x - kXMin) / kStep));
  const int r = static_cast<int>(std::lround((y - kYMin) / kStep));
  return vertexAt(c, r);
}

inline int classify(double x, double y)
{
  const double ax = std::abs(x);
  const bool left = x > 0;
  if (y >= kForeheadY) return area("forehead");
  if (y >= 2) return ax < 0.5 ? area("nose") : area(left ? "brow_l" : "brow_r");
  if (y >= -5 && y <= -1)
  {
    const double lx = lineX(y);
    if (ax >= lx - 1.0 && ax < lx) return area(left ? "nasolabial_inner_l" : "nasolabial_inner_r");
    if (ax >= lx && ax < lx + 1.2) return area(left ? "nasolabial_outer_l" : "nasolabial_outer_r");
    if (ax >= lx + 1.2) return area(left ? "cheek_l" : "cheek_r");
    return area("upper_lip");
  }
  if (y > -1) return ax < 1.3 ? area("nose") : area(left ? "cheek_l" : "cheek_r");
  return area("chin");
}

/// Feature points placed on grid vertices (code -> approximate x, y).
inline const std::map<int, std::array<double, 2>>& featurePointSpots()
{
  static const std::map<int, std::array<double, 2>> spots = {
      {803, {2.0, -3.75}}, {804, {-2.0, -3.75}}, {401, {0.75, 2.5}}, {402, {-0.75, 2.5}},
      {403, {1.75, 2.75}}, {404, {-1.75, 2.75}}, {405, {3.0, 2.5}},  {406, {-3.0, 2.5}},
      {501, {3.75, -1.5}}, {502, {-3.75, -1.5}}, {503, {3.5, 0.0}},  {504, {-3.5, 0.0}},
      {305, {3.0, 1.0}},   {306, {-3.0, 1.0}},   {915, {0.0, -1.5}}, {202, {0.0, -4.0}}};
  return spots;
}

/// The synthetic model, neutral: zero Displacement, zero FAPValues.
inline vtkSmartPointer<vtkPolyData> makeModel()
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkIntArray> areaArray, fpArray, rowArray;
  areaArray->SetName("SpecificArea");
  fpArray->SetName("FeaturePoint");
  rowArray->SetName("ForeheadRow");
  vtkNew<vtkFloatArray> uArray;
  uArray->SetName("ForeheadU");
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c)
    {
      const double x = kXMin + c * kStep, y = kYMin + r * kStep;
      points->InsertNextPoint(x, y, surfaceZ(x, y));
      areaArray->InsertNextValue(classify(x, y));
      fpArray->InsertNextValue(-1);
      rowArray->InsertNextValue(
          y >= kForeheadY ? static_cast<int>(std::lround((y - kForeheadY) / kStep)) : -1);
      uArray->InsertNextValue(y >= kForeheadY ? static_cast<float>(x / kXMax) : 0.0f);
    }
  vtkNew<vtkCellArray> polys;
  for (int r = 0; r + 1 < kRows; ++r)
    for (int c = 0; c + 1 < kCols; ++c)
    {
      // Counter-clockwise seen from +z, so the normals face forward.
      const vtkIdType a = vertexAt(c, r), b = vertexAt(c + 1, r), cc = vertexAt(c + 1, r + 1),
                      d = vertexAt(c, r + 1);
      const vtkIdType t1[3] = {a, b, cc}, t2[3] = {a, cc, d};
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetPointData()->AddArray(areaArray);
  pd->GetPointData()->AddArray(fpArray);
  pd->GetPointData()->AddArray(rowArray);
  pd->GetPointData()->AddArray(uArray);

  vtkNew<vtkStringArray> names;
  names->SetName("SpecificAreaNames");
  for (const auto& n : areaNames())
    names->InsertNextValue(n);
  pd->GetFieldData()->AddArray(names);

  vtkNew<vtkIntArray> codes;
  codes->SetName("FeaturePointCodes");
  vtkNew<vtkFloatArray> positions;
  positions->SetName("FeaturePointPositions");
  positions->SetNumberOfComponents(3);
  for (const auto& [code, xy] : featurePointSpots())
  {
    const vtkIdType v = vertexNear(xy[0], xy[1]);
    fpArray->SetValue(v, code);
    codes->InsertNextValue(code);
    positions->InsertNextTuple(points->GetPoint(v));
  }
  pd->GetFieldData()->AddArray(codes);
  pd->GetFieldData()->AddArray(positions);

  vtkNew<vtkDoubleArray> fapu;
  fapu->SetName("FAPU");
  for (double v : {1.1, 6.0, 3.0, 2.5, 4.0}) // IRISD0 ES0 ENS0 MNS0 MW0 (cm)
    fapu->InsertNextValue(v);
  pd->GetFieldData()->AddArray(fapu);

  vtkNew<vtkDoubleArray> faps;
  faps->SetName("FAPValues");
  faps->SetNumberOfTuples(68);
  faps->Fill(0);
  pd->GetFieldData()->AddArray(faps);

  vtkNew<vtkFloatArray> disp;
  disp->SetName("Displacement");
  disp->SetNumberOfComponents(3);
  disp->SetNumberOfTuples(pd->GetNumberOfPoints());
  disp->Fill(0);
  pd->GetPointData()->AddArray(disp);

  vtkNew<vtkSFAEPointNormals> normals;
  normals->SetInputData(pd);
  normals->Update();
  pd->GetPointData()->SetNormals(normals->GetOutput()->GetPointData()->GetNormals());
  return pd;
}

/// A copy of `model` (new point and Displacement arrays, new FAPValues) so that each frame is a
/// separate data set, as a pipeline would deliver it; the other arrays are shared.
inline vtkSmartPointer<vtkPolyData> frameOf(vtkPolyData* model)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(model);
  vtkNew<vtkPoints> pts;
  pts->DeepCopy(model->GetPoints());
  pd->SetPoints(pts);
  vtkNew<vtkFloatArray> disp;
  disp->DeepCopy(model->GetPointData()->GetArray("Displacement"));
  pd->GetPointData()->AddArray(disp);
  vtkNew<vtkDoubleArray> faps;
  faps->DeepCopy(model->GetFieldData()->GetArray("FAPValues"));
  pd->GetFieldData()->AddArray(faps);
  return pd;
}

inline void setFap(vtkPolyData* pd, int fap, double value)
{
  pd->GetFieldData()->GetArray("FAPValues")->SetComponent(fap - 1, 0, value);
}

/// Moves the points near the lip corners the way raising and stretching them would (a raised
/// cosine of radius 3.5 cm around 8.3 / 8.4, up and outward, `amount` cm at the corner) and
/// records it in Displacement; sets FAPs 12/13, 59/60 and 53/54 to `fapValue`.
inline void applySmile(vtkPolyData* pd, double amount, double fapValue)
{
  vtkPoints* pts = pd->GetPoints();
  vtkDataArray* disp = pd->GetPointData()->GetArray("Displacement");
  for (int side : {1, -1})
  {
    const auto& xy = featurePointSpots().at(side > 0 ? 803 : 804);
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
      double p[3], d[3];
      pts->GetPoint(i, p);
      disp->GetTuple(i, d);
      const double n[3] = {p[0] - d[0], p[1] - d[1], p[2] - d[2]};
      const double r = std::hypot(n[0] - xy[0], n[1] - xy[1]) / 3.5;
      if (r >= 1) continue;
      const double w = amount * 0.5 * (1 + std::cos(sfae::kPi * r));
      const double delta[3] = {side * 0.5 * w, 0.8 * w, 0.1 * w};
      for (int k = 0; k < 3; ++k)
      {
        p[k] += delta[k];
        d[k] += delta[k];
      }
      pts->SetPoint(i, p);
      disp->SetTuple(i, d);
    }
  }
  for (int fap : {12, 13, 59, 60, 53, 54})
    setFap(pd, fap, fapValue);
}

/// Writes `text` to a file in the build tree and returns its path. The name carries the process
/// id: CTest runs the tests of one fixture in parallel processes, and a shared file was read
/// empty by one test while another rewrote it.
inline std::string writeTemp(const std::string& name, const std::string& text)
{
  const std::string path =
      std::string(SFAE_BINARY_DIR) + "/" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

} // namespace fxtest
