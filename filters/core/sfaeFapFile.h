// The ASCII MPEG-4 FAP file (.fap, fact sheet §11): a reader that accepts the dialects found in
// published files and a writer of version 2.1 files.
//
// Format: optional '#' comment lines, a header line "<version> <name> <fps> <nframes>", then per
// frame a mask line of 68 flags (0/1, FAP 1..68) and a value line "<frame> <values>", where the
// values are those of the flagged FAPs in FAP order; FAP 1 takes 4 integers (viseme record),
// FAP 2 takes 6 (expression record), every other FAP one number in FAPU / AU.
//
// What the reader accepts, and how it reads it:
//  - Versions 2.0 and 2.1 (others: warning, read the same way). Values are never rescaled by
//    version (VREng's "divide 2.0 files by 20" is a renderer heuristic, not the format).
//  - Header: first token = version, last two = fps and nframes, everything between = the name,
//    so names with spaces ("AU Interpolation_1111.fap", Greta) or Windows paths
//    ("C:\Users\...\TempFile", Xface) are kept verbatim.
//  - fps: any finite number > 0 (decimal allowed). nframes: an integer >= 0; when the body holds
//    another number of frames the body wins (warning). The count is never used to allocate.
//  - Tokens separated by spaces or tabs, CRLF or LF line ends, a UTF-8 byte-order mark, blank
//    lines and lines whose first non-blank character is '#' anywhere.
//  - Values: integers or decimals; NaN, Inf and numbers that overflow are errors, and so is a
//    |value| above 1e9 (no FAP comes near it).
//  - Frame numbers: integers >= 0, starting anywhere (0 and 1 are common); they must increase.
//    Gaps are allowed and kept: the sequence stays sparse and the frame before a gap stays in
//    effect (FapSequence::frameAtTime); one warning sums the gaps up.
//  - Greta's 69-flag mask: accepted with a warning. The 69th flag is Greta's unused slot; its
//    value (if flagged) is skipped. Greta writes FAP 1 / FAP 2 as ONE integer, which is read as
//    viseme_select1 (resp. expression_select1) at full weight: blend 63 (resp. intensity1 63),
//    the second select 0, def/init_face 0. A value outside the select range is an error.
//  - Unmasked FAPs: see UnmaskedPolicy (default Zero, what text-file players do). The mask of
//    every frame records what the file sent, whatever the policy; FapFrame::defined what the
//    decoder holds after the policy and the fill-ins (what the deformation uses).
//  - Optional fill-ins (both off by default, applied after the policy, never changing the mask):
//    left/right (visage FAPs::interpolateLR): a FAP of one side that is 0 takes the value of its
//    mirror (sfae::mirrorFap); inner/outer lip (Xface FapFile::adjustFAPs): of the pairs
//    4<->51 ... 11<->58 the zero one takes the other's value, and 12->59, 13->60 one-way.
//    Lips run first, then left/right. Held values (Hold) are the sent ones, never fill-ins. A
//    filled-in value becomes defined, never sent.
//
// Every malformed input throws sfae::InputError naming the file, the line and what was expected.
#pragma once

#include "sfaeDiagnostics.h"
#include "sfaeFapSequence.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace sfae
{

struct FapReadOptions
{
  UnmaskedPolicy unmasked = UnmaskedPolicy::Zero;
  bool interpolateLeftRight = false;
  bool interpolateInnerOuterLip = false;
};

struct FapReadResult
{
  FapSequence sequence;
  std::vector<Warning> warnings;
};

/// Reads a .fap file. Throws InputError when the path is missing, is a directory, cannot be
/// read, or the content is malformed.
FapReadResult readFapFile(const std::string& path, const FapReadOptions& options = {});
/// Same, from a stream; `fileName` is what errors and warnings name.
FapReadResult readFap(std::istream& in, const std::string& fileName,
                      const FapReadOptions& options = {});

/// Writes `seq` as a version 2.1 file through writeFileAtomically. Only the sent (masked) values
/// are written, never the held or filled-in ones (those are the decoder's, not the file's), so
/// reading the file back with the options the sequence was decoded with gives the same sequence.
/// To save what a player shows instead, write frames made with FapFrame::definedAsSent. An empty
/// name is written as "untitled" (the header needs a name token). Throws std::invalid_argument,
/// before anything is written, when the sequence cannot be written faithfully: fps not finite
/// and positive, frame numbers not increasing or negative, a non-finite value or one beyond the
/// reader's limit, a record field out of range, a name with a line break.
void writeFapFile(const std::string& path, const FapSequence& seq);
/// Same, to a stream (validates first, then writes).
void writeFap(std::ostream& out, const FapSequence& seq);

} // namespace sfae
