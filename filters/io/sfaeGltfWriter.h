// Writes a measured rig (sfaeGltfRig.h), and optionally its animation, as glTF 2.0 with tinygltf.
//
// Layout of the file (lengths in metres, glTF's unit; SFAE's cm / 100; the MPEG-4 face frame is
// glTF's: +y up, +z the gaze):
//   scene nodes: "face" (the skinned mesh) and "neck" (the skeleton root)
//   neck (still joint) -> head (joint at FP 7.1) -> jaw (joint at the hinge)
//                                                -> eyeball_l, eyeball_r (mesh nodes)
//                      -> jaw_neck (joint at the hinge: the jaw's motion without the head's)
//   mesh "face": POSITION, NORMAL (smooth, area-weighted), COLOR_0 (BaseColor), JOINTS_0 /
//     WEIGHTS_0 over (neck, head, jaw, jaw_neck), one sparse morph target per FAP (POSITION and
//     NORMAL deltas), target names in mesh.extras.targetNames (read by three.js and Blender)
//   meshes "eyeball_l/r": same without the skin, vertices relative to the eyeball centre
//   animation (with a sequence): STEP-interpolated keys at each frame's time (a .fap frame holds
//   until the next): the meshes' morph weights, the head's rotation, the jaw's and eyeballs'
//   rotation and translation. Node "extras" and asset "extras" name the SFAE version and the
//   reference value of each target (weight = FAP value / reference).
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeGltfRig.h"

#include <string>

namespace sfae::gltf
{

/// Writes `path` (.glb: binary; .gltf: JSON with the buffer embedded) through
/// sfae::writeFileAtomically. `animation` may be null. Throws std::runtime_error for another
/// extension or a failed write.
SFAEFILTERS_EXPORT void writeGltf(const std::string& path, const Rig& rig,
                                  const Animation* animation);

/// Throws std::runtime_error unless `path` ends in .glb or .gltf (checked before any work).
SFAEFILTERS_EXPORT void checkGltfPath(const std::string& path);

/// Metres per model unit (cm).
constexpr double kMetresPerUnit = 0.01;

} // namespace sfae::gltf
