// libFuzzer target: the readers of other tools' phoneme timings (filters/speech/
// sfaeTimingFiles.cpp), one target per format, picked by SFAE_FUZZ_EXTENSION (.pho, .json, .tsv,
// .phonemes). Malformed input must end in sfae::InputError; what a reader accepts must keep the
// PhonemeTrack's promises: the format's symbol set, at least one phone, phones in time order
// and not overlapping, times finite within a day, the duration at or after the last phone's end,
// source lines increasing (in the text formats); MBROLA's and the TSV's phones touching end to
// start; readTimingFile reading what the format's own reader reads; and a phoneme list written back
// reading back equal.
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeTimingFiles.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#ifndef SFAE_FUZZ_EXTENSION
#error "SFAE_FUZZ_EXTENSION (.pho, .json, .tsv or .phonemes) must be defined"
#endif

namespace
{
using sfae::speech::PhonemeSet;
using sfae::speech::PhonemeTrack;
using sfae::speech::TimingFormat;

constexpr double kDay = 24 * 3600.0;

PhonemeTrack readDirectly(const std::string& path, TimingFormat format)
{
  switch (format)
  {
  case TimingFormat::MbrolaPho:
    return sfae::speech::readMbrolaPho(path);
  case TimingFormat::RhubarbJson:
    return sfae::speech::readRhubarbJson(path);
  case TimingFormat::RhubarbTsv:
    return sfae::speech::readRhubarbTsv(path);
  case TimingFormat::PhonemeList:
    break;
  }
  return sfae::speech::readPhonemeList(path);
}

bool sameTrack(const PhonemeTrack& a, const PhonemeTrack& b)
{
  if (a.set != b.set || a.duration != b.duration || a.phones.size() != b.phones.size())
    return false;
  for (std::size_t i = 0; i < a.phones.size(); ++i)
  {
    const auto &p = a.phones[i], &q = b.phones[i];
    if (p.start != q.start || p.end != q.end || p.symbol != q.symbol || p.stress != q.stress)
      return false;
  }
  return true;
}

/// `track` as a phoneme list: every time with the digits that read back as the same double.
std::string asPhonemeList(const PhonemeTrack& track)
{
  std::string text;
  char number[64];
  for (const auto& p : track.phones)
  {
    std::snprintf(number, sizeof number, "%.17g %.17g ", p.start, p.end);
    text += number + p.symbol;
    switch (p.stress)
    {
    case sfae::speech::Stress::Unstressed:
      text += " 0";
      break;
    case sfae::speech::Stress::Primary:
      text += " 1";
      break;
    case sfae::speech::Stress::Secondary:
      text += " 2";
      break;
    case sfae::speech::Stress::Unknown:
      break;
    }
    text += "\n";
  }
  return text;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string path = sfae::fuzz::scratchFile(SFAE_FUZZ_EXTENSION);
  static const std::string again = sfae::fuzz::scratchFile(".again.phonemes");
  static const TimingFormat format = sfae::speech::timingFormatOf(path);
  sfae::fuzz::writeInput(path, data, size);
  PhonemeTrack track;
  std::vector<sfae::Warning> warnings;
  try
  {
    track = sfae::speech::readTimingFile(path, &warnings);
  }
  catch (const sfae::InputError& e)
  {
    sfae::fuzz::require(e.file() == path, "an error that does not name the file");
    return 0;
  }
  const PhonemeSet set = format == TimingFormat::MbrolaPho     ? PhonemeSet::Sampa
                         : format == TimingFormat::PhonemeList ? PhonemeSet::Ipa
                                                               : PhonemeSet::Rhubarb;
  sfae::fuzz::require(track.set == set, "the wrong phoneme set");
  sfae::fuzz::require(track.source == path, "the track does not name its file");
  sfae::fuzz::require(!track.phones.empty(), "accepted without phones");
  for (const sfae::Warning& w : warnings)
    sfae::fuzz::require(w.file == path && w.line >= 0, "a warning that does not name the file");
  double previousEnd = 0;
  int previousLine = 0;
  for (std::size_t i = 0; i < track.phones.size(); ++i)
  {
    const auto& p = track.phones[i];
    sfae::fuzz::require(std::isfinite(p.start) && std::isfinite(p.end), "a non-finite time");
    sfae::fuzz::require(p.start >= previousEnd && p.start <= p.end && p.end <= kDay,
                        "phones out of order, overlapping or beyond a day");
    // A JSON key may spell another value's key path ("mouthCues[1]"), which then keeps the
    // line: only the text formats' lines must increase.
    sfae::fuzz::require(p.line > (format == TimingFormat::RhubarbJson ? 0 : previousLine),
                        "source lines not increasing");
    sfae::fuzz::require(!p.symbol.empty(), "a phone without a symbol");
    if (i > 0 && (format == TimingFormat::MbrolaPho || format == TimingFormat::RhubarbTsv))
      sfae::fuzz::require(p.start == previousEnd, "phones that do not follow one another");
    if (set == PhonemeSet::Rhubarb)
      sfae::fuzz::require(p.symbol.size() == 1 &&
                              ((p.symbol[0] >= 'A' && p.symbol[0] <= 'H') || p.symbol[0] == 'X'),
                          "a Rhubarb cue that is no mouth shape");
    previousEnd = p.end;
    previousLine = p.line;
  }
  if (format == TimingFormat::MbrolaPho)
    sfae::fuzz::require(track.phones.front().start == 0, "MBROLA phones not starting at 0");
  sfae::fuzz::require(std::isfinite(track.duration) && track.duration >= previousEnd &&
                          track.duration <= kDay,
                      "a duration before the last phone's end or beyond a day");
  sfae::fuzz::require(sameTrack(track, readDirectly(path, format)),
                      "readTimingFile and the format's reader read different tracks");
  if (format == TimingFormat::PhonemeList)
  {
    const std::string text = asPhonemeList(track);
    sfae::fuzz::writeInput(again, reinterpret_cast<const uint8_t*>(text.data()), text.size());
    sfae::fuzz::require(sameTrack(track, sfae::speech::readPhonemeList(again)),
                        "a phoneme list written back reads back another track");
  }
  return 0;
}
