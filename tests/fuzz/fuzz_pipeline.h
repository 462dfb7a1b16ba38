// What the model targets share: a deformation pipeline whose frame moves every FAP, through which
// each model a reader accepted is run. The loaders' checks exist so that the filters never meet
// indices they cannot use; running the filters is where that promise is tested. The result must
// be finite or an error, never a crash.
#pragma once

#include "sfaeFacePipeline.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sfae::fuzz
{

class DeformEveryFap
{
public:
  DeformEveryFap()
  {
    vtkObject::GlobalWarningDisplayOff(); // the filters' errors are expected here, and slow
    sfae::FapFrame f;
    for (int n = 3; n <= sfae::kNumFaps; ++n)
      f.set(n, (n % 2 ? 1 : -1) * 200.0 * n);
    f.viseme = {3, 7, 40, 0};
    f.expression = {1, 50, 4, 20, 0, 0};
    f.markSent(1);
    f.markSent(2);
    Faces.setFrame(f);
  }

  /// Deforms `model`; aborts (a finding) when a coordinate of the result is not finite.
  void run(vtkPolyData* model)
  {
    Producer->SetOutput(model);
    vtkPolyData* out = Faces.update();
    if (out && out->GetPoints())
    {
      vtkDataArray* pts = out->GetPoints()->GetData();
      for (vtkIdType i = 0; i < pts->GetNumberOfValues(); ++i)
        if (!std::isfinite(pts->GetComponent(i / 3, int(i % 3))))
        {
          std::fprintf(stderr, "%s: the deformed model has a non-finite coordinate\n",
                       program_invocation_short_name);
          std::abort();
        }
    }
    Producer->SetOutput(nullptr);
  }

private:
  vtkNew<vtkTrivialProducer> Producer;
  sfae::FacePipeline Faces{Producer->GetOutputPort()};
};

} // namespace sfae::fuzz
