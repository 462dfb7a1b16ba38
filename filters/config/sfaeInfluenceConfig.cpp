#include "sfaeInfluenceConfig.h"

#include "sfaeMpeg4Tables.h"
#include "sfaeRigJson.h"

namespace sfae
{
namespace
{
using nlohmann::json;

// Fills `spec` from `entry`, keys absent in `entry` keeping what `spec` already holds (the
// "default" block is read first, then each FAP's entry over a copy of it).
void readSpec(const json& entry, const std::string& file, const std::string& key,
              InfluenceSpec& spec)
{
  if (!entry.is_object()) rigjson::fail(file, key, "expected an object");
  for (auto it = entry.begin(); it != entry.end(); ++it)
  {
    const std::string k = key + "." + it.key();
    if (it.key() == "_doc") continue;
    if (it.key() == "radii")
    {
      spec.radii = rigjson::vec3(*it, file, k);
      for (double r : spec.radii)
        if (!(r > 0)) rigjson::fail(file, k, "radii must be positive");
    }
    else if (it.key() == "unit")
    {
      spec.radiiUnit = rigjson::text(*it, file, k);
      if (!rigjson::isLengthUnit(spec.radiiUnit))
        rigjson::fail(file, k, "expected cm, IRISD0, ES0, ENS0, MNS0 or MW0");
    }
    else if (it.key() == "rotate_deg")
      spec.rotationDeg = rigjson::vec3(*it, file, k);
    else if (it.key() == "areas")
    {
      if (!it->is_object()) rigjson::fail(file, k, "expected an object {area name: weight}");
      spec.areas.clear();
      for (auto a = it->begin(); a != it->end(); ++a)
        spec.areas[a.key()] = rigjson::number(*a, file, k + "." + a.key(), 0.0, 2.0);
    }
    else if (it.key() == "other_areas")
      spec.otherAreas = rigjson::number(*it, file, k, 0.0, 2.0);
    else if (it.key() == "spill")
    {
      if (!it->is_object()) rigjson::fail(file, k, "expected an object {areas: [names], width}");
      spec.spillAreas.clear();
      spec.spillWidth = 0;
      for (auto a = it->begin(); a != it->end(); ++a)
      {
        const std::string ka = k + "." + a.key();
        if (a.key() == "areas")
        {
          if (!a->is_array()) rigjson::fail(file, ka, "expected a list of area names");
          for (const auto& name : *a)
            spec.spillAreas.push_back(rigjson::text(name, file, ka));
        }
        else if (a.key() == "width")
          spec.spillWidth = rigjson::number(*a, file, ka, 0.0, 10.0);
        else
          rigjson::fail(file, ka, "unknown key (expected areas, width)");
      }
    }
    else
      rigjson::fail(file, k,
                    "unknown key (expected radii, unit, rotate_deg, areas, other_areas, spill)");
  }
}

// The right-side twin of a left entry: mirrored in x, so y and z rotations change sign.
InfluenceSpec mirrorSpec(const InfluenceSpec& s, int fap)
{
  InfluenceSpec m = s;
  m.fap = fap;
  m.rotationDeg = {s.rotationDeg[0], -s.rotationDeg[1], -s.rotationDeg[2]};
  m.areas.clear();
  for (const auto& [name, w] : s.areas)
    m.areas[rigjson::mirrorAreaName(name)] = w;
  for (std::string& name : m.spillAreas)
    name = rigjson::mirrorAreaName(name);
  m.mirrored = true;
  return m;
}
std::vector<InfluenceConfig::CoupledLimit>
coupledLimitsOf(const json& node, const std::string& path,
                const std::map<int, std::array<double, 2>>& limits)
{
  if (!node.is_object())
    rigjson::fail(path, "coupled_limits",
                  "expected {FAP name: {\"low\"|\"high\": {\"by\": FAP, \"points\": ...}}}");
  std::vector<InfluenceConfig::CoupledLimit> out;
  for (auto f = node.begin(); f != node.end(); ++f)
  {
    if (f.key() == "_doc") continue;
    const std::string fkey = "coupled_limits." + f.key();
    const int n = rigjson::fapNumber(f.key(), path, fkey);
    if (!limits.count(n)) rigjson::fail(path, fkey, "the FAP has no entry under 'limits'");
    if (!f->is_object()) rigjson::fail(path, fkey, "expected {\"low\"|\"high\": {...}}");
    for (auto s = f->begin(); s != f->end(); ++s)
    {
      const std::string key = fkey + "." + s.key();
      if (s.key() != "low" && s.key() != "high") rigjson::fail(path, key, "expected low or high");
      InfluenceConfig::CoupledLimit c;
      c.fap = n;
      c.side = s.key() == "low" ? 0 : 1;
      c.by = rigjson::fapNumber(rigjson::member(*s, "by", path, key), path, key + ".by");
      if (c.by == n) rigjson::fail(path, key + ".by", "a FAP cannot limit itself");
      const json& points = rigjson::member(*s, "points", path, key);
      if (!points.is_array() || points.empty())
        rigjson::fail(path, key + ".points", "expected [[value of 'by', limit], ...]");
      for (size_t k = 0; k < points.size(); ++k)
      {
        const std::string pkey = key + ".points[" + std::to_string(k) + "]";
        if (!points[k].is_array() || points[k].size() != 2)
          rigjson::fail(path, pkey, "expected [value of 'by', limit]");
        const double x = rigjson::number(points[k][0], path, pkey + "[0]", -1e7, 1e7);
        const double y = c.side == 0 ? rigjson::number(points[k][1], path, pkey + "[1]", -1e7, 0)
                                     : rigjson::number(points[k][1], path, pkey + "[1]", 0, 1e7);
        if (!c.points.empty() && !(x > c.points.back()[0]))
          rigjson::fail(path, pkey, "the values of 'by' must increase");
        c.points.push_back({x, y});
      }
      out.push_back(c);
    }
  }
  // One level only: a coupled limit is evaluated from values that are already final.
  for (const auto& c : out)
    for (const auto& d : out)
      if (d.fap == c.by)
        rigjson::fail(path, "coupled_limits." + std::string(fap(c.by).name),
                      "limits another FAP's limit and is itself limited by one");
  return out;
}

} // namespace

double InfluenceConfig::CoupledLimit::at(double byValue) const
{
  if (byValue <= points.front()[0]) return points.front()[1];
  for (size_t k = 1; k < points.size(); ++k)
    if (byValue <= points[k][0])
    {
      const double t = (byValue - points[k - 1][0]) / (points[k][0] - points[k - 1][0]);
      return points[k - 1][1] + t * (points[k][1] - points[k - 1][1]);
    }
  return points.back()[1];
}

InfluenceConfig loadInfluenceConfig(const std::string& path, const std::array<bool, 68>& rigidFaps)
{
  const json root = rigjson::loadFile(path);
  if (!root.is_object()) rigjson::fail(path, "(root)", "expected an object");
  InfluenceConfig cfg;
  cfg.file = path;
  if (auto it = root.find("area_smoothing_iterations"); it != root.end())
    cfg.smoothingIterations =
        static_cast<int>(rigjson::number(*it, path, "area_smoothing_iterations", 0, 100));
  if (auto it = root.find("limits"); it != root.end())
  {
    if (!it->is_object()) rigjson::fail(path, "limits", "expected {FAP name: [lo, hi]}");
    for (auto l = it->begin(); l != it->end(); ++l)
    {
      if (l.key() == "_doc") continue;
      const std::string key = "limits." + l.key();
      const int n = rigjson::fapNumber(l.key(), path, key);
      if (!l->is_array() || l->size() != 2) rigjson::fail(path, key, "expected [lo, hi]");
      const double lo = rigjson::number((*l)[0], path, key + "[0]", -1e7, 0);
      const double hi = rigjson::number((*l)[1], path, key + "[1]", 0, 1e7);
      cfg.limits[n] = {lo, hi};
    }
  }
  if (auto it = root.find("coupled_limits"); it != root.end())
    cfg.coupledLimits = coupledLimitsOf(*it, path, cfg.limits);
  if (auto it = root.find("overlap_groups"); it != root.end())
  {
    if (!it->is_array()) rigjson::fail(path, "overlap_groups", "expected [[group, ...], ...]");
    for (size_t k = 0; k < it->size(); ++k)
    {
      const std::string key = "overlap_groups[" + std::to_string(k) + "]";
      const auto& list = (*it)[k];
      if (!list.is_array() || list.empty())
        rigjson::fail(path, key, "expected a list of feature-point groups (2 for 2.x, ...)");
      std::vector<int> groups;
      for (size_t j = 0; j < list.size(); ++j)
        groups.push_back(static_cast<int>(
            rigjson::number(list[j], path, key + "[" + std::to_string(j) + "]", 2, 11)));
      cfg.overlapGroups.push_back(groups);
    }
  }
  if (auto it = root.find("fp_area_blend"); it != root.end())
    cfg.fpAreaBlend = rigjson::number(*it, path, "fp_area_blend", 0, 64);
  if (auto it = root.find("limit_knee"); it != root.end())
    cfg.limitKnee = rigjson::number(*it, path, "limit_knee", 0.1, 1);
  if (auto it = root.find("flow"); it != root.end())
  {
    if (!it->is_object()) rigjson::fail(path, "flow", "expected {max_step, max_steps}");
    cfg.flowStep = rigjson::number(rigjson::member(*it, "max_step", path, "flow"), path,
                                   "flow.max_step", 0, 10);
    cfg.flowMaxSteps = static_cast<int>(rigjson::number(
        rigjson::member(*it, "max_steps", path, "flow"), path, "flow.max_steps", 1, 256));
  }

  // A test model with a few feature points (the lattice) lists only the FAPs it shows; the rest
  // move nothing. A face leaves it false, so a FAP forgotten in the file is an error.
  bool onlyListed = false;
  if (auto it = root.find("only_listed"); it != root.end())
  {
    if (!it->is_boolean()) rigjson::fail(path, "only_listed", "expected true or false");
    onlyListed = it->get<bool>();
  }

  InfluenceSpec defaults;
  defaults.radii = {1, 1, 1};
  if (auto it = root.find("default"); it != root.end()) readSpec(*it, path, "default", defaults);

  const json& faps = rigjson::member(root, "faps", path, "");
  if (!faps.is_object()) rigjson::fail(path, "faps", "expected an object keyed by FAP name");
  for (auto it = faps.begin(); it != faps.end(); ++it)
  {
    if (it.key() == "_doc") continue;
    const std::string key = "faps." + it.key();
    const int n = rigjson::fapNumber(it.key(), path, key);
    const FapInfo& info = fap(n);
    if (info.kind != FapKind::Translation)
      rigjson::fail(path, key, "FAP " + std::to_string(n) + " is not translational");
    if (rigidFaps[n - 1])
      rigjson::fail(path, key, "FAP " + std::string(info.name) + " is rigid (rigid.json)");
    InfluenceSpec spec = defaults;
    spec.fap = n;
    readSpec(*it, path, key, spec);
    cfg.faps[n] = spec;
  }
  // A missing side is the mirror of the other one, which keeps the face symmetric by design.
  for (const auto& f : fapTable())
  {
    if (f.kind != FapKind::Translation || rigidFaps[f.number - 1]) continue;
    if (cfg.faps.count(f.number)) continue;
    const int twin = mirrorFap(f.number);
    if (twin != f.number && cfg.faps.count(twin) && !cfg.faps[twin].mirrored)
      cfg.faps[f.number] = mirrorSpec(cfg.faps[twin], f.number);
    else if (!onlyListed)
      rigjson::fail(path, "faps." + std::string(f.name),
                    "missing (every translational FAP not in rigid.json needs an entry here, "
                    "or its left/right twin does)");
  }
  return cfg;
}

} // namespace sfae
