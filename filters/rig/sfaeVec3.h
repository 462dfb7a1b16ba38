// Small vector helpers on std::array<double, 3>, the point type of the rig and the fold check
// (plain arrays, so the per-frame loops stay free of any math library's types).
#pragma once

#include <array>
#include <cmath>

namespace sfae::vec3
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
} // namespace sfae::vec3
