// data/rigid.json: the parts that move as (blended) rigid bodies — the jaw, the eyeballs and
// pupils, the tongue roll — and the collision rules that keep the lids and lips outside the
// eyeballs and teeth. Validated form of the file; see its "_doc" strings for the meaning.
#pragma once

#include "sfaeFapu.h"
#include "sfaeJsonDocument.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sfae
{

/// A smooth 0..1 ramp along one axis: 0 at `zero`, 1 at `full` (both offsets from the feature
/// point's coordinate, in `unit`), smoothstep between.
struct RigFade
{
  int axis = 1; ///< 1 = y, 2 = z
  int featurePoint = 0;
  double full = 0, zero = 0;
  LengthUnit unit = LengthUnit::Cm;
};

/// How much one specific area follows the jaw.
struct RigJawArea
{
  double weight = 1;
  std::vector<RigFade> fades;
};

struct RigJaw
{
  int openFap = 3, thrustFap = 14, shiftFap = 15;
  int referenceFp = 201;               ///< the point whose motion the FAPs prescribe (2.1)
  std::vector<int> hingeFps;           ///< hinge pivot = mean of these FPs (x set to 0) + offset
  std::array<double, 3> hingeOffset{}; ///< in hingeOffsetUnit
  LengthUnit hingeOffsetUnit = LengthUnit::Cm;
  std::array<double, 3> axis{1, 0, 0}; ///< hinge direction (normalised on load)
  int smoothingIterations = 0;
  std::map<std::string, RigJawArea> areas; ///< by specific-area name; others do not move
  /// FAPs that place their points relative to the neutral face whatever the jaw does (the lip
  /// FAPs: open_jaw "does not affect mouth opening"). On a point the jaw carries with weight w
  /// their eq.-3 displacement counts (1 - w) times, so a lip the jaw does not carry moves by
  /// exactly value x FAPU and the skin towards the chin blends into the jaw's motion.
  std::array<bool, 68> neutralRelative{};
};

struct RigEye
{
  std::string part;                  ///< Part name: eyeball_l / eyeball_r
  std::string irisArea, pupilArea;   ///< SpecificArea names
  std::vector<std::string> lidAreas; ///< kept outside this eyeball
  int yawFap = 0, pitchFap = 0, thrustFap = 0, dilateFap = 0;
  int pupilFp = 0;     ///< 3.5 / 3.6: fixes the neutral optical axis
  int centreIndex = 0; ///< tuple of EyeballCenters
};

struct RigLips
{
  std::vector<std::string> upperAreas, lowerAreas; ///< kept in front of upper / lower teeth
  std::string upperTeethPart = "teeth_upper", lowerTeethPart = "teeth_lower";
  double clearance = 0.02;          ///< in `unit`
  double cell = 0.1;                ///< in `unit`, resolution of the teeth depth map
  LengthUnit unit = LengthUnit::Cm; ///< cm or a neutral-face distance (MNS0, ...)
  /// Lip FAP pairs (top, bottom) of points in contact at rest: when top + bottom > 0 the lips
  /// would pass through each other; the lips then meet instead (see rigid.json).
  std::vector<std::array<int, 2>> contactPairs;
};

struct RigTongue
{
  int rollFap = 47;
  std::string area = "tongue";
  int axisFp = 602, leftFp = 603, rightFp = 604;
};

/// The last step of a frame: where skin triangles turned over, the displacement field is
/// relaxed (each free vertex moves towards the mean of its neighbours' displacements, feature
/// points pinned) until no skin triangle turns more than maxTurnDegrees from its neutral normal.
struct RigRelaxation
{
  double maxTurnDegrees = 80; ///< relax beyond this turn (below the fold detector's 90)
  int rings = 2;              ///< neighbours around a turned triangle that relax with it
  int maxIterations = 80;     ///< smoothing passes at most per frame
  double pinFraction = 0.1;   ///< a sent FAP pins this fraction of its smallest semi-axis
  int maxExtraRings = 8;      ///< rings the region may grow by while a fold persists
  int maxTriangles = 200;     ///< frames turning more skin triangles than this are left as they are
  int untangleIterations = 0; ///< untangling steps at most after the smoothing (0: none)
  double maxStretch = 4;      ///< an untangling may stretch no edge more (unless the frame did)
  bool enabled = false;
};

struct RigConfig
{
  std::string file;
  /// The line of every key, for problems found when the rig meets a model (an area it lacks).
  JsonLines lines;
  RigJaw jaw;
  std::vector<RigEye> eyes;
  double lidClearance = 0.05; ///< beyond the eyeball radius, in eyeLengthUnit
  LengthUnit eyeLengthUnit = LengthUnit::Cm;
  double pupilMinFraction = 0.15, pupilMaxFraction = 0.85; ///< of the iris radius
  RigLips lips;
  RigTongue tongue;
  RigRelaxation relaxation;
  /// FAPs handled here rather than by influence.json (jaw, eyeball rotation/thrust/dilation).
  std::array<bool, 68> rigidFaps{};
};

/// Reads and validates rigid.json; throws sfae::InputError naming the file, the line and the key.
RigConfig loadRigConfig(const std::string& path);

} // namespace sfae
