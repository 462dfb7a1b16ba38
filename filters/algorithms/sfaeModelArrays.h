// What every model source (the built-in face, the test lattice, a loaded head's derived rig)
// writes the same way: the model contract's integer arrays (FeaturePoint, SpecificArea, Part,
// ForeheadRow, FeaturePointCodes) and the finished output, with the outward point normals the
// per-frame path computes and the model's field data.
#pragma once

#include "vtkSFAEPointNormals.h"

#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <vector>

namespace sfae
{
inline vtkNew<vtkIntArray> intArray(const char* name, const std::vector<int>& values)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  return a;
}

/// `output` = `mesh` (every array, the field data too) with point normals computed the way the
/// per-frame path does it.
inline void setOutputWithNormals(vtkPolyData* mesh, vtkPolyData* output)
{
  vtkNew<vtkSFAEPointNormals> normals;
  normals->SetInputData(mesh);
  normals->Update();
  output->ShallowCopy(normals->GetOutput());
}
} // namespace sfae
