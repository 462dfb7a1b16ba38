#include "sfaeFxCalibration.h"

#include "sfaeJsonDocument.h"
#include "sfaeMath.h"

#include <algorithm>
#include <cmath>

namespace sfae
{
namespace fx
{
namespace
{

Part readPart(const JsonValue& node)
{
  const std::string s = node.oneOf({"both", "positive", "negative"});
  return s == "positive" ? Part::Positive : s == "negative" ? Part::Negative : Part::Both;
}

// {"terms": [{"fap": 12, "weight": 1, "part": "positive"}, ...], "clamp": "positive"}
FapCombination readCombination(const JsonValue& node, Part defaultPart)
{
  FapCombination c;
  node.allowOnly({"terms", "clamp", "full"});
  const JsonValue terms = node["terms"];
  if (terms.size() == 0) terms.fail("at least one term {\"fap\": ..., \"weight\": ...}");
  for (size_t i = 0; i < terms.size(); ++i)
  {
    const JsonValue t = terms[i];
    t.allowOnly({"fap", "weight", "part", "max"});
    FapCombination::Term term;
    term.fap = t["fap"].fapNumber();
    const FapInfo& info = fap(term.fap);
    if (info.kind != FapKind::Translation)
      t["fap"].fail("a translational FAP (FAP " + std::to_string(term.fap) + " is not)");
    term.weight = t.has("weight") ? t["weight"].number() : 1.0;
    term.part = t.has("part") ? readPart(t["part"]) : defaultPart;
    if (t.has("max")) term.max = t["max"].positive();
    c.terms.push_back(term);
  }
  if (node.has("clamp"))
  {
    const std::string clamp = node["clamp"].oneOf({"none", "positive", "negative"});
    c.clamp = clamp == "positive"   ? Part::Positive
              : clamp == "negative" ? Part::Negative
                                    : Part::Both;
  }
  return c;
}

std::map<std::string, double> readAreaWeights(const JsonValue& node)
{
  std::map<std::string, double> out;
  for (const JsonValue& weight : node.members())
    out[weight.key()] = weight.number(0.0, 1.0);
  if (out.empty()) node.fail("at least one area name with a weight in [0, 1]");
  return out;
}

void checkFormat(const JsonValue& root, const std::string& format)
{
  if (root.has("format") && root["format"].string() != format)
    root["format"].fail("\"" + format + "\"");
  if (root.has("version")) root["version"].integer(1, 1);
}

} // namespace

double FapCombination::evaluate(const double* values) const
{
  double sum = 0;
  for (const Term& t : terms)
  {
    double v = values[t.fap - 1];
    if (t.part == Part::Positive) v = std::max(0.0, v);
    if (t.part == Part::Negative) v = std::min(0.0, v);
    v = std::clamp(v, -t.max, t.max);
    sum += t.weight * v;
  }
  if (clamp == Part::Positive) sum = std::max(0.0, sum);
  if (clamp == Part::Negative) sum = std::min(0.0, sum);
  return sum;
}

FurrowCalibration loadFurrowCalibration(const std::string& path)
{
  const auto file = JsonDocument::load(path);
  const JsonValue root = file->root();
  checkFormat(root, "sfae-furrows");
  root.allowOnly({"format", "version", "furrows"});
  FurrowCalibration cal;
  cal.file = path;
  const JsonValue list = root["furrows"];
  for (size_t i = 0; i < list.size(); ++i)
  {
    const JsonValue f = list[i];
    f.allowOnly({"name", "line_field", "inner_area", "outer_area", "bulge_areas", "feature_point",
                 "radius", "K1", "K2", "drive"});
    FurrowSpec s;
    s.name = f["name"].string();
    s.source = f.source();
    s.lineField = f.has("line_field") ? f["line_field"].string() : "";
    s.innerArea = f["inner_area"].string();
    s.outerArea = f["outer_area"].string();
    s.bulgeAreas = readAreaWeights(f["bulge_areas"]);
    if (s.bulgeAreas.count(s.innerArea))
      f["bulge_areas"].fail("no weight for the inner area '" + s.innerArea +
                            "' (zone A must not bulge)");
    s.featurePoint = f["feature_point"].featurePoint();
    s.radius = f["radius"].length();
    s.K1 = f["K1"].number(0.0, 100.0);
    s.K2 = f["K2"].length();
    s.drive = readCombination(f["drive"], Part::Positive);
    s.driveFull = f["drive"]["full"].positive();
    cal.furrows.push_back(std::move(s));
  }
  return cal;
}

WrinkleCalibration loadWrinkleCalibration(const std::string& path)
{
  const auto file = JsonDocument::load(path);
  const JsonValue root = file->root();
  checkFormat(root, "sfae-wrinkles");
  root.allowOnly({"format", "version", "period_rows", "phase", "waves", "tilt_per_unit", "max_tilt",
                  "fade_rows_bottom", "fade_rows_top", "fade_side_u", "midline_blend_u", "left",
                  "right", "mask_array", "patches"});
  WrinkleCalibration c;
  c.file = path;
  // Below 2 rows per period the grid cannot show a wave (its vertices would sample it at most
  // twice a period).
  auto readWave = [](const JsonValue& node, bool withWeight)
  {
    WrinkleCalibration::Wave w;
    w.periodRows = node["period_rows"].number(2.0, 1000.0);
    w.phase = node.has("phase") ? node["phase"].number(-1.0, 1.0) : 0.0;
    if (withWeight) w.weight = node["weight"].number(-100.0, 100.0);
    return w;
  };
  if (root.has("waves"))
  {
    if (root.has("period_rows") || root.has("phase"))
      root["waves"].fail("either \"waves\" or \"period_rows\"/\"phase\", not both");
    const JsonValue list = root["waves"];
    if (!list.isArray() || list.size() == 0)
      list.fail("a non-empty array of {\"period_rows\", \"phase\", \"weight\"}");
    double total = 0;
    for (size_t i = 0; i < list.size(); ++i)
    {
      list[i].allowOnly({"period_rows", "phase", "weight"});
      c.waves.push_back(readWave(list[i], true));
      total += std::abs(c.waves.back().weight);
    }
    if (!(total > 0)) list.fail("at least one wave with a non-zero weight");
  }
  else
  {
    c.waves.push_back(readWave(root, false));
  }
  c.tiltPerUnit = root["tilt_per_unit"].number(0.0, 1.0);
  c.maxTilt = root["max_tilt"].number(0.0, 1.2); // beyond ~70 degrees a normal flips sides
  c.fadeRowsBottom = root["fade_rows_bottom"].number(0.0, 1000.0);
  c.fadeRowsTop = root["fade_rows_top"].number(0.0, 1000.0);
  c.fadeSideU = root["fade_side_u"].number(0.0, 1.0);
  c.midlineBlendU = root["midline_blend_u"].number(0.0, 1.0);
  if (root.has("mask_array")) c.maskArray = root["mask_array"].string();
  c.left = readCombination(root["left"], Part::Positive);
  c.right = readCombination(root["right"], Part::Positive);
  if (root.has("patches"))
  {
    const JsonValue list = root["patches"];
    if (!list.isArray()) list.fail("an array of wrinkle patches");
    for (size_t i = 0; i < list.size(); ++i)
    {
      const JsonValue d = list[i];
      d.allowOnly({"name", "from", "to", "along", "half_width", "fade", "period", "phase", "areas",
                   "tilt_per_unit", "max_tilt", "intensity"});
      WrinkleCalibration::Patch pt;
      pt.name = d["name"].string();
      pt.source = d.source();
      const auto points = [](const JsonValue& node)
      {
        std::vector<int> codes;
        if (node.isString())
          codes.push_back(node.featurePoint());
        else if (node.isArray() && node.size() > 0)
          for (size_t k = 0; k < node.size(); ++k)
            codes.push_back(node[k].featurePoint());
        else
          node.fail("a feature point (\"9.12\") or a non-empty list of them (their mean)");
        return codes;
      };
      pt.from = points(d["from"]);
      pt.to = points(d["to"]);
      const JsonValue along = d["along"];
      if (!along.isArray() || along.size() != 2) along.fail("[start, end] along the axis");
      pt.along = {along[size_t(0)].length(-1000.0, 1000.0),
                  along[size_t(1)].length(-1000.0, 1000.0)};
      pt.halfWidth = d["half_width"].length();
      pt.fade = d.has("fade") ? d["fade"].number(0.0, 0.5) : 0.3;
      pt.period = d["period"].length();
      if (!(pt.period.value > 0)) d["period"].fail("a wrinkle spacing greater than 0");
      pt.phase = d.has("phase") ? d["phase"].number(-1.0, 1.0) : 0.0;
      pt.areas = readAreaWeights(d["areas"]);
      pt.tiltPerUnit = d["tilt_per_unit"].number(0.0, 1.0);
      pt.maxTilt = d["max_tilt"].number(0.0, 1.2);
      pt.intensity = readCombination(d["intensity"], Part::Positive);
      c.patches.push_back(std::move(pt));
    }
  }
  return c;
}

AuxiliaryCalibration loadAuxiliaryCalibration(const std::string& path)
{
  const auto file = JsonDocument::load(path);
  const JsonValue root = file->root();
  checkFormat(root, "sfae-auxiliary");
  root.allowOnly({"format", "version", "deformations", "feature_point_pin"});
  AuxiliaryCalibration cal;
  cal.file = path;
  if (root.has("feature_point_pin")) cal.featurePointPin = root["feature_point_pin"].length();
  const JsonValue list = root["deformations"];
  for (size_t i = 0; i < list.size(); ++i)
  {
    const JsonValue d = list[i];
    d.allowOnly({"name", "region", "direction", "intensity", "unit", "scale"});
    AuxiliarySpec s;
    s.name = d["name"].string();
    s.source = d.source();
    const JsonValue region = d["region"];
    region.allowOnly({"centre", "offset", "radii", "areas", "side", "midline_fade"});
    const JsonValue centre = region["centre"];
    if (centre.isString())
    {
      s.centreFeaturePoints.push_back(centre.featurePoint());
    }
    else if (centre.isArray() && centre.size() > 0 && centre[size_t(0)].isString())
    {
      for (size_t k = 0; k < centre.size(); ++k)
        s.centreFeaturePoints.push_back(centre[k].featurePoint());
    }
    else if (centre.isArray())
    {
      s.centrePosition = centre.vec3();
    }
    else
    {
      centre.fail("a feature point (\"4.1\"), a list of them (their mean) or a position [x, y, z]");
    }
    if (region.has("offset")) s.centreOffset = region["offset"].vec3();
    const JsonValue radii = region["radii"];
    if (radii.size() != 3) radii.fail("3 semi-axes (x, y, z)");
    for (size_t k = 0; k < 3; ++k)
      s.radii[k] = radii[k].length();
    s.areas = readAreaWeights(region["areas"]);
    if (region.has("side"))
    {
      const std::string side = region["side"].oneOf({"left", "right", "both"});
      s.side = side == "left" ? 1 : side == "right" ? -1 : 0;
    }
    if (region.has("midline_fade"))
    {
      if (s.side == 0)
        region["midline_fade"].fail("no midline_fade without \"side\": \"left\" or \"right\"");
      s.midlineFade = region["midline_fade"].length();
    }

    const JsonValue dir = d["direction"];
    if (dir.isString())
    {
      dir.oneOf({"normal"});
      s.alongNormal = true;
    }
    else
    {
      s.direction = dir.vec3();
      const double n = vec3::norm(s.direction);
      if (!(n > 0)) dir.fail("a non-zero vector or \"normal\"");
      for (double& c : s.direction)
        c /= n;
    }
    s.intensity = readCombination(d["intensity"], Part::Both);
    // The FAPU of the five distances, named as sfaeMpeg4Tables names them.
    const FapUnit units[] = {FapUnit::IRISD, FapUnit::ES, FapUnit::ENS, FapUnit::MNS, FapUnit::MW};
    std::vector<std::string> names;
    for (FapUnit u : units)
      names.emplace_back(unitName(u));
    const std::string unit = d["unit"].oneOf(names);
    for (FapUnit u : units)
      if (unitName(u) == unit) s.unit = u;
    s.scale = d.has("scale") ? d["scale"].number(-100.0, 100.0) : 1.0;
    cal.deformations.push_back(std::move(s));
  }
  return cal;
}

} // namespace fx
} // namespace sfae
