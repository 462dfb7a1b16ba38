// libFuzzer target: the .fap reader (filters/core/sfaeFapFile.cpp).
//
// Beyond "no crash": malformed input must end in sfae::InputError and nothing else (main turns any
// other exception into a message that names no file), and whatever the reader accepts must be a
// sequence the writer accepts and that reads back the same — the reader's promise to the writer.
#include "fuzz_support.h"

#include "sfaeFapFile.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

namespace
{

sfae::FapReadOptions optionsFor(size_t size)
{
  // The options come from the input's length, so the fixtures of the seed corpus stay valid
  // files and every option is still exercised as mutations change the length.
  sfae::FapReadOptions o;
  o.unmasked = (size & 1) ? sfae::UnmaskedPolicy::Hold : sfae::UnmaskedPolicy::Zero;
  o.interpolateLeftRight = (size & 2) != 0;
  o.interpolateInnerOuterLip = (size & 4) != 0;
  return o;
}

bool sameFrames(const sfae::FapSequence& a, const sfae::FapSequence& b)
{
  if (a.frames.size() != b.frames.size() || a.fps != b.fps) return false;
  for (size_t i = 0; i < a.frames.size(); ++i)
  {
    const sfae::FapFrame& x = a.frames[i];
    const sfae::FapFrame& y = b.frames[i];
    if (x.frameNumber != y.frameNumber || x.mask != y.mask || x.defined != y.defined ||
        x.value != y.value)
      return false;
    const sfae::VisemeRecord &v = x.viseme, &w = y.viseme;
    if (x.defined[0] &&
        (v.select1 != w.select1 || v.select2 != w.select2 || v.blend != w.blend || v.def != w.def))
      return false;
    const sfae::ExpressionRecord &e = x.expression, &g = y.expression;
    if (x.defined[1] &&
        (e.select1 != g.select1 || e.intensity1 != g.intensity1 || e.select2 != g.select2 ||
         e.intensity2 != g.intensity2 || e.initFace != g.initFace || e.def != g.def))
      return false;
  }
  return true;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  const sfae::FapReadOptions options = optionsFor(size);
  sfae::FapReadResult r;
  try
  {
    std::istringstream in(text);
    r = sfae::readFap(in, "fuzz.fap", options);
  }
  catch (const sfae::InputError&)
  {
    return 0;
  }

  int previous = -1;
  for (const sfae::FapFrame& f : r.sequence.frames)
  {
    sfae::fuzz::require(f.frameNumber > previous, "frame numbers do not increase");
    previous = f.frameNumber;
    for (double v : f.value)
      sfae::fuzz::require(std::isfinite(v), "a value is not finite");
    for (int i = 0; i < sfae::kNumFaps; ++i)
      sfae::fuzz::require(!f.mask[i] || f.defined[i], "a sent FAP is not defined");
  }
  sfae::fuzz::require(std::isfinite(r.sequence.duration()), "the duration is not finite");

  // Fill-ins can change a sent value (a sent 0 takes its twin's), which the writer then writes,
  // so only plain decodes must round-trip exactly.
  if (options.interpolateLeftRight || options.interpolateInnerOuterLip) return 0;
  std::ostringstream out;
  sfae::writeFap(out, r.sequence); // throws (and so fails the run) if it refuses the sequence
  std::istringstream back(out.str());
  const sfae::FapReadResult again = sfae::readFap(back, "written.fap", options);
  sfae::fuzz::require(sameFrames(r.sequence, again.sequence),
                      "write-then-read changed the sequence");
  return 0;
}
