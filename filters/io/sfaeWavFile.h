// WAV (RIFF) audio in and out: what sfae speak writes beside its .fap file, what the viewer
// plays to clock a FAP stream, and what sfae render muxes into an MP4.
#pragma once

#include "SFAEFiltersModule.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sfae
{

struct WavAudio
{
  int sampleRate = 22050;
  int channels = 1;
  std::vector<std::int16_t> samples; ///< interleaved, channels per frame

  std::size_t frameCount() const { return channels > 0 ? samples.size() / channels : 0; }
  double duration() const { return sampleRate > 0 ? double(frameCount()) / sampleRate : 0; }
};

/// Reads PCM WAV: 8, 16, 24 or 32-bit integer and 32-bit float samples (WAVE_FORMAT_PCM,
/// IEEE_FLOAT, EXTENSIBLE with either), converted to 16-bit. Throws sfae::InputError naming the
/// file and what is wrong (not RIFF/WAVE, no fmt or data chunk, an unsupported encoding, a
/// truncated chunk).
SFAEFILTERS_EXPORT WavAudio readWav(const std::string& path);

/// Writes 16-bit PCM WAV atomically (sfae::writeFileAtomically). Throws std::runtime_error.
SFAEFILTERS_EXPORT void writeWav(const std::string& path, const WavAudio& audio);

/// The audio from `start` seconds for `seconds` (both rounded to whole sample frames), silence
/// where that lies outside the recording: what goes with a stretch of a FAP stream whose time 0
/// is the audio's.
SFAEFILTERS_EXPORT WavAudio audioSegment(const WavAudio& audio, double start, double seconds);

} // namespace sfae
