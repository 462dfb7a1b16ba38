#include "sfaeJsonDocument.h"

#include "sfaeDiagnostics.h"
#include "sfaeJsonParse.h"
#include "sfaeMpeg4Tables.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sfae
{
namespace
{

// Walks text that parseJsonText accepted and records the line each value starts on, by key
// path. It only has to understand valid JSON (of bounded depth), which keeps it short; keys are
// decoded as the duplicate-key check decodes them, so both name a key alike.
class LineMapper
{
public:
  LineMapper(const std::string& text, std::unordered_map<std::string, int>& lines)
      : Text(text), Lines(lines)
  {
  }
  void run()
  {
    skipSpace();
    value("");
  }

private:
  const std::string& Text;
  std::unordered_map<std::string, int>& Lines;
  std::size_t Pos = 0;
  int Line = 1;

  char peek() const { return Pos < Text.size() ? Text[Pos] : '\0'; }
  void advance()
  {
    if (peek() == '\n') ++Line;
    ++Pos;
  }
  void skipSpace()
  {
    while (Pos < Text.size() &&
           (peek() == ' ' || peek() == '\t' || peek() == '\r' || peek() == '\n'))
      advance();
  }
  /// The text between a string's quotes, escapes as written.
  std::string rawString()
  {
    advance(); // opening quote
    const std::size_t start = Pos;
    while (Pos < Text.size() && peek() != '"')
    {
      if (peek() == '\\') advance();
      advance();
    }
    const std::string raw = Text.substr(start, std::min(Pos, Text.size()) - start);
    advance(); // closing quote
    return raw;
  }
  void value(const std::string& path)
  {
    // On a key path given twice (keys holding dots or brackets) the first value keeps it.
    Lines.emplace(path, Line);
    const char c = peek();
    if (c == '{')
    {
      advance();
      skipSpace();
      while (Pos < Text.size() && peek() != '}')
      {
        const std::string key = decodeJsonString(rawString());
        skipSpace();
        advance(); // ':'
        skipSpace();
        value(jsonMemberPath(path, key));
        skipSpace();
        if (peek() == ',') advance();
        skipSpace();
      }
      advance();
    }
    else if (c == '[')
    {
      advance();
      skipSpace();
      for (std::size_t i = 0; Pos < Text.size() && peek() != ']'; ++i)
      {
        value(jsonElementPath(path, i));
        skipSpace();
        if (peek() == ',') advance();
        skipSpace();
      }
      advance();
    }
    else if (c == '"')
    {
      rawString();
    }
    else
    {
      while (Pos < Text.size() && peek() != ',' && peek() != ']' && peek() != '}' &&
             peek() != ' ' && peek() != '\t' && peek() != '\r' && peek() != '\n')
        advance();
    }
  }
};

std::string formatNumber(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string listOf(const std::vector<std::string>& items, bool quoted)
{
  std::string list;
  for (const auto& item : items)
    list += (list.empty() ? "" : ", ") + (quoted ? "\"" + item + "\"" : item);
  return list;
}

std::vector<std::string> lengthUnitNames()
{
  std::vector<std::string> names;
  for (LengthUnit u : kLengthUnits)
    names.emplace_back(lengthUnitName(u));
  return names;
}

} // namespace

std::string jsonMemberPath(const std::string& parent, const std::string& key)
{
  return parent.empty() ? key : parent + "." + key;
}

std::string jsonElementPath(const std::string& parent, std::size_t index)
{
  return parent + "[" + std::to_string(index) + "]";
}

JsonLines::JsonLines(std::string file, std::unordered_map<std::string, int> lines)
    : File(std::move(file)),
      Lines(std::make_shared<const std::unordered_map<std::string, int>>(std::move(lines)))
{
}

int JsonLines::lineOf(const std::string& path) const
{
  if (!Lines) return 0;
  std::string p = path;
  for (;;)
  {
    if (const auto it = Lines->find(p); it != Lines->end()) return it->second;
    if (p.empty()) return 0;
    const auto cut = p.find_last_of(".[");
    p.erase(cut == std::string::npos ? 0 : cut);
  }
}

std::string JsonLines::sourceOf(const std::string& path) const
{
  return File + ":" + std::to_string(lineOf(path));
}

void JsonLines::fail(const std::string& path, const std::string& message) const
{
  throw InputError(File, lineOf(path),
                   "key '" + (path.empty() ? std::string("(top level)") : path) + "': " + message);
}

std::shared_ptr<const JsonDocument> JsonDocument::load(const std::string& path,
                                                       const std::string& expected)
{
  return parse(readWholeFile(path, expected), path);
}

std::shared_ptr<const JsonDocument> JsonDocument::parse(const std::string& text,
                                                        const std::string& path)
{
  auto document = std::make_shared<JsonDocument>();
  document->Value = parseJsonText(text, path);
  std::unordered_map<std::string, int> lines;
  LineMapper(text, lines).run();
  document->Lines = JsonLines(path, std::move(lines));
  return document;
}

JsonValue JsonDocument::root() const
{
  return JsonValue(this, "", "", &Value);
}

int JsonValue::line() const
{
  return Document->lines().lineOf(Path);
}

std::string JsonValue::source() const
{
  return Document->lines().sourceOf(Path);
}

std::string JsonValue::describe(const nlohmann::json& v)
{
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

void JsonValue::fail(const std::string& expected) const
{
  error("expected " + expected);
}

void JsonValue::error(const std::string& message) const
{
  Document->lines().fail(Path, message);
}

JsonValue JsonValue::member(const std::string& key, const nlohmann::json* value) const
{
  return JsonValue(Document, jsonMemberPath(Path, key), key, value);
}

void JsonValue::allowOnly(const std::vector<std::string>& keys) const
{
  if (!isObject()) fail("an object, got " + describe(*Value));
  for (auto it = Value->begin(); it != Value->end(); ++it)
  {
    if (!it.key().empty() && it.key()[0] == '_') continue;
    if (std::find(keys.begin(), keys.end(), it.key()) != keys.end()) continue;
    member(it.key(), &it.value())
        .fail("one of the known keys here (" + listOf(keys, false) + "); '" + it.key() +
              "' is unknown");
  }
}

bool JsonValue::has(const std::string& key) const
{
  return isObject() && Value->contains(key);
}

JsonValue JsonValue::operator[](const std::string& key) const
{
  if (!isObject()) fail("an object with the key '" + key + "', got " + describe(*Value));
  const auto it = Value->find(key);
  if (it == Value->end()) Document->lines().fail(jsonMemberPath(Path, key), "missing");
  return member(key, &*it);
}

std::optional<JsonValue> JsonValue::optional(const std::string& key) const
{
  if (!isObject()) fail("an object, got " + describe(*Value));
  const auto it = Value->find(key);
  if (it == Value->end()) return std::nullopt;
  return member(key, &*it);
}

JsonValue JsonValue::operator[](std::size_t i) const
{
  if (!isArray() || i >= Value->size())
    fail("an array of at least " + std::to_string(i + 1) + " elements, got " + describe(*Value));
  return JsonValue(Document, jsonElementPath(Path, i), "", &(*Value)[i]);
}

std::size_t JsonValue::size() const
{
  if (!isArray()) fail("an array, got " + describe(*Value));
  return Value->size();
}

std::vector<JsonValue> JsonValue::elements() const
{
  std::vector<JsonValue> out;
  const std::size_t n = size();
  for (std::size_t i = 0; i < n; ++i)
    out.push_back((*this)[i]);
  return out;
}

std::vector<JsonValue> JsonValue::members() const
{
  if (!isObject()) fail("an object, got " + describe(*Value));
  std::vector<JsonValue> out;
  for (auto it = Value->begin(); it != Value->end(); ++it)
    if (it.key().empty() || it.key()[0] != '_') out.push_back(member(it.key(), &it.value()));
  return out;
}

double JsonValue::number() const
{
  if (!isNumber()) fail("a number, got " + describe(*Value));
  const double v = Value->get<double>();
  if (!std::isfinite(v)) fail("a finite number");
  return v;
}

double JsonValue::number(double min, double max) const
{
  const double v = number();
  if (!(v >= min && v <= max))
    fail("a number in [" + formatNumber(min) + ", " + formatNumber(max) + "], got " +
         formatNumber(v));
  return v;
}

double JsonValue::positive() const
{
  const double v = number();
  if (!(v > 0)) fail("a positive number, got " + describe(*Value));
  return v;
}

int JsonValue::integer(int min, int max) const
{
  if (!isInteger()) fail("an integer, got " + describe(*Value));
  // Compared as a double: a 64-bit value cast to int first could wrap into the range.
  const double v = Value->get<double>();
  if (!(v >= min && v <= max))
    fail("an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         describe(*Value));
  return static_cast<int>(v);
}

bool JsonValue::boolean() const
{
  if (!isBoolean()) fail("true or false, got " + describe(*Value));
  return Value->get<bool>();
}

std::string JsonValue::string() const
{
  if (!isString()) fail("a string, got " + describe(*Value));
  return Value->get<std::string>();
}

std::string JsonValue::oneOf(const std::vector<std::string>& choices) const
{
  if (isString())
  {
    const std::string s = Value->get<std::string>();
    if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  }
  fail("one of " + listOf(choices, true) + ", got " + describe(*Value));
}

std::array<double, 3> JsonValue::vec3() const
{
  if (!isArray() || Value->size() != 3)
    fail("an array of 3 numbers [x, y, z], got " + describe(*Value));
  return {(*this)[std::size_t(0)].number(), (*this)[std::size_t(1)].number(),
          (*this)[std::size_t(2)].number()};
}

int JsonValue::featurePoint() const
{
  if (!isString()) fail("a feature point such as \"2.1\", got " + describe(*Value));
  const std::string s = Value->get<std::string>();
  if (const auto code = parseFeaturePoint(s)) return *code;
  error("'" + s + "' is not an MPEG-4 feature point (like \"2.1\")");
}

int JsonValue::keyFeaturePoint() const
{
  if (const auto code = parseFeaturePoint(Key)) return *code;
  error("'" + Key + "' is not an MPEG-4 feature point (like \"2.1\")");
}

int JsonValue::fapNumber() const
{
  if (isString())
  {
    const std::string s = Value->get<std::string>();
    if (const auto n = fapByName(s)) return *n;
    error("'" + s + "' is not a FAP name (see sfaeMpeg4Tables)");
  }
  if (!isInteger()) fail("a FAP name or number, got " + describe(*Value));
  const double n = Value->get<double>();
  if (!(n >= 1 && n <= kNumFaps)) error("FAP number " + describe(*Value) + " not in 1..68");
  return static_cast<int>(n);
}

int JsonValue::keyFapNumber() const
{
  if (const auto n = fapByName(Key)) return *n;
  error("'" + Key + "' is not a FAP name (see sfaeMpeg4Tables)");
}

LengthUnit JsonValue::lengthUnit() const
{
  return *lengthUnitByName(oneOf(lengthUnitNames()));
}

Length JsonValue::readLength(bool positiveValue, double min, double max) const
{
  Length l;
  const auto read = [&](const JsonValue& v)
  { return positiveValue ? v.positive() : v.number(min, max); };
  if (isNumber())
  {
    l.value = read(*this);
    return l;
  }
  if (!isObject())
    fail("a length: a number (cm) or {\"value\": v, \"unit\": \"MW0\"}, got " + describe(*Value));
  allowOnly({"value", "unit"});
  l.value = read((*this)["value"]);
  l.unit = (*this)["unit"].lengthUnit();
  return l;
}

Length JsonValue::length() const
{
  return readLength(true, 0, 0);
}

Length JsonValue::length(double min, double max) const
{
  return readLength(false, min, max);
}

} // namespace sfae
