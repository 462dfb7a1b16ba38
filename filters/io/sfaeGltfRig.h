// The SFAE face as a glTF rig: what a real-time viewer can replay of the engine with morph targets,
// a small skeleton and rigid nodes. Measured from the engine itself (no rule is written twice):
// every number here comes from running vtkSFAEFapDeformFilter / vtkSFAEHeadPoseFilter.
//
//  - Morph targets, one per low-level FAP that moves the mesh by displacement: the translational
//    FAPs of eq. 3 (data/influence.json), the tongue roll and the pupil dilations. A target is
//    the engine's displacement (and the change of the area-weighted normals) at the FAP's
//    reference value, the top of its typical range (sfae::FapInfo::maxValue) for distances and
//    0.2 rad for angles (whose table ranges are quantiser limits, up to 5.5 rad), so the glTF
//    weight of FAP n is value / reference (written in mesh.extras.sfaeReferenceValues). Eq. 3 is
//    linear in the value, so these targets are exact; the tongue roll (a rotation) and the
//    collision rules of data/rigid.json (lips kept in front of the teeth, lids outside the
//    eyeballs) are sampled at the reference value and are a linear approximation elsewhere.
//  - Skeleton of the face mesh: joint "neck" (still), "head" (at FP 7.1, turned by head_pitch /
//    yaw / roll, 48-50), "jaw" (child of the head, at the jaw hinge; open_jaw, thrust_jaw,
//    shift_jaw) and "jaw_neck" (the same jaw motion under the still neck, for the chin and throat
//    the head does not turn). With w the engine's jaw weight (GetJawWeights) and h the head-pose
//    filter's neck blend (measured per vertex) the skin weights are the bilinear blend
//    still (1-h)(1-w), head h(1-w), jaw hw, jaw_neck (1-h)w: SFAE's order, jaw then head. glTF
//    skins blend matrices linearly where SFAE blends angles: the same at weights 0 and 1 (the
//    chin, teeth, tongue, the head above 7.1), a small difference in the blend zones.
//  - The eyeballs (data/rigid.json "eyes" parts) are separate meshes on nodes under the head
//    joint, pivoting about EyeballCenters; their rotation and thrust are fitted to the engine's
//    motion of the eyeball vertices each frame. What an eye FAP does to the face mesh (the lids
//    pushed out of the turned or thrust eyeball) is a morph target of the face named after it.
// glTF applies morph targets before the skin and a node's mesh before its node transform, which
// is the engine's order (eq. 3, then the jaw and eyes, then the head).
//
// Not in the rig (documented in the README): the auxiliary deformations, furrows and wrinkles,
// which are not linear in one FAP.
//
// Vertex order, relied on by the tests: the "face" mesh holds the model's points whose Part is
// not an eyeball, in increasing point id; each eyeball mesh the points of its Part, likewise.
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeFapSequence.h"
#include "sfaeShapeSet.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sfae
{
class FacePipeline;
}

namespace sfae::gltf
{

/// One morph target: sparse displacements (cm) and normal changes of the mesh's vertices.
struct MorphTarget
{
  int fap = 0;          ///< the FAP of a FAP rig's target, 0 in a shape rig
  int shape = -1;       ///< the shape (index into Rig::shapes) of a shape rig's target
  std::string name;     ///< the FAP's name
  double reference = 1; ///< FAP value whose displacement this is (weight = value / reference)
  std::vector<uint32_t> vertices; ///< mesh vertex indices, increasing
  std::vector<float> dPosition;   ///< 3 per listed vertex
  std::vector<float> dNormal;     ///< 3 per listed vertex
};

struct Mesh
{
  std::string name;
  std::vector<int64_t> modelPoint; ///< model point id of each vertex
  std::vector<float> positions;    ///< 3 per vertex, cm, relative to the mesh's pivot
  std::vector<float> normals;      ///< unit, 3 per vertex
  std::vector<float> colors;       ///< RGB 0..1, 3 per vertex
  std::vector<uint32_t> triangles;
  std::vector<MorphTarget> targets;
  bool skinned = false;
  /// neck, head, jaw, jaw_neck (sum 1), when skinned
  std::vector<std::array<float, 4>> skinWeights;
  int eye = -1; ///< index into Rig::eyes for an eyeball mesh
};

/// A rigid (or jointed) body: where it pivots and which model points follow it rigidly.
struct RigidBody
{
  std::string name;
  std::array<double, 3> pivot{}; ///< cm, model frame
  std::vector<int64_t> fitPoints;
};

struct Rig
{
  std::array<double, 3> headPivot{}; ///< FP 7.1, cm
  RigidBody jaw;                     ///< pivot = the hinge found from the engine's jaw motion
  std::vector<RigidBody> eyes;
  std::vector<Mesh> meshes;      ///< meshes[0] = "face" (skinned), then the eyeballs
  std::array<int, 3> headFaps{}; ///< head_pitch, head_yaw, head_roll
  std::vector<int> rigidFaps;    ///< FAPs that move the jaw and eyeballs as bodies
  /// A shape rig's standard (ARKit, FACS, visemes): one target per shape, the jaw and eyeballs
  /// moved by the targets rather than as bodies. Empty for the FAP rig.
  std::optional<ShapeSet> shapes;
};

/// A rigid motion in the model frame: x -> R x + t.
struct Pose
{
  std::array<double, 4> rotation{0, 0, 0, 1}; ///< quaternion x, y, z, w
  std::array<double, 3> translation{};        ///< cm
};

struct FrameSample
{
  double time = 0;                         ///< s
  std::vector<std::vector<float>> weights; ///< per mesh, per target
  std::array<double, 4> head{0, 0, 0, 1};  ///< head rotation about headPivot (quaternion x,y,z,w)
  Pose jaw;
  std::vector<Pose> eyes;
};

struct Animation
{
  std::string name;
  double duration = 0;
  std::vector<FrameSample> frames;
};

/// Measures the rig of the pipeline's model (FAPs are reset before and after). Throws
/// std::runtime_error when the model lacks what the export needs (Part array, FP 7.1).
SFAEFILTERS_EXPORT Rig buildRig(FacePipeline& pipeline);

/// The rig of a face-control standard: one morph target per shape of `shapes`, named as the
/// standard names it, each the whole pipeline's face at the shape's apex (weight 1) less the
/// neutral face (or, for a corrective, less its base shape's face); the skeleton turns the head
/// only. Throws like buildRig.
SFAEFILTERS_EXPORT Rig buildShapeRig(FacePipeline& pipeline, const ShapeSet& shapes);

/// Samples every frame of `sequence`: morph weights from the effective FAP values (after FAP 1/2
/// blending), the head rotation, and the jaw and eye poses fitted to the engine's motion. For a
/// shape rig the weights are the shapes' least-squares fit to the frame's FAP values
/// (fitShapeWeights), the jaw and eyes still (their motion is in the targets).
SFAEFILTERS_EXPORT Animation sampleAnimation(FacePipeline& pipeline, const Rig& rig,
                                             const FapSequence& sequence, const std::string& name);

} // namespace sfae::gltf
