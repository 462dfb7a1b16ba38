// The one reader of SFAE's JSON data files (data/*.json, data/lattice/*.json, the feature-point
// files): a document parsed once by parseJsonText (so NUL bytes, depth, syntax and duplicate
// keys are refused with their line) that remembers the line every value starts on, and a cursor
// with typed, validating accessors. Every problem any loader finds is reported the same way:
//   FILE:LINE: key 'jaw.hinge.fps[0]': expected ...
// with the key as a path of member names and [array indices], the form the duplicate-key check
// uses too.
#pragma once

#include "sfaeFapu.h"

#include <nlohmann/json.hpp>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sfae
{

/// Where each value of a parsed JSON file starts, by key path ("" is the top level). Copies share
/// one table, so a loaded configuration can keep it and report a problem found only when it meets
/// a model (an area name the model lacks) at the line of the key concerned.
class JsonLines
{
public:
  JsonLines() = default;
  JsonLines(std::string file, std::unordered_map<std::string, int> lines);

  const std::string& file() const { return File; }
  /// The line `path` starts on, else that of the nearest enclosing value that has one (a missing
  /// key is reported at its object); 0 when there is none (a configuration made in code).
  int lineOf(const std::string& path) const;
  /// "FILE:LINE" of `path`.
  std::string sourceOf(const std::string& path) const;
  /// Throws InputError(file, lineOf(path), "key 'PATH': MESSAGE").
  [[noreturn]] void fail(const std::string& path, const std::string& message) const;

private:
  std::string File;
  std::shared_ptr<const std::unordered_map<std::string, int>> Lines;
};

/// The key path of member `key` of the value at `parent`: "a.b", or "b" at the top level.
std::string jsonMemberPath(const std::string& parent, const std::string& key);
/// The key path of element `index` of the array at `parent`: "a.b[3]".
std::string jsonElementPath(const std::string& parent, std::size_t index);

class JsonValue;

/// A JSON data file read and parsed once. Hold it (the shared pointer) while its values are used.
class JsonDocument
{
public:
  /// Reads `path`; `expected` names the kind of file in "no such file (expected ...)". Throws
  /// InputError naming the file (and the line of a syntax error or a key given twice).
  static std::shared_ptr<const JsonDocument>
  load(const std::string& path, const std::string& expected = "a JSON calibration file");
  /// Same, from text (tests, fuzzers); `path` is only used in messages.
  static std::shared_ptr<const JsonDocument> parse(const std::string& text,
                                                   const std::string& path);

  const std::string& path() const { return Lines.file(); }
  const JsonLines& lines() const { return Lines; }
  const nlohmann::json& json() const { return Value; }
  JsonValue root() const;

private:
  nlohmann::json Value;
  JsonLines Lines;
};

/// A value inside a JsonDocument with its key path. The accessors throw InputError with the file,
/// the value's line and its key when the value is missing or not what is expected.
class JsonValue
{
public:
  JsonValue(const JsonDocument* document, std::string path, std::string key,
            const nlohmann::json* value)
      : Document(document), Path(std::move(path)), Key(std::move(key)), Value(value)
  {
  }

  const JsonDocument& document() const { return *Document; }
  /// "jaw.hinge.fps[0]"; "" for the top level.
  const std::string& path() const { return Path; }
  /// The member name this value is under ("" for an array element and the top level).
  const std::string& key() const { return Key; }
  int line() const;
  /// "FILE:LINE", for messages about what the value describes (a furrow, a deformation).
  std::string source() const;
  const nlohmann::json& json() const { return *Value; }

  bool isString() const { return Value->is_string(); }
  bool isNumber() const { return Value->is_number(); }
  bool isInteger() const { return Value->is_number_integer(); }
  bool isBoolean() const { return Value->is_boolean(); }
  bool isArray() const { return Value->is_array(); }
  bool isObject() const { return Value->is_object(); }

  bool has(const std::string& key) const;
  /// Member `key` of an object: "key 'PATH.KEY': missing" when absent (at the object's line).
  JsonValue operator[](const std::string& key) const;
  /// Member `key`, or nullopt when absent (an error when this is not an object).
  std::optional<JsonValue> optional(const std::string& key) const;
  /// Element `i` of an array.
  JsonValue operator[](std::size_t i) const;
  std::size_t size() const; ///< elements of an array (an error when this is not an array)
  /// The elements of an array, in order.
  std::vector<JsonValue> elements() const;
  /// The members of an object, sorted by key (nlohmann does not keep the file's order), the
  /// comments (keys starting with '_') left out.
  std::vector<JsonValue> members() const;

  double number() const;                       ///< finite
  double number(double min, double max) const; ///< finite, inclusive range
  double positive() const;                     ///< > 0
  int integer(int min, int max) const;
  bool boolean() const;
  std::string string() const;
  /// A string equal to one of `choices`.
  std::string oneOf(const std::vector<std::string>& choices) const;
  /// [x, y, z], finite.
  std::array<double, 3> vec3() const;
  /// A feature point written "8.3"; returns its code (803).
  int featurePoint() const;
  /// A FAP by name ("open_jaw") or number (1..68).
  int fapNumber() const;
  /// This value's member name read as a feature point / a FAP name (tables keyed by them).
  int keyFeaturePoint() const;
  int keyFapNumber() const;
  /// One of the length units (sfaeFapu.h): "cm", "IRISD0", "ES0", "ENS0", "MNS0", "MW0".
  LengthUnit lengthUnit() const;
  /// A length: a number (cm) or {"value": v, "unit": "MW0"}, the value positive...
  Length length() const;
  /// ...or within [min, max] (a position along an axis may be negative).
  Length length(double min, double max) const;

  /// Rejects members not in `keys` (a typo would otherwise pass unnoticed); members whose name
  /// starts with '_' are comments and always allowed.
  void allowOnly(const std::vector<std::string>& keys) const;

  /// Throws InputError "key 'PATH': expected EXPECTED".
  [[noreturn]] void fail(const std::string& expected) const;
  /// Throws InputError "key 'PATH': MESSAGE" (for what is not an "expected ...").
  [[noreturn]] void error(const std::string& message) const;
  /// `v` as a message quotes it: its JSON text, shortened.
  static std::string describe(const nlohmann::json& v);

private:
  JsonValue member(const std::string& key, const nlohmann::json* value) const;
  Length readLength(bool positive, double min, double max) const;

  const JsonDocument* Document;
  std::string Path;
  std::string Key;
  const nlohmann::json* Value;
};

} // namespace sfae
