// The weight W(d) of the paper's eq. 3 over the normalised ellipsoidal distance d (0 at the
// feature point, 1 on the ellipsoid). Every choice is smooth with W(0) = 1, W(1) = 0 and zero
// slope at both ends, so a displaced area joins the still skin without a crease and the
// feature point itself moves by exactly the FAP's amount.
#pragma once

#include "sfaeMath.h"

namespace sfae
{

enum class InfluenceWeight
{
  RaisedCosine = 0, ///< 0.5 (1 + cos(pi d)): the paper's choice (default)
  SmoothStep = 1,   ///< 1 - (3d^2 - 2d^3): the same ends, a little fuller in the middle
  Wendland = 2      ///< (1 - d)^4 (4d + 1): Wendland's C2 kernel, narrower peak, longer tail
};

inline double influenceWeight(InfluenceWeight kind, double d)
{
  if (!(d < 1)) return 0.0; // also catches NaN
  if (d <= 0) return 1.0;
  switch (kind)
  {
  case InfluenceWeight::SmoothStep:
    return 1.0 - smoothstep(0.0, 1.0, d);
  case InfluenceWeight::Wendland:
  {
    const double a = 1.0 - d;
    return a * a * a * a * (4.0 * d + 1.0);
  }
  case InfluenceWeight::RaisedCosine:
  default:
    return raisedCosine(d);
  }
}

} // namespace sfae
