// --audio: the WAV file that goes with a FAP stream (render muxes it into an MP4, view plays it
// and follows its clock), read and compared with the stream in one place.
#pragma once

#include "sfaeDiagnostics.h"
#include "sfaeWavFile.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace sfae::app
{

struct AudioOption
{
  std::string file;

  void addTo(CLI::App* cmd, const std::string& help);
  bool given() const { return !file.empty(); }
  /// Reads the WAV (sfae::InputError naming it when it is not one SFAE reads). Audio that lasts
  /// more than one frame longer or shorter than the stream (`streamDuration` seconds at `fps`) is
  /// not an error: a warning says so and what happens to the rest (`longer`, `shorter`, e.g.
  /// "the video cuts it").
  WavAudio load(double streamDuration, double fps, const std::string& longer,
                const std::string& shorter, std::vector<Warning>& warnings) const;
};

} // namespace sfae::app
