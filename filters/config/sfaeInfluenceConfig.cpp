#include "sfaeInfluenceConfig.h"

#include "sfaeMpeg4Tables.h"

namespace sfae
{
namespace
{

// Fills `spec` from `entry`, keys absent in `entry` keeping what `spec` already holds (the
// "default" block is read first, then each FAP's entry over a copy of it).
void readSpec(const JsonValue& entry, InfluenceSpec& spec)
{
  entry.allowOnly({"radii", "unit", "rotate_deg", "areas", "other_areas", "spill"});
  if (const auto radii = entry.optional("radii"))
  {
    spec.radii = radii->vec3();
    for (double r : spec.radii)
      if (!(r > 0)) radii->error("radii must be positive");
  }
  if (const auto unit = entry.optional("unit")) spec.radiiUnit = unit->lengthUnit();
  if (const auto rotation = entry.optional("rotate_deg")) spec.rotationDeg = rotation->vec3();
  if (const auto areas = entry.optional("areas"))
  {
    if (!areas->isObject()) areas->fail("an object {area name: weight}");
    spec.areas.clear();
    for (const JsonValue& a : areas->members())
      spec.areas[a.key()] = a.number(0.0, 2.0);
  }
  if (const auto other = entry.optional("other_areas")) spec.otherAreas = other->number(0.0, 2.0);
  if (const auto spill = entry.optional("spill"))
  {
    if (!spill->isObject()) spill->fail("an object {areas: [names], width}");
    spill->allowOnly({"areas", "width"});
    spec.spillAreas.clear();
    spec.spillWidth = 0;
    if (const auto areas = spill->optional("areas"))
    {
      if (!areas->isArray()) areas->fail("a list of area names");
      for (const JsonValue& name : areas->elements())
        spec.spillAreas.push_back(name.string());
    }
    if (const auto width = spill->optional("width")) spec.spillWidth = width->number(0.0, 10.0);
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
    m.areas[mirrorAreaName(name)] = w;
  for (std::string& name : m.spillAreas)
    name = mirrorAreaName(name);
  m.mirrored = true;
  return m;
}
std::vector<InfluenceConfig::CoupledLimit>
coupledLimitsOf(const JsonValue& node, const std::map<int, std::array<double, 2>>& limits)
{
  if (!node.isObject()) node.fail("{FAP name: {\"low\"|\"high\": {\"by\": FAP, \"points\": ...}}}");
  std::vector<InfluenceConfig::CoupledLimit> out;
  for (const JsonValue& f : node.members())
  {
    const int n = f.keyFapNumber();
    if (!limits.count(n)) f.error("the FAP has no entry under 'limits'");
    if (!f.isObject()) f.fail("{\"low\"|\"high\": {...}}");
    f.allowOnly({"low", "high"});
    for (const JsonValue& s : f.members())
    {
      s.allowOnly({"by", "points"});
      InfluenceConfig::CoupledLimit c;
      c.fap = n;
      c.side = s.key() == "low" ? 0 : 1;
      c.by = s["by"].fapNumber();
      if (c.by == n) s["by"].error("a FAP cannot limit itself");
      const JsonValue points = s["points"];
      if (!points.isArray() || points.size() == 0) points.fail("[[value of 'by', limit], ...]");
      for (const JsonValue& p : points.elements())
      {
        if (!p.isArray() || p.size() != 2) p.fail("[value of 'by', limit]");
        const double x = p[std::size_t(0)].number(-1e7, 1e7);
        const double y =
            c.side == 0 ? p[std::size_t(1)].number(-1e7, 0) : p[std::size_t(1)].number(0, 1e7);
        if (!c.points.empty() && !(x > c.points.back()[0]))
          p.error("the values of 'by' must increase");
        c.points.push_back({x, y});
      }
      out.push_back(c);
    }
  }
  // One level only: a coupled limit is evaluated from values that are already final.
  for (const auto& c : out)
    for (const auto& d : out)
      if (d.fap == c.by)
        node[std::string(fap(c.by).name)].error(
            "limits another FAP's limit and is itself limited by one");
  return out;
}

} // namespace

std::string mirrorAreaName(const std::string& name)
{
  const auto n = name.size();
  if (n > 2 && name[n - 2] == '_' && name[n - 1] == 'l') return name.substr(0, n - 1) + "r";
  if (n > 2 && name[n - 2] == '_' && name[n - 1] == 'r') return name.substr(0, n - 1) + "l";
  return name;
}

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
  const auto document = JsonDocument::load(path);
  const JsonValue root = document->root();
  root.allowOnly({"area_smoothing_iterations", "limits", "coupled_limits", "overlap_groups",
                  "fp_area_blend", "limit_knee", "flow", "only_listed", "default", "faps"});
  InfluenceConfig cfg;
  cfg.file = path;
  cfg.lines = document->lines();
  if (const auto it = root.optional("area_smoothing_iterations"))
    cfg.smoothingIterations = it->integer(0, 100);
  if (const auto limits = root.optional("limits"))
  {
    if (!limits->isObject()) limits->fail("{FAP name: [lo, hi]}");
    for (const JsonValue& l : limits->members())
    {
      const int n = l.keyFapNumber();
      if (!l.isArray() || l.size() != 2) l.fail("[lo, hi]");
      const double lo = l[std::size_t(0)].number(-1e7, 0);
      const double hi = l[std::size_t(1)].number(0, 1e7);
      cfg.limits[n] = {lo, hi};
    }
  }
  if (const auto coupled = root.optional("coupled_limits"))
    cfg.coupledLimits = coupledLimitsOf(*coupled, cfg.limits);
  if (const auto groups = root.optional("overlap_groups"))
  {
    if (!groups->isArray()) groups->fail("[[group, ...], ...]");
    for (const JsonValue& list : groups->elements())
    {
      if (!list.isArray() || list.size() == 0)
        list.fail("a list of feature-point groups (2 for 2.x, ...)");
      std::vector<int> ids;
      for (const JsonValue& g : list.elements())
        ids.push_back(g.integer(2, 11));
      cfg.overlapGroups.push_back(ids);
    }
  }
  if (const auto it = root.optional("fp_area_blend")) cfg.fpAreaBlend = it->number(0, 64);
  if (const auto it = root.optional("limit_knee")) cfg.limitKnee = it->number(0.1, 1);
  if (const auto flow = root.optional("flow"))
  {
    if (!flow->isObject()) flow->fail("{max_step, max_steps}");
    flow->allowOnly({"max_step", "max_steps"});
    cfg.flowStep = (*flow)["max_step"].number(0, 10);
    cfg.flowMaxSteps = (*flow)["max_steps"].integer(1, 256);
  }

  // A test model with a few feature points (the lattice) lists only the FAPs it shows; the rest
  // move nothing. A face leaves it false, so a FAP forgotten in the file is an error.
  bool onlyListed = false;
  if (const auto it = root.optional("only_listed")) onlyListed = it->boolean();

  InfluenceSpec defaults;
  defaults.radii = {1, 1, 1};
  if (const auto it = root.optional("default")) readSpec(*it, defaults);

  const JsonValue faps = root["faps"];
  if (!faps.isObject()) faps.fail("an object keyed by FAP name");
  for (const JsonValue& entry : faps.members())
  {
    const int n = entry.keyFapNumber();
    const FapInfo& info = fap(n);
    if (info.kind != FapKind::Translation)
      entry.error("FAP " + std::to_string(n) + " is not translational");
    if (rigidFaps[n - 1]) entry.error("FAP " + std::string(info.name) + " is rigid (rigid.json)");
    InfluenceSpec spec = defaults;
    spec.fap = n;
    readSpec(entry, spec);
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
      cfg.lines.fail("faps." + std::string(f.name),
                     "missing (every translational FAP not in rigid.json needs an entry here, "
                     "or its left/right twin does)");
  }
  return cfg;
}

} // namespace sfae
