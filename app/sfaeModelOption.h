// --model: which face the command works on (the generated one unless a file is given), for every
// command that works on a face model.
#pragma once

#include "sfaeFacePipeline.h"

#include <CLI/CLI.hpp>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>

namespace sfae::app
{

struct ModelOption
{
  std::string path;          ///< empty: the built-in face
  std::string featurePoints; ///< feature-point file of a loaded mesh (--fp)
  std::string writeRig;      ///< where to write the derived rig (--write-rig)
  std::string parameters;    ///< face parameter file for the built-in face (default data/face.json)
  /// The paper's flat test lattice (vtkSFAELatticeSource) instead of a face: its parameter file,
  /// "" when not chosen. --lattice alone is data/lattice.json.
  std::string lattice;

  void addTo(CLI::App* cmd);
  /// The pipeline on the chosen model, updated once so that a model or calibration it cannot
  /// use stops the command here. Throws InputError for a missing or unreadable model, and
  /// std::runtime_error with the failing stage's message. Warnings and notes of a derived rig go
  /// to stderr.
  std::unique_ptr<FacePipeline> makePipeline() const;
  /// The chosen model, neutral, with every array of the model contract; no deformation runs.
  /// Throws like makePipeline().
  vtkSmartPointer<vtkPolyData> neutralModel() const;
  std::string displayName() const;

private:
  std::unique_ptr<FacePipeline> assemble() const;
};

} // namespace sfae::app
