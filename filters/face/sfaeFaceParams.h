// The parameters of the built-in neutral face, read from data/face.json (documented in
// data/face.md). Plain data: the builder (sfaeFaceBuilder.h) turns them into a mesh.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sfae::face
{

/// A smooth curve y(x) through knots (x ascending): cubic Hermite with Catmull-Rom tangents,
/// limited so that it never overshoots between two knots (profiles must not ring); constant
/// beyond the end knots.
struct Curve
{
  std::vector<double> x, y;
  double operator()(double t) const;
};

/// An anisotropic raised-cosine bump on the face chart (s across, y up, both in cm), added
/// along the outward radial direction. Rotated by `angle` (degrees, counter-clockwise).
struct Bump
{
  std::string name;
  double s = 0, y = 0, rs = 1, ry = 1, height = 0, angle = 0;
  bool mirror = true; ///< also at -s (the other side of the face)
};

struct Rgb
{
  double r = 0, g = 0, b = 0;
};

struct Params
{
  std::string file; ///< where they came from (for messages)

  // mesh density (cm between grid lines)
  double colFace = 0.25, colSide = 0.4, colBack = 0.7, faceLimitS = 5.5, sideLimitS = 9.0;
  double rowFace = 0.25, rowNeck = 0.6, rowForehead = 0.3, rowScalp = 0.6;
  double faceBottomY = -9.0; ///< rowFace applies from here up to the eye blocks' top

  // head
  double scaleS = 9.5; ///< chart s = scaleS * azimuth (rad): cm at the front of the face
  double neckBottomY = -14, skullStartY = 7, crownY = 14.6, hairlineY = 11.2;
  Curve halfWidth, frontDepth, backDepth, frontExponent, backExponent; ///< head sections by y
  Curve neckHalfWidth, neckDepth, neckCentreZ;                         ///< neck sections by y
  Curve jawLine; ///< y of the jaw line (mandible border / skull base) by azimuth (degrees)
  double jawSoftness = 0.6;
  double domeExponent = 1.0; ///< dome profile: 1 = ellipse, < 1 boxier

  // eyes (left eye; the right one is its mirror image)
  double eyeS = 3.05, eyeY = 3.5, eyeballZ = 8.3, eyeballRadius = 1.22, irisRadius = 0.575;
  double pupilRatio = 1.0 / 3.0, eyeHalfWidth = 1.25, canthalTilt = 0.1, lidGap = 0.05;
  double upperLidShape = 0.6, lowerLidShape = 0.8, lidPeakShift = -0.1;
  /// How far the lids reach over the iris at rest, as fractions of its radius (0: tangent).
  double upperLidCover = 0, lowerLidCover = 0;
  std::array<double, 4> eyeBlock{0.9, 5.4, 1.9, 5.3}; ///< s0, s1, y0, y1
  double eyeFocus = 1.15, eyeStretchUp = 1.0, eyeStretchDown = 1.0;
  std::vector<double> eyeRings;     ///< ring heights above the lid margin (cm)
  std::vector<double> lidThickness; ///< extra radius over the eyeball per lid ring (cm)
  int lidRings = 4;                 ///< rings that belong to the lids
  double lidCrease = 0.1;           ///< depth of the upper lid crease (cm), at ring lidRings
  int eyeballSegments = 32;

  // mouth
  double mouthY = -3.05, mouthFocus = 2.3, seamGap = 0.02;
  std::array<double, 4> mouthBlock{-4.4, 4.4, -5.7, -0.6};
  double mouthStretchUp = 1.0, mouthStretchDown = 1.12;
  std::vector<double> mouthRings; ///< ring heights above the seam at the midline (cm)
  int vermilionRing = 6;          ///< the ring that is the vermilion border
  double bowPeakS = 0.5, bowPeak = 0.08, bowDip = 0.1, bowWidth = 0.3;
  Curve upperLip, lowerLip; ///< protrusion (cm) by lip coordinate (0 seam, 1 vermilion border)
  double lipTaper = 0.5, seamGroove = 0.1, seamGrooveWidth = 0.07;
  int nasolabialRing = 12;
  double nasolabialDepth = 0.12, nasolabialWidth = 0.2, nasolabialBulge = 0.2;
  double nasolabialTop = 70, nasolabialBottom = -35; ///< extent (degrees from the corner)

  // nose
  Curve noseHeight, noseHalfWidth, noseRoundness;

  // ears (left ear)
  double earS = 15.5, earY = 3.3, earFocus = 2.3, earProtrusion = 1.7, earBack = 1.3;
  std::array<double, 4> earBlock{14.7, 16.5, 0.3, 6.4};
  std::vector<double> earRings;
  double earConcha = 0.35;
  double earHelix = 0.15, earHelixAt = 0.2; ///< rolled rim: height (cm), ring fraction of its crest
  double earLobe = 0.4;                     ///< how far the lobe stands off, relative to the helix
  double earAntihelix = 0.1,
         earAntihelixAt = 0.45; ///< ridge inside the scapha: height, ring fraction
  double earTragus = 0.2;       ///< the tragus: a flap in front of the concha (cm out of the head)

  // bumps
  std::vector<Bump> bumps;

  // inner parts
  double teethFrontZ = 10.3, teethArchDepth = 3.5, teethHalfWidth = 2.2, teethHeight = 0.95,
         teethThickness = 0.6, teethGap = 0.0;
  double tongueLength = 4.6, tongueHalfWidth = 2.0, tongueThickness = 1.2, tongueFrontZ = 10.0;
  double cavityDepth = 5.0, cavityHalfWidth = 2.6, cavityHalfHeight = 1.9, cavityRimZ = 10.5;

  // labels
  double browY = 5.9, browHalfHeight = 0.35, browInnerS = 1.0, browOuterS = 5.2, browArch = 0.3;
  double lipCornerRadius = 0.55, nasolabialZone = 1.6, chinHalfWidth = 2.4, foreheadHalfWidth = 6.0;

  /// Feature points not fixed by the construction: chart targets (s, y) and, for points on the
  /// side of the head, the azimuth in degrees instead of s (flag set).
  struct Target
  {
    int code = 0;
    double s = 0, y = 0;
    bool azimuth = false;
  };
  std::vector<Target> targets;
  double hairOverCrown = 0.5;                    ///< 11.5 above the crown vertex
  std::array<double, 3> spineTop{0, -2.5, -3.0}; ///< 7.1

  // palette
  Rgb skin, lips, brow, sclera, iris, pupil, teeth, tongue, cavity, scalp;
  Rgb blush;                         ///< colour the cheeks tend to
  double blushS = 3.6, blushY = 0.2; ///< centre of the blush (chart cm, left side)
  double blushRadius = 2.2, blushAmount = 0.25;
  double lipBlend = 0.08, browBlend = 0.15;
  /// Painted brow (albedo only; the brow areas use areas.brow): a stroke from inner_s to outer_s
  /// whose arch peaks at `browPeakAt` of its length, `browStrokeArch` above areas.brow.y, and
  /// thins from the head to the tail.
  double browPeakAt = 0.62, browStrokeArch = 0.35, browHead = 0.2, browTail = 0.07;
  Curve hairline;            ///< height of the hairline (cm) by azimuth (degrees, 0 = midline)
  double hairBlend = 0.4;    ///< half width of the skin-to-hair colour blend (cm)
  double partingShade = 0.3; ///< how much skin colour shows along the side parting
  Rgb lidShadow;             ///< the lid skin tends to this colour (from the lid margin out)
  double lidShadowAmount = 0.15;
  double earTint = 0.3;                   ///< the ear leaf tends to the blush colour by this
  double noseTint = 0.2, noseTintY = 0.0; ///< blush on the nose tip: amount, height
  std::array<double, 2> noseTintRadius{1.0, 1.2}; ///< its radii (chart s, y)
  Rgb lash;                                       ///< lash line colour along the lid margins
  double lashUpper = 0.8, lashLower = 0.3;        ///< its strength on the upper and lower margin
  Curve hairThickness; ///< scalp rise under the hair (cm) by height (fuller at the crown, sides)
  Curve hairRamp;      ///< over how many cm inside the hairline it is reached, by azimuth
  double hairEarClearance = 1.0;     ///< the hair volume fades to nothing over this (cm) at the ear
  double hairEarClearanceBack = 2.0; ///< the same behind the ear, where the leaf leans back
  /// Side parting: a groove in the hair volume along x = partX from the front hairline back to
  /// partBackZ; partDepth = fraction of the volume missing at the line, partWidth its half width.
  double partX = 2.5, partBackZ = -2.0, partDepth = 0.5, partWidth = 0.4;
};

/// Reads and checks the parameter file. Throws sfae::InputError naming the file, the line and the
/// key (a key no parameter uses is refused as a typo).
Params loadParams(const std::string& file);

} // namespace sfae::face
