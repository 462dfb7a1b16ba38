// libFuzzer target: the face builder (filters/face/sfaeFaceBuilder) from a face.json that loads.
// fuzz_face_json covers the loader; this target builds the face the parameters describe, which
// is where a legal but odd file can go wrong (a head 10 km tall used to build for hours).
//
// The builder may refuse parameters only with the std::runtime_error of its own messages
// ("face builder: ..."); anything else (an out-of-range index, a length error) is a bug and
// reaches libFuzzer as a crash. A face it builds must be a mesh the filters can use: finite
// points, triangles of three distinct existing vertices, every label within its list, all 84
// feature points at finite positions, a finite positive FAPU.
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeFaceBuilder.h"
#include "sfaeFaceParams.h"
#include "sfaeMpeg4Tables.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace
{
using sfae::fuzz::require;

// The built-in face's grid is 80 columns by 79 rows (6,320 of its 10,009 vertices); six times
// that builds in well under a second under ASan, far inside libFuzzer's 10 s limit, and leaves
// room for every spacing and extent the loader accepts to be tried at a useful size.
constexpr double kFuzzGridBudget = 40000;

bool finite(const glm::dvec3& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

void checkMesh(const sfae::face::FaceMesh& m)
{
  const size_t n = m.points.size();
  require(n > 0 && !m.triangles.empty(), "built a face without points or triangles");
  for (const glm::dvec3& p : m.points)
    require(finite(p), "built a non-finite point");
  for (const auto& t : m.triangles)
  {
    for (int id : t)
      require(id >= 0 && static_cast<size_t>(id) < n, "a triangle names a missing vertex");
    require(t[0] != t[1] && t[1] != t[2] && t[0] != t[2], "a triangle repeats a vertex");
  }
  require(m.part.size() == n && m.area.size() == n && m.featurePoint.size() == n &&
              m.foreheadRow.size() == n && m.foreheadU.size() == n && m.tcoords.size() == n &&
              m.colour.size() == n,
          "a per-vertex label array does not match the points");
  for (size_t i = 0; i < n; ++i)
  {
    require(m.part[i] >= 0 && m.part[i] < sfae::face::NumParts, "a part id outside the parts");
    require(m.area[i] >= -1 && m.area[i] < sfae::face::NumAreas, "an area id outside the areas");
    require(std::isfinite(m.foreheadU[i]), "a non-finite forehead coordinate");
  }
  require(m.fpCodes.size() == sfae::kNumFeaturePoints && m.fpPositions.size() == m.fpCodes.size(),
          "the face does not carry all 84 feature points");
  std::set<int> codes;
  for (size_t i = 0; i < m.fpCodes.size(); ++i)
  {
    require(sfae::featurePoint(m.fpCodes[i]) != nullptr, "a code that is not a feature point");
    require(codes.insert(m.fpCodes[i]).second, "a feature point given twice");
    require(finite(m.fpPositions[i]), "a feature point at a non-finite position");
  }
  for (double u : {m.fapu.IRISD0, m.fapu.ES0, m.fapu.ENS0, m.fapu.MNS0, m.fapu.MW0})
    require(std::isfinite(u) && u > 0, "a FAPU that is not finite and positive");
  for (const auto& side : m.nasolabial)
    for (int id : side)
      require(id >= 0 && static_cast<size_t>(id) < n, "a furrow line names a missing vertex");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string path = sfae::fuzz::scratchFile(".json");
  sfae::fuzz::writeInput(path, data, size);
  sfae::face::Params params;
  try
  {
    params = sfae::face::loadParams(path);
  }
  catch (const sfae::InputError&)
  {
    return 0;
  }
  sfae::face::BuildLimits limits;
  limits.maxGridVertices = kFuzzGridBudget;
  sfae::face::FaceMesh mesh;
  try
  {
    mesh = sfae::face::buildFace(params, limits);
  }
  catch (const std::runtime_error& e)
  {
    const std::string why = e.what();
    require(why.rfind("face builder: ", 0) == 0,
            "the builder refused with an error that is not its own");
    // the builder's last-resort check: parameters the loader should have refused by key
    require(why.rfind("face builder: non-finite point", 0) != 0,
            "the builder made a non-finite point from parameters that loaded");
    return 0;
  }
  checkMesh(mesh);
  return 0;
}
