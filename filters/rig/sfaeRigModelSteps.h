// The steps of RigModel (sfaeRigModel.h). Of build, in its order: the samples (mesh points,
// then the feature points that are no vertex), the coincidence classes and the skin's triangles,
// one eq.-3 slot per FAP with an area of influence, the slots' coupling, the jaw, the eyes, the
// lips against the teeth and the tongue. Of a frame (deform): the steps after eq. 3 that move
// the samples (tongue, lips against the teeth, eyes and lids, jaw), and the relaxation of folds
// (FoldRelaxation). Private to the rig: declared here so the unit tests can check each step on
// its own.
#pragma once

#include "sfaeRigModel.h"

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sfae::rigmodel
{
using V3 = std::array<double, 3>;
using M3 = std::array<V3, 3>; // rows

/// The samples the rig moves: the mesh points, then the feature points that are no vertex, each
/// of those with the area and part of its nearest vertex.
struct Samples
{
  std::vector<V3> neutral;
  std::vector<int> nearest;  ///< per sample: its mesh point (itself for a mesh point)
  std::vector<int> area;     ///< per sample
  std::vector<int> part;     ///< per sample
  std::vector<int> fpSample; ///< per fpCodes entry: its sample
};
Samples sampleFeaturePoints(const RigModelInput& in);
/// The sample of a feature point; throws when the model has none.
int fpSampleOf(const RigModelInput& in, const std::vector<int>& fpSample, int code);

/// Coincident mesh points (duplicated seams) share one class, so they move together.
struct Classes
{
  std::vector<int> rep; ///< per mesh point
  int count = 0;
  std::vector<int> nbOffsets, nb;     ///< per class: its neighbours over every triangle
  std::vector<int> pointStart, point; ///< per class: its mesh points
};
Classes coincidenceClasses(const RigModelInput& in);

/// The skin's triangles with their neutral normals, for the relaxation of folds.
struct SkinSurface
{
  std::vector<std::array<int, 3>> triangles; ///< skin triangles not degenerate at rest
  std::vector<V3> normal0;                   ///< unit neutral normal per triangle
  std::vector<int> triStart, tri;            ///< per class: its skin triangles
  std::vector<int> nbOffsets, nb;            ///< per class: neighbours over skin edges only
};
SkinSurface skinSurface(const RigModelInput& in, const Classes& classes);

/// The id of a specific area of the model; fails naming the key that asks for it.
int requireArea(const RigModelInput& in, const std::string& name, const JsonLines& lines,
                const std::string& key);

/// W'k of the classes of an influence's spill areas (influence.json "spill"), in place: each
/// spill class takes the weight of the border class nearest along the surface, faded out.
void spillWeights(std::vector<double>& raw, const std::vector<int>& candidates,
                  const std::vector<int>& rep, const std::vector<int>& area,
                  const std::vector<char>& spillArea, double width,
                  const std::vector<int>& nbOffsets, const std::vector<int>& nb,
                  const std::vector<V3>& neutral, const Classes& classes);

/// Averages the values of the non-pinned candidates with their neighbours, `iterations` times;
/// values of 0 are pinned so an area the table keeps still stays exactly still.
std::vector<double> smoothPinned(const std::vector<double>& raw, const std::vector<int>& candidates,
                                 const std::vector<int>& nbOffsets, const std::vector<int>& nb,
                                 int iterations);

/// The ellipsoid of a FAP's area of influence round its feature point: centre, radii in model
/// units and axes rotated by the spec's angles.
RigInfluence ellipsoidOf(int fapNumber, const InfluenceSpec& spec, const V3& centre,
                         const Fapu& units);
/// x -> the ellipsoid's normalised frame (inside when |q| < 1).
M3 toUnitFrame(const RigInfluence& inf);
/// W'k per area: the table's, `other_areas` elsewhere, 1 in the feature point's own area.
std::vector<double> areaWeights(const RigModelInput& in, const InfluenceSpec& spec, int fpArea,
                                const JsonLines& lines, const std::string& key);
/// W'k per class: the smallest of its points' areas (points in no area count only where the
/// class has no area; infinity for classes of no point).
std::vector<double> classWeights(const std::vector<int>& area, const Classes& classes, int n,
                                 const std::vector<double>& areaW, double otherAreas);

/// The samples an influence can reach: inside its ellipsoid, or inside the ellipsoid swept along
/// the FAP's direction over its typical range (the flow moves the area with its point).
struct Reach
{
  std::vector<std::pair<int, double>> inside; ///< sample, d at rest (>= 1: reached by the sweep)
  std::vector<int> candidates;                ///< their classes (mesh points), sorted
};
Reach reachOf(const RigInfluence& inf, const M3& toUnit, const FapInfo& info, const Fapu& units,
              const std::vector<V3>& neutral, int n, const std::vector<int>& rep);

/// One eq.-3 slot: its influence, its per-sample entries and its pinned classes.
struct InfluenceSlot
{
  struct Entry
  {
    int sample;
    float weight, area; ///< area -1: the feature point's own entry
  };
  int fpSample = -1; ///< its feature point's sample
  RigInfluence influence;
  M3 toUnit{};
  std::vector<Entry> entries;
  std::vector<int> pins; ///< classes held when the relaxation untangles folds
};
InfluenceSlot influenceSlot(const RigModelInput& in, const Samples& samples, const Classes& classes,
                            int fapNumber, const InfluenceSpec& spec,
                            const InfluenceConfig& influence, const RigConfig& rig,
                            const Fapu& units, InfluenceWeight weightKind);
/// The classes an influence pins: its feature point's and those within the pin radius.
std::vector<int> pinnedClasses(const Reach& reach, const RigInfluence& inf, int fpSample,
                               const std::vector<V3>& neutral, int n, const std::vector<int>& rep,
                               double pinFraction);

/// Coupling[f][g]: how far slot g's unit amplitude moves slot f's feature point along f's own
/// direction, in f's FAP units (1 on the diagonal), for the FAPs solved together.
std::vector<double> slotCoupling(const std::vector<int>& eqFaps, const std::vector<int>& eqFpSample,
                                 const std::vector<V3>& eqDir, const std::vector<int>& offsets,
                                 const std::vector<int>& slot, const std::vector<float>& weight,
                                 const InfluenceConfig& influence);

/// The jaw: its hinge and the weight each sample follows it with.
struct JawRig
{
  V3 hinge{}, reference{};
  int referenceSample = -1;
  std::vector<int> samples;
  std::vector<float> weight;
};
/// The hinge: the mean of the hinge points, on the midline, plus the offset.
V3 jawHinge(const RigModelInput& in, const Samples& samples, const RigJaw& jaw, const Fapu& units);
JawRig jawRig(const RigModelInput& in, const Samples& samples, const Classes& classes,
              const RigConfig& rig, const Fapu& units);
/// The distinct values of `weights`, ascending, and each weight's index among them.
std::pair<std::vector<double>, std::vector<int>> distinctWeights(const std::vector<float>& weights);

/// The eyeballs of rigid.json's eyes, when the model has eyeball centres.
std::vector<Eye> eyeRigs(const RigModelInput& in, const Samples& samples, const RigConfig& rig,
                         double lidClearance);

/// The depth map of a row of teeth and the lip points held in front of it (empty without that
/// part).
TeethMap teethMap(const RigModelInput& in, const Samples& samples, const RigConfig& rig,
                  const std::string& partName, const std::vector<std::string>& lipAreas,
                  const std::string& key, const Fapu& units, double lipClearance);

/// Per class: in a lip area (lips.upper/lower_areas).
std::vector<char> lipClasses(const RigModelInput& in, const Samples& samples,
                             const Classes& classes, const RigConfig& rig);
/// The lip FAP pairs and the room each has at rest, in the FAPs' own unit.
std::vector<LipPair> lipContactPairs(const RigModelInput& in, const Samples& samples,
                                     const RigConfig& rig, const Fapu& units);

/// The tongue's samples and its roll axis (none without the tongue area).
struct TongueRig
{
  std::vector<int> samples;
  int axisSample = -1;
  double halfWidth = 0;
};
TongueRig tongueRig(const RigModelInput& in, const Samples& samples, const RigConfig& rig);

// The per-frame steps of RigModel::deform that act on the samples' positions `pos`.

/// Step 2: the tongue's borders turn up about its long axis (through the axis sample, along z)
/// by up to `roll`, the midline stays (a U).
void rollTongue(std::vector<V3>& pos, const std::vector<int>& samples, int axisSample,
                double halfWidth, double roll);
/// Step 3 (and after the relaxation): the upper lip stays in front of the upper teeth, by its
/// neutral gap at most the clearance.
void upperLipContact(const TeethMap& teeth, std::vector<V3>& pos);
/// Step 4: the pupil's diameter changes by `dil` (within pupilMin..pupilMax of the iris); the
/// iris ring gives way, the sclera stays.
void dilatePupil(const Eye& e, double dil, double pupilMin, double pupilMax, std::vector<V3>& pos);
/// Step 4: the eyeball turns (R = Ry(yaw) Rx(pitch) about its centre) and is thrust; returns
/// its moved centre.
V3 turnEye(const Eye& e, const FapVector& faps, const Fapu& units, std::vector<V3>& pos);
/// Step 4 (and after the relaxation): the lids slide over the eyeballs centred at `centres`.
void lidContact(const std::vector<Eye>& eyes, const std::array<V3, 2>& centres,
                std::vector<V3>& pos);
/// Step 5: the jaw's translation by its thrust and shift FAPs.
V3 jawTranslation(const FapVector& faps, int thrustFap, int shiftFap, const Fapu& units);
/// Step 6 (and after the relaxation): the lower lip stays in front of the lower teeth where the
/// jaw (rotated by the angle of cosine jc and sine js about the hinge, moved by jawT) has taken
/// them.
void lowerLipContact(const TeethMap& teeth, const V3& hinge, const V3& axis, double jc, double js,
                     const V3& jawT, std::vector<V3>& pos);

/// What the relaxation of folds reads of the rig: the neutral samples, the skin's triangles and
/// the coincidence classes with their points, neighbours and skin triangles.
struct FoldMesh
{
  const std::vector<V3>& neutral;
  const std::vector<std::array<int, 3>>& triangles;
  const std::vector<V3>& normal0;
  const std::vector<int>& repOf;
  const std::vector<int>&pointStart, &point;
  const std::vector<int>&nbOffsets, &nb;
  const std::vector<int>&triStart, &tri;
  int classes;
};

/// Step 7 of a frame, the relaxation of the skin where triangles turned over, as the steps
/// RigModel::relaxFolds takes on the positions `pos` (mesh points first): find the turned
/// triangles and the region round them (addTurned), pin what must not move (pin), smooth the
/// region's displacement (smooth), untangle what stays folded (untangle), keep the best of the
/// ways out (best).
class FoldRelaxation
{
public:
  FoldRelaxation(const FoldMesh& mesh, const RigRelaxation& relax, std::vector<V3>& pos);
  /// Adds the triangles turned beyond relax.maxTurnDegrees, with relax.rings rings of classes
  /// round them, to the region (the first time over all the skin where something moved, then
  /// over the region's triangles); whether it found any.
  bool addTurned();
  int lastFound() const { return LastFound; } ///< triangles the last addTurned found
  const std::vector<int>& region() const { return Region; }
  /// The classes that stay while the region is smoothed: `sent` (the pins of the FAPs this
  /// frame sends), the feature points, everything the frame has not moved. The untangling keeps
  /// the sent pins, the feature points and the still lips (`isLip` per class) only.
  void pin(const std::vector<char>& sent, const std::vector<int>& fpSamples, int numPoints,
           const std::vector<char>& isLip);
  const std::vector<char>& pinned() const { return Pinned; }
  /// Jacobi passes over the region's displacement, the region growing while a fold persists
  /// (at most relax.maxExtraRings rings); moves `pos`.
  void smooth();
  /// Each free vertex of a triangle still turned over moves halfway to the mean of the other
  /// corners of its turned triangles, at most `maxIt` times, the contact rules held along the
  /// way; moves `at`.
  void untangle(std::vector<V3>& at, int maxIt,
                const std::function<void(std::vector<V3>&)>& contacts);
  /// The region's triangles turned over (more than 90 degrees) at `at`.
  int countFoldedOver(const std::vector<V3>& at);
  /// The way out that folds least (then stretches least, then turns least); `before` unless
  /// one folds less.
  const std::vector<V3>* best(const std::vector<V3>& before, const std::vector<V3>& smoothed,
                              const std::vector<V3>& mended, const std::vector<V3>& direct);

private:
  bool turned(size_t t) const;
  bool moved(int i) const;
  /// Candidates := the skin triangles of the region's classes, each once.
  void regionTriangles();

  const FoldMesh& M;
  const RigRelaxation& Relax;
  std::vector<V3>& Pos;
  double CosLimit;
  std::vector<char> InRegion;
  std::vector<int> Region;
  std::vector<char> Hit; ///< per triangle: scratch marks, 0 between the steps
  std::vector<int> Candidates;
  bool First = true;
  int LastFound = 0;
  std::vector<char> Pinned, Anchored;
  std::vector<V3> Disp; ///< per class: its displacement, shared by smoothing and untangling
};

} // namespace sfae::rigmodel
