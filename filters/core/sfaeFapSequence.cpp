#include "sfaeFapSequence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sfae
{

double FapSequence::duration() const
{
  if (frames.empty()) return 0.0;
  // In double: frame numbers go up to INT_MAX, so the +1 must not overflow an int.
  return (double(frames.back().frameNumber) - double(frames.front().frameNumber) + 1.0) / fps;
}

double FapSequence::timeOf(std::size_t index) const
{
  return double(frames.at(index).frameNumber - frames.front().frameNumber) / fps;
}

double FapSequence::value(std::size_t index, int fapNumber) const
{
  if (fapNumber < 3 || fapNumber > kNumFaps)
    throw std::out_of_range("FapSequence::value: FAP " + std::to_string(fapNumber) +
                            " is not a low-level FAP (3.." + std::to_string(kNumFaps) + ")");
  return frames.at(index)[fapNumber];
}

std::size_t FapSequence::frameAtTime(double t) const
{
  if (frames.empty()) throw std::out_of_range("FapSequence::frameAtTime: empty sequence");
  if (!(t > 0.0)) return 0; // also NaN
  // The frame counted from the origin; the small epsilon keeps t = k / fps on frame k despite
  // rounding in the division the caller did.
  const double offset = std::floor(t * fps + 1e-9);
  const double last = double(frames.back().frameNumber - frames.front().frameNumber);
  if (offset >= last) return frames.size() - 1;
  const long long target = frames.front().frameNumber + static_cast<long long>(offset);
  // First frame after the target, then one back: the frame in effect (gaps hold).
  auto it = std::upper_bound(frames.begin(), frames.end(), target,
                             [](long long n, const FapFrame& f) { return n < f.frameNumber; });
  return static_cast<std::size_t>(it - frames.begin()) - 1;
}

void fillUnsent(FapFrame& f, const FapFrame& previous, UnmaskedPolicy policy)
{
  const FapFrame& fill = policy == UnmaskedPolicy::Hold ? previous : FapFrame{};
  // An unsent value is what `fill` holds, and defined only if it was there: Hold carries a
  // value (and a record) on from the last frame that had it, Zero drops it.
  for (int i = 0; i < kNumFaps; ++i)
    if (!f.mask[i])
    {
      f.value[i] = fill.value[i];
      f.defined[i] = fill.defined[i];
    }
    else
      f.defined[i] = true;
  if (!f.mask[0]) f.viseme = fill.viseme;
  if (!f.mask[1]) f.expression = fill.expression;
  f.value[0] = f.value[1] = 0.0; // records carry FAPs 1/2
}

void applyUnmaskedPolicy(FapSequence& seq, UnmaskedPolicy policy)
{
  FapFrame previous; // all zero, nothing defined: the neutral face every stream starts from (§9.2)
  for (FapFrame& f : seq.frames)
  {
    fillUnsent(f, previous, policy);
    previous = f;
  }
}

namespace
{
// One fill-in: `to` takes `from`'s value and so becomes defined (what the player shows). Only a
// defined, non-zero value is copied; a zero target is filled whether it was sent or not, as the
// rules of visage and Xface work on values.
void fillIn(FapFrame& frame, int to, int from)
{
  frame[to] = frame[from];
  frame.defined[to - 1] = true;
}

bool gives(const FapFrame& frame, int n)
{
  return frame.defined[n - 1] && frame[n] != 0.0;
}
} // namespace

void interpolateLeftRight(FapFrame& frame)
{
  for (int n = 3; n <= kNumFaps; ++n)
  {
    const int m = mirrorFap(n);
    if (m <= n) continue; // each pair once
    if (frame[n] == 0.0 && gives(frame, m))
      fillIn(frame, n, m);
    else if (frame[m] == 0.0 && gives(frame, n))
      fillIn(frame, m, n);
  }
}

void interpolateInnerOuterLip(FapFrame& frame)
{
  // Xface pairs the inner-lip FAPs 4..13 with the outer-lip FAPs 51..60 (same order, +47);
  // the corner raises 12/13 only ever fill the outer ones.
  for (int inner = 4; inner <= 13; ++inner)
  {
    const int outer = inner + 47;
    const bool bothWays = inner <= 11;
    if (frame[outer] == 0.0 && gives(frame, inner))
      fillIn(frame, outer, inner);
    else if (bothWays && frame[inner] == 0.0 && gives(frame, outer))
      fillIn(frame, inner, outer);
  }
}

} // namespace sfae
