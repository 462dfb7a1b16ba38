// `sfae info --model [--json] [--params FILE]`: a summary of the built-in face (or of the face a
// parameter file builds).
#pragma once

#include "sfaeModelOption.h"

#include <ostream>

/// Prints vertex and triangle counts, parts and specific areas with their vertex counts, the
/// feature points located (vertex or position only) and the FAPU of `model` (its `parameters`:
/// the parameter file of the built-in face, empty for data/face.json). Returns 0, or 1 after
/// printing the error when the model cannot be built.
int printModelInfo(std::ostream& out, bool json, const sfae::app::ModelOption& model);
