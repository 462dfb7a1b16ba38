// `sfae info --model [--json]`: a summary of the built-in face (wired into cmd_info by the lead).
#pragma once

#include <ostream>

/// Prints vertex and triangle counts, parts and specific areas with their vertex counts, the
/// feature points located (vertex or position only) and the FAPU. Returns 0, or 1 after printing
/// the error when the model cannot be built.
int printModelInfo(std::ostream& out, bool json);
