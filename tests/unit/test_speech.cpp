// Speech to lips (filters/speech): the phoneme tables read every set's symbols, diphthongs and
// marked symbols; the coarticulation reaches a closure between open vowels and leaves a short
// unstressed vowel unfinished; eSpeak NG's sentences in three languages close the lips of every
// p b m, tuck the lower lip for f v, round the lips for u and open them on open vowels, on the
// built-in face and the ICT head; the stream lasts
// as long as the speech; the non-verbal layer blinks at its rate and raises the brows on stressed
// words only; and the command refuses bad input without writing anything.
#include "cli_runner.h"
#include "sfaeCoarticulation.h"
#include "sfaeDataPath.h"
#include "sfaeEspeak.h"
#include "sfaeFapFile.h"
#include "sfaeFoldCheck.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeNonVerbal.h"
#include "sfaePhonemeTable.h"
#include "sfaeSpeechModel.h"
#include "test_fap_deform_util.h"
#include "test_heads.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using namespace sfae::speech;
using sfae::FapVector;

const sfae::HighLevelLibrary& library()
{
  static const sfae::HighLevelLibrary lib = []
  {
    sfae::HighLevelLibrary l;
    sfae::loadVisemes(sfae::dataFile("visemes.json"), l);
    return l;
  }();
  return lib;
}

int viseme(const char* name)
{
  for (const auto& v : sfae::visemeTable())
    if (v.name == name) return v.code;
  return -1;
}

int fapNumber(const char* name)
{
  return *sfae::fapByName(name);
}

TEST(PhonemeTable, EverySetReadsItsSymbolsDiphthongsAndMarks)
{
  const PhonemeTable& t = PhonemeTable::standard();
  const auto one = [&](PhonemeSet set, const std::string& s)
  {
    const auto parts = t.lookup(set, s);
    EXPECT_EQ(parts.size(), 1u) << s;
    return parts.empty() ? PhonemeClass{} : parts[0].cls;
  };
  EXPECT_EQ(one(PhonemeSet::Ipa, "p").viseme, viseme("PP"));
  EXPECT_EQ(one(PhonemeSet::Ipa, "m").viseme, viseme("PP"));
  EXPECT_EQ(one(PhonemeSet::Ipa, "f").viseme, viseme("FF"));
  EXPECT_EQ(one(PhonemeSet::Ipa, "ʃ").viseme, viseme("CH"));
  EXPECT_TRUE(one(PhonemeSet::Ipa, "ɑː").vowel);             // the length mark is stripped
  EXPECT_EQ(one(PhonemeSet::Ipa, "ɑ̃").viseme, viseme("aa")); // so is the nasal tilde
  EXPECT_TRUE(one(PhonemeSet::Ipa, "").pause);
  const auto ai = t.lookup(PhonemeSet::Ipa, "aɪ");
  ASSERT_EQ(ai.size(), 2u);
  EXPECT_EQ(ai[0].cls.viseme, viseme("aa"));
  EXPECT_EQ(ai[1].cls.viseme, viseme("ih"));
  EXPECT_NEAR(ai[0].share + ai[1].share, 1.0, 1e-12);
  EXPECT_GT(ai[0].share, ai[1].share);
  EXPECT_TRUE(t.lookup(PhonemeSet::Ipa, "☃").empty());
  EXPECT_EQ(one(PhonemeSet::Sampa, "tS").viseme, viseme("CH"));
  EXPECT_EQ(t.lookup(PhonemeSet::Sampa, "aI").size(), 2u);
  EXPECT_EQ(one(PhonemeSet::Sampa, "a~").viseme, viseme("aa"));
  EXPECT_TRUE(one(PhonemeSet::Sampa, "_").pause);
  EXPECT_EQ(one(PhonemeSet::Rhubarb, "A").viseme, viseme("PP"));
  EXPECT_EQ(one(PhonemeSet::Rhubarb, "G").viseme, viseme("FF"));
  EXPECT_TRUE(one(PhonemeSet::Rhubarb, "X").pause);
  EXPECT_EQ(one(PhonemeSet::Viseme, "10").viseme, viseme("aa"));
}

PhonemeTrack track(std::vector<std::pair<std::string, double>> phones, Stress stress)
{
  PhonemeTrack t;
  double at = 0.1;
  for (const auto& [s, len] : phones)
  {
    Phone p;
    p.start = at;
    p.end = at + len;
    p.symbol = s;
    p.stress = stress;
    t.phones.push_back(p);
    at += len;
  }
  t.duration = at + 0.1;
  return t;
}

TEST(Coarticulation, AClosureBetweenOpenVowelsReachesItsTarget)
{
  const SpeechModel& m = SpeechModel::standard();
  const auto segs = segmentsOf(track({{"a", 0.15}, {"b", 0.06}, {"a", 0.15}}, Stress::Primary),
                               PhonemeTable::standard());
  const FapVector mid = coarticulate(segs, 0.1 + 0.15 + 0.03, m, library());
  const FapVector& pp = library().visemes[viseme("PP")];
  for (const char* name : {"lower_t_midlip", "raise_b_midlip", "raise_b_midlip_o"})
    EXPECT_NEAR(mid[fapNumber(name) - 1], pp[fapNumber(name) - 1], 20) << name;
  // The vowels keep their opening: the closure lets go fast.
  const FapVector vowel = coarticulate(segs, 0.1 + 0.075, m, library());
  const FapVector& aa = library().visemes[viseme("aa")];
  const int lowerLip = fapNumber("raise_b_midlip");
  EXPECT_LT(vowel[lowerLip - 1], 0.75 * aa[lowerLip - 1]); // lowered (negative) nearly as far as aa
}

TEST(Coarticulation, AShortUnstressedVowelBetweenConsonantsIsNotFullyFormed)
{
  const SpeechModel& m = SpeechModel::standard();
  const int jaw = fapNumber("open_jaw");
  const auto open = [&](Stress s, double len)
  {
    const auto segs =
        segmentsOf(track({{"t", 0.07}, {"a", len}, {"t", 0.07}}, s), PhonemeTable::standard());
    return coarticulate(segs, 0.1 + 0.07 + len / 2, m, library())[jaw - 1];
  };
  const double full = library().visemes[viseme("aa")][jaw - 1];
  EXPECT_GT(open(Stress::Primary, 0.16), 0.8 * full);
  EXPECT_LT(open(Stress::Unstressed, 0.06), 0.6 * full);
  EXPECT_GT(open(Stress::Primary, 0.06), open(Stress::Unstressed, 0.06));
}

TEST(Coarticulation, RoundingIsAnticipatedAcrossAConsonant)
{
  // In "s-u" the lips start to round during the s, before the vowel (anticipatory rounding),
  // and more than they stay spread during "s-i".
  const SpeechModel& m = SpeechModel::standard();
  const int push = fapNumber("push_t_lip");
  const auto during = [&](const char* vowel)
  {
    const auto segs =
        segmentsOf(track({{"s", 0.1}, {vowel, 0.15}}, Stress::Primary), PhonemeTable::standard());
    return coarticulate(segs, 0.1 + 0.07, m, library())[push - 1];
  };
  EXPECT_GT(during("u"), during("i") + 40);
}

struct Sentence
{
  const char* voice;
  const char* text;
};
const std::vector<Sentence> kSentences = {
    {"en", "Bob met my mum. Papa paid for the movie, and we sang a happy song."},
    {"de", "Guten Morgen, Papa. Mama malt bunte Bilder am Baum."},
    {"fr", "Bonjour, je m'appelle Marie. Papa boit du vin blanc."}};

bool isBilabial(const std::string& s)
{
  return s == "p" || s == "b" || s == "m" || s == "pʰ" || s == "bː" || s == "mː";
}

/// What the tests measure of a posed mouth (cm): the inner lips' gap at the midline (FP 2.2 above
/// 2.3), the mouth's width (corner to corner, 8.3 to 8.4) and the lower lip's midpoint (2.3).
struct Mouth
{
  double gap = 0, width = 0;
  sfaetest::P3 lowerLip{};
};

Mouth mouth(sfae::test::Head& h, const sfae::FapFrame& f)
{
  h.pipeline->setFrame(f);
  vtkPolyData* pd = h.pipeline->update();
  Mouth m;
  m.gap = sfaetest::featurePointPosition(pd, 202)[1] - sfaetest::featurePointPosition(pd, 203)[1];
  m.width = sfaetest::featurePointPosition(pd, 803)[0] - sfaetest::featurePointPosition(pd, 804)[0];
  m.lowerLip = sfaetest::featurePointPosition(pd, 203);
  return m;
}

double innerLipGap(sfae::test::Head& h, const sfae::FapFrame& f)
{
  return mouth(h, f).gap;
}

TEST(SpeakLips, BilabialsCloseLabiodentalsTuckRoundedVowelsRoundOpenVowelsOpen)
{
  const SpeechModel& model = SpeechModel::standard();
  for (const Sentence& sentence : kSentences)
  {
    EspeakOptions eo;
    eo.voice = sentence.voice;
    const Speech speech = speakWithEspeak(sentence.text, eo);
    const auto segs = segmentsOf(speech.track, PhonemeTable::standard());
    LipSyncOptions lo;
    const sfae::FapSequence seq = lipSync(segs, speech.audio.duration(), model, library(), lo);
    // One timeline: the stream lasts as long as the audio, within a frame.
    EXPECT_NEAR(double(seq.size()) / seq.fps, speech.audio.duration(), 1.0 / seq.fps)
        << sentence.voice;
    int bilabials = 0, openVowels = 0, labiodentals = 0, rounded = 0;
    for (sfae::test::Head& head : sfae::test::heads())
    {
      const Mouth rest = mouth(head, sfae::FapFrame{});
      double worstClosure = -1e9, narrowestOpen = 1e9;
      int closures = 0, opens = 0;
      for (const Phone& p : speech.track.phones)
      {
        const long long mid = std::llround((p.start + p.end) / 2 * seq.fps);
        const auto frameAt = [&](long long k)
        { return seq.frames[std::size_t(std::clamp<long long>(k, 0, seq.size() - 1))]; };
        if (isBilabial(p.symbol))
        {
          double best = 1e9;
          for (long long k = mid - 1; k <= mid + 1; ++k)
            best = std::min(best, innerLipGap(head, frameAt(k)));
          worstClosure = std::max(worstClosure, best);
          ++closures;
          EXPECT_LT(best, 0.1) << head.name << ", " << sentence.voice << ": /" << p.symbol
                               << "/ at " << p.start << " s: inner lips " << best * 10
                               << " mm apart";
          ++bilabials;
        }
        const auto parts = PhonemeTable::standard().lookup(PhonemeSet::Ipa, p.symbol);
        const bool one = parts.size() == 1;
        if (one && parts[0].cls.viseme == viseme("FF"))
        {
          // The lower lip up and back under the upper teeth.
          const Mouth m = mouth(head, frameAt(mid));
          EXPECT_LT(m.lowerLip[2], rest.lowerLip[2] - 0.05)
              << head.name << ", " << sentence.voice << ": /" << p.symbol << "/ at " << p.start;
          EXPECT_LT(m.gap, 0.25) << head.name << ", " << sentence.voice << ": /" << p.symbol
                                 << "/ at " << p.start;
          ++labiodentals;
        }
        if (one && parts[0].cls.viseme == viseme("ou") && parts[0].cls.vowel &&
            p.end - p.start >= 0.06)
        {
          // Rounded: the corners drawn in.
          double narrowest = 1e9;
          for (long long k = mid - 1; k <= mid + 1; ++k)
            narrowest = std::min(narrowest, mouth(head, frameAt(k)).width);
          EXPECT_LT(narrowest, rest.width - 0.2)
              << head.name << ", " << sentence.voice << ": /" << p.symbol << "/ at " << p.start;
          ++rounded;
        }
        // An open vowel that is fully formed: stressed, or longer than a reduced vowel can be.
        const bool formed =
            p.stress == Stress::Primary || p.end - p.start > model.reduction.maxDuration;
        if (one && parts[0].cls.viseme == viseme("aa") && formed && p.end - p.start >= 0.08)
        {
          double widest = -1e9;
          for (long long k = mid - 1; k <= mid + 1; ++k)
            widest = std::max(widest, innerLipGap(head, frameAt(k)));
          narrowestOpen = std::min(narrowestOpen, widest);
          ++opens;
          EXPECT_GT(widest, 0.3) << head.name << ", " << sentence.voice << ": /" << p.symbol
                                 << "/ at " << p.start << " s: inner lips only " << widest * 10
                                 << " mm apart";
          ++openVowels;
        }
      }
      // The figures of examples/docs/speech.md.
      if (std::getenv("SFAE_PRINT_SPEECH_FIGURES"))
        std::cout << "| " << sentence.voice << " | " << head.name << " | " << closures << " | "
                  << worstClosure * 10 << " mm | " << opens << " | " << narrowestOpen * 10
                  << " mm |\n";
    }
    EXPECT_GE(bilabials, 4) << sentence.voice;
    EXPECT_GE(openVowels, 1) << sentence.voice;
    EXPECT_GE(labiodentals + rounded, 1) << sentence.voice;
  }
}

// Every frame of the sentences holds together on every head, as `sfae check` judges it: no lip
// pair crossed, no skin folded. A bilabial before a rounded vowel (the m of "movie") holds the
// lips closed while the vowel already pushes them forward: the closure must move forward whole.
TEST(SpeakLips, NoFrameCrossesTheLipsOrFoldsOnAnyHead)
{
  std::vector<Sentence> sentences = kSentences;
  sentences.push_back({"en", "Bob bought a map. Papa paid for the movie."});
  for (const Sentence& sentence : sentences)
  {
    EspeakOptions eo;
    eo.voice = sentence.voice;
    const Speech speech = speakWithEspeak(sentence.text, eo);
    const sfae::FapSequence seq =
        lipSync(segmentsOf(speech.track, PhonemeTable::standard()), speech.audio.duration(),
                SpeechModel::standard(), library());
    for (sfae::test::Head& head : sfae::test::heads())
    {
      int crossed = 0, folded = 0;
      for (std::size_t k = 0; k < seq.size(); ++k)
      {
        head.pipeline->setFrame(seq.frames[k]);
        const sfae::FoldReport r = sfae::checkFolds(head.neutral, head.pipeline->update());
        crossed += r.crossedLipPairs > 0;
        folded += r.total() > 0;
        EXPECT_EQ(r.total(), 0) << head.name << ", \"" << sentence.text << "\" frame " << k << ": "
                                << r.summary();
      }
      std::cout << head.name << ", " << sentence.voice << " \"" << sentence.text
                << "\": " << crossed << " of " << seq.size() << " frames cross the lips, " << folded
                << " fold\n";
    }
  }
}

TEST(Espeak, PhonemesCarryTimesAndStress)
{
  const Speech s = speakWithEspeak("Hello Bob.", {});
  ASSERT_GE(s.track.phones.size(), 6u);
  EXPECT_EQ(s.audio.sampleRate, 22050);
  double last = 0;
  bool stressedVowel = false, unstressedVowel = false;
  for (const Phone& p : s.track.phones)
  {
    EXPECT_GE(p.start, last - 1e-9);
    EXPECT_GE(p.end, p.start);
    last = p.end;
    if (p.symbol == "əʊ") stressedVowel = p.stress == Stress::Primary;
    if (p.symbol == "ə") unstressedVowel = p.stress == Stress::Unstressed;
  }
  EXPECT_LE(last, s.audio.duration() + 1e-9);
  EXPECT_TRUE(stressedVowel) << "hello's second vowel carries the stress";
  EXPECT_TRUE(unstressedVowel) << "hello's first vowel does not";
  EXPECT_THROW(speakWithEspeak(" ", {}), std::invalid_argument);
  EspeakOptions bad;
  bad.voice = "no-such-voice";
  EXPECT_THROW(speakWithEspeak("hello", bad), std::invalid_argument);
}

TEST(NonVerbal, BlinksComeAtTheirRateAndBrowsRiseOnStressedWordsOnly)
{
  const SpeechModel& m = SpeechModel::standard();
  const auto times = blinkTimes(600, m.blinks, 7);
  const double perMinute = double(times.size()) / 10;
  // The exponential intervals' mean is 60/perMinute, lengthened a little by the minimum gap.
  EXPECT_GT(perMinute, 0.6 * m.blinks.perMinute);
  EXPECT_LT(perMinute, 1.1 * m.blinks.perMinute);
  for (std::size_t k = 1; k < times.size(); ++k)
    EXPECT_GE(times[k] - times[k - 1], m.blinks.minInterval - 1e-9);
  EXPECT_EQ(blinkTimes(600, m.blinks, 7), times) << "the same seed, the same blinks";

  const auto segs = segmentsOf(
      track({{"t", 0.08}, {"a", 0.2}, {"t", 0.3}, {"a", 0.2}, {"t", 0.08}}, Stress::Unstressed),
      PhonemeTable::standard());
  EXPECT_TRUE(browRaiseTimes(segs, m.brows).empty());
  auto stressed = segs;
  for (Segment& s : stressed)
    if (s.vowel) s.stress = Stress::Primary;
  const auto raises = browRaiseTimes(stressed, m.brows);
  ASSERT_EQ(raises.size(), 1u) << "two stressed vowels 0.5 s apart: one raise (minInterval)";
  EXPECT_NEAR(raises[0], 0.18 - m.brows.rise, 1e-9);

  // The layer's FAPs: blinks close the lids, the head moves, the lips are left alone.
  sfae::FapSequence seq = lipSync(stressed, 8.0, m, library());
  const sfae::FapSequence lipsOnly = seq;
  addNonVerbal(seq, stressed, m, {});
  const int lid = fapNumber("close_t_l_eyelid"), yaw = fapNumber("head_yaw"),
            brow = fapNumber("raise_l_i_eyebrow"), lip = fapNumber("raise_b_midlip");
  double maxLid = 0, maxYaw = 0, maxBrow = 0;
  for (std::size_t k = 0; k < seq.size(); ++k)
  {
    maxLid = std::max(maxLid, seq.frames[k][lid]);
    maxYaw = std::max(maxYaw, std::abs(seq.frames[k][yaw]));
    maxBrow = std::max(maxBrow, seq.frames[k][brow]);
    EXPECT_EQ(seq.frames[k][lip], lipsOnly.frames[k][lip]);
    EXPECT_TRUE(seq.frames[k].mask[lid - 1]) << "sent in every frame, zero at rest";
  }
  EXPECT_GT(maxLid, 0.9 * m.blinks.faps[lid - 1]);
  EXPECT_GT(maxYaw, 0.2 * m.head.amplitude[1]);
  EXPECT_LE(maxYaw, m.head.amplitude[1] + 1);
  EXPECT_GT(maxBrow, 0.9 * m.brows.faps[brow - 1]);
}

TEST(SpeakCli, WritesTheStreamAndTheWavOnOneTimeline)
{
  const fs::path dir = sfae::test::scratchDir("speak_cli");
  const std::string fap = (dir / "talk.fap").string(), wav = (dir / "talk.wav").string();
  const auto r =
      sfae::test::runSfae("speak " + sfae::test::shellQuote("Bob bought a map.") + " --out " +
                          sfae::test::shellQuote(fap) + " --wav " + sfae::test::shellQuote(wav));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto wavBytes = fs::file_size(wav);
  // 16-bit mono at 22050 Hz after a 44-byte header.
  const double wavSeconds = double(wavBytes - 44) / 2 / 22050;
  const auto info = sfae::test::runSfae("info --fap " + sfae::test::shellQuote(fap) + " --json");
  ASSERT_EQ(info.status, 0) << info.err;
  const auto at = info.out.find("\"frames\"");
  ASSERT_NE(at, std::string::npos) << info.out;
  const int frames = std::stoi(info.out.substr(info.out.find(':', at) + 1));
  EXPECT_NEAR(frames / 25.0, wavSeconds, 1 / 25.0);
}

TEST(SpeakCli, BadInputIsAClearErrorAndWritesNothing)
{
  const fs::path dir = sfae::test::scratchDir("speak_bad");
  const std::string fap = sfae::test::shellQuote((dir / "x.fap").string());
  const std::string wav = sfae::test::shellQuote((dir / "x.wav").string());
  struct Case
  {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"speak hello --voice no-such-voice --out " + fap + " --wav " + wav,
       "unknown voice 'no-such-voice'"},
      {"speak ' ' --out " + fap + " --wav " + wav, "the text is empty"},
      {"speak --text-file " + sfae::test::shellQuote((dir / "none.txt").string()) + " --out " + fap,
       "none.txt"},
      {"speak hello --out " + sfae::test::shellQuote((dir / "x.txt").string()), "writes a .fap"}};
  for (const Case& c : cases)
  {
    const auto r = sfae::test::runSfae(c.args);
    EXPECT_EQ(r.status, 1) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(fs::is_empty(dir)) << c.args << ": nothing written";
  }
}
} // namespace

namespace
{
TEST(SpeakCli, ItsPhonemeListConvertsToTheSameLips)
{
  // sfae speak --phonemes writes what sfae convert reads; both go through one coarticulation,
  // so the lips agree to the rounding of the list's millisecond times.
  const fs::path dir = sfae::test::scratchDir("speak_roundtrip");
  const auto q = [&](const char* name) { return sfae::test::shellQuote((dir / name).string()); };
  const auto a = sfae::test::runSfae("speak 'Papa paid for the movie.' --still --out " +
                                     q("speak.fap") + " --phonemes " + q("talk.txt"));
  ASSERT_EQ(a.status, 0) << a.err;
  const auto b =
      sfae::test::runSfae("convert " + q("talk.txt") + " --still --out " + q("convert.fap"));
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(b.err, "") << "no warnings: every phoneme of the list is known";
  const sfae::FapSequence x = sfae::readFapFile((dir / "speak.fap").string()).sequence;
  const sfae::FapSequence y = sfae::readFapFile((dir / "convert.fap").string()).sequence;
  ASSERT_NEAR(double(x.size()), double(y.size()), 1);
  double worst = 0;
  for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k)
    for (int n = 3; n <= sfae::kNumFaps; ++n)
      worst = std::max(worst, std::abs(x.frames[k][n] - y.frames[k][n]));
  EXPECT_LE(worst, 8) << "FAP units";
}
} // namespace
