#include "sfaeFeaturePointFile.h"

#include "sfaeDiagnostics.h"
#include "sfaeMpeg4Tables.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace sfae
{
namespace
{
using nlohmann::json;

long long vertexId(const JsonValue& v)
{
  if (!v.isInteger() || v.json().get<long long>() < 0) v.fail("a vertex id (an integer >= 0)");
  return v.json().get<long long>();
}

// A vertex id, or [a, b] (two integers) for the inclusive range a..b.
std::array<long long, 2> idRange(const JsonValue& v)
{
  if (!v.isArray())
  {
    const long long a = vertexId(v);
    return {a, a};
  }
  if (v.size() != 2) v.error("a range is [first, last]");
  const long long a = vertexId(v[std::size_t(0)]), b = vertexId(v[std::size_t(1)]);
  if (b < a) v.error("range [first, last] with last < first");
  return {a, b};
}

std::vector<std::array<long long, 2>> idRanges(const JsonValue& v)
{
  if (!v.isArray()) v.fail("a list of vertex ids or [first, last]");
  std::vector<std::array<long long, 2>> out;
  for (const JsonValue& e : v.elements())
    out.push_back(idRange(e));
  return out;
}

// Sorted ids written back as single ids and [first, last] runs.
json compactIds(std::vector<long long> ids)
{
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  json out = json::array();
  for (size_t i = 0; i < ids.size();)
  {
    size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1)
      ++j;
    if (j - i >= 2)
      out.push_back({ids[i], ids[j]});
    else
      for (size_t k = i; k <= j; ++k)
        out.push_back(ids[k]);
    i = j + 1;
  }
  return out;
}

json vec(const std::array<double, 3>& p)
{
  // Rounded to 1e-6 so written files stay readable; well below any mesh's vertex spacing.
  json a = json::array();
  for (double c : p)
    a.push_back(std::round(c * 1e6) / 1e6);
  return a;
}
// Top-level keys and the members of object values one per line, everything deeper compact:
// readable and diff-friendly without one line per vertex id.
std::string twoLevels(const json& root)
{
  std::string out = "{\n";
  size_t i = 0;
  for (auto it = root.begin(); it != root.end(); ++it, ++i)
  {
    out += "  " + json(it.key()).dump() + ": ";
    if (it->is_object() && !it->empty())
    {
      out += "{\n";
      size_t j = 0;
      for (auto m = it->begin(); m != it->end(); ++m, ++j)
        out +=
            "    " + json(m.key()).dump() + ": " + m->dump() + (j + 1 < it->size() ? ",\n" : "\n");
      out += "  }";
    }
    else
      out += it->dump();
    out += i + 1 < root.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}
} // namespace

const std::vector<std::string>& featurePointFilePartKeys()
{
  static const std::vector<std::string> keys = {"skin",        "eyeball_l",   "eyeball_r",
                                                "teeth_upper", "teeth_lower", "tongue",
                                                "cavity",      "teeth",       "drop"};
  return keys;
}

FeaturePointFile readFeaturePointFile(const std::string& path)
{
  const auto document = JsonDocument::load(path, "a feature-point file (JSON)");
  const JsonValue root = document->root();
  root.allowOnly({"$schema", "format", "version", "mesh", "vertex_count", "snap_warning_distance",
                  "feature_points", "parts", "areas", "faps", "area_smoothing_iterations", "fapu",
                  "eyeballs", "license"});
  FeaturePointFile f;
  f.path = path;
  f.lines = document->lines();
  if (const auto format = root.optional("format"))
    if (format->string() != "sfae-feature-points") format->fail("\"sfae-feature-points\"");
  if (const auto version = root.optional("version")) version->integer(1, 1);
  if (const auto v = root.optional("mesh")) f.mesh = v->string();
  if (const auto v = root.optional("license")) f.license = v->string();
  if (const auto v = root.optional("vertex_count")) f.vertexCount = vertexId(*v);
  if (const auto v = root.optional("snap_warning_distance"))
    f.snapWarningDistance = v->number(0.0, 1e300);
  if (const auto v = root.optional("feature_points"))
  {
    if (!v->isObject()) v->fail("an object keyed by FP (\"2.1\")");
    std::map<int, std::string> keyOfCode; // "2.1" and "2.01" are two keys, one point
    for (const JsonValue& p : v->members())
    {
      const int code = p.keyFeaturePoint();
      FeaturePointEntry e;
      if (p.isInteger())
        e.vertex = vertexId(p);
      else if (p.isArray())
        e.position = p.vec3();
      else if (p.isObject())
      {
        p.allowOnly({"vertex", "position"});
        if (const auto q = p.optional("vertex")) e.vertex = vertexId(*q);
        if (const auto q = p.optional("position")) e.position = q->vec3();
        if (!e.vertex && !e.position) p.error("give a vertex id, a position or both");
      }
      else
        p.fail("a vertex id, a position [x, y, z] or {vertex, position}");
      const auto [first, fresh] = keyOfCode.emplace(code, p.key());
      if (!fresh)
        p.error("feature point " + featurePointName(code) + " is given twice (as '" +
                first->second + "' and '" + p.key() + "')");
      f.points[code] = e;
    }
  }
  if (const auto v = root.optional("parts"))
  {
    if (!v->isObject()) v->fail("an object keyed by part");
    v->allowOnly(featurePointFilePartKeys());
    for (const JsonValue& p : v->members())
    {
      if (!p.isArray()) p.fail("a list of group names and ranges");
      PartSelection sel;
      for (const JsonValue& e : p.elements())
      {
        if (e.isString())
          sel.groups.push_back(e.string());
        else
          sel.ranges.push_back(idRange(e));
      }
      f.parts[p.key()] = sel;
    }
  }
  if (const auto v = root.optional("areas"))
  {
    if (!v->isObject()) v->fail("an object keyed by specific area");
    for (const JsonValue& a : v->members())
    {
      std::vector<long long> ids;
      for (const auto& r : idRanges(a))
        for (long long i = r[0]; i <= r[1]; ++i)
          ids.push_back(i);
      f.areas[a.key()] = ids;
    }
  }
  if (const auto v = root.optional("faps"))
  {
    if (!v->isObject()) v->fail("an object keyed by FAP name");
    nlohmann::json overrides = nlohmann::json::object();
    for (const JsonValue& p : v->members())
    {
      p.keyFapNumber();
      if (!p.isObject()) p.fail("an object");
      overrides[p.key()] = p.json();
    }
    f.fapOverrides = overrides.dump();
  }
  if (const auto v = root.optional("area_smoothing_iterations"))
    f.areaSmoothingIterations = v->integer(0, 100);
  if (const auto u = root.optional("fapu"))
  {
    std::vector<std::string> names;
    for (LengthUnit d : kNeutralDistances)
      names.emplace_back(lengthUnitName(d));
    if (!u->isObject())
      u->fail("{" + names[0] + ", " + names[1] + ", " + names[2] + ", " + names[3] + ", " +
              names[4] + "}");
    u->allowOnly(names);
    Fapu fapu;
    for (LengthUnit d : kNeutralDistances)
      fapu.setDistance(d, (*u)[std::string(lengthUnitName(d))].number(1e-9, 1e300));
    f.fapu = fapu;
  }
  if (const auto v = root.optional("eyeballs"))
  {
    if (!v->isObject()) v->fail("{centre_l, centre_r, radius}");
    v->allowOnly({"centre_l", "centre_r", "radius"});
    f.eyeballCenters = {(*v)["centre_l"].vec3(), (*v)["centre_r"].vec3()};
    f.eyeballRadius = (*v)["radius"].number(1e-9, 1e300);
  }
  if (f.points.empty()) f.lines.fail("feature_points", "missing or empty");
  return f;
}

void writeFeaturePointFile(const FeaturePointFile& f, const std::string& path)
{
  json root = json::object();
  root["format"] = "sfae-feature-points";
  root["version"] = 1;
  if (!f.mesh.empty()) root["mesh"] = f.mesh;
  if (f.vertexCount) root["vertex_count"] = *f.vertexCount;
  if (f.snapWarningDistance) root["snap_warning_distance"] = *f.snapWarningDistance;
  json fps = json::object();
  for (const auto& [code, e] : f.points)
  {
    json o = json::object();
    if (e.vertex) o["vertex"] = *e.vertex;
    if (e.position) o["position"] = vec(*e.position);
    fps[featurePointName(code)] = o;
  }
  root["feature_points"] = fps;
  if (!f.parts.empty())
  {
    json parts = json::object();
    for (const auto& [name, sel] : f.parts)
    {
      json l = json::array();
      for (const auto& g : sel.groups)
        l.push_back(g);
      for (const auto& r : sel.ranges)
        l.push_back(json::array({r[0], r[1]}));
      parts[name] = l;
    }
    root["parts"] = parts;
  }
  if (f.fapu)
  {
    json fapu = json::object();
    for (LengthUnit d : kNeutralDistances)
      fapu[std::string(lengthUnitName(d))] = f.fapu->unitLength(d);
    root["fapu"] = fapu;
  }
  if (f.eyeballCenters && f.eyeballRadius)
    root["eyeballs"] = {{"centre_l", vec((*f.eyeballCenters)[0])},
                        {"centre_r", vec((*f.eyeballCenters)[1])},
                        {"radius", *f.eyeballRadius}};
  if (!f.fapOverrides.empty()) root["faps"] = json::parse(f.fapOverrides);
  if (f.areaSmoothingIterations) root["area_smoothing_iterations"] = *f.areaSmoothingIterations;
  if (!f.areas.empty())
  {
    json areas = json::object();
    for (const auto& [name, ids] : f.areas)
      areas[name] = compactIds(ids);
    root["areas"] = areas;
  }
  if (!f.license.empty()) root["license"] = f.license;
  const std::string text = twoLevels(root);
  writeTextAtomically(path, text);
}

} // namespace sfae
