// What every SFAE algorithm does with its output in the same way: it starts from the input passed
// through, and a failure leaves nothing in it. A failed RequestData reports why with vtkErrorMacro
// (the file and line of a bad calibration, or the array the input lacks) and ends with
//
//     return sfae::failRequest(output);
//
// so a consumer that ignores the error still never takes a half-made frame for a result.
#pragma once

#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

namespace sfae
{

/// `output` = `input` as it came: the same points and cells and every point, cell and field
/// array (shared, not copied). The filter then replaces what it computes.
inline void passInputThrough(vtkPolyData* input, vtkPolyData* output)
{
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
}

/// Empties `output` and returns 0, RequestData's failure. Emptied, not left as it is: before
/// RequestData runs, the executive has already handed the output the input's field data, and the
/// filter may have begun filling it.
inline int failRequest(vtkDataObject* output)
{
  if (output) output->Initialize();
  return 0;
}

} // namespace sfae
