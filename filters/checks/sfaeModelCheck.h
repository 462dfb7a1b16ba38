// The checks a face model read from a file must pass before the filters see it: the filters
// index arrays with the values they find (area ids, vertex ids of triangles, feature point
// codes), so a model from another tool with a stray value would otherwise read out of bounds.
// A model that passes is safe to deform; whether it has every feature point the calibration
// needs is decided by the filters themselves (their message is reported as the model's error).
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeDiagnostics.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace sfae
{

/// Throws InputError(file, 0, ...) for the first problem found: no points or no triangles,
/// coordinates not finite, a triangle naming a vertex that does not exist, a missing or
/// mis-sized model array (SpecificArea + SpecificAreaNames, FeaturePointCodes +
/// FeaturePointPositions, FAPU), ids outside their name lists, feature point codes that are
/// not MPEG-4 codes or that are given twice, FAPU not finite and > 0, a forehead grid
/// (ForeheadRow, ForeheadU) with values that are not integers / finite. Appends a warning for
/// non-manifold edges (edges of more than two triangles: normals crease there).
SFAEFILTERS_EXPORT void checkFaceModel(vtkPolyData* mesh, const std::string& file,
                                       std::vector<Warning>* warnings = nullptr);

/// The part of checkFaceModel any mesh must pass before SFAE computes with it (a user's mesh that
/// a feature-point file turns into a model): points, finite coordinates within +-1e6 cm,
/// polygons or triangle strips, every cell naming vertices that exist (polygons and strips 3 or
/// more), and, when the mesh has a Part point array, one integer per vertex naming an entry of
/// PartNames (or -1). Non-manifold edges are a warning.
SFAEFILTERS_EXPORT void checkMeshGeometry(vtkPolyData* mesh, const std::string& file,
                                          std::vector<Warning>* warnings = nullptr);

} // namespace sfae
