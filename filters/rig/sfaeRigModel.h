// The per-model precomputation of vtkSFAEFapDeformFilter and its per-frame evaluation, in plain
// C++ over plain arrays (the filter only moves data between VTK arrays and this).
//
// Built once per model and calibration (RigModel::build): for every eq.-3 FAP the list of the
// points inside its ellipsoid with their weights W(d) * W'k, turned into a per-point list so a
// frame is one pass over the influenced points; the jaw weights; the eyeball, pupil, iris,
// lid, lip and tongue point lists. A frame (RigModel::deform) then costs about the number of
// influenced points.
//
// Order of a frame (each step in the frame of the previous one):
//   1. eq. 3: x += sum_f W(d_f) W'k,f * FAP_f * FAPU_f * direction_f   (this sum is the
//      "Displacement" output: the local part, before any rigid motion). Large values are applied
//      as a flow of small eq.-3 steps with the areas of influence moving along with their
//      feature points (influence.json "flow"), which cannot fold the skin.
//   2. tongue roll about the tongue's long axis (through 6.2, along z)
//   3. the upper lip kept in front of the upper teeth
//   4. eyes: pupil dilation, then eyeball rotation (R = Ry(yaw) Rx(pitch), about the centre)
//      and thrust; the lids are then pushed forward (along z only, so their vertical FAP motion
//      stays exact) to stay clearance outside the (thrust-moved) eyeball sphere
//   5. jaw: blended rotation about the hinge by w * theta plus translation w * t, where theta
//      makes the reference point 2.1 move down by exactly open_jaw * MNS.
//   6. the lower lip kept in front of the lower teeth where the jaw has taken them.
//   7. where skin triangles turned over, the displacement is relaxed (rigid.json "relaxation"),
//      feature points pinned; then steps 3, 4's lid rule and 6 are applied again.
// The lip FAPs place the lips relative to the neutral face whatever the jaw does (the standard:
// open_jaw "does not affect mouth opening"): the jaw does not carry the lips (rigid.json), and
// on the skin it carries with weight w a lip FAP's eq.-3 displacement counts (1 - w) times. Lip
// FAP pairs that would push the lips through each other are first reduced so the lips meet (in a
// flow, again by what the flow carries the lips past each other).
// Feature points that are no vertex of the mesh (7.1, maybe 6.x) are carried as extra
// "virtual" samples after the mesh points, taking the specific area and part of the nearest
// vertex, so their moved positions are known too.
#pragma once

#include "sfaeFapu.h"
#include "sfaeHighLevelFaps.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeInfluenceWeight.h"
#include "sfaeRigConfig.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace sfae
{

/// What the rig needs to know about a face model (the model contract's arrays).
struct RigModelInput
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int64_t, 3>> triangles;
  std::vector<int> specificArea; ///< per point, id into areaNames (-1 = none)
  std::vector<std::string> areaNames;
  std::vector<int> part; ///< per point, id into partNames (-1 = none)
  std::vector<std::string> partNames;
  std::vector<int> featurePoint; ///< per point, FP code or -1
  std::vector<int> fpCodes;      ///< FeaturePointCodes
  std::vector<std::array<double, 3>> fpPositions;
  Fapu fapu;
  std::vector<std::array<double, 3>> eyeballCenters; ///< left, right (may be empty)
  double eyeballRadius = 0;
};

/// The area of influence of one FAP, for display and tests.
struct RigInfluence
{
  int fap = 0;
  std::vector<int64_t> pointIds; ///< mesh points only
  std::vector<float> weights;    ///< W(d) * W'k, 1 at the feature point
  std::array<double, 3> centre{};
  std::array<double, 3> radii{};               ///< cm
  std::array<std::array<double, 3>, 3> axes{}; ///< axes[i] = direction of radii[i]
};

namespace rigmodel
{
/// An eyeball's rig: its pivot, axis and radius, its pupil, iris and lid samples.
struct Eye
{
  std::array<double, 3> centre{}, axis{};
  double radius = 0, pupilAngle = 0, irisAngle = 0;
  std::vector<int> samples, pupil, iris, lids;
  std::vector<double> lidRadius; ///< per lid: radius + its neutral clearance (frame-invariant)
  int yawFap = 0, pitchFap = 0, thrustFap = 0, dilateFap = 0;
};
/// A row of teeth as a depth map (largest z per cell) and the lip samples kept in front of it.
struct TeethMap
{
  double x0 = 0, y0 = 0, cell = 1;
  int nx = 0, ny = 0;
  std::vector<float> zmax; ///< -inf where no tooth
  std::vector<int> lipSamples;
  std::vector<double> lipGap; ///< per lip sample: its neutral gap, at most the clearance
  double depthAt(double x, double y) const;
};
/// Two lip FAPs that push the lips towards each other.
struct LipPair
{
  int top, bottom; ///< FAP numbers
  double room;     ///< top + bottom may reach this before the lips touch (FAP units)
};
/// W(d) * W'k, with W'k drawn towards 1 near the feature point: W'k + (1 - W'k) W^p
/// (p = influence.json fp_area_blend, 0: W'k as given).
inline double blendedWeight(double w, double a, double fpAreaBlend)
{
  if (!(a > 0) || fpAreaBlend <= 0 || a >= 1) return w * a;
  const double p = fpAreaBlend == 0.5 ? std::sqrt(w)
                   : fpAreaBlend == 1 ? w
                                      : std::pow(w, fpAreaBlend);
  return w * (a + (1 - a) * p);
}
} // namespace rigmodel

class RigModel
{
public:
  /// Throws sfae::InputError (calibration names unknown to the model, naming file and key) or
  /// std::runtime_error (the model lacks what the contract promises).
  void build(const RigModelInput& in, const InfluenceConfig& influence, const RigConfig& rig,
             InfluenceWeight weight);

  /// Deforms one frame. `faps` = effective low-level values (index n-1). Writes the moved
  /// points (3 * numberOfPoints() floats, mesh points only), the eq.-3 displacement per mesh
  /// point (same size) and the moved position of every feature point (3 *
  /// numberOfFeaturePoints(), in fpCodes order). The filter passes its output arrays, so a
  /// frame writes each value once. Not reentrant: one frame at a time per model (the scratch
  /// positions are kept between frames to spare the allocation).
  void deform(const FapVector& faps, float* points, float* displacement, float* fpPositions) const;

  /// The anatomical limits of influence.json (unless switched off): values past what the face
  /// can do saturate smoothly. The deformation filter applies them before deform and before
  /// publishing FAPValues, so every stage sees the same values.
  void applyLimits(FapVector& faps) const;
  /// The value each FAP was applied with in the last frame (index n-1): for the eq.-3 FAPs the
  /// amplitude after the lip contact rule and the overlap solve (what the linear sum of their
  /// fields used), for the others the value itself.
  const FapVector& appliedAmplitudes() const { return Applied; }
  /// The largest value of FAP n (on the side of `sign`) that the rig applies as plain eq. 3,
  /// linear in the value: below its limit's knee and within one flow step (infinity for FAPs
  /// without either). glTF morph targets are sampled there.
  double linearRange(int fapNumber, int sign) const;
  /// `faps` with the lip contact pairs of rigid.json applied: lips that would pass through
  /// each other meet instead (what deform starts from; where a flow of eq. 3 carries the lips
  /// past the meeting, deform narrows the pairs' room by the overshoot). `amplitudes` (when
  /// given) receives overlapAmplitudes of the returned values, so the caller need not solve
  /// them again.
  FapVector withLipContact(const FapVector& faps, std::vector<double>* amplitudes = nullptr) const;
  /// The soft limit: v itself up to knee * limit, then smoothly towards the limit.
  static double softLimit(double v, double lo, double hi, double knee);
  /// Off: values are used as sent, past the limits too (to measure the limits).
  void setApplyLimits(bool on) { ApplyLimits = on; }
  /// Off: lips may pass through each other (to measure one FAP's own field).
  void setLipContact(bool on) { LipContact = on; }

  /// The amplitude of every eq.-3 slot for these values: the value itself, except where the
  /// areas of influence of several sent FAPs overlap (then solved so each sent feature point
  /// moves by exactly its own value). `solved` (when given) says whether the solve was taken:
  /// false where it would swing the skin and the plain sum was kept.
  std::vector<double> overlapAmplitudes(const FapVector& faps, bool* solved = nullptr) const;

  const RigInfluence* influence(int fap) const;
  /// Jaw weight of every mesh point (0 = still, 1 = moves with the jaw).
  std::vector<float> jawWeights() const;
  /// Angle (rad) about the hinge axis that moves the reference point down by `down` cm.
  double jawAngleFor(double down) const;
  /// The jaw angle a frame produces (from its open_jaw value).
  double jawAngleOf(const FapVector& faps) const;
  int numberOfPoints() const { return NumPoints; }
  int numberOfFeaturePoints() const { return static_cast<int>(FpSample.size()); }

private:
  using Eye = rigmodel::Eye;
  using TeethMap = rigmodel::TeethMap;

  int NumPoints = 0;
  int NumSamples = 0;
  std::vector<std::array<double, 3>> Neutral; ///< samples: mesh points then virtual FPs
  std::vector<int> FpSample;                  ///< per fpCodes entry
  Fapu Units;
  double LidClearance = 0, PupilMin = 0, PupilMax = 0, LipClearance = 0;

  // eq. 3, per sample: entries [Offsets[i], Offsets[i+1]) of (FapSlot, Weight).
  std::vector<int> EqFaps;                  ///< FAP number per slot
  std::array<int, kNumFaps> SlotOfFap{};    ///< slot per FAP (index n-1), -1 = none
  std::vector<std::array<double, 3>> EqDir; ///< unit size * direction per slot
  std::vector<char> EqNeutralRelative;      ///< per slot: counts (1 - jaw weight) times
  std::vector<int> Offsets, Slot;
  std::vector<float> Weight;     ///< W(d) W'k at rest
  std::vector<float> AreaFactor; ///< W'k (smoothed), -1 for the feature point's own entry
  std::vector<std::array<double, 3>> EqCentre; ///< per slot: the neutral feature point
  std::vector<std::array<std::array<double, 3>, 3>> EqToUnit; ///< per slot: x -> ellipsoid frame
  std::vector<double> EqMinRadius;                            ///< per slot: smallest semi-axis
  std::vector<int> EqFpSample;                                ///< per slot: its feature point
  std::vector<int> EqPinStart, EqPin; ///< per slot: the classes pinned when it is sent
  std::vector<double> Coupling;       ///< slots x slots, see overlapAmplitudes
  InfluenceWeight WeightKind = InfluenceWeight::RaisedCosine;
  double FpAreaBlend = 0; ///< influence.json fp_area_blend (0: W'k as given)
  /// W(d) * W'k, with W'k drawn towards 1 near the feature point: W'k + (1 - W'k) W^p. The
  /// skin right around a feature point then moves with it whatever its area, so a corner
  /// stretched far does not run into the slower area beside it; areas of weight 0 stay still.
  double blendedWeight(double w, double a) const
  {
    return rigmodel::blendedWeight(w, a, FpAreaBlend);
  }
  double FlowStep = 0; ///< largest step, as a fraction of the smallest semi-axis (0: one step)
  int FlowMaxSteps = 1;
  std::vector<RigInfluence> Influences; ///< per slot

  // jaw
  std::vector<int> JawSamples;
  std::vector<float> JawWeight;
  std::vector<float> SampleJawWeight; ///< per sample (0 for the points the jaw leaves)
  // Many jaw samples share a weight (the rigid chin and teeth all have 1), so a frame evaluates
  // cos and sin of w * theta once per distinct weight: JawDistinct[JawWeightIndex[k]] = weight k.
  std::vector<int> JawWeightIndex;
  std::vector<double> JawDistinct;
  std::array<double, 3> Hinge{}, HingeAxis{}, JawReference{};
  int JawReferenceSample = -1;
  int OpenFap = 0, ThrustFap = 0, ShiftFap = 0;

  std::vector<Eye> Eyes;
  TeethMap UpperTeeth, LowerTeeth;
  using LipPair = rigmodel::LipPair;
  std::vector<LipPair> LipContactPairs;

  // tongue roll
  std::vector<int> TongueSamples;
  int TongueRollFap = 0, TongueAxisSample = -1;
  double TongueHalfWidth = 0;

  std::array<std::array<double, 2>, kNumFaps> Limit{}; ///< [lo, hi] per FAP; 0, 0 = none
  double LimitKnee = 0.8;
  std::vector<InfluenceConfig::CoupledLimit> CoupledLimits;
  bool ApplyLimits = true;
  bool LipContact = true;

  // withLipContact with each pair's room narrowed by slack[i] (FAP units; empty: none).
  FapVector lipContact(const FapVector& faps, std::vector<double>* amplitudes,
                       const std::vector<double>& slack) const;
  // The flowed lips are brought to their meeting in at most this many passes, each applying the
  // contact rule again; a pair within the tolerance (FAP units) of it is met.
  static constexpr int kLipFlowPasses = 4;
  static constexpr double kLipFlowTolerance = 0.05;

  // The steps of a frame's eq. 3 (deform): how many flow steps the values need, the feature
  // points' paths over them (FlowCentres, their ends in FlowEnd), every sample's path (into Pos
  // and `displacement`).
  int flowSteps() const;
  std::array<double, 3> eq3Increment(int sample, const std::array<double, 3>& p,
                                     const std::array<double, 3>* centres) const;
  void flowFeaturePoints(int steps) const;
  void flowSamples(int steps, std::vector<std::array<double, 3>>& pos, float* displacement) const;
  // Step 5 of a frame: the jaw's samples rotated about the hinge and moved by `jawT`, by weight.
  void moveJaw(std::vector<std::array<double, 3>>& pos, double theta,
               const std::array<double, 3>& jawT) const;
  // relaxation of folds; `contacts` applies the lip and lid contact rules to a set of positions
  bool relaxFolds(std::vector<std::array<double, 3>>& pos,
                  const std::function<void(std::vector<std::array<double, 3>>&)>& contacts) const;
  RigRelaxation Relax;
  std::vector<char> RepIsLip; ///< per representative: in a lip area (lips.upper/lower_areas)
  int RepCount = 0;
  std::vector<int> RepOf;                   ///< per mesh point: its coincidence class
  std::vector<int> RepPointStart, RepPoint; ///< per class: its mesh points
  std::vector<int> RepNbOffsets, RepNb;     ///< per class: neighbouring classes
  std::vector<int> RepTriStart, RepTri;     ///< per class: its skin triangles
  std::vector<std::array<int, 3>> SkinTriangles;
  std::vector<std::array<double, 3>> SkinNormal0; ///< unit neutral normal per skin triangle

  // Per-frame scratch, kept so a frame allocates nothing.
  mutable std::vector<std::array<double, 3>> Pos;     ///< samples, in the frame's steps
  mutable std::vector<std::array<double, 3>> SlotVec; ///< per eq.-3 slot: amplitude * unit * dir
  mutable std::vector<std::array<double, 3>> SlotCentreVec; ///< per slot: its FP's motion
  mutable std::vector<std::array<double, 3>> FlowCentres;   ///< per flow step and slot: its FP
  mutable std::vector<std::array<double, 3>> FlowEnd;       ///< per slot: its FP after the flow
  mutable FapVector Applied{};
  mutable std::vector<std::array<double, 2>> JawCosSin;
};

} // namespace sfae
