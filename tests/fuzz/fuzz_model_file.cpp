// libFuzzer targets for the face model reader (filters/sfaeMeshIO.cpp readModelMesh: VTK's
// readers, then sfae::checkFaceModel), one per format; CMake compiles this source once per
// extension with SFAE_FUZZ_EXTENSION set (".vtp", ".vtk").
//
// A model the reader accepts is run through the whole deformation pipeline with a frame that
// moves every FAP: the check exists so that the filters never meet indices they cannot use, and
// this is where that promise is tested. The result must be finite or an error, never a crash.
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeFacePipeline.h"
#include "sfaeMeshIO.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#ifndef SFAE_FUZZ_EXTENSION
#error "compile with -DSFAE_FUZZ_EXTENSION=\".vtp\" or \".vtk\""
#endif

namespace
{
struct Pipeline
{
  vtkNew<vtkTrivialProducer> producer;
  sfae::FacePipeline faces{producer->GetOutputPort()};
  Pipeline()
  {
    vtkObject::GlobalWarningDisplayOff(); // the filters' errors are expected here, and slow
    sfae::FapFrame f;
    for (int n = 3; n <= sfae::kNumFaps; ++n)
      f.set(n, (n % 2 ? 1 : -1) * 200.0 * n);
    f.viseme = {3, 7, 40, 0};
    f.expression = {1, 50, 4, 20, 0, 0};
    f.mask[0] = f.mask[1] = true;
    faces.setFrame(f);
  }
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static Pipeline pipeline;
  static const std::string path = sfae::fuzz::scratchFile(SFAE_FUZZ_EXTENSION);
  sfae::fuzz::writeInput(path, data, size);
  vtkSmartPointer<vtkPolyData> mesh;
  try
  {
    mesh = sfae::readModelMesh(path);
  }
  catch (const sfae::InputError&)
  {
    return 0;
  }
  pipeline.producer->SetOutput(mesh);
  vtkPolyData* out = pipeline.faces.update();
  if (out && out->GetPoints())
  {
    vtkDataArray* pts = out->GetPoints()->GetData();
    for (vtkIdType i = 0; i < pts->GetNumberOfValues(); ++i)
      if (!std::isfinite(pts->GetComponent(i / 3, int(i % 3))))
      {
        std::fprintf(stderr, "fuzz_model: the deformed model has a non-finite coordinate\n");
        std::abort();
      }
  }
  pipeline.producer->SetOutput(nullptr);
  return 0;
}
