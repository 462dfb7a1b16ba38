// libFuzzer targets for the face model reader (filters/io/sfaeMeshIO.cpp readModelMesh: VTK's
// readers, then sfae::checkFaceModel), one per format; CMake compiles this source once per
// extension with SFAE_FUZZ_EXTENSION set (".vtp", ".vtk"). A model the reader accepts is
// deformed with every FAP (fuzz_pipeline.h).
#include "fuzz_pipeline.h"
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeMeshIO.h"

#ifndef SFAE_FUZZ_EXTENSION
#error "compile with -DSFAE_FUZZ_EXTENSION=\".vtp\" or \".vtk\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static sfae::fuzz::DeformEveryFap pipeline;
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
  pipeline.run(mesh);
  return 0;
}
