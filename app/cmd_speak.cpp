// sfae speak: text to a talking face. eSpeak NG speaks the text (any of its voices); its phonemes
// and their times become lip FAPs through the coarticulation model, with blinks, head motion
// and brow raises unless switched off. The .fap file and the WAV share one timeline.
#include "sfaeCommand.h"
#include "sfaeDiagnostics.h"
#include "sfaeEspeak.h"
#include "sfaeFapFile.h"
#include "sfaeSpeechOptions.h"
#include "sfaeTimingFiles.h"
#include "sfaeWavFile.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace sfae::app
{
namespace
{
struct SpeakOptions
{
  std::string text, textFile, out, wav, phonemes;
  speech::EspeakOptions voice;
  SpeechOptions speech;
  bool listVoices = false;
};

int run(const SpeakOptions& o)
{
  if (o.listVoices)
  {
    for (const speech::VoiceInfo& v : speech::espeakVoices())
      std::cout << v.name << "\t" << v.languages << "\n";
    return 0;
  }
  if (o.out.empty()) throw std::runtime_error("--out FILE.fap is required");
  if (lowercaseExtension(o.out) != ".fap")
    throw std::runtime_error(o.out + ": --out writes a .fap file");
  if (!o.wav.empty() && lowercaseExtension(o.wav) != ".wav")
    throw std::runtime_error(o.wav + ": --wav writes a .wav file");
  if (!o.text.empty() && !o.textFile.empty())
    throw std::runtime_error("give the text or --text-file, not both");
  const std::string text =
      o.textFile.empty() ? o.text : readWholeFile(o.textFile, "a UTF-8 text file to speak");
  const speech::Speech s = speech::speakWithEspeak(text, o.voice);
  std::vector<Warning> warnings;
  const FapSequence seq = o.speech.animate(s.track, s.audio.duration(), "sfae speak", &warnings);
  for (const Warning& w : warnings)
    std::cerr << w.text() << "\n";
  if (!o.wav.empty()) writeWav(o.wav, s.audio);
  if (!o.phonemes.empty()) speech::writePhonemeList(o.phonemes, s.track);
  writeFapFile(o.out, seq);
  std::cout << "wrote " << o.out << " (" << seq.size() << " frames at " << seq.fps << " fps, "
            << std::fixed << std::setprecision(2) << double(seq.size()) / seq.fps << " s, "
            << s.track.phones.size() << " phonemes)";
  if (!o.wav.empty())
    std::cout << " and " << o.wav << " (" << s.audio.duration() << " s at " << s.audio.sampleRate
              << " Hz)";
  std::cout << "\n";
  return 0;
}

CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<SpeakOptions>();
      CLI::App* cmd = app.add_subcommand(
          "speak", "speak a text with eSpeak NG and write the talking face's FAP file (lips "
                   "coarticulated, blinks, head motion, brows) and the speech as WAV");
      cmd->add_option("text", opts->text, "the words to speak (UTF-8)");
      cmd->add_option("--text-file", opts->textFile, "read the words from a UTF-8 text file");
      cmd->add_option("--voice,-v", opts->voice.voice,
                      "eSpeak NG voice or language: en, en-us, de, fr, es, ... (--list-voices)");
      cmd->add_option("--out,-o", opts->out, "the .fap file to write");
      cmd->add_option("--wav", opts->wav, "also write the speech as a WAV file");
      cmd->add_option("--phonemes", opts->phonemes,
                      "also write the phonemes and their times as a plain phoneme list (the "
                      "format sfae convert reads)");
      cmd->add_option("--fps", opts->speech.fps, "the .fap file's rate (default 25)")
          ->check(CLI::Range(1.0, 1000.0));
      cmd->add_option("--rate", opts->voice.wordsPerMinute,
                      "speaking rate in words per minute (default 175)")
          ->check(CLI::Range(80, 450));
      cmd->add_option("--pitch", opts->voice.pitch, "voice pitch 0..100 (default the voice's)")
          ->check(CLI::Range(0, 100));
      cmd->add_flag("--list-voices", opts->listVoices, "list eSpeak NG's voices and stop");
      opts->speech.addTo(cmd);
      cmd->callback([opts]() { exitStatus() = run(*opts); });
    });
} // namespace
} // namespace sfae::app
