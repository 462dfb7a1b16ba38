// Builds the built-in neutral face from its parameters: the skin (a chart grid with ring
// structures stitched in for the mouth, the eyes and the ears), the eyeballs, teeth, tongue and
// oral cavity, with the labels the deformation code relies on (parts, specific areas, feature
// points, forehead rows). Deterministic: the same parameters give the same mesh bit for bit.
#pragma once

#include "sfaeFaceParams.h"
#include "sfaeFapu.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <string_view>
#include <vector>

namespace sfae::face
{

enum Part
{
  PartSkin,
  PartEyeballL,
  PartEyeballR,
  PartTeethUpper,
  PartTeethLower,
  PartTongue,
  PartCavity,
  NumParts
};

enum Area
{
  Scalp,
  Forehead,
  BrowL,
  BrowR,
  UpperLidL,
  LowerLidL,
  UpperLidR,
  LowerLidR,
  Nose,
  CheekL,
  CheekR,
  NasolabialInnerL,
  NasolabialOuterL,
  NasolabialInnerR,
  NasolabialOuterR,
  UpperLip,
  LowerLip,
  LipCornerL,
  LipCornerR,
  Chin,
  JawL,
  JawR,
  EarL,
  EarR,
  Neck,
  EyeballL,
  IrisL,
  PupilL,
  EyeballR,
  IrisR,
  PupilR,
  TeethUpper,
  TeethLower,
  Tongue,
  CavityUpper,
  CavityLower,
  NumAreas
};

std::string_view areaName(int area);
std::string_view partName(int part);

struct FaceMesh
{
  std::vector<glm::dvec3> points;
  std::vector<std::array<int, 3>> triangles; ///< counter-clockwise seen from outside
  std::vector<int> part, area, featurePoint, foreheadRow;
  std::vector<float> foreheadU;
  std::vector<glm::vec2> tcoords;
  std::vector<std::array<unsigned char, 3>> colour;
  std::vector<int> fpCodes;            ///< all 84, table order
  std::vector<glm::dvec3> fpPositions; ///< beside fpCodes
  std::array<glm::dvec3, 2> eyeCentre; ///< left, right
  double eyeRadius = 0;
  std::array<std::vector<int>, 2> nasolabial; ///< vertex ids along each furrow line (L, R)
  Fapu fapu;
};

/// How large a face the builder agrees to make. A head is about 25 cm tall and 60 cm round, so
/// the default allows spacings far finer than any useful mesh while refusing a parameter typo
/// (crown_y 1e6) that would otherwise build for hours; a fuzzer sets a smaller budget so that
/// every input builds within its time limit.
struct BuildLimits
{
  double maxGridVertices = 4e6;
};

/// Throws std::runtime_error (its message starting "face builder: ") if the parameters cannot
/// make a valid face (e.g. a ring block that does not fit its grid cells) or ask for a grid
/// beyond `limits`.
FaceMesh buildFace(const Params& p, const BuildLimits& limits = {});

} // namespace sfae::face
