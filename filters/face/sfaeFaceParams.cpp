#include "sfaeFaceParams.h"
#include "sfaeFaceParamSteps.h"

#include "sfaeDiagnostics.h"
#include "sfaeJsonDocument.h"
#include "sfaeMath.h"
#include "sfaeMpeg4Tables.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sfae::face
{

double Curve::operator()(double t) const
{
  const size_t n = x.size();
  if (n == 0) return 0.0;
  if (n == 1 || t <= x.front()) return y.front();
  if (t >= x.back()) return y.back();
  const size_t i = std::upper_bound(x.begin(), x.end(), t) - x.begin() - 1;
  const double h = x[i + 1] - x[i];
  const double d = (y[i + 1] - y[i]) / h;
  // Catmull-Rom tangent (non-uniform), zero at a local extremum and limited to 3x the secant
  // (Fritsch-Carlson), so the curve stays between its knots.
  auto tangent = [&](size_t k)
  {
    if (k == 0) return (y[1] - y[0]) / (x[1] - x[0]);
    if (k == n - 1) return (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]);
    const double dl = (y[k] - y[k - 1]) / (x[k] - x[k - 1]);
    const double dr = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
    if (dl * dr <= 0) return 0.0;
    const double m = (y[k + 1] - y[k - 1]) / (x[k + 1] - x[k - 1]);
    const double lim = 3.0 * std::min(std::abs(dl), std::abs(dr));
    return std::copysign(std::min(std::abs(m), lim), m);
  };
  double m0 = tangent(i), m1 = tangent(i + 1);
  if (d == 0) m0 = m1 = 0;
  const double u = (t - x[i]) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * y[i] + (u3 - 2 * u2 + u) * h * m0 + (-2 * u3 + 3 * u2) * y[i + 1] +
         (u3 - u2) * h * m1;
}

namespace params
{
void readMesh(const Reader& r, Params& p)
{
  p.colFace = r.spacing("mesh.column_spacing.face");
  p.colSide = r.spacing("mesh.column_spacing.side");
  p.colBack = r.spacing("mesh.column_spacing.back");
  p.faceLimitS = r.positive("mesh.column_spacing.face_until_s");
  p.sideLimitS = r.positive("mesh.column_spacing.side_until_s");
  p.rowFace = r.spacing("mesh.row_spacing.face");
  p.rowNeck = r.spacing("mesh.row_spacing.neck");
  p.rowForehead = r.spacing("mesh.row_spacing.forehead");
  p.rowScalp = r.spacing("mesh.row_spacing.scalp");
  p.faceBottomY = r.num("mesh.row_spacing.face_from_y");
}

void readHead(const Reader& r, Params& p)
{
  p.scaleS = r.positive("head.chart_scale");
  p.neckBottomY = r.num("head.neck_bottom_y");
  p.skullStartY = r.num("head.dome_start_y");
  p.crownY = r.num("head.crown_y");
  p.hairlineY = r.num("head.hairline_y");
  p.halfWidth = r.positiveCurve("head.sections.half_width");
  p.frontDepth = r.positiveCurve("head.sections.front_depth");
  p.backDepth = r.positiveCurve("head.sections.back_depth");
  p.frontExponent = r.curveWithin("head.sections.front_exponent", kMinExponent, kMaxExponent);
  p.backExponent = r.curveWithin("head.sections.back_exponent", kMinExponent, kMaxExponent);
  p.neckHalfWidth = r.positiveCurve("head.neck.half_width");
  p.neckDepth = r.positiveCurve("head.neck.half_depth");
  p.neckCentreZ = r.curve("head.neck.centre_z");
  p.jawLine = r.curve("head.jaw_line.y_by_azimuth");
  p.jawSoftness = r.positive("head.jaw_line.softness");
  p.domeExponent = r.within("head.dome_exponent", kMinExponent, kMaxExponent);
  if (!(p.neckBottomY < p.faceBottomY && p.faceBottomY < p.mouthY && p.skullStartY < p.crownY))
    r.fail("head", "expected neck_bottom_y < face rows < dome_start_y < crown_y");
  // The dome's rows are split at the hairline; a hairline at or above the crown splits nothing
  // and left the scalp's arc with no length (NaN azimuths).
  if (!(p.hairlineY < p.crownY)) r.fail("head.hairline_y", "must lie below crown_y");
}

void readEyes(const Reader& r, Params& p)
{
  p.eyeS = r.positive("eyes.centre.0");
  p.eyeY = r.num("eyes.centre.1");
  p.eyeballZ = r.num("eyes.eyeball_centre_z");
  p.eyeballRadius = r.positive("eyes.eyeball_radius");
  p.irisRadius = r.positive("eyes.iris_radius");
  p.pupilRatio = r.positive("eyes.pupil_to_iris");
  p.eyeHalfWidth = r.positive("eyes.half_width");
  p.canthalTilt = r.num("eyes.canthal_tilt");
  p.lidGap = r.positive("eyes.lid_gap");
  p.upperLidShape = r.positive("eyes.upper_lid_shape");
  p.lowerLidShape = r.positive("eyes.lower_lid_shape");
  p.lidPeakShift = r.num("eyes.lid_peak_shift");
  // Optional (0: the lids tangent to the iris, the face of files written before them).
  p.upperLidCover = r.numOr("eyes", "upper_lid_cover", 0.0);
  p.lowerLidCover = r.numOr("eyes", "lower_lid_cover", 0.0);
  // Beyond half the iris the eye reads closed, and the lids must not cross at rest.
  if (p.upperLidCover < 0 || p.upperLidCover > 0.5)
    r.fail("eyes.upper_lid_cover", "must be 0 (tangent to the iris) to 0.5 of the iris radius");
  if (p.lowerLidCover < 0 || p.lowerLidCover > 0.5)
    r.fail("eyes.lower_lid_cover", "must be 0 (tangent to the iris) to 0.5 of the iris radius");
  p.eyeBlock = r.fixed<4>("eyes.block");
  p.eyeFocus = r.positive("eyes.focus");
  p.eyeStretchUp = r.positive("eyes.stretch_up");
  p.eyeStretchDown = r.positive("eyes.stretch_down");
  p.eyeRings = r.list("eyes.ring_heights", 3, true);
  p.lidThickness = r.list("eyes.lid_thickness", 1);
  p.lidCrease = r.num("eyes.lid_crease");
  p.lidRings = r.integer("eyes.lid_rings", 1, static_cast<int>(p.eyeRings.size()));
  p.eyeballSegments = r.integer("eyes.eyeball_segments", 12, 96);
  if (p.irisRadius >= p.eyeballRadius) r.fail("eyes.iris_radius", "must be below eyeball_radius");
  // The eyeball's rings run pupil edge, iris edge, sclera: a pupil as wide as the iris or
  // wider has no iris ring to lie inside (and beyond the eyeball the ring has no angle at all).
  if (p.pupilRatio >= 1)
    r.fail("eyes.pupil_to_iris", "must be below 1 (the pupil lies inside the iris)");
  if (p.eyeHalfWidth > p.eyeballRadius + p.lidGap)
    r.fail("eyes.half_width", "the eye corners must lie on the lid sphere (<= radius + lid_gap)");
}

void readMouth(const Reader& r, Params& p)
{
  p.mouthY = r.num("mouth.centre_y");
  p.mouthFocus = r.positive("mouth.half_width");
  p.seamGap = r.positive("mouth.seam_gap");
  p.mouthBlock = r.fixed<4>("mouth.block");
  p.mouthStretchUp = r.positive("mouth.stretch_up");
  p.mouthStretchDown = r.positive("mouth.stretch_down");
  p.mouthRings = r.list("mouth.ring_heights", 4, true);
  const int nm = static_cast<int>(p.mouthRings.size());
  p.vermilionRing = r.integer("mouth.vermilion_ring", 1, nm - 1);
  p.bowPeakS = r.positive("mouth.cupids_bow.peak_s");
  p.bowPeak = r.num("mouth.cupids_bow.peak");
  p.bowDip = r.num("mouth.cupids_bow.dip");
  p.bowWidth = r.positive("mouth.cupids_bow.width");
  p.upperLip = r.curve("mouth.upper_lip_profile");
  p.lowerLip = r.curve("mouth.lower_lip_profile");
  p.lipTaper = r.positive("mouth.lip_taper");
  p.seamGroove = r.num("mouth.seam_groove.depth");
  p.seamGrooveWidth = r.positive("mouth.seam_groove.width");
}

void readNasolabial(const Reader& r, Params& p)
{
  const int nm = static_cast<int>(p.mouthRings.size());
  p.nasolabialRing = r.integer("nasolabial.ring", p.vermilionRing + 1, nm - 1);
  p.nasolabialDepth = r.num("nasolabial.depth");
  p.nasolabialWidth = r.positive("nasolabial.width");
  p.nasolabialBulge = r.num("nasolabial.bulge");
  p.nasolabialTop = r.num("nasolabial.from_degrees");
  p.nasolabialBottom = r.num("nasolabial.to_degrees");
}

void readNose(const Reader& r, Params& p)
{
  p.noseHeight = r.curve("nose.height_by_y");
  p.noseHalfWidth = r.positiveCurve("nose.half_width_by_y");
  p.noseRoundness = r.positiveCurve("nose.roundness_by_y");
}

void readEars(const Reader& r, Params& p)
{
  p.earS = r.positive("ears.centre.0");
  p.earY = r.num("ears.centre.1");
  p.earFocus = r.positive("ears.half_length");
  p.earProtrusion = r.positive("ears.protrusion");
  p.earBack = r.num("ears.lean_back");
  p.earBlock = r.fixed<4>("ears.block");
  p.earRings = r.list("ears.ring_widths", 3, true);
  p.earConcha = r.num("ears.concha_depth");
  p.earHelix = r.num("ears.helix.height");
  p.earHelixAt = r.positive("ears.helix.at");
  p.earLobe = r.num("ears.lobe");
  p.earAntihelix = r.num("ears.antihelix.height");
  p.earAntihelixAt = r.positive("ears.antihelix.at");
  p.earTragus = r.num("ears.tragus");
}

void readBumps(const Reader& r, Params& p)
{
  const JsonValue bumps = r.at("bumps.list");
  if (!bumps.isArray()) r.fail("bumps.list", "expected an array");
  for (size_t i = 0; i < bumps.size(); ++i)
  {
    const std::string k = "bumps.list." + std::to_string(i);
    Bump b;
    b.name = r.text(k + ".name");
    b.s = r.num(k + ".centre.0");
    b.y = r.num(k + ".centre.1");
    b.rs = r.positive(k + ".radius.0");
    b.ry = r.positive(k + ".radius.1");
    b.height = r.num(k + ".height");
    b.angle = r.numOr(k, "angle", 0.0);
    b.mirror = b.s != 0;
    p.bumps.push_back(b);
  }
}

void readInnerParts(const Reader& r, Params& p)
{
  p.teethFrontZ = r.num("teeth.front_z");
  p.teethArchDepth = r.positive("teeth.arch_depth");
  p.teethHalfWidth = r.positive("teeth.arch_half_width");
  p.teethHeight = r.positive("teeth.height");
  p.teethThickness = r.positive("teeth.thickness");
  p.tongueLength = r.positive("tongue.length");
  p.tongueHalfWidth = r.positive("tongue.half_width");
  p.tongueThickness = r.positive("tongue.thickness");
  p.tongueFrontZ = r.num("tongue.tip_z");
  p.cavityDepth = r.positive("cavity.depth");
  p.cavityHalfWidth = r.positive("cavity.half_width");
  p.cavityHalfHeight = r.positive("cavity.half_height");
  p.cavityRimZ = r.num("cavity.rim_z");
}

void readAreas(const Reader& r, Params& p)
{
  p.browY = r.num("areas.brow.y");
  p.browHalfHeight = r.positive("areas.brow.half_height");
  p.browInnerS = r.positive("areas.brow.inner_s");
  p.browOuterS = r.positive("areas.brow.outer_s");
  p.browArch = r.num("areas.brow.arch");
  p.lipCornerRadius = r.positive("areas.lip_corner_radius");
  p.nasolabialZone = r.positive("areas.nasolabial_zone_width");
  p.chinHalfWidth = r.positive("areas.chin_half_width");
  p.foreheadHalfWidth = r.positive("areas.forehead_half_width");
}

void readFeaturePoints(const Reader& r, Params& p)
{
  const JsonValue fps = r.at("feature_points.targets");
  if (!fps.isObject()) r.fail("feature_points.targets", "expected an object");
  for (const JsonValue& v : fps.members())
  {
    const std::string k = "feature_points.targets." + v.key();
    const auto code = parseFeaturePoint(v.key());
    if (!code) v.error("not an MPEG-4 feature point name");
    Params::Target t;
    t.code = *code;
    if (v.isObject() && r.has(k, "azimuth"))
    {
      t.azimuth = true;
      t.s = r.num(k + ".azimuth");
      t.y = r.num(k + ".y");
    }
    else
    {
      const auto a = r.fixed<2>(k);
      t.s = a[0];
      t.y = a[1];
    }
    // A target off the head has no nearest vertex worth the name (and one 1e122 cm away has
    // none the search could rank): keep it on the chart, the azimuth within a half turn.
    if (!(t.y >= p.neckBottomY && t.y <= p.crownY))
      r.fail(k, "y must lie between head.neck_bottom_y and head.crown_y");
    const double halfTurn = t.azimuth ? 180.0 : kPi * p.scaleS;
    if (!(std::abs(t.s) <= halfTurn))
      r.fail(k, t.azimuth ? "azimuth must lie within -180..180 degrees"
                          : "s must lie within a half turn of the chart (pi x head.chart_scale)");
    p.targets.push_back(t);
  }
  p.hairOverCrown = r.positive("feature_points.hair_thickness");
  p.spineTop = r.fixed<3>("feature_points.top_of_spine");
}

void readPalette(const Reader& r, Params& p)
{
  p.skin = r.colour("palette.skin");
  p.lips = r.colour("palette.lips");
  p.brow = r.colour("palette.brow");
  p.sclera = r.colour("palette.sclera");
  p.iris = r.colour("palette.iris");
  p.pupil = r.colour("palette.pupil");
  p.teeth = r.colour("palette.teeth");
  p.tongue = r.colour("palette.tongue");
  p.cavity = r.colour("palette.cavity");
  p.blush = r.colour("palette.blush.colour");
  p.blushS = r.num("palette.blush.centre.0");
  p.blushY = r.num("palette.blush.centre.1");
  p.blushRadius = r.positive("palette.blush.radius");
  p.blushAmount = r.num("palette.blush.amount");
  p.scalp = r.colour("palette.scalp");
  p.lipBlend = r.positive("palette.lip_blend");
  p.browBlend = r.positive("palette.brow_blend");
  p.browPeakAt = r.positive("palette.brow_stroke.peak_at");
  if (p.browPeakAt >= 1) r.fail("palette.brow_stroke.peak_at", "expected a fraction below 1");
  p.browStrokeArch = r.num("palette.brow_stroke.arch");
  p.browHead = r.positive("palette.brow_stroke.head_half_height");
  p.browTail = r.positive("palette.brow_stroke.tail_half_height");
  p.hairline = r.curve("palette.hairline_by_azimuth");
  p.hairBlend = r.positive("palette.hair_blend");
  p.partingShade = r.num("palette.parting_shade");
  p.lidShadow = r.colour("palette.lid_shadow.colour");
  p.lidShadowAmount = r.num("palette.lid_shadow.amount");
  p.earTint = r.num("palette.ear_tint");
  p.noseTint = r.num("palette.nose_tint.amount");
  p.noseTintY = r.num("palette.nose_tint.y");
  p.noseTintRadius = {r.positive("palette.nose_tint.radius.0"),
                      r.positive("palette.nose_tint.radius.1")};
  p.lash = r.colour("palette.lash_line.colour");
  p.lashUpper = r.num("palette.lash_line.upper");
  p.lashLower = r.num("palette.lash_line.lower");
}

void readHairVolume(const Reader& r, Params& p)
{
  p.hairThickness = r.curve("head.hair_volume.thickness_by_y");
  p.hairRamp = r.curve("head.hair_volume.ramp_by_azimuth");
  p.hairEarClearance = r.positive("head.hair_volume.ear_clearance");
  p.hairEarClearanceBack = r.positive("head.hair_volume.ear_clearance_behind");
  p.partX = r.num("head.hair_volume.parting.x");
  p.partBackZ = r.num("head.hair_volume.parting.back_z");
  p.partDepth = r.num("head.hair_volume.parting.depth");
  p.partWidth = r.positive("head.hair_volume.parting.half_width");
}

} // namespace params

Params loadParams(const std::string& file)
{
  const auto document = JsonDocument::load(file, "a face parameter file (JSON)");
  if (!document->json().is_object()) throw InputError(file, 1, "expected a JSON object");
  const params::Reader r(document->root());

  Params p;
  p.file = file;
  for (const params::Section section : params::kSections)
    section(r, p);
  // Last: only now does the reader know every key some section asked for.
  r.rejectUnknownKeys();
  return p;
}

} // namespace sfae::face
