// The effects filters' promise not to fold skin: an effect (a cheek swell, a frown, a furrow's
// bulge) adds its displacement on top of a face the deformation has already laid out, and where
// that addition turns a triangle over (more than 90 degrees from its neutral normal) the effect,
// not the skin, gives way: its displacement is halved at that triangle's vertices until the
// triangle holds. Triangles the stage before left turned over are not this effect's doing and
// are left alone.
#pragma once

#include "vtkType.h"

#include <array>
#include <vector>

class vtkPolyData;

namespace sfae
{
namespace fx
{

class FoldGuard
{
public:
  /// The model's triangles, their neutral normals and the triangles around each vertex; called
  /// when the model changes (its neutral positions as neutralPositions returns them). Forgets
  /// the watched sets.
  void build(vtkPolyData* model, const std::vector<std::array<double, 3>>& neutral);

  /// A set of vertices an effect moves (each once), watched from now on: returns its handle.
  /// Called with the model's precomputed vertex lists, so a frame only tests their triangles.
  int watch(const std::vector<vtkIdType>& ids);

  /// `base` are the points before the effect (3 floats per point) and `delta` what it adds to
  /// each vertex of the watched set `handle` (3 per id, in its order). Returns, per id, the
  /// fraction of its delta to keep: 1 where nothing turns over, less where the effect would fold
  /// the skin (halved at most kMaxHalvings times, then 0).
  std::vector<double> keep(int handle, const float* base, const std::vector<double>& delta) const;

  static constexpr int kMaxHalvings = 6;

private:
  struct Watched
  {
    std::vector<vtkIdType> ids;
    std::vector<int> triangles; ///< every triangle with a corner in ids
  };
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<std::array<double, 3>> Normal0;
  std::vector<int> TriStart, Tri; // triangles of each vertex (CSR)
  // Vertices at the same neutral position (a seam) give way together, so no crack opens.
  std::vector<int> GroupOf;
  std::vector<Watched> Sets;
  mutable std::vector<int> SlotOf;       // id -> index into ids, -1 elsewhere (scratch)
  mutable std::vector<double> GroupKept; // per group (scratch)
  mutable std::vector<int> GroupHalvings;
};

} // namespace fx
} // namespace sfae
