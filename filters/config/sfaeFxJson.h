// Calibration JSON with positions: a parsed document that remembers the line every value starts
// on, so a bad value in data/furrows.json (or wrinkles.json, auxiliary.json) is reported as
// "FILE:LINE: key 'furrows/0/K1': expected ...", and a cursor type with typed, validating getters.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace sfae
{
namespace fx
{

class JsonNode;

/// A JSON file read and parsed once. Throws sfae::InputError naming the file (and the line of a
/// syntax error) when it cannot be read or parsed.
class JsonFile
{
public:
  static std::shared_ptr<const JsonFile> load(const std::string& path);
  /// Same, from text (tests); `path` is only used in messages.
  static std::shared_ptr<const JsonFile> parse(const std::string& text, const std::string& path);

  const std::string& path() const { return Path; }
  /// Line (1-based) where the value at `pointer` starts; the nearest known parent's line when the
  /// value does not exist (a missing key is reported at its object).
  int lineOf(const std::string& pointer) const;
  JsonNode root() const;

private:
  std::string Path;
  nlohmann::json Value;
  std::unordered_map<std::string, int> Lines; // JSON pointer -> line
};

/// A value inside a JsonFile plus its JSON pointer. Getters throw sfae::InputError with the file,
/// the line and the key when the value is missing or not what is expected.
class JsonNode
{
public:
  JsonNode(const JsonFile* file, std::string pointer, const nlohmann::json* value)
      : File(file), Pointer(std::move(pointer)), Value(value)
  {
  }

  const std::string& pointer() const { return Pointer; }
  const nlohmann::json& json() const { return *Value; }
  bool isString() const { return Value->is_string(); }
  bool isArray() const { return Value->is_array(); }
  bool isObject() const { return Value->is_object(); }
  bool isNumber() const { return Value->is_number(); }

  bool has(const std::string& key) const;
  /// Member `key` of an object (error when missing or when this is not an object).
  JsonNode operator[](const std::string& key) const;
  std::optional<JsonNode> optional(const std::string& key) const;
  /// Element `i` of an array.
  JsonNode operator[](size_t i) const;
  size_t size() const; ///< elements of an array (error when not an array)
  /// Members of an object in file order is not kept by nlohmann; these come sorted by key.
  std::vector<std::pair<std::string, JsonNode>> members() const;

  double number() const;
  double number(double min, double max) const; ///< inclusive range
  double positive() const;                     ///< > 0
  int integer(int min, int max) const;
  bool boolean() const;
  std::string string() const;
  /// One of `choices`.
  std::string oneOf(const std::vector<std::string>& choices) const;
  std::array<double, 3> vec3() const;
  /// A feature point written "8.3"; returns its code (803).
  int featurePoint() const;
  /// A FAP number 3..68 written as a number or its name ("raise_l_cornerlip").
  int fapNumber() const;

  /// Rejects members not in `keys` (a typo would otherwise pass silently); members whose name
  /// starts with '_' are comments and always allowed.
  void allowOnly(const std::vector<std::string>& keys) const;

  /// Throws InputError "key 'POINTER': expected WHAT".
  [[noreturn]] void fail(const std::string& expected) const;

private:
  const JsonFile* File;
  std::string Pointer;
  const nlohmann::json* Value;
};

} // namespace fx
} // namespace sfae
