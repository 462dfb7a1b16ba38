// glTF 2.0 export of the rigged face (sfae export --gltf): the face with one morph target per FAP
// that displaces it (or per shape of a face-control standard: --morphs arkit, facs, visemes), a
// neck/head/jaw skeleton, eyeball nodes and, when the frame options pose the face, an animation.
// The rig is described in filters/io/sfaeGltfRig.h.
#pragma once

#include "sfaeFrameOptions.h"
#include "sfaeModelOption.h"

#include <string>

namespace sfae::app
{

/// The morph sets --morphs takes: "fap" (one target per FAP) and the shape standards.
inline constexpr const char* kMorphSets[] = {"fap", "arkit", "facs", "visemes"};

/// Writes `out` (.glb or .gltf) for the chosen model with the `morphs` set's targets; with a FAP
/// file (or --set / --viseme / --expression) the frames become the animation. Prints a one-line
/// summary to stdout and the reader's warnings to stderr. Throws InputError /
/// std::runtime_error (no file is left behind).
void exportGltf(const std::string& out, const ModelOption& model, const FrameOptions& frames,
                const std::string& morphs = "fap");

} // namespace sfae::app
