#include "sfaePhonemeTable.h"

#include "sfaeDataPath.h"
#include "sfaeJsonDocument.h"
#include "sfaeMpeg4Tables.h"

namespace sfae::speech
{
namespace
{
int visemeCode(const JsonValue& v)
{
  if (const auto code = visemeByName(v.string())) return *code;
  v.fail("an MPEG-4 viseme name (PP, FF, TH, DD, kk, CH, SS, nn, RR, aa, E, ih, oh, ou)");
}

std::string removeAll(std::string text, const std::vector<std::string>& marks)
{
  for (const std::string& m : marks)
    for (std::size_t at = text.find(m); !m.empty() && at != std::string::npos;
         at = text.find(m, at))
      text.erase(at, m.size());
  return text;
}
} // namespace

PhonemeTable PhonemeTable::load(const std::string& path)
{
  const auto doc = JsonDocument::load(path, "a phoneme table (data/phonemes.json)");
  const JsonValue root = doc->root();
  root.allowOnly({"diphthongFirst", "sets"});
  PhonemeTable table;
  table.DiphthongFirst = root["diphthongFirst"].number(0.05, 0.95);
  const JsonValue sets = root["sets"];
  sets.allowOnly({"ipa", "sampa", "rhubarb", "viseme"});
  for (PhonemeSet set :
       {PhonemeSet::Ipa, PhonemeSet::Sampa, PhonemeSet::Rhubarb, PhonemeSet::Viseme})
  {
    const JsonValue s = sets[phonemeSetName(set)];
    s.allowOnly({"strip", "pauses", "consonants", "vowels"});
    SetTable& t = table.Sets[std::size_t(set)];
    for (const JsonValue& m : s["strip"].elements())
      t.strip.push_back(m.string());
    for (const JsonValue& p : s["pauses"].elements())
      t.pauses.insert(p.string());
    for (const char* kind : {"consonants", "vowels"})
      for (const JsonValue& entry : s[kind].members())
      {
        PhonemeClass c;
        c.viseme = visemeCode(entry);
        c.vowel = std::string(kind) == "vowels";
        if (entry.key().empty() || !t.symbols.emplace(entry.key(), c).second)
          entry.error("a phoneme must be a non-empty symbol listed once per set");
        t.longest = std::max(t.longest, entry.key().size());
      }
  }
  return table;
}

const PhonemeTable& PhonemeTable::standard()
{
  static const PhonemeTable table = load(dataFile("phonemes.json"));
  return table;
}

std::vector<PhonemePart> PhonemeTable::lookup(PhonemeSet set, const std::string& symbol) const
{
  const SetTable& t = Sets[std::size_t(set)];
  PhonemeClass pause;
  pause.pause = true;
  if (t.pauses.count(symbol)) return {{pause, 1}};
  if (const auto it = t.symbols.find(symbol); it != t.symbols.end()) return {{it->second, 1}};
  const std::string bare = removeAll(symbol, t.strip);
  if (bare.empty()) return {{pause, 1}}; // only marks: a boundary, not a sound
  if (t.pauses.count(bare)) return {{pause, 1}};
  // Longest known symbols one after the other: a diphthong, a nasal vowel, an affricate the
  // table has no entry for.
  std::vector<PhonemeClass> parts;
  for (std::size_t at = 0; at < bare.size();)
  {
    std::size_t len = std::min(t.longest, bare.size() - at);
    for (; len > 0; --len)
      if (const auto it = t.symbols.find(bare.substr(at, len)); it != t.symbols.end())
      {
        parts.push_back(it->second);
        break;
      }
    if (len == 0) return {};
    at += len;
  }
  std::vector<PhonemePart> out;
  for (std::size_t k = 0; k < parts.size(); ++k)
  {
    double share = 1.0 / double(parts.size());
    if (parts.size() == 2) share = k == 0 ? DiphthongFirst : 1 - DiphthongFirst;
    out.push_back({parts[k], share});
  }
  return out;
}

} // namespace sfae::speech
