// The fold detector: does a deformed face still hold together? It compares a deformed mesh with
// its neutral model (the same points and cells, carrying the model contract's arrays, see
// vtkSFAEFaceSource.h) and counts what a viewer would call broken:
//
//  - flipped skin triangles: a triangle of the skin whose normal turned more than
//    `maxTurnDegrees` (90) from its neutral normal, i.e. skin folded over itself;
//  - crossed lips: an inner upper-lip feature point (2.2, 2.6, 2.7) below its lower-lip partner
//    (2.3, 2.8, 2.9) along the face's own up axis (the neutral face's, turned with the head);
//  - lips through the teeth: a lip vertex in front of its teeth at rest that is now behind the
//    front of the (moved) teeth;
//  - lids through the eyeballs: a lid vertex outside its eyeball at rest that is now inside the
//    (moved) eyeball sphere.
// Depth comparisons use the head's frame: the deformed mesh is first brought back by the rigid
// head pose that best maps the neutral skull (scalp, ears, neck) onto it, so a head turn alone
// is never a fold. Tolerances are small fractions of the face's own FAPU, so the check works on
// any head.
#pragma once

#include "SFAEFiltersModule.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace sfae
{

struct FoldReport
{
  int flippedTriangles = 0;          ///< skin triangles turned more than maxTurnDegrees
  double worstTurnDegrees = 0;       ///< the largest turn of any skin triangle
  int crossedLipPairs = 0;           ///< inner lip pairs whose upper point is below the lower
  int lipVerticesInTeeth = 0;        ///< lip vertices behind the front of their teeth
  int lidVerticesInEyeballs = 0;     ///< lid vertices inside their eyeball
  std::vector<long long> flippedIds; ///< the flipped triangles (cell ids of triangles)

  int total() const
  {
    return flippedTriangles + crossedLipPairs + lipVerticesInTeeth + lidVerticesInEyeballs;
  }
  /// One line: "0 folds" or what was found.
  std::string summary() const;
};

struct FoldCheckOptions
{
  double maxTurnDegrees = 90;
  /// Penetration tolerances as fractions of MNS0 (lips) and IRISD0 (lids).
  double lipTolerance = 0.01, lidTolerance = 0.02;
};

/// Throws std::runtime_error when the two meshes do not match or the neutral lacks the
/// contract arrays (SpecificArea, Part, their name tables, FAPU).
SFAEFILTERS_EXPORT FoldReport checkFolds(vtkPolyData* neutral, vtkPolyData* deformed,
                                         const FoldCheckOptions& options = {});

} // namespace sfae
