// Internal state shared by the parts of the face builder (skin, inner parts, labels).
#pragma once

#include "sfaeFaceBuilder.h"
#include "sfaeFaceShape.h"

#include <map>

namespace sfae::face
{

enum Region
{
  RegionGrid,
  RegionMouth,
  RegionEye,
  RegionEar,
  RegionInner
};

/// Where a vertex came from in the construction; the labelling reads it.
struct VertexTag
{
  int region = RegionGrid;
  double s = 0, y = 0; ///< chart position
  double side = 0;     ///< +1 left feature, -1 right (eyes, ears)
  int ring = -1;       ///< ring index in a ring block (0 = innermost)
  int rings = 0;       ///< number of rings of that block (boundary excluded)
  double cn = 0, sn = 0;
  int row = -1;      ///< grid row index
  bool dome = false; ///< on the skull dome
};

/// The vertex ids of one ring block: ring[r][k], r = 0 innermost, the last one the boundary.
struct RingBlock
{
  std::vector<std::vector<int>> ring;
  std::vector<double> cn, sn;
};

struct Builder
{
  Builder(const Params& p, const BuildLimits& limits, FaceMesh& m) : P(p), L(limits), S(p), M(m) {}

  int vertex(const glm::dvec3& x, int part, const VertexTag& tag);
  void triangle(int a, int b, int c);
  /// Two triangles for the quad a b c d (counter-clockwise), split along the shorter diagonal.
  void quad(int a, int b, int c, int d);

  void buildSkin();
  void buildEyeballs();
  void buildTeeth();
  void buildTongue();
  void buildCavity();
  void label();

  const Params& P;
  const BuildLimits L;
  Shape S;
  FaceMesh& M;
  std::vector<VertexTag> tags;
  std::map<int, int> fpVertex;          ///< feature point code -> vertex
  std::map<int, glm::dvec3> fpPosition; ///< position-only feature points
  RingBlock mouth, eye[2], ear[2];      ///< [0] left, [1] right
  std::vector<int> crownRow;            ///< vertices of the last row below the crown
  int crownVertex = -1;
  std::vector<int> backColumn; ///< skin vertices on the back midline, bottom to top
  int foreheadFirstRow = 0, foreheadLastRow = 0;
};

} // namespace sfae::face
