// The MPEG-4 Face Animation tables (ISO/IEC 14496-2 FBA): the 68 FAPs, the 84 feature points,
// the viseme and expression codes. This is the only place these facts are written down; every
// other part of SFAE asks these tables. Sources and decisions are in sfaeMpeg4Tables.cpp.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace sfae
{

/// Units FAP values are expressed in (fact sheet §2).
enum class FapUnit
{
  None, ///< FAPs 1 and 2 (records, not single values)
  IRISD,
  ES,
  ENS,
  MNS,
  MW,
  AU ///< angle unit, 1e-5 rad
};

/// What a FAP does to the model.
enum class FapKind
{
  HighLevel,   ///< FAP 1 (viseme) or FAP 2 (expression)
  Translation, ///< moves its feature point along `direction`
  Rotation,    ///< rotates a rigid part about `direction` (right-hand rule, positive value)
  Dilation,    ///< pupil dilation: scales the pupil
  TongueRoll   ///< curls the tongue into a U about its long axis
};

struct Vec3
{
  double x, y, z;
};

constexpr int kNumFaps = 68;
constexpr int kNumFeaturePoints = 84;
constexpr int kNumFapGroups = 10;
constexpr int kNumVisemes = 15;     // 0 (silence) + 14
constexpr int kNumExpressions = 7;  // 0 (neutral) + 6
constexpr double kAngleUnit = 1e-5; // AU in radians

/// A feature-point code as the FeaturePoint array stores it: group * 100 + index (2.10 -> 210).
constexpr int fpCode(int group, int index)
{
  return group * 100 + index;
}
constexpr int fpGroup(int code)
{
  return code / 100;
}
constexpr int fpIndex(int code)
{
  return code % 100;
}

struct FapInfo
{
  int number;            ///< 1..68
  std::string_view name; ///< e.g. "open_jaw"
  std::string_view description;
  int group; ///< 1..10
  FapUnit unit;
  bool bidirectional;
  std::string_view motion; ///< positive motion as the standard words it: "down", "left", ...
  Vec3 direction;          ///< unit vector in the face frame; the rotation axis for rotations
  FapKind kind;
  int featurePoint;  ///< fpCode of the point it moves (or rotates about); 0 for FAPs 1, 2
  int featurePoint2; ///< second FP (tongue_roll acts on 6.3 and 6.4), else 0
  int quantStep;     ///< QP
  int intraRange;    ///< default max |quantised value|, intra frames
  int interRange;    ///< same, predicted frames
  double minValue;   ///< typical range of the value (see rangeOf in the .cpp)
  double maxValue;
};

struct FeaturePointInfo
{
  int code; ///< group * 100 + index
  std::string_view description;
  char side; ///< 'L' face's own left (+x), 'R' right, 'M' midline
};

struct FapGroupInfo
{
  int group;
  int firstFap;
  int count;
  std::string_view region;
};

struct NamedCode
{
  int code;
  std::string_view name;
  std::string_view description;
};

/// All 68 FAPs in number order (index = number - 1).
const std::array<FapInfo, kNumFaps>& fapTable();
/// All 84 feature points in group, index order.
const std::array<FeaturePointInfo, kNumFeaturePoints>& featurePointTable();
const std::array<FapGroupInfo, kNumFapGroups>& fapGroupTable();
const std::array<NamedCode, kNumVisemes>& visemeTable();
const std::array<NamedCode, kNumExpressions>& expressionTable();

/// FAP by number (1..68); throws std::out_of_range otherwise.
const FapInfo& fap(int number);
/// FAP number by name, if any.
std::optional<int> fapByName(std::string_view name);
/// Viseme code (0..14) by name ("sil", "PP", ... "ou"), if any.
std::optional<int> visemeByName(std::string_view name);
/// Expression code (0..6) by name ("neutral", "joy", ... "surprise"), if any.
std::optional<int> expressionByName(std::string_view name);
/// Feature point by code, or nullptr when the code is not one of the 84.
const FeaturePointInfo* featurePoint(int code);
/// Parses "2.10" into 210; nullopt when it is not one of the 84 codes.
std::optional<int> parseFeaturePoint(std::string_view text);
/// Formats 210 as "2.10".
std::string featurePointName(int code);
/// Whether some low-level FAP moves (or rotates about) this feature point.
bool isMovedByFap(int code);
/// The FAP of the symmetric side (6 <-> 7), or the FAP itself when it has no side.
int mirrorFap(int number);
/// The value of mirrorFap(number) that mirrors `value` of FAP `number` in the face's midplane
/// (x -> -x): the same value where the standard words both sides alike (stretch outward, raise
/// up), the negated one where the motion crosses the midplane (the eyeballs' yaw, both "left";
/// shift_jaw, bend_nose, head_yaw, head_roll on the midline). Taken from the directions.
double mirrorFapValue(int number, double value);
/// The feature point of the symmetric side (3.1 <-> 3.2), or the point itself on the midline.
int mirrorFeaturePoint(int code);
std::string_view unitName(FapUnit unit);

} // namespace sfae
