#include "sfaeFxJson.h"

#include "sfaeDiagnostics.h"
#include "sfaeJsonParse.h"
#include "sfaeMpeg4Tables.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sfae
{
namespace fx
{
namespace
{

std::string escapeKey(const std::string& key)
{
  std::string out;
  for (char c : key)
  {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

// Walks text that nlohmann already accepted and records the line each value starts on. It only
// has to understand valid JSON, which keeps it short.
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
  size_t Pos = 0;
  int Line = 1;

  char peek() const { return Pos < Text.size() ? Text[Pos] : '\0'; }
  void advance()
  {
    if (peek() == '\n') ++Line;
    ++Pos;
  }
  void skipSpace()
  {
    while (Pos < Text.size() && std::isspace(static_cast<unsigned char>(Text[Pos])))
      advance();
  }
  std::string stringToken()
  {
    std::string s;
    advance(); // opening quote
    while (Pos < Text.size() && peek() != '"')
    {
      if (peek() == '\\')
      {
        advance();
        // Escapes only matter for keys; \uXXXX in a key is kept verbatim (never used here).
        const char e = peek();
        s += e == 'n' ? '\n' : e == 't' ? '\t' : e;
      }
      else
      {
        s += peek();
      }
      advance();
    }
    advance(); // closing quote
    return s;
  }
  void value(const std::string& pointer)
  {
    Lines.emplace(pointer, Line);
    const char c = peek();
    if (c == '{')
    {
      advance();
      skipSpace();
      while (peek() != '}' && Pos < Text.size())
      {
        const std::string key = stringToken();
        skipSpace();
        advance(); // ':'
        skipSpace();
        value(pointer + "/" + escapeKey(key));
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
      for (size_t i = 0; peek() != ']' && Pos < Text.size(); ++i)
      {
        value(pointer + "/" + std::to_string(i));
        skipSpace();
        if (peek() == ',') advance();
        skipSpace();
      }
      advance();
    }
    else if (c == '"')
    {
      stringToken();
    }
    else
    {
      while (Pos < Text.size() && !std::isspace(static_cast<unsigned char>(peek())) &&
             peek() != ',' && peek() != ']' && peek() != '}')
        advance();
    }
  }
};

std::string describe(const nlohmann::json& v)
{
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

} // namespace

std::shared_ptr<const JsonFile> JsonFile::load(const std::string& path)
{
  return parse(readWholeFile(path, "a JSON calibration file"), path);
}

std::shared_ptr<const JsonFile> JsonFile::parse(const std::string& text, const std::string& path)
{
  auto file = std::make_shared<JsonFile>();
  file->Path = path;
  file->Value = parseJsonText(text, path);
  LineMapper(text, file->Lines).run();
  return file;
}

int JsonFile::lineOf(const std::string& pointer) const
{
  std::string p = pointer;
  for (;;)
  {
    auto it = Lines.find(p);
    if (it != Lines.end()) return it->second;
    if (p.empty()) return 0;
    p = p.substr(0, p.rfind('/'));
  }
}

JsonNode JsonFile::root() const
{
  return JsonNode(this, "", &Value);
}

void JsonNode::fail(const std::string& expected) const
{
  const std::string key = Pointer.empty() ? "(top level)" : Pointer.substr(1);
  throw InputError(File->path(), File->lineOf(Pointer), "key '" + key + "': expected " + expected);
}

void JsonNode::allowOnly(const std::vector<std::string>& keys) const
{
  if (!Value->is_object()) fail("an object, got " + describe(*Value));
  for (auto it = Value->begin(); it != Value->end(); ++it)
  {
    if (!it.key().empty() && it.key()[0] == '_') continue;
    if (std::find(keys.begin(), keys.end(), it.key()) != keys.end()) continue;
    std::string list;
    for (const auto& k : keys)
      list += (list.empty() ? "" : ", ") + k;
    JsonNode(File, Pointer + "/" + escapeKey(it.key()), &it.value())
        .fail("one of the known keys here (" + list + "); '" + it.key() + "' is unknown");
  }
}

bool JsonNode::has(const std::string& key) const
{
  return Value->is_object() && Value->contains(key);
}

JsonNode JsonNode::operator[](const std::string& key) const
{
  if (!Value->is_object()) fail("an object with member '" + key + "'");
  auto it = Value->find(key);
  if (it == Value->end())
  {
    const std::string where =
        Pointer.empty() ? "the top-level object" : "'" + Pointer.substr(1) + "'";
    throw InputError(File->path(), File->lineOf(Pointer), "missing key '" + key + "' in " + where);
  }
  return JsonNode(File, Pointer + "/" + escapeKey(key), &*it);
}

std::optional<JsonNode> JsonNode::optional(const std::string& key) const
{
  if (!Value->is_object()) fail("an object");
  auto it = Value->find(key);
  if (it == Value->end()) return std::nullopt;
  return JsonNode(File, Pointer + "/" + escapeKey(key), &*it);
}

JsonNode JsonNode::operator[](size_t i) const
{
  if (!Value->is_array() || i >= Value->size())
    fail("an array with at least " + std::to_string(i + 1) + " elements");
  return JsonNode(File, Pointer + "/" + std::to_string(i), &(*Value)[i]);
}

size_t JsonNode::size() const
{
  if (!Value->is_array()) fail("an array, got " + describe(*Value));
  return Value->size();
}

std::vector<std::pair<std::string, JsonNode>> JsonNode::members() const
{
  if (!Value->is_object()) fail("an object, got " + describe(*Value));
  std::vector<std::pair<std::string, JsonNode>> out;
  for (auto it = Value->begin(); it != Value->end(); ++it)
    out.emplace_back(it.key(), JsonNode(File, Pointer + "/" + escapeKey(it.key()), &it.value()));
  return out;
}

double JsonNode::number() const
{
  if (!Value->is_number()) fail("a number, got " + describe(*Value));
  const double v = Value->get<double>();
  if (!std::isfinite(v)) fail("a finite number");
  return v;
}

double JsonNode::number(double min, double max) const
{
  const double v = number();
  if (v < min || v > max)
  {
    std::ostringstream s;
    s << "a number in [" << min << ", " << max << "], got " << v;
    fail(s.str());
  }
  return v;
}

double JsonNode::positive() const
{
  const double v = number();
  if (!(v > 0)) fail("a positive number, got " + describe(*Value));
  return v;
}

int JsonNode::integer(int min, int max) const
{
  if (!Value->is_number_integer()) fail("an integer, got " + describe(*Value));
  const long long v = Value->get<long long>();
  if (v < min || v > max)
    fail("an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         std::to_string(v));
  return static_cast<int>(v);
}

bool JsonNode::boolean() const
{
  if (!Value->is_boolean()) fail("true or false, got " + describe(*Value));
  return Value->get<bool>();
}

std::string JsonNode::string() const
{
  if (!Value->is_string()) fail("a string, got " + describe(*Value));
  return Value->get<std::string>();
}

std::string JsonNode::oneOf(const std::vector<std::string>& choices) const
{
  std::string list;
  for (const auto& c : choices)
    list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  if (!Value->is_string()) fail("one of " + list + ", got " + describe(*Value));
  const std::string s = Value->get<std::string>();
  for (const auto& c : choices)
    if (s == c) return s;
  fail("one of " + list + ", got " + describe(*Value));
}

std::array<double, 3> JsonNode::vec3() const
{
  if (!Value->is_array() || Value->size() != 3)
    fail("an array of 3 numbers [x, y, z], got " + describe(*Value));
  return {(*this)[size_t(0)].number(), (*this)[size_t(1)].number(), (*this)[size_t(2)].number()};
}

int JsonNode::featurePoint() const
{
  if (!Value->is_string())
    fail("a feature point as a string such as \"8.3\", got " + describe(*Value));
  const auto code = parseFeaturePoint(Value->get<std::string>());
  if (!code)
    fail("one of the 84 MPEG-4 feature points (\"2.1\" .. \"11.6\"), got " + describe(*Value));
  return *code;
}

int JsonNode::fapNumber() const
{
  if (Value->is_string())
  {
    const auto n = fapByName(Value->get<std::string>());
    if (!n || *n < 3)
      fail("a low-level FAP name such as \"raise_l_cornerlip\", got " + describe(*Value));
    return *n;
  }
  return integer(3, kNumFaps);
}

} // namespace fx
} // namespace sfae
