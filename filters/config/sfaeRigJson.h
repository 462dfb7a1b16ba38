// Reading the deformation calibration files (influence.json, rigid.json, visemes.json,
// expressions.json): parse errors carry the line, value errors name the key, both as
// sfae::InputError so every caller reports "FILE:LINE: message" the same way.
#pragma once

#include "sfaeDiagnostics.h"
#include "sfaeFapu.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>

namespace sfae
{
namespace rigjson
{

/// Parses a JSON file; a syntax error reports the line it is on, a missing file says so.
nlohmann::json loadFile(const std::string& path);

/// Throws InputError(file, 0, "key 'KEY': MESSAGE").
[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& message);

/// Object member that must exist.
const nlohmann::json& member(const nlohmann::json& object, const char* name,
                             const std::string& file, const std::string& key);

/// A finite number in [lo, hi].
double number(const nlohmann::json& value, const std::string& file, const std::string& key,
              double lo = -1e300, double hi = 1e300);

/// Three finite numbers.
std::array<double, 3> vec3(const nlohmann::json& value, const std::string& file,
                           const std::string& key);

/// A string.
std::string text(const nlohmann::json& value, const std::string& file, const std::string& key);

/// The length of one "unit" for calibration distances: "cm" = 1, "IRISD0", "ES0", "ENS0",
/// "MNS0", "MW0" = that neutral-face distance (not divided by 1024). Returns a negative value
/// when the name is not one of these (so loaders can validate before a model is known).
double lengthUnit(const std::string& name, const Fapu& fapu);
bool isLengthUnit(const std::string& name);

/// FAP number from its name ("open_jaw") or number ("3" / 3).
int fapNumber(const nlohmann::json& value, const std::string& file, const std::string& key);
int fapNumber(const std::string& name, const std::string& file, const std::string& key);

/// Feature point code from "2.10".
int featurePointCode(const nlohmann::json& value, const std::string& file, const std::string& key);

/// Swaps the side suffix of a specific-area name: "brow_l" <-> "brow_r"; others unchanged.
std::string mirrorAreaName(const std::string& name);

} // namespace rigjson
} // namespace sfae
