// Phoneme timings written by other tools, read as PhonemeTracks:
//  - MBROLA .pho: one phone per line, "SYMBOL DURATION_MS [POS% PITCH_HZ]...", ';' comments,
//    SAMPA symbols, '_' silence; the phones follow one another from time 0;
//  - Rhubarb Lip Sync JSON ({"metadata": {...}, "mouthCues": [{"start", "end", "value"}]}) and
//    TSV ("START<TAB>SHAPE" per line, each cue lasting until the next; the last one, X, closes);
//    shapes A-H and X;
//  - a plain phoneme list: "START END PHONEME" per line (seconds, IPA), '#' comments.
// Every error names the file, the line (and column where there is one) and what was expected.
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeDiagnostics.h"
#include "sfaePhonemeTrack.h"

#include <string>
#include <vector>

namespace sfae::speech
{

enum class TimingFormat
{
  MbrolaPho,
  RhubarbJson,
  RhubarbTsv,
  PhonemeList
};

/// The format of a timing file by its extension (.pho, .json, .tsv, .txt / .phonemes), or throws
/// InputError when the extension is none of these.
SFAEFILTERS_EXPORT TimingFormat timingFormatOf(const std::string& path);

/// Whether `path` has one of the timing extensions (for sfae convert's dispatch).
SFAEFILTERS_EXPORT bool isTimingFile(const std::string& path);

SFAEFILTERS_EXPORT PhonemeTrack readMbrolaPho(const std::string& path);
SFAEFILTERS_EXPORT PhonemeTrack readRhubarbJson(const std::string& path);
SFAEFILTERS_EXPORT PhonemeTrack readRhubarbTsv(const std::string& path);
SFAEFILTERS_EXPORT PhonemeTrack readPhonemeList(const std::string& path);
/// Writes `track` as a plain phoneme list (atomically), the times to the millisecond: pauses as
/// "_", phones shorter than a millisecond left out, the stress column only where it is known.
SFAEFILTERS_EXPORT void writePhonemeList(const std::string& path, const PhonemeTrack& track);

/// Dispatches on timingFormatOf(path).
SFAEFILTERS_EXPORT PhonemeTrack readTimingFile(const std::string& path,
                                               std::vector<Warning>* warnings = nullptr);

} // namespace sfae::speech
