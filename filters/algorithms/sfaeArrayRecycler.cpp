#include "sfaeArrayRecycler.h"

#include <vtkSMPTools.h>

#include <algorithm>
#include <cstring>

namespace sfae
{

vtkSmartPointer<vtkFloatArray> ArrayRecycler::floats(const char* name, int components,
                                                     vtkIdType tuples)
{
  vtkSmartPointer<vtkFloatArray> array;
  // A free array large enough first (no reallocation), else any free one.
  for (int pass = 0; pass < 2 && !array; ++pass)
    for (const auto& candidate : this->Pool)
      if (candidate->GetReferenceCount() == 1 &&
          (pass == 1 || candidate->GetSize() >= components * tuples))
      {
        array = candidate;
        break;
      }
  if (!array)
  {
    array = vtkSmartPointer<vtkFloatArray>::New();
    if (this->Pool.size() < kPoolSize) this->Pool.push_back(array);
  }
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  array->Modified(); // same size keeps the MTime otherwise, and mappers would not re-upload
  return array;
}

vtkSmartPointer<vtkFloatArray> ArrayRecycler::copyOf(vtkDataArray* source, const char* name)
{
  const int nc = source->GetNumberOfComponents();
  const vtkIdType nt = source->GetNumberOfTuples();
  auto array = this->floats(name ? name : source->GetName(), nc, nt);
  float* out = array->GetPointer(0);
  if (auto* f = vtkFloatArray::FastDownCast(source))
  {
    // Split over the threads: a large mesh's copy is bound by memory bandwidth, and one core
    // does not reach it.
    const float* in = f->GetPointer(0);
    const vtkIdType values = nt * nc, block = 1 << 16;
    vtkSMPTools::For(0, (values + block - 1) / block,
                     [&](vtkIdType b0, vtkIdType b1)
                     {
                       const vtkIdType v0 = b0 * block, v1 = std::min(values, b1 * block);
                       std::memcpy(out + v0, in + v0, sizeof(float) * (v1 - v0));
                     });
  }
  else
    for (vtkIdType t = 0; t < nt; ++t)
      for (int c = 0; c < nc; ++c)
        out[t * nc + c] = static_cast<float>(source->GetComponent(t, c));
  return array;
}

vtkSmartPointer<vtkPoints> ArrayRecycler::pointsCopyOf(vtkPoints* source)
{
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetData(this->copyOf(source->GetData(), "Points"));
  return pts;
}

vtkSmartPointer<vtkPoints> ArrayRecycler::points(vtkIdType n)
{
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetData(this->floats("Points", 3, n));
  return pts;
}

} // namespace sfae
