// Speech from eSpeak NG (Debian's libespeak-ng): the audio of a text in any of its voices and
// the phonemes it spoke, with their times (its phoneme events, in IPA) and their stress (read
// from its own phoneme transcription of the same text).
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaePhonemeTrack.h"
#include "sfaeWavFile.h"

#include <string>
#include <vector>

namespace sfae::speech
{

struct EspeakOptions
{
  std::string voice = "en"; ///< a voice name or language ("en", "de", "fr", "en-us", ...)
  int wordsPerMinute = 0;   ///< 0: the voice's own rate (175); else 80..450
  int pitch = -1;           ///< -1: the voice's own; else 0..100
};

struct Speech
{
  PhonemeTrack track; ///< IPA, times in seconds from the start of the audio
  WavAudio audio;     ///< mono, 16-bit, at eSpeak's rate (22050 Hz)
};

/// Speaks `text` (UTF-8). Throws std::invalid_argument for an empty text or an unknown voice
/// (the message says how to list the voices) and std::runtime_error when eSpeak fails.
/// eSpeak keeps global state: calls are serialised.
SFAEFILTERS_EXPORT Speech speakWithEspeak(const std::string& text, const EspeakOptions& options);

struct VoiceInfo
{
  std::string name;      ///< what --voice takes
  std::string languages; ///< its language tags
};

/// The voices eSpeak NG has here.
SFAEFILTERS_EXPORT std::vector<VoiceInfo> espeakVoices();

} // namespace sfae::speech
