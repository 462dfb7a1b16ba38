// From timed phonemes to the lips: each phone becomes a segment with its viseme's target and a
// dominance over time on each channel of FAPs (data/speech.json), and every frame of the FAP
// stream is the dominance-weighted mean of the targets around it (Cohen and Massaro's model).
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeDiagnostics.h"
#include "sfaeFapSequence.h"
#include "sfaeHighLevelFaps.h"
#include "sfaePhonemeTable.h"
#include "sfaeSpeechModel.h"

#include <string>
#include <vector>

namespace sfae::speech
{

/// A phone, or a part of one (a diphthong's two vowels), as the lips see it.
struct Segment
{
  double start = 0, end = 0; ///< s
  int viseme = 0;            ///< 0: a pause (the neutral mouth)
  bool vowel = false;
  bool pause = false;
  Stress stress = Stress::Unknown;
  bool wordStart = false;
  std::string symbol; ///< the phone it came from
};

/// The segments of `track`: each phone looked up in `table` (a diphthong split in two), a phone
/// the table cannot read left out with one warning per symbol, silence added before the first
/// phone and after the last up to the track's duration.
SFAEFILTERS_EXPORT std::vector<Segment> segmentsOf(const PhonemeTrack& track,
                                                   const PhonemeTable& table,
                                                   std::vector<Warning>* warnings = nullptr);

struct LipSyncOptions
{
  double fps = 25;
  /// Also write FAP 1: the viseme in effect, the next one and their blend, for players that
  /// animate visemes. The low-level FAPs of the same frame still win where both are decoded.
  bool visemeFap = false;
  std::string name = "sfae speak"; ///< the .fap header's name
};

/// The FAP stream of `segments` over `duration` seconds: round(duration * fps) frames (at least
/// one), frame k at time k / fps, every FAP of the model's channels sent in every frame.
SFAEFILTERS_EXPORT FapSequence lipSync(const std::vector<Segment>& segments, double duration,
                                       const SpeechModel& model, const HighLevelLibrary& library,
                                       const LipSyncOptions& options = {});

/// The coarticulated FAP values at time `t` (the inner loop of lipSync, for tests). A channel
/// of a phone whose dominance holds takes that phone's target within `holdMargin` seconds of it
/// (lipSync passes half a frame).
SFAEFILTERS_EXPORT FapVector coarticulate(const std::vector<Segment>& segments, double t,
                                          const SpeechModel& model, const HighLevelLibrary& library,
                                          double holdMargin = 0);

} // namespace sfae::speech
