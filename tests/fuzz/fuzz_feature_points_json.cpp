// libFuzzer target: the feature-point file of a loaded face mesh
// (filters/config/sfaeFeaturePointFile, the "sidecar" of data/feature-points.schema.json).
// Malformed input must end in sfae::InputError; what it accepts must hold valid feature point codes
// and finite positions, and must survive being written and read back (the derived rig writes this
// format).
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeFeaturePointFile.h"
#include "sfaeMpeg4Tables.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string path = sfae::fuzz::scratchFile(".json");
  static const std::string back = sfae::fuzz::scratchFile(".back.json");
  sfae::fuzz::writeInput(path, data, size);
  sfae::FeaturePointFile f;
  try
  {
    f = sfae::readFeaturePointFile(path);
  }
  catch (const sfae::InputError&)
  {
    return 0;
  }
  for (const auto& [code, entry] : f.points)
  {
    sfae::fuzz::require(sfae::featurePoint(code) != nullptr,
                        "accepted a code that is not a feature point");
    sfae::fuzz::require(entry.vertex || entry.position, "a point with neither vertex nor position");
    if (entry.position)
      for (double c : *entry.position)
        sfae::fuzz::require(std::isfinite(c), "non-finite position");
  }
  // What was accepted is written the way the derived rig writes it, and must read back.
  sfae::writeFeaturePointFile(f, back);
  const sfae::FeaturePointFile again = sfae::readFeaturePointFile(back);
  sfae::fuzz::require(again.points.size() == f.points.size(), "write-then-read changed the points");
  sfae::fuzz::require(again.parts.size() == f.parts.size(), "write-then-read changed the parts");
  return 0;
}
