#include "sfaeRigConfig.h"

#include "sfaeMath.h"
#include "sfaeMpeg4Tables.h"

#include <cmath>

namespace sfae
{
namespace
{

std::vector<std::string> names(const JsonValue& v)
{
  if (!v.isArray()) v.fail("an array of names, got " + JsonValue::describe(v.json()));
  std::vector<std::string> out;
  for (const JsonValue& e : v.elements())
    out.push_back(e.string());
  return out;
}

RigFade readFade(const JsonValue& v, int axis)
{
  v.allowOnly({"fp", "full", "zero", "unit"});
  RigFade f;
  f.axis = axis;
  f.featurePoint = v["fp"].featurePoint();
  f.full = v["full"].number();
  f.zero = v["zero"].number();
  if (f.full == f.zero) v.error("full and zero must differ");
  if (const auto unit = v.optional("unit")) f.unit = unit->lengthUnit();
  return f;
}

int claim(RigConfig& cfg, const JsonValue& v)
{
  const int n = v.fapNumber();
  if (cfg.rigidFaps[n - 1]) v.error("FAP used twice in rigid.json");
  cfg.rigidFaps[n - 1] = true;
  return n;
}

void readJaw(RigConfig& cfg, const JsonValue& j)
{
  j.allowOnly({"open", "thrust", "shift", "reference_fp", "hinge", "smoothing_iterations",
               "neutral_relative_faps", "areas"});
  RigJaw& jaw = cfg.jaw;
  jaw.openFap = claim(cfg, j["open"]);
  jaw.thrustFap = claim(cfg, j["thrust"]);
  jaw.shiftFap = claim(cfg, j["shift"]);
  jaw.referenceFp = j["reference_fp"].featurePoint();
  const JsonValue hinge = j["hinge"];
  hinge.allowOnly({"fps", "offset", "unit", "axis"});
  const JsonValue fps = hinge["fps"];
  if (!fps.isArray() || fps.size() == 0) fps.fail("a list of feature points (\"10.7\", ...)");
  for (const JsonValue& fp : fps.elements())
    jaw.hingeFps.push_back(fp.featurePoint());
  jaw.hingeOffset = hinge["offset"].vec3();
  if (const auto unit = hinge.optional("unit")) jaw.hingeOffsetUnit = unit->lengthUnit();
  const JsonValue axis = hinge["axis"];
  jaw.axis = axis.vec3();
  const double len = vec3::norm(jaw.axis);
  if (!(len > 1e-9)) axis.error("must not be zero");
  for (double& a : jaw.axis)
    a /= len;
  if (const auto it = j.optional("smoothing_iterations"))
    jaw.smoothingIterations = it->integer(0, 100);
  const JsonValue areas = j["areas"];
  if (!areas.isObject()) areas.fail("{area name: weight}");
  for (const JsonValue& entry : areas.members())
  {
    RigJawArea a;
    if (entry.isNumber())
      a.weight = entry.number(0, 1);
    else if (entry.isObject())
    {
      entry.allowOnly({"weight", "fade_y", "fade_z"});
      a.weight = entry["weight"].number(0, 1);
      if (const auto f = entry.optional("fade_y")) a.fades.push_back(readFade(*f, 1));
      if (const auto f = entry.optional("fade_z")) a.fades.push_back(readFade(*f, 2));
    }
    else
      entry.fail("a weight or {weight, fade_y, fade_z}");
    jaw.areas[entry.key()] = a;
  }
  if (const auto list = j.optional("neutral_relative_faps"))
  {
    if (!list->isArray()) list->fail("a list of FAP names");
    for (const JsonValue& v : list->elements())
    {
      const int n = v.fapNumber();
      if (fap(n).kind != FapKind::Translation || cfg.rigidFaps[n - 1])
        v.fail("a translational FAP of influence.json");
      jaw.neutralRelative[n - 1] = true;
    }
  }
}

void readEyes(RigConfig& cfg, const JsonValue& e)
{
  e.allowOnly({"eyeballs", "lid_clearance", "unit", "pupil_min_fraction", "pupil_max_fraction"});
  const JsonValue list = e["eyeballs"];
  // None is a model without eyes (the test lattice); a face has both.
  if (!list.isArray() || (list.size() != 2 && list.size() != 0))
    list.fail("two entries (left, right), or none");
  for (std::size_t i = 0; i < list.size(); ++i)
  {
    const JsonValue v = list[i];
    v.allowOnly({"part", "iris_area", "pupil_area", "lid_areas", "yaw", "pitch", "thrust", "dilate",
                 "pupil_fp"});
    RigEye eye;
    eye.centreIndex = static_cast<int>(i);
    eye.part = v["part"].string();
    eye.irisArea = v["iris_area"].string();
    eye.pupilArea = v["pupil_area"].string();
    eye.lidAreas = names(v["lid_areas"]);
    eye.yawFap = claim(cfg, v["yaw"]);
    eye.pitchFap = claim(cfg, v["pitch"]);
    eye.thrustFap = claim(cfg, v["thrust"]);
    eye.dilateFap = claim(cfg, v["dilate"]);
    eye.pupilFp = v["pupil_fp"].featurePoint();
    // The rotation FAPs of the eyes must really be the rotations the code applies.
    if (fap(eye.yawFap).kind != FapKind::Rotation) v["yaw"].fail("a rotation FAP");
    if (fap(eye.pitchFap).kind != FapKind::Rotation) v["pitch"].fail("a rotation FAP");
    if (fap(eye.dilateFap).kind != FapKind::Dilation) v["dilate"].fail("a pupil dilation FAP");
    cfg.eyes.push_back(eye);
  }
  cfg.lidClearance = e["lid_clearance"].number(0, 1);
  cfg.eyeLengthUnit = e["unit"].lengthUnit();
  cfg.pupilMinFraction = e["pupil_min_fraction"].number(0.01, 0.99);
  cfg.pupilMaxFraction = e["pupil_max_fraction"].number(0.01, 0.99);
  if (cfg.pupilMinFraction >= cfg.pupilMaxFraction)
    e["pupil_min_fraction"].error("must be below pupil_max_fraction");
}

void readLips(RigConfig& cfg, const JsonValue& l)
{
  l.allowOnly({"upper_areas", "lower_areas", "upper_teeth_part", "lower_teeth_part", "clearance",
               "cell", "unit", "contact_pairs"});
  cfg.lips.upperAreas = names(l["upper_areas"]);
  cfg.lips.lowerAreas = names(l["lower_areas"]);
  cfg.lips.upperTeethPart = l["upper_teeth_part"].string();
  cfg.lips.lowerTeethPart = l["lower_teeth_part"].string();
  cfg.lips.clearance = l["clearance"].number(0, 1);
  cfg.lips.cell = l["cell"].number(0.001, 1);
  cfg.lips.unit = l["unit"].lengthUnit();
  if (const auto pairs = l.optional("contact_pairs"))
  {
    if (!pairs->isArray()) pairs->fail("[top, bottom] pairs");
    for (const JsonValue& p : pairs->elements())
    {
      if (!p.isArray() || p.size() != 2) p.fail("[top, bottom]");
      std::array<int, 2> pair{};
      for (std::size_t k = 0; k < 2; ++k)
      {
        pair[k] = p[k].fapNumber();
        // top moves its point down for positive values, bottom up: top + bottom > 0 closes.
        const double y = fap(pair[k]).direction.y;
        if (fap(pair[k]).kind != FapKind::Translation || (k == 0 ? y >= 0 : y <= 0))
          p.fail(k == 0 ? "a FAP that moves the upper lip down"
                        : "a FAP that moves the lower lip up");
      }
      // Both must measure along y in the same unit, so top + bottom is the change of the gap.
      if (fap(pair[0]).unit != fap(pair[1]).unit) p.error("the two FAPs must share a unit");
      cfg.lips.contactPairs.push_back(pair);
    }
  }
}

void readTongue(RigConfig& cfg, const JsonValue& t)
{
  t.allowOnly({"roll", "area", "axis_fp", "left_fp", "right_fp"});
  const int n = claim(cfg, t["roll"]);
  if (fap(n).kind != FapKind::TongueRoll) t["roll"].fail("the tongue roll FAP");
  cfg.tongue.rollFap = n;
  cfg.tongue.area = t["area"].string();
  cfg.tongue.axisFp = t["axis_fp"].featurePoint();
  cfg.tongue.leftFp = t["left_fp"].featurePoint();
  cfg.tongue.rightFp = t["right_fp"].featurePoint();
}

void readRelaxation(RigRelaxation& relaxation, const JsonValue& r)
{
  r.allowOnly({"max_turn_deg", "rings", "max_iterations", "pin_fraction", "max_extra_rings",
               "max_triangles", "untangle_iterations", "max_stretch"});
  relaxation.enabled = true;
  relaxation.maxTurnDegrees = r["max_turn_deg"].number(1, 179);
  relaxation.rings = r["rings"].integer(0, 20);
  relaxation.maxIterations = r["max_iterations"].integer(0, 10000);
  relaxation.pinFraction = r["pin_fraction"].number(0, 1);
  relaxation.maxExtraRings = r["max_extra_rings"].integer(0, 1000);
  relaxation.maxTriangles = r["max_triangles"].integer(0, 1000000000);
  if (const auto it = r.optional("untangle_iterations"))
    relaxation.untangleIterations = it->integer(0, 10000);
  if (const auto it = r.optional("max_stretch")) relaxation.maxStretch = it->number(1, 1000);
}
} // namespace

RigConfig loadRigConfig(const std::string& path)
{
  const auto document = JsonDocument::load(path);
  const JsonValue root = document->root();
  root.allowOnly({"jaw", "eyes", "lips", "tongue", "relaxation"});
  RigConfig cfg;
  cfg.file = path;
  cfg.lines = document->lines();
  readJaw(cfg, root["jaw"]);
  readEyes(cfg, root["eyes"]);
  readLips(cfg, root["lips"]);
  readTongue(cfg, root["tongue"]);
  if (const auto r = root.optional("relaxation")) readRelaxation(cfg.relaxation, *r);
  return cfg;
}

} // namespace sfae
