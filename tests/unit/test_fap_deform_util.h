// Shared helpers of the deformation tests: running the filter on a model, reading positions
// back, catching VTK error messages.
#pragma once

#include "test_fap_deform_mesh.h"
#include "vtkSFAEFapDeformFilter.h"

#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <array>
#include <map>
#include <string>

namespace sfaetest
{

using P3 = std::array<double, 3>;

inline P3 featurePointPosition(vtkPolyData* pd, int code)
{
  vtkDataArray* codes = pd->GetFieldData()->GetArray("FeaturePointCodes");
  vtkDataArray* pos = pd->GetFieldData()->GetArray("FeaturePointPositions");
  for (vtkIdType k = 0; k < codes->GetNumberOfTuples(); ++k)
    if (static_cast<int>(codes->GetComponent(k, 0)) == code)
    {
      P3 p;
      pos->GetTuple(k, p.data());
      return p;
    }
  return {NAN, NAN, NAN};
}

inline int areaOf(vtkPolyData* pd, vtkIdType i)
{
  return static_cast<int>(pd->GetPointData()->GetArray("SpecificArea")->GetComponent(i, 0));
}

inline int modelAreaId(vtkPolyData* pd, const std::string& name)
{
  auto* names =
      vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  for (vtkIdType i = 0; names && i < names->GetNumberOfValues(); ++i)
    if (names->GetValue(i) == name) return static_cast<int>(i);
  return -1;
}

inline double fapuDistance(vtkPolyData* pd, int index)
{
  return pd->GetFieldData()->GetArray("FAPU")->GetComponent(index, 0);
}

/// Deforms `model` with the given FAP values (FAP number -> value) and returns a copy.
inline vtkSmartPointer<vtkPolyData> deform(vtkSFAEFapDeformFilter* filter, vtkPolyData* model,
                                           const std::map<int, double>& faps)
{
  filter->SetInputData(model);
  filter->ResetFaps();
  for (const auto& [n, v] : faps)
    filter->SetFap(n, v);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(filter->GetOutput());
  return out;
}

inline double distance(const P3& a, const P3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

/// Collects the messages of vtkErrorMacro (so a test can check what an error says).
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    Messages += static_cast<const char*>(data);
    Messages += "\n";
  }
  std::string Messages;
};

} // namespace sfaetest
