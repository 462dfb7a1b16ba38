// The feature-point file (sidecar) of a loaded face mesh: which vertex (or position) is each
// MPEG-4 feature point, which mesh groups are eyeballs, teeth, tongue, optional specific-area
// labels, optional per-FAP overrides of data/influence.json, optional FAPU and eyeball pivots.
// The format is documented by data/feature-points.schema.json; examples/models/ has an example.
// The same format is the "calibration file" the derived rig writes back (everything filled in),
// so a user can edit the derived rig and load it again.
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeFapu.h"
#include "sfaeJsonDocument.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sfae
{

struct FeaturePointEntry
{
  std::optional<long long> vertex;               ///< vertex id as in the mesh file
  std::optional<std::array<double, 3>> position; ///< model units
};

/// Vertices given to a part: by mesh group (OBJ material/group, or PartNames of a VTP/VTK) and
/// by inclusive vertex id ranges.
struct PartSelection
{
  std::vector<std::string> groups;
  std::vector<std::array<long long, 2>> ranges;
};

struct FeaturePointFile
{
  std::string path; ///< where it was read from (for messages)
  /// The line of every key, for problems found when the file meets its mesh (a group it lacks).
  JsonLines lines;
  std::string mesh; ///< informational: the mesh it belongs to
  std::optional<long long> vertexCount;
  std::optional<double> snapWarningDistance; ///< model units; default 1% of the mesh's diagonal
  std::map<int, FeaturePointEntry> points;   ///< by FP code (group*100+index)
  /// Keys: skin, eyeball_l, eyeball_r, teeth_upper, teeth_lower, tongue, cavity, plus "teeth"
  /// (both rows in one group, split at the mouth line) and "drop" (faces not drawn or animated:
  /// transparent shells, lashes).
  std::map<std::string, PartSelection> parts;
  std::map<std::string, std::vector<long long>> areas; ///< specific-area name -> vertex ids
  std::string fapOverrides; ///< JSON object keyed by FAP name, merged over influence.json (or "")
  /// Replaces influence.json's area_smoothing_iterations (a mesh dense where areas meet needs
  /// more passes for the same smoothing distance).
  std::optional<int> areaSmoothingIterations;
  std::optional<Fapu> fapu;
  std::optional<std::array<std::array<double, 3>, 2>> eyeballCenters; ///< left, right
  std::optional<double> eyeballRadius;
  std::string license;
};

/// Reads and validates `path`. Throws sfae::InputError naming the file, the line, the key and
/// what was expected.
SFAEFILTERS_EXPORT FeaturePointFile readFeaturePointFile(const std::string& path);

/// Writes `file` (atomically) as JSON in the same format.
SFAEFILTERS_EXPORT void writeFeaturePointFile(const FeaturePointFile& file,
                                              const std::string& path);

/// The part keys the file accepts.
SFAEFILTERS_EXPORT const std::vector<std::string>& featurePointFilePartKeys();

} // namespace sfae
