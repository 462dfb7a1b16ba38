// The derived rig of a loaded face mesh (towards the MPEG-4 Calibration profile: the model is
// given, the engine derives its animation rules). From a triangle mesh, its groups and its
// feature-point file this makes the model contract the deformation pipeline reads (see
// vtkSFAEFaceSource.h): FeaturePoint/SpecificArea/Part/BaseColor/Normals point arrays and the
// FeaturePointCodes/Positions, FAPU, EyeballCenters/Radius field arrays.
//
//  - feature points: a vertex id, or a position snapped to the nearest vertex of the part the
//    point belongs on (pupils on eyeballs, 6.x on the tongue, skin otherwise), with a warning
//    when the snap moves it further than snap_warning_distance;
//  - FAPU from the feature points (unless the file gives them);
//  - parts from mesh groups; eyeball pivots and radius by a least-squares sphere fit of each
//    eyeball part; iris and pupil areas by the angle about the centre-to-pupil axis (IRISD0);
//  - specific areas of the skin, when the file does not label them, by geodesic growth over
//    the skin's edges from seed lines through (blends of) feature points: regions follow the
//    surface, so they cannot leak across an open mouth seam or through the eyelid openings;
//    then smoothed (mode filter) and made one connected piece each;
//  - feature points the file lacks estimated where that is well defined (a side's point
//    mirrored from its twin, lip-contour midpoints along the contour, the ear contact points
//    10.7-10.10 from the ear points or the head's proportions), each with a warning; top of
//    spine 7.1 (head pivot) estimated behind the ear contact points when not given; the jaw
//    hinge follows from the ear contact points through rigid.json;
//  - feature points a FAP needs that cannot be estimated are reported by name with the FAPs
//    that cannot work without them; those FAPs are switched off through the merged influence
//    file. Only the jaw's 2.1 and 2.4/2.5 are required.
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeDiagnostics.h"
#include "sfaeFeaturePointFile.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace sfae
{

/// The groups of a mesh (OBJ materials or groups; PartNames of a VTP/VTK file).
struct MeshGroups
{
  std::vector<std::string> names;
  std::vector<int> pointGroup;    ///< per point (-1: none)
  std::vector<int> triangleGroup; ///< per triangle, or empty (then a triangle takes its first
                                  ///< corner's group)
};

struct DerivedRig
{
  vtkSmartPointer<vtkPolyData> model; ///< the model contract, ready for the pipeline
  FeaturePointFile calibration;       ///< everything derived, as an editable feature-point file
  /// influence.json overrides (FAPs switched off for missing FPs, then the file's own "faps"
  /// over them); empty when nothing is overridden.
  std::string influenceOverrides;
  int areaSmoothingIterations = -1; ///< replaces influence.json's value when >= 0
  std::vector<Warning> warnings;
  std::vector<std::string> notes; ///< what was estimated or will be skipped
};

/// `mesh`: triangles only. Throws sfae::InputError (naming the feature-point file) when the
/// file does not fit the mesh or lacks feature points the rig cannot do without.
SFAEFILTERS_EXPORT DerivedRig deriveRig(vtkPolyData* mesh, const MeshGroups& groups,
                                        const FeaturePointFile& fp);

/// `baseInfluenceFile` (data/influence.json) with the FAP entries of `overrides` (a JSON
/// object keyed by FAP name) merged over it key by key, and area_smoothing_iterations
/// replaced when `smoothingIterations` >= 0, as JSON text.
SFAEFILTERS_EXPORT std::string mergeInfluence(const std::string& baseInfluenceFile,
                                              const std::string& overrides,
                                              int smoothingIterations = -1);

} // namespace sfae
