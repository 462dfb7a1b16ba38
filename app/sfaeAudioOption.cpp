#include "sfaeAudioOption.h"

#include <cmath>
#include <cstdio>

namespace sfae::app
{

void AudioOption::addTo(CLI::App* cmd, const std::string& help)
{
  cmd->add_option("--audio", file, help);
}

WavAudio AudioOption::load(double streamDuration, double fps, const std::string& longer,
                           const std::string& shorter, std::vector<Warning>& warnings) const
{
  WavAudio audio = readWav(file);
  const double difference = audio.duration() - streamDuration;
  if (std::abs(difference) > 1 / fps)
  {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the audio lasts %.2f s, the FAP stream %.2f s: ", audio.duration(),
                  streamDuration);
    warnings.push_back({file, 0, text + (difference > 0 ? longer : shorter)});
  }
  return audio;
}

} // namespace sfae::app
