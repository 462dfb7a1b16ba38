// A timed phoneme sequence: what text-to-speech, MBROLA .pho files, Rhubarb Lip Sync and plain
// phoneme lists all come down to before the lips are computed from them (sfaeCoarticulation).
#pragma once

#include <string>
#include <vector>

namespace sfae::speech
{

/// The symbol set a track's phonemes are written in; each has its table in data/phonemes.json.
enum class PhonemeSet
{
  Ipa,     ///< IPA, UTF-8 (espeak-ng's phoneme events, plain phoneme lists)
  Sampa,   ///< SAMPA / X-SAMPA ASCII (MBROLA .pho files)
  Rhubarb, ///< Rhubarb Lip Sync's mouth shapes A-H and X
  Viseme   ///< MPEG-4 viseme numbers 0..14 written as text
};

/// "ipa", "sampa", "rhubarb", "viseme": the names data/phonemes.json and messages use.
const char* phonemeSetName(PhonemeSet set);

enum class Stress
{
  Unknown, ///< the source does not say (Rhubarb, .pho, plain lists)
  Unstressed,
  Secondary,
  Primary
};

struct Phone
{
  double start = 0;   ///< seconds from the start of the track
  double end = 0;     ///< seconds; end >= start
  std::string symbol; ///< as the source writes it; "" or a silence symbol is a pause
  Stress stress = Stress::Unknown;
  bool wordStart = false; ///< the first phone of a word (when the source knows words)
  int line = 0;           ///< the source line it came from (0: none), for messages
};

struct PhonemeTrack
{
  PhonemeSet set = PhonemeSet::Ipa;
  std::string source;        ///< the file (or "espeak-ng") it came from, for messages
  std::vector<Phone> phones; ///< in time order, not overlapping
  double duration = 0;       ///< seconds; >= the last phone's end (trailing silence counts)
};

} // namespace sfae::speech
