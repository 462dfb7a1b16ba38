// The analytic surface of the built-in face: head sections, dome, neck and the feature relief
// (nose, lips, folds, bumps), all functions of the face chart (s across, y up, in cm).
#pragma once

#include "sfaeFaceParams.h"
#include "sfaeMath.h"

#include <glm/vec3.hpp>

namespace sfae::face
{

/// Elliptic coordinates of a chart point in a feature frame (mouth, eye, ear): mu >= 0 grows
/// outward from the segment between the two foci, nu is the angle (0 at the +u focus, pi/2 on
/// the +w side). The w axis is stretched by kPos / kNeg on its two sides.
struct EllipticFrame
{
  double cs = 0, cy = 0; ///< centre in the chart
  double a = 1;          ///< half distance between the foci
  double kPos = 1, kNeg = 1;
  bool vertical = false; ///< foci along y (ears) instead of s
  double side = 1;       ///< -1 mirrors u (right side of the face)

  /// chart -> (u along the focal axis, w across it)
  void local(double s, double y, double& u, double& w) const;
  void chart(double u, double w, double& s, double& y) const;
  /// (mu, cos nu, sin nu) of a chart point; exact at the axes so that midline vertices stay on
  /// the midline.
  void coords(double s, double y, double& mu, double& cn, double& sn) const;
  /// The chart point at (mu, nu).
  void point(double mu, double cn, double sn, double& s, double& y) const;
};

class Shape
{
public:
  explicit Shape(const Params& p);

  double azimuth(double s) const { return s / P.scaleS; }
  /// Outward horizontal direction at chart column s.
  glm::dvec3 radial(double s) const;
  /// Head section (no relief) at chart point (s, y), y at most the dome start.
  glm::dvec3 section(double s, double y) const;
  /// Skull dome above the dome start, phi in [0, pi/2] from its base to the crown.
  glm::dvec3 dome(double s, double phi) const;
  /// Outward relief of the features at (s, y), in cm.
  double relief(double s, double y) const;
  /// Skin point of the chart (section + relief), for y up to the dome start.
  glm::dvec3 surface(double s, double y) const;

  /// Vertical lip coordinate: 0 at the seam, 1 at the vermilion border (+ upper, - lower).
  double lipCoordinate(double s, double y, double* cosNu = nullptr) const;
  /// How much hair covers the skin point at azimuth column s and height y (0 skin .. 1 hair):
  /// a blend across the hairline measured across the line, so the steep runs (in front of and
  /// behind the ear) are as soft as the level ones.
  double hair(double s, double y) const;
  /// Signed distance (cm, + towards the crown) from the hairline, across the line.
  double hairDistance(double s, double y) const;
  /// Cupid's bow: relative height change of the upper vermilion border at lateral position x.
  double bow(double x) const;

  const EllipticFrame& mouthFrame() const { return Mouth; }
  EllipticFrame eyeFrame(double side) const;
  EllipticFrame earFrame(double side) const;
  double mouthMu(double height) const; ///< mu of a ring of that midline height
  const Params& params() const { return P; }

private:
  double sectionRadius(double alpha, double y) const;
  double nose(double s, double y) const;
  double lips(double s, double y) const;
  double nasolabial(double s, double y) const;

  const Params& P;
  EllipticFrame Mouth;
  double VermilionMu = 1, NasolabialMu = 1;
  std::vector<double> Hairline; ///< hairline height every HairlineStep degrees of azimuth
  static constexpr double HairlineStep = 0.5;
};

/// Raised cosine: 1 at 0, 0 from |t| >= 1, smooth.
double bell(double t);

} // namespace sfae::face
