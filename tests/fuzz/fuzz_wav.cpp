// libFuzzer target: the WAV reader (filters/io/sfaeWavFile.cpp). Malformed input must end in
// sfae::InputError; what it accepts must be whole frames of 1 to 8 channels at a positive rate,
// no more samples than the file's bytes can hold (an 8-bit sample is the smallest), and writing
// it with writeWav and reading that back must give the same audio.
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeWavFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string path = sfae::fuzz::scratchFile(".wav");
  static const std::string again = sfae::fuzz::scratchFile(".again.wav");
  sfae::fuzz::writeInput(path, data, size);
  sfae::WavAudio audio;
  try
  {
    audio = sfae::readWav(path);
  }
  catch (const sfae::InputError&)
  {
    return 0;
  }
  sfae::fuzz::require(audio.channels >= 1 && audio.channels <= 8, "channel count");
  sfae::fuzz::require(audio.sampleRate > 0, "sample rate");
  sfae::fuzz::require(audio.samples.size() % size_t(audio.channels) == 0, "partial frame");
  sfae::fuzz::require(audio.samples.size() <= size, "more samples than the file has bytes");
  sfae::writeWav(again, audio);
  const sfae::WavAudio back = sfae::readWav(again);
  sfae::fuzz::require(back.sampleRate == audio.sampleRate && back.channels == audio.channels &&
                          back.samples == audio.samples,
                      "the written WAV reads back different audio");
  return 0;
}
