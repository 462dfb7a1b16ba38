// The phoneme-to-viseme tables of data/phonemes.json: what each phoneme of a set looks like on
// the lips (an MPEG-4 viseme), whether it is a vowel, and which symbols are pauses.
#pragma once

#include "sfaeDiagnostics.h"
#include "sfaePhonemeTrack.h"

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace sfae::speech
{

struct PhonemeClass
{
  int viseme = 0; ///< MPEG-4 viseme code 0..14 (0: the neutral mouth of a pause)
  bool vowel = false;
  bool pause = false;
};

/// A symbol as the table reads it: one part for most, two or more for a diphthong or a cluster
/// the table has no entry for, each with its share of the phone's time.
struct PhonemePart
{
  PhonemeClass cls;
  double share = 1;
};

class PhonemeTable
{
public:
  /// Reads data/phonemes.json's format. Throws InputError with the file, line and key.
  static PhonemeTable load(const std::string& path);
  /// The table of the data folder.
  static const PhonemeTable& standard();

  /// The parts `symbol` of `set` reads as; empty when the table cannot read it.
  std::vector<PhonemePart> lookup(PhonemeSet set, const std::string& symbol) const;

private:
  struct SetTable
  {
    std::map<std::string, PhonemeClass> symbols;
    std::set<std::string> pauses;
    std::vector<std::string> strip;
    std::size_t longest = 1; ///< the longest symbol, in bytes
  };
  std::array<SetTable, 4> Sets;
  double DiphthongFirst = 0.6;
};

} // namespace sfae::speech
