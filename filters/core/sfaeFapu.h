// FAP units measured on a neutral face (fact sheet §2).
#pragma once

#include "sfaeMpeg4Tables.h"

#include <functional>
#include <optional>
#include <string>

namespace sfae
{

/// The five neutral-face distances, in model units (cm for the built-in face). The FAPU itself
/// is the distance / 1024; AU is the fixed angle unit.
struct Fapu
{
  double IRISD0 = 0, ES0 = 0, ENS0 = 0, MNS0 = 0, MW0 = 0;

  /// Size of one unit of `unit`: X0 / 1024 for distances, 1e-5 rad for AU, 0 for None.
  double unitSize(FapUnit unit) const;
  /// Whether every distance is finite and positive.
  bool valid() const;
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
