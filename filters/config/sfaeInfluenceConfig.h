// data/influence.json: the area of influence of every FAP that deforms the skin locally
// (paper eq. 3). See the "_doc" strings in that file for the format; this is its validated form.
#pragma once

#include "sfaeFapu.h"
#include "sfaeJsonDocument.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace sfae
{

/// The ellipsoid and the specific-area weights W'k of one FAP.
struct InfluenceSpec
{
  int fap = 0;
  std::array<double, 3> radii{};         ///< semi-axes along the rotated x, y, z, in `radiiUnit`
  LengthUnit radiiUnit = LengthUnit::Cm; ///< cm or a neutral-face distance: IRISD0, ES0, ENS0...
  std::array<double, 3> rotationDeg{};   ///< ellipsoid axes = Rz * Ry * Rx applied to x, y, z
  std::map<std::string, double> areas;   ///< W'k by specific-area name
  double otherAreas = 0;                 ///< W'k of every area not named in `areas`
  /// Areas of weight 0 next to the moving ones that the weight may reach into, fading to 0
  /// over `spillWidth` (in `radiiUnit`) from their border: skin the FAP pushes against (the
  /// orbit below a lowered brow) gives way instead of being folded over.
  std::vector<std::string> spillAreas;
  double spillWidth = 0;
  bool mirrored = false; ///< derived from the other side's entry
};

struct InfluenceConfig
{
  std::string file;
  /// The line of every key, for problems found when the areas meet a model (an area it lacks).
  JsonLines lines;
  int smoothingIterations = 0; ///< passes of W'k smoothing across area borders (0 = none)
  /// Large values as a flow of eq.-3 steps: no step moves further than flowStep times the
  /// smallest semi-axis of its ellipsoid (0 = always one step, plain eq. 3), at most
  /// flowMaxSteps steps.
  double flowStep = 0;
  int flowMaxSteps = 1;
  /// Anatomical limits [lo, hi] of FAP values (FAP units, by FAP number): beyond knee * limit
  /// a value saturates smoothly towards the limit, so values past what the face can do (the
  /// quantiser ranges of the standard reach a 3 cm lip corner stretch) do not fold it.
  std::map<int, std::array<double, 2>> limits;
  double limitKnee = 0.8;
  /// A limit that narrows as another FAP grows: the `side` limit (0 lower, 1 upper) of FAP
  /// `fap` is at most as wide as a piecewise-linear function of the value of FAP `by` (after
  /// its own limit) through `points` {value of by, limit}, constant beyond the first and last
  /// point. Two motions that are each fine alone can run into each other together (a brow
  /// lowered deeply and squeezed as well runs into the upper lid).
  struct CoupledLimit
  {
    int fap = 0;
    int side = 0;
    int by = 0;
    std::vector<std::array<double, 2>> points;
    double at(double byValue) const;
  };
  std::vector<CoupledLimit> coupledLimits;
  /// Near its feature point an area of influence moves every area alike: W'k is drawn towards
  /// 1 as W'k + (1 - W'k) W(d)^fpAreaBlend (0 = W'k as given; areas of weight 0 stay still).
  double fpAreaBlend = 0;
  /// Which sent FAPs' amplitudes are solved together so each sent feature point moves by
  /// exactly its value where areas overlap: FAPs whose feature points are of one MPEG-4 group
  /// (2.x, 4.x, ...), the groups of each inner list counting as one (e.g. {2, 8}: the inner and
  /// outer lips). Empty (the key absent): every overlapping pair.
  std::vector<std::vector<int>> overlapGroups;
  std::map<int, InfluenceSpec> faps; ///< by FAP number
};

/// Reads and validates the file. `rigidFaps` are FAPs handled by rigid.json (jaw, eyeballs):
/// they must not appear here; every other translational FAP must (or its mirror must), unless the
/// file says "only_listed": true (a test model: FAPs not listed move nothing). Throws
/// sfae::InputError naming the file, the line and the key.
InfluenceConfig loadInfluenceConfig(const std::string& path, const std::array<bool, 68>& rigidFaps);

/// The specific-area name of the other side: "brow_l" <-> "brow_r"; others unchanged.
std::string mirrorAreaName(const std::string& name);

} // namespace sfae
