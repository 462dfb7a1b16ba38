// The small maths every layer uses, written once: pi, the smooth ramps, and vector helpers on
// std::array<double, 3>, the point type of the rig, the effects and the fold check (plain arrays,
// so the per-frame loops stay free of any math library's types; the face generator works in GLM
// vectors, which it needs for much more than these).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace sfae
{

constexpr double kPi = 3.14159265358979323846;

/// 0 below e0, 1 above e1, and 3t^2 - 2t^3 of t = (x - e0) / (e1 - e0) between: zero slope at
/// both ends. e1 < e0 gives the falling ramp; e0 == e1 is a step (1 from x = e0 on).
inline double smoothstep(double e0, double e1, double x)
{
  if (e1 == e0) return x < e0 ? 0.0 : 1.0;
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

/// 0.5 (1 + cos(pi d)): 1 at d = 0, 0 at d = 1, zero slope at both (the paper's fall-off; the
/// caller decides what lies beyond d = 1).
inline double raisedCosine(double d)
{
  return 0.5 * (1.0 + std::cos(kPi * d));
}

namespace vec3
{
using V3 = std::array<double, 3>;

inline V3 sub(const V3& a, const V3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline V3 add(const V3& a, const V3& b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline V3 scale(const V3& a, double s)
{
  return {a[0] * s, a[1] * s, a[2] * s};
}
inline double dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline V3 cross(const V3& a, const V3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const V3& a)
{
  return std::sqrt(dot(a, a));
}
inline double distance(const V3& a, const V3& b)
{
  return norm(sub(a, b));
}
/// a + t (b - a).
inline V3 lerp(const V3& a, const V3& b, double t)
{
  return add(a, scale(sub(b, a), t));
}
} // namespace vec3

} // namespace sfae
