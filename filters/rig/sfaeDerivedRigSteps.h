// The steps of deriveRig (sfaeDerivedRig.h), in the order it takes them: read the mesh, sort its
// vertices into parts, snap and estimate the feature points, measure the FAPU, label the inner
// parts, grow the skin areas, write the model contract. Private to the rig: declared here so the
// unit tests can check each step on its own.
#pragma once

#include "sfaeDerivedRig.h"

#include "sfaeFapu.h"
#include "sfaeRigConfig.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

class vtkPolyData;

namespace sfae::derivedrig
{
using V3 = std::array<double, 3>;
using Triangle = std::array<vtkIdType, 3>;

/// The parts of the model contract, in the built-in face's order (face::partName).
enum Part
{
  Skin = 0,
  EyeL,
  EyeR,
  TeethUpper,
  TeethLower,
  Tongue,
  Cavity
};

/// The contract's area and part names, in the built-in face's order (data/influence.json and
/// rigid.json refer to these names; keeping the order keeps area ids comparable).
const std::vector<std::string>& areaNames();
const std::vector<std::string>& partNames();
int areaId(const std::string& name); ///< -1 for a name the contract does not have
int partId(const std::string& name);

/// The warnings and notes of a derivation, in the order the steps give them.
struct Messages
{
  std::string file; ///< the feature-point file the warnings name
  JsonLines lines;  ///< its keys' lines, for the errors of the steps that have no file at hand
  std::vector<Warning> warnings;
  std::vector<std::string> notes;
  void warn(const std::string& message) { warnings.push_back({file, 0, message}); }
};

/// The mesh as the derivation reads it: positions, triangles (polygons fanned), extent.
struct Surface
{
  std::vector<V3> points;
  std::vector<Triangle> triangles;
  double diagonal = 0; ///< of the bounding box
  V3 centre{0, 0, 0};  ///< of the bounding box
};
/// Throws when the file's vertex_count is not the mesh's.
Surface readSurface(vtkPolyData* mesh, const FeaturePointFile& fp);

/// Each vertex's part from the file's parts (groups and vertex ranges).
struct PartLabels
{
  std::vector<int> part;        ///< Part per vertex
  std::vector<char> splitTeeth; ///< in the file's "teeth": upper or lower row still to decide
  std::vector<char> dropped;    ///< in the file's "drop"
  std::set<int> dropGroups;     ///< the mesh groups of "drop"
};
PartLabels assignParts(vtkIdType n, const MeshGroups& groups, const FeaturePointFile& fp);

/// The triangles without those of the "drop" parts (a note says how many went); throws when
/// none is left.
std::vector<Triangle> dropTriangles(const std::vector<Triangle>& triangles,
                                    const MeshGroups& groups, const PartLabels& parts,
                                    Messages& log);

/// 1 for each vertex a triangle uses.
std::vector<char> usedVertices(vtkIdType n, const std::vector<Triangle>& triangles);

/// Snapping positions to vertices: the nearest used vertex of a part (teeth given as one group
/// count as either row), else of any part.
struct SnapMesh
{
  const std::vector<V3>& points;
  const std::vector<char>& used;
  const PartLabels& parts;
  long long nearest(const V3& p, int wantPart) const;
};
/// The part a feature point lies on: pupils on the eyeballs, 6.x on the tongue, the teeth's
/// 9.8-9.11 on their row, everything else on the skin.
int partOfFeaturePoint(int code);

/// The feature points known so far: a vertex where the point is one, and every position.
struct FeaturePoints
{
  std::map<int, long long> vertex;
  std::map<int, V3> position;
  bool has(int code) const { return position.count(code) > 0; }
  std::optional<V3> at(int code) const;
};

/// The file's feature points on the mesh: vertices checked, positions snapped onto their part
/// (a warning when the snap moves a point far); 7.1 and 11.5 given by position stay positions.
FeaturePoints snapFeaturePoints(const FeaturePointFile& fp, const SnapMesh& mesh, double diagonal,
                                Messages& log);

/// The x of the face's midline: the mean of the midline points and of the middles of the pairs.
double midlineX(const FeaturePoints& fps, double fallback);

/// Feature points the file lacks that follow from others: a side's point mirrored from its twin,
/// lip-contour midpoints along the contour (examples/models/README.md, "Sparse feature-point
/// files"). Each one a vertex of its part and a warning.
void estimateMirroredAndContourPoints(FeaturePoints& fps, const SnapMesh& mesh,
                                      const std::vector<Triangle>& triangles, double midX,
                                      Messages& log);

/// The FAPU: the file's, else measured from the feature points; throws when not all positive.
Fapu resolveFapu(const FeaturePointFile& fp, const FeaturePoints& fps);

/// The ear contact points 10.7-10.10 (the jaw hinge) the file lacks: from the ear points, else
/// from the head's proportions.
void estimateEarContacts(FeaturePoints& fps, const SnapMesh& mesh, const Fapu& fapu, double midX,
                         Messages& log);

/// Throws, naming them, when feature points the jaw needs (rigid.json) are missing.
void requireJawPoints(const RigConfig& rig, const FeaturePoints& fps, const std::string& file);

/// The points that are positions without a vertex: 7.1 and 11.5 when the file gives them so.
std::vector<int> positionOnlyPoints(const FeaturePoints& fps);

/// 7.1, the head pivot, when the file lacks it: behind and below the ear contact points.
/// Appended to `virtualFps`, with a note.
void estimateSpine(FeaturePoints& fps, const RigConfig& rig, const Fapu& fapu,
                   std::vector<int>& virtualFps, Messages& log);

/// Feature points still missing are parked at the centre (positions, appended to `virtualFps`)
/// with a warning each; returns the translation FAPs that are switched off for want of them.
std::vector<std::string> parkMissingPoints(FeaturePoints& fps, const RigConfig& rig,
                                           const V3& centre, std::vector<int>& virtualFps,
                                           Messages& log);

/// The influence.json overrides: the switched-off FAPs, then the file's own "faps" over them
/// (JSON text; empty when there is nothing to override).
std::string influenceOverrides(const std::vector<std::string>& switchedOff,
                               const std::string& fapOverrides);

/// Teeth given as one group become an upper and a lower row, by connected piece.
void splitTeethRows(PartLabels& parts, const std::vector<Triangle>& triangles,
                    const std::vector<V3>& points, const FeaturePoints& fps, double mouthY);

struct Eyeballs
{
  std::optional<std::array<V3, 2>> centres; ///< [0] left, [1] right; none: the eyes do not turn
  double radius = 0;
};
/// The file's eyeballs, else spheres fitted to the eyeball parts (a note when there are none).
Eyeballs fitEyeballs(const FeaturePointFile& fp, const std::vector<V3>& points,
                     const std::vector<char>& used, const std::vector<int>& part, Messages& log);

/// Least-squares sphere through the points; false when they do not define one.
bool fitSphere(const std::vector<V3>& pts, V3& centre, double& radius);

/// The areas of everything but the skin: eyeball, iris and pupil by the angle about the
/// centre-to-pupil axis; teeth rows, tongue, and the cavity above and below the mouth. The
/// skin stays -1.
std::vector<int> innerPartAreas(const std::vector<V3>& points, const std::vector<int>& part,
                                const Eyeballs& eyes, const FeaturePoints& fps, const Fapu& fapu,
                                double mouthY, const std::string& file);

/// The file's own area labels, over whatever was derived.
void applyFileAreas(std::vector<int>& area, const FeaturePointFile& fp);

/// The skin as a graph: coincident vertices (split seams) are one node.
struct SkinGraph
{
  std::vector<int> node;                  ///< per vertex (-1: not skin)
  std::vector<V3> position;               ///< per node
  std::vector<std::vector<int>> adjacent; ///< per node, sorted, no repeats
  int size() const { return static_cast<int>(position.size()); }
  int nearest(const V3& p) const; ///< -1 when the graph is empty
};
SkinGraph buildSkinGraph(const Surface& surface, const std::vector<Triangle>& triangles,
                         const std::vector<char>& used, const std::vector<int>& part);

/// Where each skin area grows from: seed lines (snapped to the skin) and the largest geodesic
/// distance it may reach (infinity: bounded only by its neighbours).
struct AreaSeeds
{
  std::string area;
  /// Seed lines (a point is a line of one), followed over the surface between their points.
  std::vector<std::vector<V3>> lines;
  double cap = std::numeric_limits<double>::infinity();
  std::function<bool(const V3&)> allowed; ///< where it may grow (empty: anywhere)
  /// The area of a point it reached, when it grows two areas at once (empty: `area`).
  std::function<std::string(const V3&)> split;
};

/// The feature points the seeds are placed with: only those with a vertex (parked and
/// position-only points seed nothing).
struct SeedPoints
{
  const FeaturePoints& fps;
  const std::vector<int>& virtualFps;
  bool ok(std::initializer_list<int> codes) const;
  V3 at(int code) const { return fps.position.at(code); }
  /// A seed line through the known points of `codes` (missing ones are skipped).
  std::vector<V3> lineOf(std::initializer_list<int> codes) const;
};

/// The seeds of every skin area, in the order they compete (the order breaks ties).
std::vector<AreaSeeds> seedAreas(const SeedPoints& pts, const Fapu& fapu, double midX,
                                 const V3& centre, const SkinGraph& graph);
/// One side's areas (0 left, 1 right): brow, lids, lip corner, cheek, jaw, ear, nasolabial.
void addSideSeeds(std::vector<AreaSeeds>& seeds, const SeedPoints& pts, const Fapu& fapu, int side);
/// The nasolabial fold's line for a side, from the nose wing down past the outer lip corner
/// (empty without 9.1/8.3 of that side and 8.1, 8.2).
std::vector<V3> nasolabialFold(const SeedPoints& pts, const Fapu& fapu, int side);
/// The side of the fold a point is on, in the frontal plane (the sign of the nearest segment).
double sideOfFold(const std::vector<V3>& fold, const V3& p);
/// The areas on the midline below the brows: lips, nose, chin.
void addMidlineSeeds(std::vector<AreaSeeds>& seeds, const SeedPoints& pts, const Fapu& fapu);
/// The forehead between brows and hairline, and the scalp above and behind it.
void addForeheadAndScalpSeeds(std::vector<AreaSeeds>& seeds, const SeedPoints& pts,
                              const Fapu& fapu, double midX, const V3& centre,
                              const SkinGraph& graph);
void addNeckSeeds(std::vector<AreaSeeds>& seeds, const SeedPoints& pts, const Fapu& fapu);

/// The competitive growth from the seeds: each node's seed set (its owner).
struct Growth
{
  std::vector<int> owner; ///< per node: seed-set index (-1: unreached; <= -2: cavity area -2-owner)
  std::vector<int> setArea;                                 ///< per seed set
  std::vector<std::function<std::string(const V3&)>> split; ///< per seed set
  std::vector<int> seededBy;   ///< per node: the area whose seed line runs through it (-1: none)
  std::vector<char> fixedNode; ///< per node: labelled by the file
};
/// Dijkstra from all seed lines at once, the first area to reach a node owns it; capped areas
/// stop at their cap. Skin already labelled (by the file) seeds its own area.
Growth growAreas(const SkinGraph& graph, const std::vector<AreaSeeds>& seeds,
                 const std::vector<int>& area, double es);
/// Skin enclosed by capped areas takes the area around it, along the surface; returns which
/// nodes were enclosed.
std::vector<char> fillEnclosed(const SkinGraph& graph, std::vector<int>& owner);
/// Skin not connected to any seed takes the Euclidean-nearest owned node's; returns how many.
int fillUnreached(const SkinGraph& graph, std::vector<int>& owner);
/// Enclosed skin within a mouth width of the mouth's centre becomes the cavity.
void mouthInsideToCavity(const SkinGraph& graph, std::vector<int>& owner,
                         const std::vector<char>& enclosed, const V3& mouthCentre, double mw);
/// Each node's area: its owner's (split where the seed set splits) or a cavity area.
std::vector<int> nodeLabels(const SkinGraph& graph, const Growth& growth);
/// Upper and lower lids meet at the line through the eye corners.
void separateLids(std::vector<int>& label, const SkinGraph& graph, const FeaturePoints& fps);
/// A mode filter over the labels (kLabelSmoothingPasses), leaving the file's labels.
void smoothLabels(std::vector<int>& label, const SkinGraph& graph,
                  const std::vector<char>& fixedNode);
/// Each area one connected piece: stray pieces join the area they share most edges with.
/// Returns how many nodes moved.
int joinStrayPieces(std::vector<int>& label, const SkinGraph& graph,
                    const std::vector<int>& seededBy, const std::vector<char>& fixedNode);

/// The skin areas by geodesic growth, into `area` where it is still -1.
void labelSkinAreas(std::vector<int>& area, const Surface& surface,
                    const std::vector<Triangle>& triangles, const std::vector<char>& used,
                    const std::vector<int>& part, const SeedPoints& pts, const Fapu& fapu,
                    double midX, bool fileHasAreas, Messages& log);

/// The albedo of an area (the skin colour for the skin's areas and unlabelled points).
std::array<unsigned char, 3> baseColour(const std::string& area);

/// The model contract: the triangles with the point and field arrays the pipeline reads.
vtkSmartPointer<vtkPolyData> contractModel(const std::vector<V3>& points,
                                           const std::vector<Triangle>& triangles,
                                           const std::vector<char>& used,
                                           const std::vector<int>& part,
                                           const std::vector<int>& area, const FeaturePoints& fps,
                                           const Fapu& fapu, const Eyeballs& eyes);

/// The calibration written back: everything resolved, so loading it gives the same rig.
void writeBackCalibration(FeaturePointFile& cal, const FeaturePointFile& given,
                          const std::vector<V3>& points, const FeaturePoints& fps,
                          const std::vector<int>& area);

} // namespace sfae::derivedrig
