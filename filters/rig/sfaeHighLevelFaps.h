// FAP 1 (visemes) and FAP 2 (expressions): the low-level FAP vectors of data/visemes.json and
// data/expressions.json, and the rule that turns one frame into effective low-level values.
//
// Blending (fact sheet §5):
//   viseme part     = V[select1] * blend/63 + V[select2] * (1 - blend/63)     (FAP 1 defined)
//   expression part = E[select1] * intensity1/63 + E[select2] * intensity2/63 (FAP 2 defined)
//   high-level      = viseme part + expression part
// Combination with the low-level FAPs of the same frame (our rule, the standard leaves it to
// the renderer): a low-level FAP DEFINED in the frame (FapFrame::defined: sent, held by
// --unmasked hold, or filled in by an interpolation option) OVERRIDES the high-level value of
// that FAP; an undefined one takes the high-level value (0 without FAP 1/2). "Defined", not
// "sent": the decoding options must show on the face, so a held jaw value stays and a held
// viseme keeps playing. A stream that carries both a viseme and its own jaw value gets exactly
// the jaw value it sent, and a stream with only FAP 1/2 is driven entirely by the tables. The def
// and init_face bits do not change the animation (visage: "used only for encoding purposes").
#pragma once

#include "sfaeFapFrame.h"
#include "sfaeMpeg4Tables.h"

#include <array>
#include <string>

namespace sfae
{
class JsonValue;

using FapVector = std::array<double, kNumFaps>; ///< index n-1 for FAP n

struct HighLevelLibrary
{
  std::array<FapVector, kNumVisemes> visemes{};         ///< by viseme code; 0 (sil) is neutral
  std::array<FapVector, kNumExpressions> expressions{}; ///< by expression code; 0 is neutral
};

/// A {FAP name: value} object of a data file: low-level FAPs by name (or number), each value
/// within twice the FAP's typical range (beyond is a typo; designers may exaggerate up to it).
/// Throws sfae::InputError with the key's line.
FapVector readFapVector(const JsonValue& entry);

/// Reads the visemes file into `lib.visemes`. Every viseme 1..14 must be present, keyed by its
/// name from visemeTable() ("PP", "aa"...); values by FAP name. Throws sfae::InputError.
void loadVisemes(const std::string& path, HighLevelLibrary& lib);
/// Same for expressions ("joy"... from expressionTable()).
void loadExpressions(const std::string& path, HighLevelLibrary& lib);

/// The viseme part alone (select codes clamped to 0..14, blend to 0..63).
FapVector visemeBlend(const VisemeRecord& r, const HighLevelLibrary& lib);
/// The expression part alone (codes clamped to 0..6, intensities to 0..63).
FapVector expressionBlend(const ExpressionRecord& r, const HighLevelLibrary& lib);
/// Effective low-level values of a frame by the rule above. Entries 0 and 1 (FAPs 1, 2) are 0.
FapVector effectiveFaps(const FapFrame& frame, const HighLevelLibrary& lib);

} // namespace sfae
