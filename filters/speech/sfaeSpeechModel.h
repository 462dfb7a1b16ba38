// The parameters of data/speech.json: the coarticulation's channels and dominance functions,
// the vowel-reduction rule, and the non-verbal layer (blinks, head motion, brows).
#pragma once

#include "sfaeHighLevelFaps.h"

#include <array>
#include <string>
#include <vector>

namespace sfae::speech
{

/// One phone's hold on one channel: alpha inside the phone, exp(-(d/before)^power) before it
/// and exp(-(d/after)^power) after it, d in seconds to the phone's nearest edge.
struct Dominance
{
  double alpha = 0.5;
  double before = 0.06; ///< s
  double after = 0.05;  ///< s
  double power = 1.5;
  /// The phone must be seen: frames within half a frame of it take its target on this channel
  /// outright (a closure shorter than a frame would otherwise fall between two frames).
  bool hold = false;
};

struct Channel
{
  std::string name;
  std::vector<int> faps; ///< FAP numbers
};

struct VowelReduction
{
  double maxDuration = 0.09; ///< s
  double target = 0.6;
  double alpha = 0.5;
};

struct BlinkParams
{
  double perMinute = 17;
  double minInterval = 1.8;                             ///< s
  double closing = 0.08, closed = 0.04, opening = 0.15; ///< s
  FapVector faps{};
};

struct HeadParams
{
  std::array<double, 3> amplitude{}; ///< head_pitch, head_yaw, head_roll (AU)
  std::vector<double> periods;       ///< s
};

struct BrowParams
{
  double minVowel = 0.08, minInterval = 1.2;   ///< s
  double rise = 0.12, hold = 0.18, fall = 0.3; ///< s
  FapVector faps{};
};

struct SpeechModel
{
  double window = 0.4; ///< s: phones further than this from a time do not weigh on it
  std::vector<Channel> channels;
  /// [viseme code][channel]
  std::array<std::vector<Dominance>, kNumVisemes> dominance;
  VowelReduction reduction;
  unsigned seed = 1;
  BlinkParams blinks;
  HeadParams head;
  BrowParams brows;

  /// Reads data/speech.json's format. Throws InputError with the file, line and key.
  static SpeechModel load(const std::string& path);
  /// The model of the data folder.
  static const SpeechModel& standard();
};

} // namespace sfae::speech
