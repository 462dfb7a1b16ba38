// What a speaking face does besides its lips: blinks at a natural rate, a little head motion,
// the brows rising on stressed words (data/speech.json's "nonverbal"). Added on top of the lip
// stream, in FAPs the lips do not use.
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeCoarticulation.h"

namespace sfae::speech
{

struct NonVerbalOptions
{
  bool blinks = true;
  bool head = true;
  bool brows = true;
  /// The random draws' seed (blink times, head phases); 0 takes the model's, so a file is the
  /// same every time it is made from the same input.
  unsigned seed = 0;
};

/// Adds the enabled parts to every frame of `seq` (frame k at time k / seq.fps), sending their
/// FAPs in every frame (zero at rest) so a player that holds values cannot keep a stale blink.
SFAEFILTERS_EXPORT void addNonVerbal(FapSequence& seq, const std::vector<Segment>& segments,
                                     const SpeechModel& model, const NonVerbalOptions& options);

/// The blink envelope's start times over `duration` seconds (for tests and the docs).
SFAEFILTERS_EXPORT std::vector<double> blinkTimes(double duration, const BlinkParams& p,
                                                  unsigned seed);

/// The brow raises' start times: words with a primary-stressed vowel of at least minVowel,
/// no two closer than minInterval.
SFAEFILTERS_EXPORT std::vector<double> browRaiseTimes(const std::vector<Segment>& segments,
                                                      const BrowParams& p);

} // namespace sfae::speech
