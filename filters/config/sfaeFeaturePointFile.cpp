#include "sfaeFeaturePointFile.h"

#include "sfaeDiagnostics.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeRigJson.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace sfae
{
namespace
{
using nlohmann::json;

long long vertexId(const json& v, const std::string& file, const std::string& key)
{
  if (!v.is_number_integer() || v.get<long long>() < 0)
    rigjson::fail(file, key, "expected a vertex id (an integer >= 0)");
  return v.get<long long>();
}

// A list of ids where [a, b] (two integers) stands for the inclusive range a..b.
std::vector<std::array<long long, 2>> idRanges(const json& v, const std::string& file,
                                               const std::string& key)
{
  if (!v.is_array()) rigjson::fail(file, key, "expected a list of vertex ids or [first, last]");
  std::vector<std::array<long long, 2>> out;
  for (size_t i = 0; i < v.size(); ++i)
  {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (v[i].is_array())
    {
      if (v[i].size() != 2) rigjson::fail(file, k, "a range is [first, last]");
      const long long a = vertexId(v[i][0], file, k), b = vertexId(v[i][1], file, k);
      if (b < a) rigjson::fail(file, k, "range [first, last] with last < first");
      out.push_back({a, b});
    }
    else
    {
      const long long a = vertexId(v[i], file, k);
      out.push_back({a, a});
    }
  }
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
  const json root = rigjson::loadFile(path);
  FeaturePointFile f;
  f.path = path;
  if (!root.is_object()) rigjson::fail(path, "(root)", "expected an object");
  for (auto it = root.begin(); it != root.end(); ++it)
  {
    const std::string& k = it.key();
    const json& v = *it;
    if (k == "_doc" || k == "$schema" || k == "format" || k == "version")
      continue;
    else if (k == "mesh")
      f.mesh = rigjson::text(v, path, k);
    else if (k == "license")
      f.license = rigjson::text(v, path, k);
    else if (k == "vertex_count")
      f.vertexCount = vertexId(v, path, k);
    else if (k == "snap_warning_distance")
      f.snapWarningDistance = rigjson::number(v, path, k, 0.0);
    else if (k == "feature_points")
    {
      if (!v.is_object()) rigjson::fail(path, k, "expected an object keyed by FP (\"2.1\")");
      std::map<int, std::string> keyOfCode; // "2.1" and "2.01" are two keys, one point
      for (auto p = v.begin(); p != v.end(); ++p)
      {
        const std::string key = k + "." + p.key();
        if (p.key() == "_doc") continue;
        const int code = rigjson::featurePointCode(json(p.key()), path, key);
        FeaturePointEntry e;
        if (p->is_number_integer())
          e.vertex = vertexId(*p, path, key);
        else if (p->is_array())
          e.position = rigjson::vec3(*p, path, key);
        else if (p->is_object())
        {
          for (auto q = p->begin(); q != p->end(); ++q)
          {
            if (q.key() == "vertex")
              e.vertex = vertexId(*q, path, key + ".vertex");
            else if (q.key() == "position")
              e.position = rigjson::vec3(*q, path, key + ".position");
            else if (q.key() != "_doc")
              rigjson::fail(path, key + "." + q.key(), "unknown key (expected vertex, position)");
          }
          if (!e.vertex && !e.position)
            rigjson::fail(path, key, "give a vertex id, a position or both");
        }
        else
          rigjson::fail(path, key,
                        "expected a vertex id, a position [x, y, z] or {vertex, position}");
        const auto [first, fresh] = keyOfCode.emplace(code, p.key());
        if (!fresh)
          rigjson::fail(path, key,
                        "feature point " + featurePointName(code) + " is given twice (as '" +
                            first->second + "' and '" + p.key() + "')");
        f.points[code] = e;
      }
    }
    else if (k == "parts")
    {
      if (!v.is_object()) rigjson::fail(path, k, "expected an object keyed by part");
      const auto& keys = featurePointFilePartKeys();
      for (auto p = v.begin(); p != v.end(); ++p)
      {
        const std::string key = k + "." + p.key();
        if (std::find(keys.begin(), keys.end(), p.key()) == keys.end())
          rigjson::fail(path, key,
                        "unknown part (expected skin, eyeball_l, eyeball_r, teeth_upper, "
                        "teeth_lower, tongue, cavity, teeth or drop)");
        if (!p->is_array()) rigjson::fail(path, key, "expected a list of group names and ranges");
        PartSelection sel;
        for (size_t i = 0; i < p->size(); ++i)
        {
          const json& e = (*p)[i];
          const std::string ek = key + "[" + std::to_string(i) + "]";
          if (e.is_string())
            sel.groups.push_back(e.get<std::string>());
          else
          {
            auto r = idRanges(json::array({e}), path, ek);
            sel.ranges.push_back(r[0]);
          }
        }
        f.parts[p.key()] = sel;
      }
    }
    else if (k == "areas")
    {
      if (!v.is_object()) rigjson::fail(path, k, "expected an object keyed by specific area");
      for (auto a = v.begin(); a != v.end(); ++a)
      {
        std::vector<long long> ids;
        for (const auto& r : idRanges(*a, path, k + "." + a.key()))
          for (long long i = r[0]; i <= r[1]; ++i)
            ids.push_back(i);
        f.areas[a.key()] = ids;
      }
    }
    else if (k == "faps")
    {
      if (!v.is_object()) rigjson::fail(path, k, "expected an object keyed by FAP name");
      for (auto p = v.begin(); p != v.end(); ++p)
      {
        rigjson::fapNumber(p.key(), path, k + "." + p.key());
        if (!p->is_object()) rigjson::fail(path, k + "." + p.key(), "expected an object");
      }
      f.fapOverrides = v.dump();
    }
    else if (k == "area_smoothing_iterations")
      f.areaSmoothingIterations = static_cast<int>(rigjson::number(v, path, k, 0, 100));
    else if (k == "fapu")
    {
      const json& u = v;
      if (!u.is_object()) rigjson::fail(path, k, "expected {IRISD0, ES0, ENS0, MNS0, MW0}");
      auto get = [&](const char* name)
      { return rigjson::number(rigjson::member(u, name, path, k), path, k + "." + name, 1e-9); };
      f.fapu = Fapu{get("IRISD0"), get("ES0"), get("ENS0"), get("MNS0"), get("MW0")};
    }
    else if (k == "eyeballs")
    {
      if (!v.is_object()) rigjson::fail(path, k, "expected {centre_l, centre_r, radius}");
      f.eyeballCenters = {
          rigjson::vec3(rigjson::member(v, "centre_l", path, k), path, k + ".centre_l"),
          rigjson::vec3(rigjson::member(v, "centre_r", path, k), path, k + ".centre_r")};
      f.eyeballRadius =
          rigjson::number(rigjson::member(v, "radius", path, k), path, k + ".radius", 1e-9);
    }
    else
      rigjson::fail(path, k,
                    "unknown key (expected mesh, vertex_count, snap_warning_distance, "
                    "feature_points, parts, areas, faps, area_smoothing_iterations, fapu, "
                    "eyeballs, license)");
  }
  if (f.points.empty()) rigjson::fail(path, "feature_points", "missing or empty");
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
    root["fapu"] = {{"IRISD0", f.fapu->IRISD0},
                    {"ES0", f.fapu->ES0},
                    {"ENS0", f.fapu->ENS0},
                    {"MNS0", f.fapu->MNS0},
                    {"MW0", f.fapu->MW0}};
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
