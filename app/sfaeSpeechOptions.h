// What sfae speak and sfae convert (from a timing file) share: the FAP stream's rate, FAP 1,
// and the switches of the non-verbal layer, and the one way a phoneme track becomes FAPs.
#pragma once

#include "sfaeDiagnostics.h"
#include "sfaeFapSequence.h"
#include "sfaeNonVerbal.h"
#include "sfaePhonemeTrack.h"

#include <CLI/CLI.hpp>

#include <vector>

namespace sfae::app
{

struct SpeechOptions
{
  double fps = 25;
  bool visemeFap = false;
  bool still = false;
  bool noBlinks = false, noHead = false, noBrows = false;
  unsigned seed = 0;

  /// --fps is left to the caller (convert has its own); the rest are added here.
  void addTo(CLI::App* cmd);
  /// The lips of `track` (data/phonemes.json, data/speech.json) over `duration` seconds, with
  /// the non-verbal layer as switched.
  FapSequence animate(const speech::PhonemeTrack& track, double duration, const std::string& name,
                      std::vector<Warning>* warnings) const;
};

} // namespace sfae::app
