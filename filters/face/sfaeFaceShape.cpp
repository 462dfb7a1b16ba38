#include "sfaeFaceShape.h"

#include <algorithm>
#include <cmath>

namespace sfae::face
{

double bell(double t)
{
  t = std::abs(t);
  return t >= 1 ? 0.0 : raisedCosine(t);
}

void EllipticFrame::local(double s, double y, double& u, double& w) const
{
  if (vertical)
  {
    u = y - cy;
    w = side * (s - cs);
  }
  else
  {
    u = side * (s - cs);
    w = y - cy;
  }
}

void EllipticFrame::chart(double u, double w, double& s, double& y) const
{
  if (vertical)
  {
    y = cy + u;
    s = cs + side * w;
  }
  else
  {
    s = cs + side * u;
    y = cy + w;
  }
}

void EllipticFrame::coords(double s, double y, double& mu, double& cn, double& sn) const
{
  double u, w;
  local(s, y, u, w);
  w /= (w >= 0 ? kPos : kNeg);
  if (w == 0 && std::abs(u) >= a)
  {
    // on the focal axis beyond a focus: exactly nu = 0 or pi
    mu = std::acosh(std::abs(u) / a);
    cn = u > 0 ? 1.0 : -1.0;
    sn = 0.0;
    return;
  }
  if (u == 0)
  {
    // on the perpendicular axis: exactly nu = +-pi/2 (keeps midline vertices on the midline)
    mu = std::asinh(std::abs(w) / a);
    cn = 0.0;
    sn = w < 0 ? -1.0 : 1.0;
    return;
  }
  const double d1 = std::hypot(u - a, w), d2 = std::hypot(u + a, w);
  mu = std::acosh(std::max(1.0, (d1 + d2) / (2 * a)));
  cn = std::clamp((d2 - d1) / (2 * a), -1.0, 1.0);
  sn = std::sqrt(std::max(0.0, 1 - cn * cn));
  if (w < 0) sn = -sn;
}

void EllipticFrame::point(double mu, double cn, double sn, double& s, double& y) const
{
  const double u = a * std::cosh(mu) * cn;
  double w = a * std::sinh(mu) * sn;
  w *= (sn >= 0 ? kPos : kNeg);
  chart(u, w, s, y);
}

Shape::Shape(const Params& p) : P(p)
{
  Mouth.cs = 0;
  Mouth.cy = p.mouthY;
  Mouth.a = p.mouthFocus;
  Mouth.kPos = p.mouthStretchUp;
  Mouth.kNeg = p.mouthStretchDown;
  VermilionMu = mouthMu(p.mouthRings[p.vermilionRing]);
  NasolabialMu = mouthMu(p.mouthRings[p.nasolabialRing]);
  for (double a = 0; a <= 180.0 + 1e-9; a += HairlineStep)
    Hairline.push_back(p.hairline(a));
}

double Shape::mouthMu(double height) const
{
  return std::asinh(height / P.mouthFocus);
}

EllipticFrame Shape::eyeFrame(double side) const
{
  EllipticFrame f;
  f.cs = side * P.eyeS;
  f.cy = P.eyeY;
  f.a = P.eyeFocus;
  f.kPos = P.eyeStretchUp;
  f.kNeg = P.eyeStretchDown;
  f.side = side;
  return f;
}

EllipticFrame Shape::earFrame(double side) const
{
  EllipticFrame f;
  f.cs = side * P.earS;
  f.cy = P.earY;
  f.a = P.earFocus;
  f.vertical = true;
  f.side = side;
  return f;
}

glm::dvec3 Shape::radial(double s) const
{
  const double a = azimuth(s);
  return {std::sin(a), 0.0, std::cos(a)};
}

double Shape::sectionRadius(double alpha, double y) const
{
  const double ca = std::cos(alpha), sa = std::abs(std::sin(alpha));
  // head: superellipse |x/W|^n + |z/D|^n = 1, front and back halves with their own D and n
  const double W = P.halfWidth(y);
  const double D = ca >= 0 ? P.frontDepth(y) : P.backDepth(y);
  const double n = ca >= 0 ? P.frontExponent(y) : P.backExponent(y);
  // (a^n + b^n)^(-1/n), scaled by the larger term so neither power under- or overflows
  const double a = sa / W, b = std::abs(ca) / D, big = std::max(a, b);
  const double rf = 1.0 / (big * std::pow(std::pow(a / big, n) + std::pow(b / big, n), 1.0 / n));
  // neck: ellipse centred at z = zc; intersect the ray from the head axis
  const double Wn = P.neckHalfWidth(y), Dn = P.neckDepth(y), zc = P.neckCentreZ(y);
  const double A = sa * sa / (Wn * Wn) + ca * ca / (Dn * Dn);
  const double B = -2 * zc * ca / (Dn * Dn);
  const double C = zc * zc / (Dn * Dn) - 1;
  const double rn = (-B + std::sqrt(std::max(0.0, B * B - 4 * A * C))) / (2 * A);
  // the jaw line (mandible border, skull base at the back) separates the two
  const double yj = P.jawLine(std::abs(alpha) * 180.0 / kPi);
  const double m = smoothstep(yj - P.jawSoftness, yj + P.jawSoftness, y);
  return m * rf + (1 - m) * rn;
}

glm::dvec3 Shape::section(double s, double y) const
{
  const double a = azimuth(s);
  const double r = sectionRadius(a, y);
  return {r * std::sin(a), y, r * std::cos(a)};
}

glm::dvec3 Shape::dome(double s, double phi) const
{
  const double a = azimuth(s);
  const double r = sectionRadius(a, P.skullStartY);
  const double e = P.domeExponent;
  const double c = std::pow(std::max(0.0, std::cos(phi)), e);
  const double sn = std::pow(std::max(0.0, std::sin(phi)), e);
  return {r * std::sin(a) * c, P.skullStartY + (P.crownY - P.skullStartY) * sn,
          r * std::cos(a) * c};
}

double Shape::bow(double x) const
{
  const double ax = std::abs(x);
  return P.bowPeak * std::exp(-std::pow((ax - P.bowPeakS) / P.bowWidth, 2)) -
         P.bowDip * std::exp(-std::pow(ax / (0.6 * P.bowWidth), 2));
}

double Shape::lipCoordinate(double s, double y, double* cosNu) const
{
  double yy = y;
  if (y > P.mouthY) yy = P.mouthY + (y - P.mouthY) / (1 + bow(s));
  double mu, cn, sn;
  Mouth.coords(s, yy, mu, cn, sn);
  if (cosNu) *cosNu = cn;
  const double rho = mu / VermilionMu;
  return y >= P.mouthY ? rho : -rho;
}

double Shape::hair(double s, double y) const
{
  return smoothstep(-P.hairBlend, P.hairBlend, hairDistance(s, y));
}

double Shape::hairDistance(double s, double y) const
{
  // distance in the chart (cm) to the sampled hairline; a local slope correction would shrink
  // the distance far above the steep runs behind the ear
  const double az = std::abs(azimuth(s)) * 180.0 / kPi;
  const double cmPerDegree = P.scaleS * kPi / 180.0;
  const double h = P.hairline(az);
  double best = std::abs(y - h);
  const int n = static_cast<int>(Hairline.size());
  const int k0 = static_cast<int>(az / HairlineStep);
  for (int k = std::max(0, k0 - 60); k <= std::min(n - 1, k0 + 61); ++k)
  {
    const double ds = (k * HairlineStep - az) * cmPerDegree;
    if (std::abs(ds) < best) best = std::min(best, std::hypot(ds, y - Hairline[k]));
  }
  return y >= h ? best : -best;
}

double Shape::nose(double s, double y) const
{
  const double h = P.noseHeight(y);
  if (h <= 0) return 0.0;
  const double w = P.noseHalfWidth(y);
  return h * std::pow(bell(s / w), P.noseRoundness(y));
}

double Shape::lips(double s, double y) const
{
  double cn = 0;
  const double rho = lipCoordinate(s, y, &cn);
  const double sn = std::sqrt(std::max(0.0, 1 - cn * cn));
  const double taper = std::pow(sn, P.lipTaper);
  const double profile = rho >= 0 ? P.upperLip(rho) : P.lowerLip(-rho);
  // the lips roll inward at their contact line; the groove shows the closed seam
  const double d = (y - P.mouthY) / P.seamGrooveWidth;
  const double groove = -P.seamGroove * std::exp(-d * d) * std::pow(sn, 0.3);
  return profile * taper + groove;
}

double Shape::nasolabial(double s, double y) const
{
  double mu, cn, sn;
  Mouth.coords(s, y, mu, cn, sn);
  const double nu = std::atan2(sn, std::abs(cn)) * 180.0 / kPi; // from the corner, + up
  const double along = smoothstep(P.nasolabialBottom - 15, P.nasolabialBottom + 10, nu) *
                       (1 - smoothstep(P.nasolabialTop - 10, P.nasolabialTop + 5, nu));
  if (along <= 0) return 0.0;
  const double k = sn >= 0 ? P.mouthStretchUp : P.mouthStretchDown;
  const double scale = P.mouthFocus * std::sqrt(std::pow(std::sinh(mu), 2) + sn * sn) * k;
  const double d = (mu - NasolabialMu) * scale; // signed distance, + on the cheek side
  const double w = P.nasolabialWidth;
  const double groove = -P.nasolabialDepth * std::exp(-std::pow(d / w, 2));
  const double bulge =
      P.nasolabialBulge * smoothstep(-0.5 * w, 1.5 * w, d) * (1 - smoothstep(2 * w, 9 * w, d));
  return along * (groove + bulge);
}

double Shape::relief(double s, double y) const
{
  double r = nose(s, y) + lips(s, y) + nasolabial(s, y);
  for (const Bump& b : P.bumps)
  {
    for (int m = 0; m < (b.mirror ? 2 : 1); ++m)
    {
      const double sign = m == 0 ? 1.0 : -1.0;
      const double ds = s - sign * b.s, dy = y - b.y;
      const double ang = sign * b.angle * kPi / 180.0;
      const double u = std::cos(ang) * ds + std::sin(ang) * dy;
      const double v = -std::sin(ang) * ds + std::cos(ang) * dy;
      const double t = std::hypot(u / b.rs, v / b.ry);
      if (t < 1) r += b.height * bell(t);
    }
  }
  return r;
}

glm::dvec3 Shape::surface(double s, double y) const
{
  return section(s, y) + relief(s, y) * radial(s);
}

} // namespace sfae::face
