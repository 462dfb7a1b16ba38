// The ICT-FaceKit head of ../shared/reference (beside the checkout; CI always has it), for the
// tests about a loaded head. The product never needs it: without it those tests say so.
#pragma once

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace sfae::test
{
struct ReferenceHead
{
  std::string mesh;          ///< generic_neutral_mesh.obj
  std::string featurePoints; ///< examples/models/ict-head.fp.json
};

inline std::optional<ReferenceHead> referenceHead()
{
  namespace fs = std::filesystem;
  const fs::path source = fs::path(SFAE_TEST_DATA).parent_path().parent_path();
  const fs::path mesh =
      source.parent_path() / "shared" / "reference" / "ict-head" / "generic_neutral_mesh.obj";
  const fs::path fp = source / "examples" / "models" / "ict-head.fp.json";
  if (!fs::exists(mesh) || !fs::exists(fp))
  {
    static bool said = false;
    if (!said)
      std::cerr << "note: " << mesh.string()
                << " is not there: the tests on the ICT head are skipped\n";
    said = true;
    return std::nullopt;
  }
  return ReferenceHead{mesh.string(), fp.string()};
}
} // namespace sfae::test
