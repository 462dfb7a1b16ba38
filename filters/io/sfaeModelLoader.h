// Loading a face model from a file: the built-in contract straight from a .vtp/.vtk that
// carries the SFAE arrays, or any OBJ, PLY, VTP or legacy VTK mesh plus a feature-point file
// (sfaeFeaturePointFile.h), from which the rig is derived (sfaeDerivedRig.h).
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeDiagnostics.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace sfae
{

struct LoadedModel
{
  vtkSmartPointer<vtkPolyData> model;
  /// The influence file the deformation filter must use (vtkSFAEFapDeformFilter::
  /// SetCalibrationFile) when the feature-point file overrides FAPs; empty: data/influence.json.
  std::string influenceFile;
  std::vector<Warning> warnings;
  std::vector<std::string> notes;
};

struct ModelLoadOptions
{
  std::string meshPath;
  std::string featurePointPath; ///< empty: the mesh must carry the SFAE arrays (.vtp/.vtk)
  /// Where to write the derived rig as an editable feature-point file (empty: not written).
  std::string writeCalibration;
  /// Where to write the merged influence file when one is needed. Empty: beside
  /// writeCalibration ("<name>.influence.json") or, without it, in the temporary directory.
  std::string influenceOutput;
};

/// Whether the loader reads this extension (".obj", ".ply", ".vtp", ".vtk").
SFAEFILTERS_EXPORT bool isLoadableMeshExtension(const std::string& ext);

/// Reads the mesh (OBJ keeping its vertex order, PLY, VTP, VTK; polygons triangulated) and,
/// with a feature-point file, derives its rig. Throws sfae::InputError naming the file.
SFAEFILTERS_EXPORT LoadedModel loadModel(const ModelLoadOptions& options);

} // namespace sfae
