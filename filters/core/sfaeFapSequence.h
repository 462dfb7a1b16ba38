// A FAP stream in memory: what a .fap file (or any other FAP source) decodes to, ready for a
// player. Plain data plus the few look-ups every consumer needs; no file format here.
#pragma once

#include "sfaeFapFrame.h"

#include <cstddef>
#include <string>
#include <vector>

namespace sfae
{

/// What a frame holds for the FAPs it did not send (fact sheet §9.2). The implementations disagree,
/// so the choice is explicit:
///  - Zero: an unsent FAP is 0 (neutral) in that frame. What the text-file players do (Xface's
///    FapFile, the visage encoder reading a .fap), and therefore what .fap authors expect.
///  - Hold: an unsent FAP keeps the value of the last frame that sent it (0 before the first),
///    what an MPEG-4 bitstream decoder does.
/// FAP 1/2 records follow the same rule (Zero: an all-zero record = silence / neutral).
enum class UnmaskedPolicy
{
  Zero,
  Hold
};

struct FapSequence
{
  std::string version = "2.1";  ///< header version token as read ("2.0", "2.1"); written as 2.1
  std::string name;             ///< header name (may contain spaces, drive letters, backslashes)
  double fps = 25.0;            ///< frames per second, > 0
  long long declaredFrames = 0; ///< the header's frame count (informational; the body wins)
  /// Frames in increasing frameNumber order. Gaps in the numbering are kept (the list is
  /// sparse): a frame stays in effect until the next stored frame, so a gap means "no change"
  /// and never costs memory, whatever the numbers are.
  std::vector<FapFrame> frames;

  std::size_t size() const { return frames.size(); }
  bool empty() const { return frames.empty(); }

  /// Seconds from the first frame's start to the last frame's end:
  /// (last.frameNumber - first.frameNumber + 1) / fps; 0 when empty. The first frame number is
  /// the time origin, so files numbered from 0 and from 1 both start at t = 0.
  double duration() const;
  /// Start time (s) of frames[index] relative to the first frame.
  double timeOf(std::size_t index) const;
  /// Value of low-level FAP `fapNumber` (3..68) in frames[index]. Throws std::out_of_range for
  /// an index past the end or a FAP number outside 3..68 (FAPs 1/2 are records: use
  /// frames[i].viseme / .expression).
  double value(std::size_t index, int fapNumber) const;
  /// Index of the frame in effect at time t (s): the last stored frame starting at or before t.
  /// t before 0 gives the first frame, t past the end the last. Throws std::out_of_range when
  /// the sequence is empty.
  std::size_t frameAtTime(double t) const;
};

/// Fills every unsent value and record of `seq` by `policy` (Hold: from the previous frame, 0
/// before the first) and sets FapFrame::defined to match: with Hold a value held from a frame
/// that had it defined is defined, with Zero only the sent ones are. The masks (what was sent)
/// are left as they are. The .fap reader calls it; so can any other FAP source.
void applyUnmaskedPolicy(FapSequence& seq, UnmaskedPolicy policy);
/// The same for one frame that follows `previous` (what the decoder held before it): a live
/// stream's frames are filled as they arrive.
void fillUnsent(FapFrame& frame, const FapFrame& previous, UnmaskedPolicy policy);
/// visage's left/right rule (FAPs::interpolateLR, fact sheet §9.3): a FAP of one side that is 0
/// takes its mirror's value (sfae::mirrorFap) when that is defined and not 0, and becomes
/// defined. Masks unchanged: a fill-in is never "sent".
void interpolateLeftRight(FapFrame& frame);
/// Xface's lip rule (FapFile::adjustFAPs, §9.3): of the inner/outer pairs 4<->51 ... 11<->58 the
/// one that is 0 takes the other's (defined, non-zero) value and becomes defined; 12 -> 59 and
/// 13 -> 60 one way only. Masks unchanged.
void interpolateInnerOuterLip(FapFrame& frame);

} // namespace sfae
