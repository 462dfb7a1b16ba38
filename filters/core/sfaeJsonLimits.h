// A limit every JSON file SFAE reads is held to before it is parsed: nesting depth. nlohmann's
// parser copes with any depth, but copying, comparing, printing and our own line mapper walk the
// value recursively, so a file of a million '[' would overflow the stack instead of being
// refused. No data file needs more than a few levels.
#pragma once

#include <string>

namespace sfae
{

/// The deepest nesting the data files may use.
constexpr int kMaxJsonDepth = 64;

/// Throws InputError(file, LINE, ...) at the first '[' or '{' (outside strings) that opens a
/// level deeper than kMaxJsonDepth.
void checkJsonDepth(const std::string& text, const std::string& file);

} // namespace sfae
