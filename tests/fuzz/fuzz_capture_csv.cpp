// libFuzzer target: the face-capture CSV reader (filters/io/sfaeCaptureCsv.cpp: OpenFace 2 and
// Live Link Face). Malformed input must end in sfae::InputError; what it accepts must be a FAP
// stream with finite values, at the rate asked for, frames numbered 0, 1, 2, ...; writing it as
// Live Link Face CSV and reading that back must give a stream of the same length (checked up to
// 2,000 frames).
#include "fuzz_support.h"

#include "sfaeCaptureCsv.h"
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeHighLevelFaps.h"

#include <cmath>

constexpr size_t kMaxRoundTripFrames = 2000;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string path = sfae::fuzz::scratchFile(".csv");
  static const std::string again = sfae::fuzz::scratchFile(".again.csv");
  static const sfae::HighLevelLibrary library = []
  {
    sfae::HighLevelLibrary lib;
    sfae::loadVisemes(sfae::dataFile("visemes.json"), lib);
    sfae::loadExpressions(sfae::dataFile("expressions.json"), lib);
    return lib;
  }();
  sfae::fuzz::writeInput(path, data, size);
  sfae::FapSequence seq;
  try
  {
    seq = sfae::readCaptureCsv(path);
  }
  catch (const sfae::InputError&)
  {
    return 0;
  }
  sfae::fuzz::require(!seq.empty() && seq.fps == 25, "accepted without frames at 25 fps");
  for (size_t i = 0; i < seq.size(); ++i)
  {
    sfae::fuzz::require(seq.frames[i].frameNumber == static_cast<int>(i), "frame numbering");
    for (double v : seq.frames[i].value)
      sfae::fuzz::require(std::isfinite(v), "a non-finite FAP value");
  }
  // An hour's span is a valid input; its write-back (a fit per frame) is checked on the short
  // streams only, so one input stays well inside libFuzzer's time limit under the sanitizers.
  if (seq.size() > kMaxRoundTripFrames) return 0;
  sfae::writeLiveLinkCsv(again, seq, library);
  const sfae::FapSequence back = sfae::readCaptureCsv(again);
  sfae::fuzz::require(back.size() == seq.size(), "the written CSV reads back another length");
  return 0;
}
