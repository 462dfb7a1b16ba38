// Speech: the lips and the non-verbal layer of sfae speak for a minute of speech (the
// coarticulation over eSpeak NG's phonemes, then blinks, head and brows), and eSpeak NG's own
// synthesis of the sentence that minute is made of, each against real time.
#include "sfaeCoarticulation.h"
#include "sfaeDataPath.h"
#include "sfaeEspeak.h"
#include "sfaeNonVerbal.h"

#include <benchmark/benchmark.h>

namespace
{
using namespace sfae::speech;

const char* kSentence = "Bob met my mum at the market, and they talked about the weather for "
                        "a while before buying bread, apples and a bunch of flowers.";

const Speech& speech()
{
  static const Speech s = speakWithEspeak(kSentence, {});
  return s;
}

/// The sentence's segments repeated end to end until they cover a minute.
const std::vector<Segment>& minute(double& duration)
{
  static double d = 0;
  static const std::vector<Segment> all = []
  {
    const auto one = segmentsOf(speech().track, PhonemeTable::standard());
    const double len = speech().track.duration;
    std::vector<Segment> out;
    for (double offset = 0; offset + len <= 60.0 + len; offset += len)
      for (Segment s : one)
      {
        s.start += offset;
        s.end += offset;
        out.push_back(s);
      }
    d = out.back().end;
    return out;
  }();
  duration = d;
  return all;
}

void LipSync(benchmark::State& state)
{
  sfae::HighLevelLibrary lib;
  sfae::loadVisemes(sfae::dataFile("visemes.json"), lib);
  const SpeechModel& model = SpeechModel::standard();
  double duration = 0;
  const auto& segs = minute(duration);
  std::size_t frames = 0;
  for (auto _ : state)
  {
    sfae::FapSequence seq = lipSync(segs, duration, model, lib);
    addNonVerbal(seq, segs, model, {});
    frames = seq.size();
    benchmark::DoNotOptimize(seq.frames.data());
  }
  state.counters["speech_seconds"] = duration;
  state.counters["frames"] = double(frames);
}
BENCHMARK(LipSync)->Name("Speech/LipSync")->Unit(benchmark::kMillisecond);

void Espeak(benchmark::State& state)
{
  double seconds = 0;
  for (auto _ : state)
  {
    const Speech s = speakWithEspeak(kSentence, {});
    seconds = s.audio.duration();
    benchmark::DoNotOptimize(s.audio.samples.data());
  }
  state.counters["speech_seconds"] = seconds;
}
BENCHMARK(Espeak)->Name("Speech/Espeak")->Unit(benchmark::kMillisecond);
} // namespace
