// The calibration of the "effects" filters (furrows, forehead wrinkles, auxiliary deformations):
// what data/furrows.json, data/wrinkles.json and data/auxiliary.json hold, loaded and validated in
// one place. Every loader throws sfae::InputError naming the file, the line and the key.
// VTK-free on purpose: the filters translate area names into ids when they meet a model. When a
// filter reads its file again: sfaeCalibrationSlot.h.
#pragma once

#include "sfaeFapu.h"
#include "sfaeMpeg4Tables.h"

#include <array>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace sfae
{
namespace fx
{

/// Which part of a FAP value a term uses.
enum class Part
{
  Both,
  Positive, ///< max(0, v)
  Negative  ///< min(0, v)
};

/// sum_i weight_i * part_i(FAP_i), then clamped to its positive or negative part (or not).
struct FapCombination
{
  struct Term
  {
    int fap = 0;
    double weight = 1;
    Part part = Part::Both;
    /// The FAP counts up to this magnitude (FAP units) and no further: a deformation that
    /// follows one FAP need not grow with it over that FAP's whole range.
    double max = std::numeric_limits<double>::infinity();
  };
  std::vector<Term> terms;
  Part clamp = Part::Both;
  /// `values[n-1]` is FAP n.
  double evaluate(const double* values) const;
};

/// One furrow (data/furrows.json "furrows" entry): the line between two areas that creases when
/// the skin beside it bulges (paper eq. 2).
struct FurrowSpec
{
  std::string name;
  std::string source;    ///< "FILE:LINE" of the entry, for messages about the model
  std::string lineField; ///< field array with the line's vertex ids, used when the model has it
  std::string innerArea; ///< zone A: moves but does not bulge
  std::string outerArea; ///< the other side of the line (zone B's core)
  std::map<std::string, double> bulgeAreas; ///< zone B: area name -> weight (0..1)
  int featurePoint = 0; ///< the FP the driving FAPs move (d is measured from it)
  Length radius;        ///< d = |x - FP| / radius
  double K1 = 0;        ///< bulge height per cm of displacement
  Length K2;            ///< how fast the bulge rises away from the line
  FapCombination drive; ///< > 0 when the furrow is active
  double driveFull = 1; ///< drive value at which eq. 2 applies in full
};

struct FurrowCalibration
{
  std::string file;
  std::vector<FurrowSpec> furrows;
};

/// data/wrinkles.json: horizontal forehead wrinkles as a periodic tilt of the normals.
struct WrinkleCalibration
{
  std::string file;
  /// One periodic function of the row: weight * sin(2 pi (row / periodRows + phase)).
  struct Wave
  {
    double periodRows = 3; ///< rows of the grid per wrinkle
    double phase = 0;      ///< fraction of a period added to row / period
    double weight = 1;
  };
  /// The tilt profile is the sum of the waves divided by the sum of |weight| (so it stays within
  /// -1..1): one wave is a regular row of wrinkles, several give wrinkles of unequal depth and
  /// spacing, as skin folds. "period_rows"/"phase" in the file are the one-wave form.
  std::vector<Wave> waves;
  double tiltPerUnit = 0;     ///< radians of tilt per unit of a side's intensity
  double maxTilt = 0;         ///< radians
  double fadeRowsBottom = 1;  ///< rows over which the tilt fades in above the brow line
  double fadeRowsTop = 1;     ///< rows over which it fades out below the top row
  double fadeSideU = 0.2;     ///< width in ForeheadU over which it fades out at |u| -> 1
  double midlineBlendU = 0.2; ///< half-width in ForeheadU of the left/right blend at u = 0
  /// A point array (FurrowBulge: wrinkles on a bulge) that scales the tilt, each vertex by its
  /// value over the largest value on the grid in the frame; empty: no mask.
  std::string maskArray;
  FapCombination left; ///< intensity of the face's left side (FAP units)
  FapCombination right;
  /// Wrinkles anchored on feature points instead of a grid, so any head with the points has them
  /// (the bridge of the nose wrinkling with raise_nose): lines across the axis that runs from the
  /// mean of `from` to the mean of `to`, each normal tilted toward that axis by
  /// A * fade * sin(2 pi (s / period + phase)), s the distance along the axis from `from`.
  struct Patch
  {
    std::string name;
    std::string source;                  ///< "FILE:LINE" of the entry
    std::vector<int> from, to;           ///< feature points: the axis's start and its direction
    std::array<Length, 2> along;         ///< extent of s (negative: beyond `from`, away from `to`)
    Length halfWidth;                    ///< extent across the axis (perpendicular to it and to z)
    double fade = 0.3;                   ///< share of the extent and the half-width that fades in
    Length period;                       ///< wrinkle spacing
    double phase = 0;                    ///< fraction of a period
    std::map<std::string, double> areas; ///< area name -> weight
    double tiltPerUnit = 0;              ///< radians per FAP unit of the intensity
    double maxTilt = 0;                  ///< radians
    FapCombination intensity;            ///< positive part of a weighted sum of FAPs
  };
  std::vector<Patch> patches;
};

/// One data/auxiliary.json "deformations" entry: a displacement whose size is a weighted sum of
/// FAPs, inside an ellipsoid, on some areas, along a direction.
struct AuxiliarySpec
{
  std::string name;
  std::string source;                   ///< "FILE:LINE" of the entry, for messages about the model
  std::vector<int> centreFeaturePoints; ///< the centre is their mean (neutral) position...
  std::array<double, 3> centrePosition{}; ///< ...or this position when there are none (cm)
  std::array<double, 3> centreOffset{};   ///< added to the centre (cm)
  std::array<Length, 3> radii;            ///< ellipsoid semi-axes along x, y, z
  std::map<std::string, double> areas;    ///< area name -> weight
  /// +1: only the face's left (x > 0), -1: only its right, 0: both. With a side, the weight
  /// also fades in over `midlineFade` from the midline (a smoothstep of |x|), so motions toward
  /// the midline vanish there instead of crossing it.
  int side = 0;
  Length midlineFade;
  bool alongNormal = false;          ///< direction = the neutral vertex normal
  std::array<double, 3> direction{}; ///< else this unit vector
  FapCombination intensity;          ///< in FAP units
  FapUnit unit = FapUnit::MNS;       ///< the FAPU the intensity is measured in
  double scale = 1;                  ///< displacement = intensity * unit size * scale
};

struct AuxiliaryCalibration
{
  std::string file;
  std::vector<AuxiliarySpec> deformations;
  /// Each deformation fades out to 0 at the feature points of the FAPs that drive it, over this
  /// radius (a smoothstep of the distance; 0 = no fade), so a FAP still moves its own feature
  /// point by exactly value x FAPU when its auxiliary deformations are on.
  Length featurePointPin;
};

FurrowCalibration loadFurrowCalibration(const std::string& path);
WrinkleCalibration loadWrinkleCalibration(const std::string& path);
AuxiliaryCalibration loadAuxiliaryCalibration(const std::string& path);

} // namespace fx
} // namespace sfae
