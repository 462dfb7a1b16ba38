// FAP units measured on a neutral face (fact sheet §2).
#pragma once

#include "sfaeMpeg4Tables.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace sfae
{

/// The units the data files write lengths in: cm, or one of the five neutral-face distances, so
/// a length scales with a loaded head. A distance unit is the distance itself (0.8 MW0 is 0.8
/// mouth widths), not the FAPU, which is a 1024th of it.
enum class LengthUnit
{
  Cm,
  IRISD0,
  ES0,
  ENS0,
  MNS0,
  MW0
};
inline constexpr std::array<LengthUnit, 6> kLengthUnits = {LengthUnit::Cm,   LengthUnit::IRISD0,
                                                           LengthUnit::ES0,  LengthUnit::ENS0,
                                                           LengthUnit::MNS0, LengthUnit::MW0};
/// The five distances alone, in the order of Fapu's members (and of a model's FAPU array).
inline constexpr std::array<LengthUnit, 5> kNeutralDistances = {
    LengthUnit::IRISD0, LengthUnit::ES0, LengthUnit::ENS0, LengthUnit::MNS0, LengthUnit::MW0};
/// "cm", "IRISD0", "ES0", "ENS0", "MNS0", "MW0": how the files write them.
std::string_view lengthUnitName(LengthUnit unit);
std::optional<LengthUnit> lengthUnitByName(std::string_view name);

/// The five neutral-face distances, in model units (cm for the built-in face). The FAPU itself
/// is the distance / 1024; AU is the fixed angle unit.
struct Fapu
{
  double IRISD0 = 0, ES0 = 0, ENS0 = 0, MNS0 = 0, MW0 = 0;

  /// Size of one unit of `unit`: X0 / 1024 for distances, 1e-5 rad for AU, 0 for None.
  double unitSize(FapUnit unit) const;
  /// Length of one `unit`: 1 for cm, else that distance (model units).
  double unitLength(LengthUnit unit) const;
  /// Sets the distance `unit` (one of kNeutralDistances; cm is not a distance and is ignored).
  void setDistance(LengthUnit unit, double value);
  /// Whether every distance is finite and positive.
  bool valid() const;
};

/// A length as the data files write it: a number (cm) or {"value": 0.8, "unit": "MW0"}.
struct Length
{
  double value = 0;
  LengthUnit unit = LengthUnit::Cm;
  /// In model units (cm for the built-in face) on a face with these distances.
  double cm(const Fapu& fapu) const;
};

/// Looks a feature point's neutral position up by code; nullopt when the model lacks it.
using FeaturePointLookup = std::function<std::optional<Vec3>(int code)>;

/// Measures the FAPU from feature points:
///   IRISD0 = 3.1.y - 3.3.y   (left eye: eyelids tangent to the iris in the neutral face)
///   ES0    = 3.5.x - 3.6.x   (pupil centres)
///   ENS0   = mean(3.5.y, 3.6.y) - 9.15.y   (pupil line to the bottom middle edge of the nose)
///   MNS0   = 9.15.y - 2.2.y
///   MW0    = 8.3.x - 8.4.x   (outer lip corners)
/// Throws std::runtime_error naming the missing feature points.
Fapu measureFapu(const FeaturePointLookup& lookup);

/// "IRISD0=1.10 ES0=6.20 ..." for messages and reports.
std::string describeFapu(const Fapu& fapu);

} // namespace sfae
