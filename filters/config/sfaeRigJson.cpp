#include "sfaeRigJson.h"

#include "sfaeMpeg4Tables.h"

#include "sfaeDiagnostics.h"
#include "sfaeJsonParse.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sfae
{
namespace rigjson
{

nlohmann::json loadFile(const std::string& path)
{
  return parseJsonText(readWholeFile(path, "a JSON calibration file"), path);
}

void fail(const std::string& file, const std::string& key, const std::string& message)
{
  throw InputError(file, 0, "key '" + key + "': " + message);
}

const nlohmann::json& member(const nlohmann::json& object, const char* name,
                             const std::string& file, const std::string& key)
{
  if (!object.is_object()) fail(file, key, "expected an object");
  auto it = object.find(name);
  if (it == object.end()) fail(file, key.empty() ? name : key + "." + name, "missing");
  return *it;
}

double number(const nlohmann::json& value, const std::string& file, const std::string& key,
              double lo, double hi)
{
  if (!value.is_number()) fail(file, key, "expected a number");
  const double v = value.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
  {
    std::ostringstream msg;
    msg << "expected a number in [" << lo << ", " << hi << "], got " << v;
    fail(file, key, msg.str());
  }
  return v;
}

std::array<double, 3> vec3(const nlohmann::json& value, const std::string& file,
                           const std::string& key)
{
  if (!value.is_array() || value.size() != 3) fail(file, key, "expected an array of 3 numbers");
  std::array<double, 3> v{};
  for (int i = 0; i < 3; ++i)
    v[i] = number(value[i], file, key + "[" + std::to_string(i) + "]");
  return v;
}

std::string text(const nlohmann::json& value, const std::string& file, const std::string& key)
{
  if (!value.is_string()) fail(file, key, "expected a string");
  return value.get<std::string>();
}

double lengthUnit(const std::string& name, const Fapu& fapu)
{
  if (name == "cm") return 1.0;
  if (name == "IRISD0") return fapu.IRISD0;
  if (name == "ES0") return fapu.ES0;
  if (name == "ENS0") return fapu.ENS0;
  if (name == "MNS0") return fapu.MNS0;
  if (name == "MW0") return fapu.MW0;
  return -1.0;
}

bool isLengthUnit(const std::string& name)
{
  const Fapu one{1, 1, 1, 1, 1};
  return lengthUnit(name, one) > 0;
}

int fapNumber(const std::string& name, const std::string& file, const std::string& key)
{
  if (auto n = fapByName(name)) return *n;
  fail(file, key, "'" + name + "' is not a FAP name (see sfaeMpeg4Tables)");
}

int fapNumber(const nlohmann::json& value, const std::string& file, const std::string& key)
{
  if (value.is_number_integer())
  {
    const int n = value.get<int>();
    if (n < 1 || n > kNumFaps) fail(file, key, "FAP number " + std::to_string(n) + " not in 1..68");
    return n;
  }
  return fapNumber(text(value, file, key), file, key);
}

int featurePointCode(const nlohmann::json& value, const std::string& file, const std::string& key)
{
  const std::string s = text(value, file, key);
  if (auto code = parseFeaturePoint(s)) return *code;
  fail(file, key, "'" + s + "' is not an MPEG-4 feature point (like \"2.1\")");
}

std::string mirrorAreaName(const std::string& name)
{
  const auto n = name.size();
  if (n > 2 && name[n - 2] == '_' && name[n - 1] == 'l') return name.substr(0, n - 1) + "r";
  if (n > 2 && name[n - 2] == '_' && name[n - 1] == 'r') return name.substr(0, n - 1) + "l";
  return name;
}

} // namespace rigjson
} // namespace sfae
