#include "sfaeSpeechOptions.h"

#include "sfaeCoarticulation.h"
#include "sfaeDataPath.h"

namespace sfae::app
{

void SpeechOptions::addTo(CLI::App* cmd)
{
  cmd->add_flag("--viseme-fap", visemeFap,
                "also write FAP 1 (the viseme in effect, the next, their blend) for players that "
                "animate visemes");
  cmd->add_flag("--still", still, "lips only: no blinks, head motion or brow raises");
  cmd->add_flag("--no-blinks", noBlinks, "no blinks");
  cmd->add_flag("--no-head", noHead, "no head motion");
  cmd->add_flag("--no-brows", noBrows, "no brow raises on stressed words");
  cmd->add_option(
         "--seed", seed,
         "seed of the blinks' and head motion's random draws (default: data/speech.json's)")
      ->check(CLI::Range(1u, 2147483647u));
}

FapSequence SpeechOptions::animate(const speech::PhonemeTrack& track, double duration,
                                   const std::string& name, std::vector<Warning>* warnings) const
{
  using namespace speech;
  HighLevelLibrary library;
  loadVisemes(dataFile("visemes.json"), library);
  const SpeechModel& model = SpeechModel::standard();
  const std::vector<Segment> segments = segmentsOf(track, PhonemeTable::standard(), warnings);
  LipSyncOptions lo;
  lo.fps = fps;
  lo.visemeFap = visemeFap;
  lo.name = name;
  FapSequence seq = lipSync(segments, duration, model, library, lo);
  NonVerbalOptions nv;
  nv.blinks = !still && !noBlinks;
  nv.head = !still && !noHead;
  nv.brows = !still && !noBrows;
  nv.seed = seed;
  addNonVerbal(seq, segments, model, nv);
  return seq;
}

} // namespace sfae::app
