// Labels of the built face: specific areas, albedo, feature points, forehead rows, FAPU.
#include "sfaeFaceBuild.h"
#include "sfaeFaceLabelSteps.h"

#include "sfaeMpeg4Tables.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sfae::face
{

std::string_view areaName(int area)
{
  static const char* names[NumAreas] = {"scalp",
                                        "forehead",
                                        "brow_l",
                                        "brow_r",
                                        "upper_lid_l",
                                        "lower_lid_l",
                                        "upper_lid_r",
                                        "lower_lid_r",
                                        "nose",
                                        "cheek_l",
                                        "cheek_r",
                                        "nasolabial_inner_l",
                                        "nasolabial_outer_l",
                                        "nasolabial_inner_r",
                                        "nasolabial_outer_r",
                                        "upper_lip",
                                        "lower_lip",
                                        "lip_corner_l",
                                        "lip_corner_r",
                                        "chin",
                                        "jaw_l",
                                        "jaw_r",
                                        "ear_l",
                                        "ear_r",
                                        "neck",
                                        "eyeball_l",
                                        "iris_l",
                                        "pupil_l",
                                        "eyeball_r",
                                        "iris_r",
                                        "pupil_r",
                                        "teeth_upper",
                                        "teeth_lower",
                                        "tongue",
                                        "cavity_upper",
                                        "cavity_lower"};
  return area >= 0 && area < NumAreas ? names[area] : "";
}

std::string_view partName(int part)
{
  static const char* names[NumParts] = {"skin",        "eyeball_l", "eyeball_r", "teeth_upper",
                                        "teeth_lower", "tongue",    "cavity"};
  return part >= 0 && part < NumParts ? names[part] : "";
}

namespace
{
unsigned char byte(double v)
{
  return static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
}
Rgb mix(const Rgb& a, const Rgb& b, double t)
{
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}
} // namespace

namespace labels
{
namespace
{
// The brow's centre line by chart s: an arch between its inner and outer ends.
double browLine(const Params& P, double s)
{
  const double t =
      (std::abs(s) - 0.5 * (P.browInnerS + P.browOuterS)) / (0.5 * (P.browOuterS - P.browInnerS));
  return P.browY + P.browArch * (1 - t * t);
}

// The corners and midpoints of a part (mouth, eye, ear) are the ring vertices on its frame's
// axes; they exist where the block's border crosses a grid line through the part's centre beyond
// the part's foci. A block narrower than its part, or off its centre, has none.
template <class Pred>
void setFromRing(std::map<int, int>& fpVertex, int code, const RingBlock& rb, int r, Pred pred)
{
  for (size_t k = 0; k < rb.cn.size(); ++k)
    if (pred(rb.cn[k], rb.sn[k]))
    {
      fpVertex[code] = rb.ring[r][k];
      return;
    }
  throw std::runtime_error("face builder: no vertex for feature point " + featurePointName(code) +
                           " on ring " + std::to_string(r) +
                           " of its block: the block's border must cross the row and the column "
                           "through the part's centre, beyond the part's corners (widen the "
                           "block or move the part)");
}

// A search that finds no vertex means the parameters moved the part it searches out of reach;
// say which feature point, before a -1 indexes anything.
int found(int v, int code, const char* where)
{
  if (v < 0)
    throw std::runtime_error("face builder: no vertex for feature point " + featurePointName(code) +
                             ": " + where);
  return v;
}

bool isUp(double c, double s)
{
  return c == 0 && s > 0;
}
bool isDown(double c, double s)
{
  return c == 0 && s < 0;
}
bool isPlus(double c, double s)
{
  return c == 1 && s == 0;
}
bool isMinus(double c, double s)
{
  return c == -1 && s == 0;
}

// The vertex of mouth ring r, on the upper or lower lip, whose x is closest to targetX.
int closestOnRing(const FaceMesh& M, const RingBlock& mouth, int r, bool upper, double targetX)
{
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < mouth.cn.size(); ++k)
  {
    if (upper ? mouth.sn[k] <= 0 : mouth.sn[k] >= 0) continue;
    const int v = mouth.ring[r][k];
    const double d = std::abs(M.points[v].x - targetX);
    if (d < bd)
    {
      bd = d;
      best = v;
    }
  }
  return best;
}
} // namespace

int skinArea(const Params& P, const Shape& S, double muNL, const VertexTag& t, const glm::dvec3& x)
{
  const double s = t.s, y = t.y, as = std::abs(s);
  const bool left = s > 0 || (s == 0 && x.x >= 0);
  const double azDeg = std::abs(S.azimuth(s)) * 180.0 / kPi;
  const double yj = P.jawLine(azDeg);
  if (t.region == RegionEar) return t.side > 0 ? EarL : EarR;
  if (t.region == RegionEye && t.ring <= P.lidRings)
    return t.sn >= 0 ? (t.side > 0 ? UpperLidL : UpperLidR) : (t.side > 0 ? LowerLidL : LowerLidR);
  if (t.dome || y > P.hairlineY)
    return (y <= P.hairlineY + 1e-9 && as <= P.foreheadHalfWidth) ? Forehead : Scalp;
  if (y < yj - 0.3 * P.jawSoftness) return Neck;
  if (azDeg > 95) return Scalp;
  return faceArea(P, S, muNL, s, y, left);
}

int faceArea(const Params& P, const Shape& S, double muNL, double s, double y, bool left)
{
  const double as = std::abs(s);
  const EllipticFrame& mf = S.mouthFrame();
  double mu, cn, sn;
  mf.coords(s, y, mu, cn, sn);
  const double k = sn >= 0 ? P.mouthStretchUp : P.mouthStretchDown;
  const double scale = P.mouthFocus * std::sqrt(std::pow(std::sinh(mu), 2) + sn * sn) * k;
  const double dNL = (mu - muNL) * scale;
  const double nu = std::atan2(sn, std::abs(cn)) * 180.0 / kPi;
  const double rho = S.lipCoordinate(s, y);
  const bool nose = (P.noseHeight(y) > 0.02 && as < 1.1 * P.noseHalfWidth(y)) ||
                    std::hypot((as - 1.0) / 0.8, (y - (P.mouthY + 2.45)) / 0.6) < 1;
  const bool brow = as >= P.browInnerS - 0.3 && as <= P.browOuterS + 0.2 &&
                    std::abs(y - browLine(P, s)) < P.browHalfHeight;
  if (brow) return left ? BrowL : BrowR;
  if (y >= P.eyeBlock[3] - 1e-9) return as <= P.foreheadHalfWidth ? Forehead : Scalp;
  if (std::hypot(as - P.mouthFocus, y - P.mouthY) < P.lipCornerRadius)
    return left ? LipCornerL : LipCornerR;
  if (nose && y > P.mouthY + 1.2) return Nose;
  if (as < P.eyeBlock[0] + 0.3 && y > P.eyeY)
    // between the eyes: the root of the nose, and above it the glabella, which the brow FAPs
    // carry with the forehead (a cheek label would pin it and fold the skin there)
    return y > P.eyeY + 1.0 ? Forehead : Nose;
  if (nu > P.nasolabialBottom - 10 && nu < P.nasolabialTop && std::abs(dNL) < P.nasolabialZone &&
      y < P.eyeY - 1.2)
    return dNL <= 0 ? (left ? NasolabialInnerL : NasolabialInnerR)
                    : (left ? NasolabialOuterL : NasolabialOuterR);
  if (mu <= muNL && y >= P.mouthY) return UpperLip;
  if (mu <= muNL && rho > -2.0) return LowerLip;
  if (as < P.chinHalfWidth && y < P.mouthY) return Chin;
  if (y < P.mouthY + 0.8) return left ? JawL : JawR;
  return left ? CheekL : CheekR;
}

void labelSkinAreas(const Params& P, const Shape& S, FaceMesh& M,
                    const std::vector<VertexTag>& tags)
{
  const double muNL = S.mouthMu(P.mouthRings[P.nasolabialRing]);
  for (size_t v = 0; v < M.points.size(); ++v)
    if (M.part[v] == PartSkin) M.area[v] = skinArea(P, S, muNL, tags[v], M.points[v]);
}

Rgb lidColour(const Params& P, const VertexTag& t)
{
  Rgb c = P.skin;
  // the lash line: dark along the upper lid margin, heavier towards the outer corner, a trace on
  // the lower lid; without it the open lids read as a stare
  if (t.ring <= 2)
  {
    const double along = smoothstep(-0.95, -0.2, t.cn) * (0.7 + 0.3 * smoothstep(0.0, 0.8, t.cn));
    static constexpr double byRing[3] = {1.0, 0.9, 0.55};
    const double amount =
        t.sn > 0 ? byRing[t.ring] * P.lashUpper : (t.ring == 0 ? P.lashLower : 0.0);
    c = mix(c, P.lash, amount * along);
  }
  // thin lid skin over the orbit looks a little darker and warmer than the cheek
  else
    c = mix(c, P.lidShadow, P.lidShadowAmount * (1 - smoothstep(3.0, t.rings, t.ring)));
  return c;
}

Rgb earColour(const Params& P, const Shape& S, const VertexTag& t)
{
  // the leaf keeps the skin colour; the rings where it joins the head take the hair around it,
  // so no skin-coloured block stands out of the hair above the ear
  Rgb c = P.skin;
  const double attach = smoothstep(0.55, 0.95, double(t.ring) / t.rings);
  c = mix(c, P.blush, P.earTint * (1 - attach)); // thin, well-perfused skin
  c = mix(c, P.scalp, attach * S.hair(t.s, t.y));
  return c;
}

Rgb skinColour(const Params& P, const Shape& S, const VertexTag& t, const glm::dvec3& x)
{
  Rgb c = P.skin;
  // living skin is rosier over the cheeks than over the forehead and the jaw
  if (!t.dome)
    c = mix(c, P.blush,
            P.blushAmount *
                bell(std::hypot(std::abs(t.s) - P.blushS, t.y - P.blushY) / P.blushRadius));
  // the nose tip and alae are rosier too
  if (!t.dome)
    c = mix(c, P.blush,
            P.noseTint * bell(std::hypot(t.s / P.noseTintRadius[0],
                                         (t.y - P.noseTintY) / P.noseTintRadius[1])));
  const double rho = std::abs(S.lipCoordinate(t.s, t.y));
  const double lip = 1 - smoothstep(1 - P.lipBlend, 1 + P.lipBlend, rho);
  c = mix(c, P.lips, lip);
  const double as = std::abs(t.s);
  if (!t.dome && as > P.browInnerS - 0.4 && as < P.browOuterS + 0.3)
  {
    // a stroke that rises to its arch two thirds of the way out and thins to the tail
    const double u = std::clamp((as - P.browInnerS) / (P.browOuterS - P.browInnerS), 0.0, 1.0);
    const double k = std::log(0.5) / std::log(P.browPeakAt);
    const double yc = P.browY + P.browStrokeArch * std::sin(kPi * std::pow(u, k));
    const double hh = P.browHead + (P.browTail - P.browHead) * std::pow(u, 0.8);
    const double d = std::abs(t.y - yc) / hh;
    const double along = smoothstep(P.browInnerS - 0.4, P.browInnerS + 0.4, as) *
                         (1 - smoothstep(P.browOuterS - 0.4, P.browOuterS + 0.2, as));
    // the head of the brow is lighter (sparse hairs), the body full
    const double density = 0.55 + 0.45 * smoothstep(0.0, 0.3, u);
    c = mix(c, P.brow, density * along * (1 - smoothstep(1 - P.browBlend, 1 + P.browBlend, d)));
  }
  // hair: above the hairline, which runs by azimuth from the forehead over the temples, in front
  // of and behind the ear down to the nape (a curve, so the edge crosses the coarse back columns
  // without steps)
  c = mix(c, P.scalp, S.hair(t.s, t.dome ? x.y : t.y));
  // the side parting shows a thin line of scalp
  if (x.z > P.partBackZ && x.y > P.hairlineY - 2.0)
    c = mix(c, P.skin,
            P.partingShade * bell((x.x - P.partX) / (0.5 * P.partWidth)) *
                smoothstep(P.partBackZ, P.partBackZ + 2.0, x.z) *
                smoothstep(0.3, 1.0, S.hairDistance(t.s, t.dome ? x.y : t.y)));
  return c;
}

Rgb vertexColour(const Params& P, const Shape& S, int area, const VertexTag& t, const glm::dvec3& x)
{
  switch (area)
  {
  case EyeballL:
  case EyeballR:
    return P.sclera;
  case IrisL:
  case IrisR:
    return P.iris;
  case PupilL:
  case PupilR:
    return P.pupil;
  case TeethUpper:
  case TeethLower:
    return P.teeth;
  case Tongue:
    return P.tongue;
  case CavityUpper:
  case CavityLower:
    return P.cavity;
  default:
    if (t.region == RegionEye) return lidColour(P, t);
    if (t.region == RegionEar) return earColour(P, S, t);
    return skinColour(P, S, t, x);
  }
}

void albedo(const Params& P, const Shape& S, FaceMesh& M, const std::vector<VertexTag>& tags)
{
  const size_t n = M.points.size();
  M.colour.resize(n);
  for (size_t v = 0; v < n; ++v)
  {
    const Rgb c = vertexColour(P, S, M.area[v], tags[v], M.points[v]);
    M.colour[v] = {byte(c.r), byte(c.g), byte(c.b)};
  }
}

void mouthFeaturePoints(const Params& P, const FaceMesh& M, const RingBlock& mouth,
                        std::map<int, int>& fpVertex)
{
  const int Rv = P.vermilionRing;
  setFromRing(fpVertex, 202, mouth, 0, isUp);
  setFromRing(fpVertex, 203, mouth, 0, isDown);
  setFromRing(fpVertex, 204, mouth, 0, isPlus);
  setFromRing(fpVertex, 205, mouth, 0, isMinus);
  setFromRing(fpVertex, 801, mouth, Rv, isUp);
  setFromRing(fpVertex, 802, mouth, Rv, isDown);
  setFromRing(fpVertex, 803, mouth, Rv, isPlus);
  setFromRing(fpVertex, 804, mouth, Rv, isMinus);
  // midpoints along the contours: the ring vertex closest to half the corner's x
  auto closest = [&](int r, bool upper, double targetX)
  { return closestOnRing(M, mouth, r, upper, targetX); };
  const double x24 = M.points[fpVertex[204]].x, x83 = M.points[fpVertex[803]].x;
  const char* contour = "the mouth ring has no vertex on that lip";
  fpVertex[206] = found(closest(0, true, 0.5 * x24), 206, contour);
  fpVertex[207] = found(closest(0, true, -0.5 * x24), 207, contour);
  fpVertex[208] = found(closest(0, false, 0.5 * x24), 208, contour);
  fpVertex[209] = found(closest(0, false, -0.5 * x24), 209, contour);
  fpVertex[805] = found(closest(Rv, true, 0.5 * x83), 805, contour);
  fpVertex[806] = found(closest(Rv, true, -0.5 * x83), 806, contour);
  fpVertex[807] = found(closest(Rv, false, 0.5 * x83), 807, contour);
  fpVertex[808] = found(closest(Rv, false, -0.5 * x83), 808, contour);
  // Cupid's bow peaks: highest vertex of the upper vermilion border on each side, looked for
  // where the shape raises the border (three widths of its bell beyond the peak)
  const double reach = P.bowPeakS + 3 * P.bowWidth;
  for (int sgn : {1, -1})
  {
    int best = -1;
    for (size_t k = 0; k < mouth.cn.size(); ++k)
    {
      const int v = mouth.ring[Rv][k];
      if (mouth.sn[k] <= 0 || M.points[v].x * sgn <= 0 || std::abs(M.points[v].x) > reach) continue;
      if (best < 0 || M.points[v].y > M.points[best].y) best = v;
    }
    const int code = sgn > 0 ? 810 : 809;
    fpVertex[code] = found(best, code,
                           "no upper vermilion vertex near the Cupid's bow on its side "
                           "(mouth.cupids_bow.peak_s + 3 x width from the midline; "
                           "mouth.half_width, mouth.ring_heights)");
  }
}

void eyeAndEarFeaturePoints(const Params& P, const FaceMesh& M, const RingBlock (&eye)[2],
                            const RingBlock (&ear)[2], std::map<int, int>& fpVertex)
{
  for (int e = 0; e < 2; ++e)
  {
    const bool L = e == 0;
    setFromRing(fpVertex, L ? 301 : 302, eye[e], 0, isUp);
    setFromRing(fpVertex, L ? 303 : 304, eye[e], 0, isDown);
    setFromRing(fpVertex, L ? 307 : 312, eye[e], 0, isPlus);  // lateral canthus
    setFromRing(fpVertex, L ? 311 : 308, eye[e], 0, isMinus); // medial canthus
    setFromRing(fpVertex, L ? 313 : 314, eye[e], P.lidRings, isUp);
    setFromRing(fpVertex, L ? 309 : 310, eye[e], P.lidRings, isDown);
    // ears: rim extremes and the contact points on the outermost ear ring
    const RingBlock& er = ear[e];
    int top = er.ring[0][0], bottom = top, backmost = top;
    for (int v : er.ring[0])
    {
      if (M.points[v].y > M.points[top].y) top = v;
      if (M.points[v].y < M.points[bottom].y) bottom = v;
      if (M.points[v].z < M.points[backmost].z) backmost = v;
    }
    fpVertex[L ? 1001 : 1002] = top;
    fpVertex[L ? 1003 : 1004] = backmost;
    fpVertex[L ? 1005 : 1006] = bottom;
    const int outer = static_cast<int>(er.ring.size()) - 2;
    setFromRing(fpVertex, L ? 1007 : 1008, er, outer, isMinus);
    setFromRing(fpVertex, L ? 1009 : 1010, er, outer, isPlus);
  }
}

void headFeaturePoints(const Params& P, const FaceMesh& M, const std::vector<VertexTag>& tags,
                       int crownVertex, const std::vector<int>& backColumn,
                       std::map<int, int>& fpVertex, std::map<int, glm::dvec3>& fpPosition)
{
  fpVertex[1104] = crownVertex;
  fpPosition[1105] = M.points[crownVertex] + glm::dvec3(0, P.hairOverCrown, 0);
  {
    int backmost = backColumn.front();
    for (int v : backColumn)
      if (M.points[v].y > P.eyeY && M.points[v].z < M.points[backmost].z) backmost = v;
    fpVertex[1106] = backmost;
  }
  fpPosition[701] = {P.spineTop[0], P.spineTop[1], P.spineTop[2]};
  // the nose tip is the most forward skin point
  int tip = -1;
  for (size_t v = 0; v < M.points.size(); ++v)
    if (M.part[v] == PartSkin && tags[v].s == 0 && (tip < 0 || M.points[v].z > M.points[tip].z))
      tip = int(v);
  fpVertex[903] = found(tip, 903, "no skin vertex on the midline");
}

void chartTargetFeaturePoints(const Params& P, const FaceMesh& M,
                              const std::vector<VertexTag>& tags, std::map<int, int>& fpVertex,
                              const std::map<int, glm::dvec3>& fpPosition)
{
  const size_t n = M.points.size();
  std::vector<int> owner(n, -1);
  for (const auto& [code, v] : fpVertex)
  {
    if (owner[v] >= 0)
      throw std::runtime_error("face builder: feature points " + featurePointName(owner[v]) +
                               " and " + featurePointName(code) + " fall on one vertex");
    owner[v] = code;
  }
  auto nearest = [&](double s, double y)
  {
    int best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for (size_t v = 0; v < n; ++v)
    {
      if (M.part[v] != PartSkin || owner[v] >= 0 || tags[v].region == RegionEar) continue;
      // On the dome the chart row is not a height: compare with the vertex's own height there
      // (as the hair colouring does), so targets above the dome start (11.x on the hairline)
      // reach it.
      const double vy = tags[v].dome ? M.points[v].y : tags[v].y;
      const double d = std::hypot(tags[v].s - s, vy - y);
      if (d < bd)
      {
        bd = d;
        best = int(v);
      }
    }
    return best;
  };
  for (const auto& t : P.targets)
  {
    if (fpVertex.count(t.code) || fpPosition.count(t.code)) continue;
    const double s = t.azimuth ? t.s * kPi / 180.0 * P.scaleS : t.s;
    for (int code : {t.code, mirrorFeaturePoint(t.code)})
    {
      if (fpVertex.count(code)) continue;
      const int v = found(nearest(code == t.code ? s : -s, t.y), code,
                          "every free skin vertex of the chart is taken by another feature point");
      fpVertex[code] = v;
      owner[v] = code;
    }
  }
}

void listFeaturePoints(FaceMesh& M, const std::map<int, int>& fpVertex,
                       const std::map<int, glm::dvec3>& fpPosition)
{
  M.featurePoint.assign(M.points.size(), -1);
  for (const auto& [code, v] : fpVertex)
    M.featurePoint[v] = code;
  std::string missing;
  for (const auto& fp : featurePointTable())
  {
    glm::dvec3 x;
    if (auto it = fpVertex.find(fp.code); it != fpVertex.end())
      x = M.points[it->second];
    else if (auto jt = fpPosition.find(fp.code); jt != fpPosition.end())
      x = jt->second;
    else
    {
      missing += " " + featurePointName(fp.code);
      continue;
    }
    M.fpCodes.push_back(fp.code);
    M.fpPositions.push_back(x);
  }
  if (!missing.empty())
    throw std::runtime_error("face builder: no place for feature point(s)" + missing +
                             " (add them to feature_points.targets)");
}

void foreheadRows(const Params& P, FaceMesh& M, const std::vector<VertexTag>& tags,
                  int foreheadLastRow)
{
  const size_t n = M.points.size();
  M.foreheadRow.assign(n, -1);
  M.foreheadU.assign(n, 0.0f);
  int firstRow = -1;
  for (size_t v = 0; v < n; ++v)
  {
    const VertexTag& t = tags[v];
    if (t.region == RegionGrid && t.row >= 0 && t.y >= P.browY - P.browHalfHeight &&
        (firstRow < 0 || t.row < firstRow))
      firstRow = t.row;
  }
  // without a row above the brows the wrinkle rows would start wherever the grid does
  if (firstRow < 0)
    throw std::runtime_error("face builder: no grid row at or above the brows for the forehead "
                             "rows (areas.brow.y - areas.brow.half_height lies above the grid)");
  for (size_t v = 0; v < n; ++v)
  {
    const VertexTag& t = tags[v];
    if (M.part[v] != PartSkin || t.region != RegionGrid || t.row < firstRow ||
        t.row > foreheadLastRow || std::abs(t.s) > P.foreheadHalfWidth)
      continue;
    M.foreheadRow[v] = t.row - firstRow;
    M.foreheadU[v] = static_cast<float>(t.s / P.foreheadHalfWidth);
  }
}

void nasolabialLines(const Params& P, FaceMesh& M, const RingBlock& mouth)
{
  // ordered from the nose wing down, i.e. by decreasing angle from the mouth corner
  const int nl = P.nasolabialRing;
  for (int side = 0; side < 2; ++side)
  {
    std::vector<std::pair<double, int>> line;
    for (size_t k = 0; k < mouth.cn.size(); ++k)
    {
      if ((side == 0) != (mouth.cn[k] > 0) || mouth.cn[k] == 0) continue;
      const double nu = std::atan2(mouth.sn[k], std::abs(mouth.cn[k])) * 180.0 / kPi;
      if (nu >= P.nasolabialBottom && nu <= P.nasolabialTop)
        line.push_back({-nu, mouth.ring[nl][k]});
    }
    std::sort(line.begin(), line.end());
    for (const auto& [key, v] : line)
      M.nasolabial[side].push_back(v);
  }
}

void textureChart(const Params& P, FaceMesh& M, const std::vector<VertexTag>& tags)
{
  const size_t n = M.points.size();
  M.tcoords.resize(n);
  for (size_t v = 0; v < n; ++v)
  {
    const double u = 0.5 + tags[v].s / (2 * kPi * P.scaleS);
    const double w = (M.points[v].y - P.neckBottomY) / (P.crownY - P.neckBottomY);
    M.tcoords[v] = {static_cast<float>(u), static_cast<float>(w)};
  }
}

Fapu faceFapu(const FaceMesh& M)
{
  try
  {
    return measureFapu(
        [&](int code) -> std::optional<Vec3>
        {
          for (size_t i = 0; i < M.fpCodes.size(); ++i)
            if (M.fpCodes[i] == code)
              return Vec3{M.fpPositions[i].x, M.fpPositions[i].y, M.fpPositions[i].z};
          return std::nullopt;
        });
  }
  catch (const std::runtime_error& e)
  {
    // Parameters can place the feature points so that a FAPU is not positive (a mouth raised
    // above the nose tip): the face.json's to change, not a fault of the builder.
    throw std::runtime_error(std::string("face builder: ") + e.what() +
                             ": the eyes must lie apart and above the nose tip, the mouth below "
                             "it (eyes.centre, nose, mouth.centre_y)");
  }
}
} // namespace labels

void Builder::label()
{
  using namespace labels;
  labelSkinAreas(P, S, M, tags);
  albedo(P, S, M, tags);
  // The feature points the construction fixes, then those the parameters place on the chart.
  mouthFeaturePoints(P, M, mouth, fpVertex);
  eyeAndEarFeaturePoints(P, M, eye, ear, fpVertex);
  headFeaturePoints(P, M, tags, crownVertex, backColumn, fpVertex, fpPosition);
  chartTargetFeaturePoints(P, M, tags, fpVertex, fpPosition);
  listFeaturePoints(M, fpVertex, fpPosition);
  foreheadRows(P, M, tags, foreheadLastRow);
  nasolabialLines(P, M, mouth);
  textureChart(P, M, tags);
  M.fapu = faceFapu(M);
}

FaceMesh buildFace(const Params& p, const BuildLimits& limits)
{
  FaceMesh m;
  Builder b(p, limits, m);
  b.buildSkin();
  b.buildEyeballs();
  b.buildTeeth();
  b.buildTongue();
  b.buildCavity();
  b.label();
  // The loader refuses every parameter known to make a point non-finite; should one slip past,
  // say where instead of handing a NaN face down the pipeline. (fuzz_face_build counts this
  // refusal as a find: the loader is the place for the check that names the key.)
  for (size_t v = 0; v < m.points.size(); ++v)
  {
    const glm::dvec3& x = m.points[v];
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      throw std::runtime_error("face builder: non-finite point at vertex " + std::to_string(v) +
                               " (" + std::string(partName(m.part[v])) +
                               "): a size or curve in the parameters is out of its range");
  }
  return m;
}

} // namespace sfae::face
