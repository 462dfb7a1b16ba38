// libFuzzer target: a user's head mesh with a feature-point file, as `sfae render --model
// head.ply --fp head.fp.json` loads it (filters/io/sfaeModelLoader.cpp loadModel): VTK's PLY,
// legacy VTK or XML reader in the child process, sfae::checkMeshGeometry, the triangulation and the
// rig derivation, then every FAP deforms the result (fuzz_pipeline.h). The first input byte picks
// the format (0 PLY, 1 legacy VTK, 2 VTP, by its value modulo 3), the rest is the file; the
// feature points are those of the tiny test model as positions (head.fp.json), snapped to
// whatever vertices the fuzzer makes. Malformed meshes must end in sfae::InputError.
#include "fuzz_pipeline.h"
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeModelLoader.h"

#ifndef SFAE_FUZZ_HEAD_FP
#error "compile with -DSFAE_FUZZ_HEAD_FP=\"<feature-point file>\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static sfae::fuzz::DeformEveryFap pipeline;
  static const std::string paths[3] = {sfae::fuzz::scratchFile(".ply"),
                                       sfae::fuzz::scratchFile(".vtk"),
                                       sfae::fuzz::scratchFile(".vtp")};
  if (size == 0) return 0;
  const std::string& path = paths[data[0] % 3];
  sfae::fuzz::writeInput(path, data + 1, size - 1);
  sfae::ModelLoadOptions options;
  options.meshPath = path;
  options.featurePointPath = SFAE_FUZZ_HEAD_FP;
  sfae::LoadedModel loaded;
  try
  {
    loaded = sfae::loadModel(options);
  }
  catch (const sfae::InputError&)
  {
    return 0;
  }
  sfae::fuzz::require(loaded.influenceFile.empty(),
                      "head.fp.json has no overrides, yet an influence file was written");
  pipeline.run(loaded.model);
  return 0;
}
