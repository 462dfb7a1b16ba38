// Parsing the JSON data files (data/*.json): one place that turns every way a text can fail to be
// JSON into sfae::InputError "FILE:LINE: invalid JSON: ...", so no loader lets one of
// nlohmann's own exceptions (which name no file) reach the user.
//
// Two limits apply before nlohmann sees the text: nesting depth (nlohmann parses any depth, but
// copying, printing and our line mapper walk values recursively, so a file of a million '['
// would overflow the stack instead of being refused), and numbers must fit a double (nlohmann
// throws out_of_range for 1e400, not parse_error).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace sfae
{

/// The deepest nesting the data files may use (they need a few levels).
constexpr int kMaxJsonDepth = 64;

/// Throws InputError(file, LINE, ...) at the first '[' or '{' (outside strings) that opens a
/// level deeper than kMaxJsonDepth.
void checkJsonDepth(const std::string& text, const std::string& file);

/// Throws InputError(file, LINE, ...) at the second of two equal keys in one object, naming the
/// key's path ("faps.open_jaw.radii") and the first one's line. `text` must be valid JSON.
void checkJsonUniqueKeys(const std::string& text, const std::string& file);

/// The string a JSON string token denotes, from its text between the quotes (`raw` itself when
/// it does not decode). The scans of valid text that name keys (duplicates, lines) share it, so
/// they spell a key alike.
std::string decodeJsonString(const std::string& raw);

/// checkJsonDepth, nlohmann::json::parse, then checkJsonUniqueKeys; every failure is an
/// InputError with the line.
nlohmann::json parseJsonText(const std::string& text, const std::string& file);

} // namespace sfae
