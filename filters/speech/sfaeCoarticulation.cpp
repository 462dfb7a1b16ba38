#include "sfaeCoarticulation.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace sfae::speech
{
namespace
{
/// Whether segment k is a reduced vowel: short, not marked stressed, consonants on each side.
bool isReduced(const std::vector<Segment>& s, std::size_t k, const VowelReduction& r)
{
  const Segment& v = s[k];
  if (!v.vowel || v.end - v.start > r.maxDuration) return false;
  if (v.stress == Stress::Primary || v.stress == Stress::Secondary) return false;
  const auto consonant = [](const Segment& x) { return !x.vowel && !x.pause; };
  return k > 0 && k + 1 < s.size() && consonant(s[k - 1]) && consonant(s[k + 1]);
}

double falloff(double distance, double width, double power)
{
  return std::exp(-std::pow(distance / width, power));
}
} // namespace

std::vector<Segment> segmentsOf(const PhonemeTrack& track, const PhonemeTable& table,
                                std::vector<Warning>* warnings)
{
  std::vector<Segment> out;
  std::set<std::string> unknown;
  const auto pauseUntil = [&](double from, double to)
  {
    if (to <= from) return;
    if (!out.empty() && out.back().pause && out.back().end >= from - 1e-9)
    {
      out.back().end = to;
      return;
    }
    Segment p;
    p.start = from;
    p.end = to;
    p.pause = true;
    out.push_back(p);
  };
  double t = 0;
  for (const Phone& ph : track.phones)
  {
    const auto parts = table.lookup(track.set, ph.symbol);
    if (parts.empty())
    {
      if (unknown.insert(ph.symbol).second && warnings)
        warnings->push_back({track.source, ph.line,
                             "phoneme '" + ph.symbol + "' is not in the " +
                                 phonemeSetName(track.set) +
                                 " table of data/phonemes.json: the lips pass over it"});
      continue;
    }
    pauseUntil(t, ph.start);
    double at = ph.start;
    for (std::size_t k = 0; k < parts.size(); ++k)
    {
      const double len = (ph.end - ph.start) * parts[k].share;
      if (parts[k].cls.pause)
        pauseUntil(at, at + len);
      else
      {
        Segment s;
        s.start = at;
        s.end = at + len;
        s.viseme = parts[k].cls.viseme;
        s.vowel = parts[k].cls.vowel;
        s.stress = ph.stress;
        s.wordStart = ph.wordStart && k == 0;
        s.symbol = ph.symbol;
        out.push_back(s);
      }
      at += len;
    }
    t = std::max(t, ph.end);
  }
  pauseUntil(t, std::max(t, track.duration));
  return out;
}

FapVector coarticulate(const std::vector<Segment>& segments, double t, const SpeechModel& model,
                       const HighLevelLibrary& library, double holdMargin)
{
  FapVector out{};
  if (segments.empty()) return out;
  // The segments within the window: they are in time order, so a binary search finds the first.
  const auto first = std::lower_bound(segments.begin(), segments.end(), t - model.window,
                                      [](const Segment& s, double v) { return s.end < v; });
  const auto end = std::upper_bound(first, segments.end(), t + model.window,
                                    [](double v, const Segment& s) { return v < s.start; });
  // Whether each segment in the window is a reduced vowel: once, not once per channel.
  std::vector<bool> reducedAt;
  for (auto it = first; it != end; ++it)
    reducedAt.push_back(isReduced(segments, std::size_t(it - segments.begin()), model.reduction));
  for (std::size_t c = 0; c < model.channels.size(); ++c)
  {
    // A holding phone within reach of t: the nearest one's target, outright.
    const Segment* held = nullptr;
    double nearest = holdMargin;
    for (auto it = first; it != end; ++it)
    {
      const double d = t < it->start ? it->start - t : t > it->end ? t - it->end : 0;
      if (model.dominance[it->viseme][c].hold && d <= nearest)
      {
        held = &*it;
        nearest = d;
      }
    }
    if (held)
    {
      for (int n : model.channels[c].faps)
        out[n - 1] = library.visemes[held->viseme][n - 1];
      continue;
    }
    double weight = 0;
    FapVector sum{};
    for (auto it = first; it != end; ++it)
    {
      const Dominance& d = model.dominance[it->viseme][c];
      const bool reduced = reducedAt[std::size_t(it - first)];
      double w = d.alpha * (reduced ? model.reduction.alpha : 1.0);
      if (t < it->start)
        w *= falloff(it->start - t, d.before, d.power);
      else if (t > it->end)
        w *= falloff(t - it->end, d.after, d.power);
      if (w <= 0) continue;
      const double scale = reduced ? model.reduction.target : 1.0;
      const FapVector& target = library.visemes[it->viseme];
      for (int n : model.channels[c].faps)
        sum[n - 1] += w * scale * target[n - 1];
      weight += w;
    }
    if (weight > 0)
      for (int n : model.channels[c].faps)
        out[n - 1] = sum[n - 1] / weight;
  }
  return out;
}

FapSequence lipSync(const std::vector<Segment>& segments, double duration, const SpeechModel& model,
                    const HighLevelLibrary& library, const LipSyncOptions& options)
{
  FapSequence seq;
  seq.fps = options.fps;
  seq.name = options.name;
  const long long frames = std::max<long long>(1, std::llround(duration * options.fps));
  seq.declaredFrames = frames;
  seq.frames.reserve(std::size_t(frames));
  std::size_t current = 0;
  for (long long k = 0; k < frames; ++k)
  {
    const double t = double(k) / options.fps;
    const FapVector v = coarticulate(segments, t, model, library, 0.5 / options.fps);
    FapFrame f;
    f.frameNumber = int(k);
    for (const Channel& c : model.channels)
      for (int n : c.faps)
        f.set(n, std::round(v[n - 1]) + 0.0); // + 0.0: no "-0" in the file
    if (options.visemeFap)
    {
      // The segment in effect and the next one that shows, blended by how far the frame is
      // through the current one.
      while (current + 1 < segments.size() && segments[current].end <= t)
        ++current;
      const Segment* now = segments.empty() ? nullptr : &segments[current];
      const Segment* next = now && current + 1 < segments.size() ? &segments[current + 1] : now;
      const double len = now ? std::max(1e-6, now->end - now->start) : 1;
      const double through = now ? std::clamp((t - now->start) / len, 0.0, 1.0) : 0;
      f.viseme.select1 = now ? now->viseme : 0;
      f.viseme.select2 = next ? next->viseme : 0;
      f.viseme.blend = int(std::lround(63 * (1 - through)));
      f.markSent(1);
    }
    seq.frames.push_back(f);
  }
  return seq;
}

} // namespace sfae::speech
