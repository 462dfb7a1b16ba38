#include "sfaeRigConfig.h"

#include "sfaeMath.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeRigJson.h"

#include <cmath>

namespace sfae
{
namespace
{
using nlohmann::json;

std::vector<std::string> names(const json& v, const std::string& file, const std::string& key)
{
  if (!v.is_array()) rigjson::fail(file, key, "expected an array of names");
  std::vector<std::string> out;
  for (size_t i = 0; i < v.size(); ++i)
    out.push_back(rigjson::text(v[i], file, key + "[" + std::to_string(i) + "]"));
  return out;
}

RigFade readFade(const json& v, int axis, const std::string& file, const std::string& key)
{
  RigFade f;
  f.axis = axis;
  f.featurePoint =
      rigjson::featurePointCode(rigjson::member(v, "fp", file, key), file, key + ".fp");
  f.full = rigjson::number(rigjson::member(v, "full", file, key), file, key + ".full");
  f.zero = rigjson::number(rigjson::member(v, "zero", file, key), file, key + ".zero");
  if (f.full == f.zero) rigjson::fail(file, key, "full and zero must differ");
  if (auto it = v.find("unit"); it != v.end())
  {
    f.unit = rigjson::text(*it, file, key + ".unit");
    if (!rigjson::isLengthUnit(f.unit))
      rigjson::fail(file, key + ".unit", "expected cm, IRISD0, ES0, ENS0, MNS0 or MW0");
  }
  return f;
}

int claim(RigConfig& cfg, const json& v, const std::string& key)
{
  const int n = rigjson::fapNumber(v, cfg.file, key);
  if (cfg.rigidFaps[n - 1]) rigjson::fail(cfg.file, key, "FAP used twice in rigid.json");
  cfg.rigidFaps[n - 1] = true;
  return n;
}

void readJaw(RigConfig& cfg, const json& j)
{
  const std::string& file = cfg.file;
  RigJaw& jaw = cfg.jaw;
  jaw.openFap = claim(cfg, rigjson::member(j, "open", file, "jaw"), "jaw.open");
  jaw.thrustFap = claim(cfg, rigjson::member(j, "thrust", file, "jaw"), "jaw.thrust");
  jaw.shiftFap = claim(cfg, rigjson::member(j, "shift", file, "jaw"), "jaw.shift");
  jaw.referenceFp = rigjson::featurePointCode(rigjson::member(j, "reference_fp", file, "jaw"), file,
                                              "jaw.reference_fp");
  const json& hinge = rigjson::member(j, "hinge", file, "jaw");
  const json& fps = rigjson::member(hinge, "fps", file, "jaw.hinge");
  if (!fps.is_array() || fps.empty()) rigjson::fail(file, "jaw.hinge.fps", "expected FP names");
  for (size_t i = 0; i < fps.size(); ++i)
    jaw.hingeFps.push_back(
        rigjson::featurePointCode(fps[i], file, "jaw.hinge.fps[" + std::to_string(i) + "]"));
  jaw.hingeOffset =
      rigjson::vec3(rigjson::member(hinge, "offset", file, "jaw.hinge"), file, "jaw.hinge.offset");
  if (auto it = hinge.find("unit"); it != hinge.end())
  {
    jaw.hingeOffsetUnit = rigjson::text(*it, file, "jaw.hinge.unit");
    if (!rigjson::isLengthUnit(jaw.hingeOffsetUnit))
      rigjson::fail(file, "jaw.hinge.unit", "expected cm, IRISD0, ES0, ENS0, MNS0 or MW0");
  }
  jaw.axis =
      rigjson::vec3(rigjson::member(hinge, "axis", file, "jaw.hinge"), file, "jaw.hinge.axis");
  const double len = vec3::norm(jaw.axis);
  if (!(len > 1e-9)) rigjson::fail(file, "jaw.hinge.axis", "must not be zero");
  for (double& a : jaw.axis)
    a /= len;
  if (auto it = j.find("smoothing_iterations"); it != j.end())
    jaw.smoothingIterations =
        static_cast<int>(rigjson::number(*it, file, "jaw.smoothing_iterations", 0, 100));
  const json& areas = rigjson::member(j, "areas", file, "jaw");
  if (!areas.is_object()) rigjson::fail(file, "jaw.areas", "expected {area name: weight}");
  for (auto it = areas.begin(); it != areas.end(); ++it)
  {
    const std::string key = "jaw.areas." + it.key();
    RigJawArea a;
    if (it->is_number())
      a.weight = rigjson::number(*it, file, key, 0, 1);
    else if (it->is_object())
    {
      a.weight =
          rigjson::number(rigjson::member(*it, "weight", file, key), file, key + ".weight", 0, 1);
      if (auto f = it->find("fade_y"); f != it->end())
        a.fades.push_back(readFade(*f, 1, file, key + ".fade_y"));
      if (auto f = it->find("fade_z"); f != it->end())
        a.fades.push_back(readFade(*f, 2, file, key + ".fade_z"));
    }
    else
      rigjson::fail(file, key, "expected a weight or {weight, fade_y, fade_z}");
    jaw.areas[it.key()] = a;
  }
  if (auto it = j.find("neutral_relative_faps"); it != j.end())
  {
    if (!it->is_array()) rigjson::fail(file, "jaw.neutral_relative_faps", "expected FAP names");
    for (size_t i = 0; i < it->size(); ++i)
    {
      const std::string key = "jaw.neutral_relative_faps[" + std::to_string(i) + "]";
      const int n = rigjson::fapNumber((*it)[i], file, key);
      if (fap(n).kind != FapKind::Translation || cfg.rigidFaps[n - 1])
        rigjson::fail(file, key, "expected a translational FAP of influence.json");
      jaw.neutralRelative[n - 1] = true;
    }
  }
}

/// The "unit" of an object's lengths: cm or a neutral-face distance (so they scale with a head).
std::string lengthUnitOf(const json& object, const std::string& file, const std::string& key)
{
  const std::string unit =
      rigjson::text(rigjson::member(object, "unit", file, key), file, key + ".unit");
  if (!rigjson::isLengthUnit(unit))
    rigjson::fail(file, key + ".unit", "expected cm, IRISD0, ES0, ENS0, MNS0 or MW0");
  return unit;
}

void readEyes(RigConfig& cfg, const json& e)
{
  const std::string& file = cfg.file;
  const json& list = rigjson::member(e, "eyeballs", file, "eyes");
  // None is a model without eyes (the test lattice); a face has both.
  if (!list.is_array() || (list.size() != 2 && !list.empty()))
    rigjson::fail(file, "eyes.eyeballs", "expected two entries (left, right), or none");
  for (size_t i = 0; i < list.size(); ++i)
  {
    const std::string key = "eyes.eyeballs[" + std::to_string(i) + "]";
    const json& v = list[i];
    RigEye eye;
    eye.centreIndex = static_cast<int>(i);
    eye.part = rigjson::text(rigjson::member(v, "part", file, key), file, key + ".part");
    eye.irisArea =
        rigjson::text(rigjson::member(v, "iris_area", file, key), file, key + ".iris_area");
    eye.pupilArea =
        rigjson::text(rigjson::member(v, "pupil_area", file, key), file, key + ".pupil_area");
    eye.lidAreas = names(rigjson::member(v, "lid_areas", file, key), file, key + ".lid_areas");
    eye.yawFap = claim(cfg, rigjson::member(v, "yaw", file, key), key + ".yaw");
    eye.pitchFap = claim(cfg, rigjson::member(v, "pitch", file, key), key + ".pitch");
    eye.thrustFap = claim(cfg, rigjson::member(v, "thrust", file, key), key + ".thrust");
    eye.dilateFap = claim(cfg, rigjson::member(v, "dilate", file, key), key + ".dilate");
    eye.pupilFp = rigjson::featurePointCode(rigjson::member(v, "pupil_fp", file, key), file,
                                            key + ".pupil_fp");
    cfg.eyes.push_back(eye);
  }
  cfg.lidClearance = rigjson::number(rigjson::member(e, "lid_clearance", file, "eyes"), file,
                                     "eyes.lid_clearance", 0, 1);
  cfg.eyeLengthUnit = lengthUnitOf(e, file, "eyes");
  cfg.pupilMinFraction = rigjson::number(rigjson::member(e, "pupil_min_fraction", file, "eyes"),
                                         file, "eyes.pupil_min_fraction", 0.01, 0.99);
  cfg.pupilMaxFraction = rigjson::number(rigjson::member(e, "pupil_max_fraction", file, "eyes"),
                                         file, "eyes.pupil_max_fraction", 0.01, 0.99);
  if (cfg.pupilMinFraction >= cfg.pupilMaxFraction)
    rigjson::fail(file, "eyes.pupil_min_fraction", "must be below pupil_max_fraction");
}

void readLips(RigConfig& cfg, const json& l)
{
  const std::string& file = cfg.file;
  cfg.lips.upperAreas =
      names(rigjson::member(l, "upper_areas", file, "lips"), file, "lips.upper_areas");
  cfg.lips.lowerAreas =
      names(rigjson::member(l, "lower_areas", file, "lips"), file, "lips.lower_areas");
  cfg.lips.upperTeethPart = rigjson::text(rigjson::member(l, "upper_teeth_part", file, "lips"),
                                          file, "lips.upper_teeth_part");
  cfg.lips.lowerTeethPart = rigjson::text(rigjson::member(l, "lower_teeth_part", file, "lips"),
                                          file, "lips.lower_teeth_part");
  cfg.lips.clearance =
      rigjson::number(rigjson::member(l, "clearance", file, "lips"), file, "lips.clearance", 0, 1);
  cfg.lips.cell =
      rigjson::number(rigjson::member(l, "cell", file, "lips"), file, "lips.cell", 0.001, 1);
  cfg.lips.unit = lengthUnitOf(l, file, "lips");
  if (auto it = l.find("contact_pairs"); it != l.end())
  {
    if (!it->is_array()) rigjson::fail(file, "lips.contact_pairs", "expected [top, bottom] pairs");
    for (size_t i = 0; i < it->size(); ++i)
    {
      const std::string key = "lips.contact_pairs[" + std::to_string(i) + "]";
      const json& p = (*it)[i];
      if (!p.is_array() || p.size() != 2) rigjson::fail(file, key, "expected [top, bottom]");
      std::array<int, 2> pair{};
      for (int k = 0; k < 2; ++k)
      {
        pair[k] = rigjson::fapNumber(p[k], file, key + "[" + std::to_string(k) + "]");
        // top moves its point down for positive values, bottom up: top + bottom > 0 closes.
        const double y = fap(pair[k]).direction.y;
        if (fap(pair[k]).kind != FapKind::Translation || (k == 0 ? y >= 0 : y <= 0))
          rigjson::fail(file, key,
                        k == 0 ? "expected a FAP that moves the upper lip down"
                               : "expected a FAP that moves the lower lip up");
      }
      // Both must measure along y in the same unit, so top + bottom is the change of the gap.
      if (fap(pair[0]).unit != fap(pair[1]).unit)
        rigjson::fail(file, key, "the two FAPs must share a unit");
      cfg.lips.contactPairs.push_back(pair);
    }
  }
}

void readTongue(RigConfig& cfg, const json& t)
{
  const std::string& file = cfg.file;
  const int n = claim(cfg, rigjson::member(t, "roll", file, "tongue"), "tongue.roll");
  if (fap(n).kind != FapKind::TongueRoll)
    rigjson::fail(file, "tongue.roll", "expected the tongue roll FAP");
  cfg.tongue.rollFap = n;
  cfg.tongue.area = rigjson::text(rigjson::member(t, "area", file, "tongue"), file, "tongue.area");
  cfg.tongue.axisFp = rigjson::featurePointCode(rigjson::member(t, "axis_fp", file, "tongue"), file,
                                                "tongue.axis_fp");
  cfg.tongue.leftFp = rigjson::featurePointCode(rigjson::member(t, "left_fp", file, "tongue"), file,
                                                "tongue.left_fp");
  cfg.tongue.rightFp = rigjson::featurePointCode(rigjson::member(t, "right_fp", file, "tongue"),
                                                 file, "tongue.right_fp");
}
} // namespace

RigConfig loadRigConfig(const std::string& path)
{
  const json root = rigjson::loadFile(path);
  if (!root.is_object()) rigjson::fail(path, "(root)", "expected an object");
  RigConfig cfg;
  cfg.file = path;
  readJaw(cfg, rigjson::member(root, "jaw", path, ""));
  readEyes(cfg, rigjson::member(root, "eyes", path, ""));
  readLips(cfg, rigjson::member(root, "lips", path, ""));
  readTongue(cfg, rigjson::member(root, "tongue", path, ""));
  if (auto it = root.find("relaxation"); it != root.end())
  {
    const json& r = *it;
    cfg.relaxation.enabled = true;
    cfg.relaxation.maxTurnDegrees =
        rigjson::number(rigjson::member(r, "max_turn_deg", path, "relaxation"), path,
                        "relaxation.max_turn_deg", 1, 179);
    cfg.relaxation.rings = static_cast<int>(rigjson::number(
        rigjson::member(r, "rings", path, "relaxation"), path, "relaxation.rings", 0, 20));
    cfg.relaxation.maxIterations =
        static_cast<int>(rigjson::number(rigjson::member(r, "max_iterations", path, "relaxation"),
                                         path, "relaxation.max_iterations", 0, 10000));
    cfg.relaxation.pinFraction =
        rigjson::number(rigjson::member(r, "pin_fraction", path, "relaxation"), path,
                        "relaxation.pin_fraction", 0, 1);
    cfg.relaxation.maxExtraRings =
        static_cast<int>(rigjson::number(rigjson::member(r, "max_extra_rings", path, "relaxation"),
                                         path, "relaxation.max_extra_rings", 0, 1000));
    cfg.relaxation.maxTriangles =
        static_cast<int>(rigjson::number(rigjson::member(r, "max_triangles", path, "relaxation"),
                                         path, "relaxation.max_triangles", 0, 1e9));
    if (r.contains("untangle_iterations"))
      cfg.relaxation.untangleIterations = static_cast<int>(
          rigjson::number(rigjson::member(r, "untangle_iterations", path, "relaxation"), path,
                          "relaxation.untangle_iterations", 0, 10000));
    if (r.contains("max_stretch"))
      cfg.relaxation.maxStretch =
          rigjson::number(rigjson::member(r, "max_stretch", path, "relaxation"), path,
                          "relaxation.max_stretch", 1, 1000);
  }
  // The rotation FAPs of the eyes must really be the rotations the code applies.
  for (const RigEye& e : cfg.eyes)
  {
    if (fap(e.yawFap).kind != FapKind::Rotation || fap(e.pitchFap).kind != FapKind::Rotation)
      rigjson::fail(path, "eyes.eyeballs", "yaw and pitch must be rotation FAPs");
    if (fap(e.dilateFap).kind != FapKind::Dilation)
      rigjson::fail(path, "eyes.eyeballs", "dilate must be a pupil dilation FAP");
  }
  return cfg;
}

} // namespace sfae
