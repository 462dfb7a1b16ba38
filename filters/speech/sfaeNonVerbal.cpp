#include "sfaeNonVerbal.h"

#include "sfaeMath.h"
#include "sfaeMpeg4Tables.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace sfae::speech
{
namespace
{
/// A uniform draw in (0, 1) from the 32-bit generator (whose output the standard fixes, unlike
/// the distributions', so the same seed gives the same file with any library).
double uniform(std::mt19937& gen)
{
  return (double(gen()) + 0.5) / 4294967296.0;
}

/// 0 before `start`, up over `rise`, 1 for `hold`, down over `fall`, 0 after.
double envelope(double t, double start, double rise, double hold, double fall)
{
  const double d = t - start;
  if (d <= 0 || d >= rise + hold + fall) return 0;
  if (d < rise) return smoothstep(0.0, rise, d);
  if (d < rise + hold) return 1;
  return 1 - smoothstep(0.0, fall, d - rise - hold);
}

/// Sends every FAP `faps` moves, at `weight` times its value (0 at rest).
void addScaled(FapFrame& f, const FapVector& faps, double weight)
{
  for (int n = 3; n <= kNumFaps; ++n)
    if (faps[n - 1] != 0)
      f.set(n, (f.defined[n - 1] ? f[n] : 0.0) + std::round(weight * faps[n - 1]) + 0.0);
}
} // namespace

std::vector<double> blinkTimes(double duration, const BlinkParams& p, unsigned seed)
{
  std::mt19937 gen(seed);
  const double mean = 60.0 / p.perMinute;
  std::vector<double> times;
  // The first blink comes early (speakers blink as they start), the rest at exponential
  // intervals no shorter than minInterval.
  double t = 0.2 + 0.5 * mean * uniform(gen);
  while (t < duration)
  {
    times.push_back(t);
    t += std::max(p.minInterval, -mean * std::log(uniform(gen)));
  }
  return times;
}

std::vector<double> browRaiseTimes(const std::vector<Segment>& segments, const BrowParams& p)
{
  std::vector<double> times;
  for (const Segment& s : segments)
    if (s.vowel && s.stress == Stress::Primary && s.end - s.start >= p.minVowel)
    {
      // Peak on the stressed vowel: the rise ends as the vowel starts.
      const double start = std::max(0.0, s.start - p.rise);
      if (times.empty() || start - times.back() >= p.minInterval) times.push_back(start);
    }
  return times;
}

void addNonVerbal(FapSequence& seq, const std::vector<Segment>& segments, const SpeechModel& model,
                  const NonVerbalOptions& options)
{
  const unsigned seed = options.seed ? options.seed : model.seed;
  const double duration = double(seq.frames.size()) / seq.fps;
  const std::vector<double> blinks =
      options.blinks ? blinkTimes(duration, model.blinks, seed) : std::vector<double>{};
  const std::vector<double> brows =
      options.brows ? browRaiseTimes(segments, model.brows) : std::vector<double>{};
  std::mt19937 gen(seed ^ 0x9e3779b9u);
  std::array<std::vector<double>, 3> phases;
  for (auto& axis : phases)
    for (std::size_t k = 0; k < model.head.periods.size(); ++k)
      axis.push_back(2 * kPi * uniform(gen));
  const std::array<int, 3> headFaps{*fapByName("head_pitch"), *fapByName("head_yaw"),
                                    *fapByName("head_roll")};
  const BlinkParams& b = model.blinks;
  const BrowParams& br = model.brows;
  for (FapFrame& f : seq.frames)
  {
    const double t = double(f.frameNumber) / seq.fps;
    if (options.blinks)
    {
      double w = 0;
      for (double s : blinks)
        w = std::max(w, envelope(t, s, b.closing, b.closed, b.opening));
      addScaled(f, b.faps, w);
    }
    if (options.brows)
    {
      double w = 0;
      for (double s : brows)
        w = std::max(w, envelope(t, s, br.rise, br.hold, br.fall));
      addScaled(f, br.faps, w);
    }
    if (options.head)
    {
      // From rest at the start: the sway fades in over its shortest period.
      const double fadeIn = smoothstep(0.0, model.head.periods.back(), t);
      for (int a = 0; a < 3; ++a)
      {
        double v = 0;
        for (std::size_t k = 0; k < model.head.periods.size(); ++k)
          v += std::sin(2 * kPi * t / model.head.periods[k] + phases[a][k]);
        v *= model.head.amplitude[a] / double(model.head.periods.size()) * fadeIn;
        f.set(headFaps[a], std::round(v) + 0.0); // + 0.0: no "-0" in the file
      }
    }
  }
}

} // namespace sfae::speech
