// Output arrays that come back. A filter that allocates new point-sized arrays every frame makes
// the kernel map and zero fresh pages every frame: at 1M triangles that was a tenth of a frame
// (page faults inside the parallel loops, which serialise the threads). The recycler hands out
// an array of an earlier frame that nobody holds any more (its only reference is the
// recycler's), so the pipeline's rule stays intact: an array still in a consumer's hands, in a
// downstream output or a copy a caller kept, is never written again.
#pragma once

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>

#include <vector>

namespace sfae
{

class ArrayRecycler
{
public:
  /// A float array with `components` x `tuples` values, named `name`, marked modified. Its
  /// values are whatever an earlier frame left: the caller writes every one.
  vtkSmartPointer<vtkFloatArray> floats(const char* name, int components, vtkIdType tuples);

  /// A copy of `source` (any type) as a float array named like it (or `name`).
  vtkSmartPointer<vtkFloatArray> copyOf(vtkDataArray* source, const char* name = nullptr);

  /// New float vtkPoints holding a copy of `source`'s coordinates.
  vtkSmartPointer<vtkPoints> pointsCopyOf(vtkPoints* source);

  /// New float vtkPoints of `n` points whose coordinates the caller writes.
  vtkSmartPointer<vtkPoints> points(vtkIdType n);

private:
  // A frame in flight holds one generation of arrays, the frame being made another: three per
  // kind is enough for any linear pipeline, and beyond that the recycler allocates as before.
  static constexpr std::size_t kPoolSize = 6;
  std::vector<vtkSmartPointer<vtkFloatArray>> Pool;
};

} // namespace sfae
