// The face-control standards SFAE speaks besides MPEG-4, as sets of named shapes, each a FAP
// vector at weight 1 (its apex): ARKit's 52 blendshapes (data/arkit.json), FACS action units
// (data/facs.json) and Oculus Lipsync's 15 visemes (data/oculus-visemes.json, whose FAP vectors
// are the MPEG-4 visemes of data/visemes.json). Weights add: weights w give sum w_s * shape_s.
// The way back, FAP values to weights, is a least-squares fit (fitShapeWeights).
#pragma once

#include "sfaeHighLevelFaps.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sfae
{

enum class ShapeStandard
{
  Arkit,
  Facs,
  Visemes
};

struct Shape
{
  std::string name; ///< as the standard spells it: "mouthSmileLeft", "AU12", "viseme_PP"
  FapVector faps{}; ///< at weight 1
  /// A corrective's base: the shape this one is measured on top of (ARKit's mouthClose on
  /// jawOpen), -1 for none. Its FAP vector is still its own; the base adds only to measure it.
  int on = -1;
};

struct ShapeSet
{
  ShapeStandard standard = ShapeStandard::Arkit;
  std::string file; ///< where it was read from
  std::vector<Shape> shapes;

  /// Index of the shape named `name`, if any.
  std::optional<int> find(std::string_view name) const;
  /// sum of weights[s] * shapes[s].faps (weights.size() == shapes.size()).
  FapVector faps(const std::vector<double>& weights) const;
};

/// "arkit", "facs", "visemes" -> the standard; nullopt for another name.
std::optional<ShapeStandard> shapeStandardByName(std::string_view name);
std::string_view shapeStandardName(ShapeStandard standard);

/// Reads an ARKit or FACS file ({"shapes": [{"name", "faps": {FAP name: value}, "on"?}]}), in
/// its order. Throws sfae::InputError with the file, line and key.
ShapeSet loadShapeFile(const std::string& path, ShapeStandard standard);
/// Reads the viseme map ({"visemes": [{"name", "mpeg4": MPEG-4 viseme name}]}) and takes each
/// shape's FAP vector from the visemes file (data/visemes.json's format).
ShapeSet loadVisemeSet(const std::string& mapPath, const std::string& visemesPath);
/// The standard's shapes from the data folder (data/arkit.json, data/facs.json, or
/// data/oculus-visemes.json with data/visemes.json).
ShapeSet loadShapeSet(ShapeStandard standard);

/// The weights, each in [0, 1], whose FAP vector is nearest `faps` in the least-squares sense,
/// every FAP measured in units of its typical range (so a lip and a brow count alike); FAPs no
/// shape moves are ignored. Exact where the shapes that are used do not overlap in FAPs (one FAP
/// vector, one shape).
std::vector<double> fitShapeWeights(const ShapeSet& set, const FapVector& faps);

} // namespace sfae
