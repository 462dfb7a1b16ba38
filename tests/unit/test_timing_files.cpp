// Phoneme timings written by other tools (sfaeTimingFiles.h): an MBROLA .pho file, Rhubarb Lip
// Sync's JSON and TSV of the same cues and a plain phoneme list, written here from the formats'
// published descriptions (tests/data/speech), read back with their exact times, symbols and
// symbol sets; what editors and other systems do to text (CR LF, a byte-order mark) tolerated;
// every malformed file refused with its file, line and the column of what is wrong.
#include "sfaeDiagnostics.h"
#include "sfaePhonemeTrack.h"
#include "sfaeTimingFiles.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using sfae::speech::Phone;
using sfae::speech::PhonemeSet;
using sfae::speech::PhonemeTrack;
using sfae::speech::Stress;
using sfae::speech::TimingFormat;

std::string fixture(const std::string& name)
{
  return (fs::path(SFAE_TEST_DATA) / "speech" / name).string();
}

/// A file of this test process named `name` holding `text` (bytes as they are).
std::string scratch(const std::string& name, const std::string& text)
{
  const fs::path dir = fs::temp_directory_path() / ("sfae-timing-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

struct Expected
{
  double start, end;
  std::string symbol;
  int line;
  Stress stress = Stress::Unknown;
};

void expectPhones(const PhonemeTrack& track, const std::vector<Expected>& expected)
{
  ASSERT_EQ(track.phones.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    const Phone& p = track.phones[i];
    SCOPED_TRACE("phone " + std::to_string(i) + " '" + expected[i].symbol + "'");
    EXPECT_DOUBLE_EQ(p.start, expected[i].start);
    EXPECT_DOUBLE_EQ(p.end, expected[i].end);
    EXPECT_EQ(p.symbol, expected[i].symbol);
    EXPECT_EQ(p.line, expected[i].line);
    EXPECT_EQ(p.stress, expected[i].stress);
    EXPECT_FALSE(p.wordStart) << "none of these formats marks words";
  }
}

const std::vector<Expected> kHelloPho = {{0.00, 0.05, "_", 3},  {0.05, 0.11, "h", 4},
                                         {0.11, 0.18, "@", 5},  {0.18, 0.26, "l", 6},
                                         {0.26, 0.44, "@U", 8}, {0.44, 0.48, "_", 9}};
const std::vector<Expected> kHelloCues = {
    {0.00, 0.05, "X", 7},  {0.05, 0.11, "B", 8},  {0.11, 0.18, "C", 9}, {0.18, 0.26, "H", 10},
    {0.26, 0.35, "E", 11}, {0.35, 0.44, "F", 12}, {0.44, 0.50, "X", 13}};

/// The InputError reading `text` as a file named `name` (by its extension) gives, with the
/// scratch file's name replaced by `name`; "" when it reads.
struct Failure
{
  std::string file;
  int line = -1;
  std::string message;
};

Failure failureOf(const std::string& name, const std::string& text)
{
  const std::string path = scratch(name, text);
  try
  {
    sfae::speech::readTimingFile(path);
  }
  catch (const sfae::InputError& e)
  {
    return {e.file() == path ? name : e.file(), e.line(), e.message()};
  }
  return {};
}

std::vector<sfae::Warning> warningsOf(const std::string& name, const std::string& text)
{
  std::vector<sfae::Warning> warnings;
  sfae::speech::readTimingFile(scratch(name, text), &warnings);
  return warnings;
}

} // namespace

TEST(TimingFiles, PhonemeSetsHaveTheNamesOfTheirTables)
{
  EXPECT_STREQ(sfae::speech::phonemeSetName(PhonemeSet::Ipa), "ipa");
  EXPECT_STREQ(sfae::speech::phonemeSetName(PhonemeSet::Sampa), "sampa");
  EXPECT_STREQ(sfae::speech::phonemeSetName(PhonemeSet::Rhubarb), "rhubarb");
  EXPECT_STREQ(sfae::speech::phonemeSetName(PhonemeSet::Viseme), "viseme");
}

TEST(TimingFiles, TheFormatIsTheExtensions)
{
  EXPECT_EQ(sfae::speech::timingFormatOf("a/hello.pho"), TimingFormat::MbrolaPho);
  EXPECT_EQ(sfae::speech::timingFormatOf("HELLO.PHO"), TimingFormat::MbrolaPho);
  EXPECT_EQ(sfae::speech::timingFormatOf("hello.json"), TimingFormat::RhubarbJson);
  EXPECT_EQ(sfae::speech::timingFormatOf("hello.tsv"), TimingFormat::RhubarbTsv);
  EXPECT_EQ(sfae::speech::timingFormatOf("hello.txt"), TimingFormat::PhonemeList);
  EXPECT_EQ(sfae::speech::timingFormatOf("hello.Phonemes"), TimingFormat::PhonemeList);
  for (const char* yes : {"x.pho", "x.json", "x.tsv", "x.txt", "x.phonemes"})
    EXPECT_TRUE(sfae::speech::isTimingFile(yes)) << yes;
  for (const char* no : {"x.fap", "x.csv", "x.wav", "x", "pho", "x.pho.bak"})
    EXPECT_FALSE(sfae::speech::isTimingFile(no)) << no;
  try
  {
    sfae::speech::timingFormatOf("speech.wav");
    ADD_FAILURE() << "a .wav file has no timing format";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_STREQ(e.what(), "speech.wav: unknown timing-file format '.wav' (expected .pho, .json, "
                           ".tsv, .txt or .phonemes)");
  }
  EXPECT_EQ(failureOf("speech", "a 100\n").message,
            "no extension (expected .pho, .json, .tsv, .txt or .phonemes)");
}

TEST(TimingFiles, MbrolaPhoPhonesFollowOneAnotherFromZero)
{
  const std::string path = fixture("hello.pho");
  const PhonemeTrack track = sfae::speech::readMbrolaPho(path);
  EXPECT_EQ(track.set, PhonemeSet::Sampa);
  EXPECT_EQ(track.source, path);
  expectPhones(track, kHelloPho);
  EXPECT_DOUBLE_EQ(track.duration, 0.48);
  // Each phone starts exactly where the one before ends: no gap, no overlap from rounding.
  for (std::size_t i = 1; i < track.phones.size(); ++i)
    EXPECT_EQ(track.phones[i].start, track.phones[i - 1].end);
}

TEST(TimingFiles, RhubarbJsonCuesAndTheSoundsDuration)
{
  const std::string path = fixture("hello_rhubarb.json");
  const PhonemeTrack track = sfae::speech::readRhubarbJson(path);
  EXPECT_EQ(track.set, PhonemeSet::Rhubarb);
  EXPECT_EQ(track.source, path);
  expectPhones(track, kHelloCues);
  EXPECT_DOUBLE_EQ(track.duration, 0.50);
  // The sound may last beyond the last cue; without metadata the track ends with the cues.
  const std::string cues = R"("mouthCues": [{"start": 0, "end": 0.2, "value": "A"}])";
  EXPECT_DOUBLE_EQ(sfae::speech::readTimingFile(
                       scratch("long.json", R"({"metadata": {"duration": 1.5}, )" + cues + "}"))
                       .duration,
                   1.5);
  EXPECT_DOUBLE_EQ(sfae::speech::readTimingFile(scratch("bare.json", "{" + cues + "}")).duration,
                   0.2);
}

TEST(TimingFiles, RhubarbTsvCuesLastUntilTheNextAndTheLastClosesTheTrack)
{
  const std::string path = fixture("hello_rhubarb.tsv");
  const PhonemeTrack track = sfae::speech::readRhubarbTsv(path);
  EXPECT_EQ(track.set, PhonemeSet::Rhubarb);
  // The same cues as the JSON file, but the TSV's last X closes the track: it lasts no time and
  // the track ends where it starts.
  std::vector<Expected> expected = kHelloCues;
  for (std::size_t i = 0; i < expected.size(); ++i)
    expected[i].line = static_cast<int>(i) + 1;
  expected.back().end = expected.back().start;
  expectPhones(track, expected);
  EXPECT_DOUBLE_EQ(track.duration, 0.44);
  // Spaces serve as well as a tab.
  const PhonemeTrack spaced =
      sfae::speech::readRhubarbTsv(scratch("spaced.tsv", "0.00  X\n 0.25 A \n0.40 X\n"));
  expectPhones(spaced, {{0, 0.25, "X", 1}, {0.25, 0.40, "A", 2}, {0.40, 0.40, "X", 3}});
}

TEST(TimingFiles, PhonemeListsKeepGapsAsPausesAndReadStress)
{
  const std::string path = fixture("hello.phonemes");
  const PhonemeTrack track = sfae::speech::readPhonemeList(path);
  EXPECT_EQ(track.set, PhonemeSet::Ipa);
  expectPhones(track, {{0.05, 0.11, "h", 4},
                       {0.11, 0.18, "\xC9\x99", 5, Stress::Unstressed}, // ə
                       {0.18, 0.26, "l", 6},
                       {0.26, 0.44, "o\xCA\x8A", 7, Stress::Primary}}); // oʊ
  EXPECT_DOUBLE_EQ(track.duration, 0.44);
  const PhonemeTrack txt = sfae::speech::readTimingFile(scratch("s.txt", "0 0.1 a 2\n"));
  expectPhones(txt, {{0, 0.1, "a", 1, Stress::Secondary}});
}

TEST(TimingFiles, ReadTimingFileDispatchesToTheFormatsReader)
{
  for (const char* name :
       {"hello.pho", "hello_rhubarb.json", "hello_rhubarb.tsv", "hello.phonemes"})
  {
    SCOPED_TRACE(name);
    const std::string path = fixture(name);
    std::vector<sfae::Warning> warnings;
    const PhonemeTrack track = sfae::speech::readTimingFile(path, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front().text();
    PhonemeTrack direct;
    switch (sfae::speech::timingFormatOf(path))
    {
    case TimingFormat::MbrolaPho:
      direct = sfae::speech::readMbrolaPho(path);
      break;
    case TimingFormat::RhubarbJson:
      direct = sfae::speech::readRhubarbJson(path);
      break;
    case TimingFormat::RhubarbTsv:
      direct = sfae::speech::readRhubarbTsv(path);
      break;
    case TimingFormat::PhonemeList:
      direct = sfae::speech::readPhonemeList(path);
      break;
    }
    EXPECT_EQ(track.set, direct.set);
    EXPECT_EQ(track.duration, direct.duration);
    ASSERT_EQ(track.phones.size(), direct.phones.size());
    for (std::size_t i = 0; i < track.phones.size(); ++i)
    {
      EXPECT_EQ(track.phones[i].start, direct.phones[i].start);
      EXPECT_EQ(track.phones[i].end, direct.phones[i].end);
      EXPECT_EQ(track.phones[i].symbol, direct.phones[i].symbol);
    }
  }
}

TEST(TimingFiles, WindowsLineEndsAndAByteOrderMarkReadAsTheSameFile)
{
  const std::string bom = "\xEF\xBB\xBF";
  const auto windows = [&](const std::string& name)
  {
    std::ifstream in(fixture(name), std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string out = bom;
    for (char c : text)
      out += c == '\n' ? std::string("\r\n") : std::string(1, c);
    return out;
  };
  expectPhones(sfae::speech::readTimingFile(scratch("crlf.pho", windows("hello.pho"))), kHelloPho);
  expectPhones(sfae::speech::readTimingFile(scratch("crlf.json", windows("hello_rhubarb.json"))),
               kHelloCues);
  const PhonemeTrack tsv =
      sfae::speech::readTimingFile(scratch("crlf.tsv", windows("hello_rhubarb.tsv")));
  ASSERT_EQ(tsv.phones.size(), kHelloCues.size());
  EXPECT_EQ(tsv.phones.front().symbol, "X");
  EXPECT_DOUBLE_EQ(tsv.duration, 0.44);
  const PhonemeTrack list =
      sfae::speech::readTimingFile(scratch("crlf.phonemes", windows("hello.phonemes")));
  ASSERT_EQ(list.phones.size(), 4u);
  EXPECT_EQ(list.phones[3].symbol, "o\xCA\x8A");
  // A comment in another encoding (Latin-1 'é') is a comment: only symbols must be UTF-8.
  expectPhones(sfae::speech::readTimingFile(scratch("latin1.pho", "; d\xE9"
                                                                  "but\na 100\n")),
               {{0, 0.1, "a", 2}});
}

TEST(TimingFiles, OdditiesThatDoNotStopTheReaderAreWarnedOfOnce)
{
  auto w = warningsOf("empty.json", R"({"mouthCues": [
  {"start": 0, "end": 0.1, "value": "A"},
  {"start": 0.1, "end": 0.1, "value": "B"},
  {"start": 0.2, "end": 0.2, "value": "C"}]})");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].line, 3);
  EXPECT_EQ(w[0].message,
            "2 cue(s) of no length (start = end), the first 'B' at 0.1 s: kept, lasting no time");

  w = warningsOf("extra.json", R"({"metadata": {"soundFile": "a.wav", "duration": 0.2,
  "version": 2}, "mouthCues": [
  {"start": 0, "end": 0.1, "value": "A", "confidence": 0.9},
  {"start": 0.1, "end": 0.2, "value": "B", "confidence": 0.8}]})");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].line, 2);
  EXPECT_EQ(w[0].message, "key 'metadata.version': not a key Rhubarb Lip Sync writes; ignored (as "
                          "are 2 more unknown key(s))");

  w = warningsOf("short.json", R"({"metadata": {"duration": 0.1},
  "mouthCues": [{"start": 0, "end": 0.3, "value": "A"}]})");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].line, 1);
  EXPECT_EQ(w[0].message, "key 'metadata.duration': the sound lasts 0.1 s, less than the cues "
                          "(the last, line 2, ends at 0.3 s): the track lasts until the cues end");
  EXPECT_DOUBLE_EQ(
      sfae::speech::readTimingFile(scratch("short.json", R"({"metadata": {"duration": 0.1},
  "mouthCues": [{"start": 0, "end": 0.3, "value": "A"}]})"))
          .duration,
      0.3);

  w = warningsOf("open.tsv", "0\tX\n0.1\tA\n0.1\tB\n0.3\tD\n");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].line, 2);
  EXPECT_EQ(w[0].message,
            "1 cue(s) of no length (start = end), the first 'A' at 0.1 s: kept, lasting no time");
  EXPECT_EQ(w[1].line, 4);
  EXPECT_EQ(w[1].message, "the last cue is 'D', not X (rest): it closes the track at 0.3 s and "
                          "lasts no time, as Rhubarb's closing X does");

  w = warningsOf("touch.phonemes", "0 0.1 a\n0.1 0.1 b\n0.1 0.3 c\n");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].line, 2);
  EXPECT_NE(w[0].text().find("touch.phonemes:2: warning: 1 phone(s) of no length (start = end), "
                             "the first 'b' at 0.1 s"),
            std::string::npos)
      << w[0].text();
}

namespace
{
struct BadCase
{
  std::string name; ///< the file name: its extension picks the reader
  std::string text;
  int line;
  std::string message;
};

const std::vector<BadCase>& badCases()
{
  static const std::vector<BadCase> cases = {
      // MBROLA .pho
      {"word.pho", "a\n", 1,
       "column 2: expected a duration in milliseconds (a positive number), found nothing after "
       "the phoneme 'a'"},
      {"word.pho", "; a word\n_ 50\na x\n", 3,
       "column 2: expected a duration in milliseconds (a positive number), found 'x'"},
      {"word.pho", "_ 50\na 0\n", 2,
       "column 2: expected a duration in milliseconds (a positive number), found '0'"},
      {"word.pho", "a -5\n", 1,
       "column 2: expected a duration in milliseconds (a positive number), found '-5'"},
      {"word.pho", "a 100ms\n", 1,
       "column 2: expected a duration in milliseconds (a positive number), found '100ms'"},
      {"word.pho", "a 0x10\n", 1,
       "column 2: expected a duration in milliseconds (a positive number), found '0x10'"},
      {"word.pho", "a 100 50 120 80\n", 1,
       "column 5: a pitch position without its pitch: after the duration come pairs POSITION "
       "PITCH (percent of the phone's duration, Hz), found 3 number(s)"},
      {"word.pho", "a 100 120 100\n", 1,
       "column 3: expected a position in percent of the phone's duration (0..100), found '120'"},
      {"word.pho", "a 100 50 0\n", 1,
       "column 4: expected a pitch in Hz (a positive number up to 20000), found '0'"},
      {"word.pho", "a 100 50 nan\n", 1,
       "column 4: expected a pitch in Hz (a positive number up to 20000), found 'nan'"},
      {"word.pho", "a 86400000\nb 1\n", 2,
       "column 2: with this phone's '1' ms the phones last more than 24 hours: is this a duration "
       "in milliseconds?"},
      {"word.pho", "; only comments\n\n#\n", 0,
       "no phones: expected lines 'SYMBOL DURATION [POSITION PITCH]...' (durations in "
       "milliseconds), found none"},
      {"word.pho", std::string("a 100\nb\0 100\n", 12), 2,
       "binary data (byte '\\x00') where text was expected (a MBROLA .pho file)"},
      {"word.pho", "a\xFF 100\n", 1,
       "column 1: the phoneme 'a\\xff' is not UTF-8 text (a file in another encoding?)"},
      {"word.pho", "a 100\rb 100\r", 1,
       "a carriage return (byte '\\x0d') inside the line: expected lines ending in LF or CR LF"},
      // Rhubarb TSV
      {"cues.tsv", "0.00\tX\n0.05\n", 2,
       "expected two columns, START (seconds) and SHAPE, found 1"},
      {"cues.tsv", "0.00\tX\tA\n", 1, "expected two columns, START (seconds) and SHAPE, found 3"},
      {"cues.tsv", "zero\tX\n", 1,
       "column 1: expected a start time in seconds (0..86400), found 'zero'"},
      {"cues.tsv", "-0.5\tX\n", 1,
       "column 1: expected a start time in seconds (0..86400), found '-0.5'"},
      {"cues.tsv", "1e6\tX\n", 1,
       "column 1: expected a start time in seconds (0..86400), found '1e6'"},
      {"cues.tsv", "0\tX\n0.5\tA\n0.4\tX\n", 3,
       "column 1: the cue starts at 0.4 s, before the cue of line 2 (at 0.5 s): the times must "
       "not decrease"},
      {"cues.tsv", "0\ta\n", 1,
       "column 2: expected a Rhubarb mouth shape (A, B, C, D, E, F, G, H or X), found 'a'"},
      {"cues.tsv", "\n\n", 0,
       "no phones: expected lines 'START<TAB>SHAPE' (times in seconds), found none"},
      // Rhubarb JSON
      {"cues.json", "", 0, "empty file: expected a JSON object"},
      {"cues.json", "[]", 1,
       "key '(top level)': expected an object with the key 'mouthCues', got []"},
      {"cues.json", "{\n  \"metadata\": {\"duration\": 1}\n}", 1, "key 'mouthCues': missing"},
      {"cues.json", "{\"mouthCues\": {}}", 1, "key 'mouthCues': expected an array, got {}"},
      {"cues.json", "{\n\"mouthCues\": []}", 2,
       "key 'mouthCues': no cues: expected at least one {\"start\": s, \"end\": s, \"value\": "
       "shape}"},
      {"cues.json", "{\"mouthCues\": [\n{\"start\": 0, \"value\": \"A\"}]}", 2,
       "key 'mouthCues[0].end': missing"},
      {"cues.json", "{\"mouthCues\": [\n{\"start\": \"0\", \"end\": 1, \"value\": \"A\"}]}", 2,
       "key 'mouthCues[0].start': expected a time in seconds (0..86400), got \"0\""},
      {"cues.json", "{\"mouthCues\": [\n{\"start\": 0, \"end\": 1e300, \"value\": \"A\"}]}", 2,
       "key 'mouthCues[0].end': expected a time in seconds (0..86400), got 1e+300"},
      {"cues.json", "{\"mouthCues\": [\n{\"start\": 0.2, \"end\": 0.1, \"value\": \"A\"}]}", 2,
       "key 'mouthCues[0].end': the cue ends at 0.1 s, before it starts (0.2 s)"},
      {"cues.json",
       "{\"mouthCues\": [\n{\"start\": 0, \"end\": 0.2, \"value\": \"A\"},\n"
       "{\"start\": 0.1, \"end\": 0.3, \"value\": \"B\"}]}",
       3,
       "key 'mouthCues[1].start': the cue starts at 0.1 s, before the cue of line 2 ends (0.2 "
       "s): cues must be in time order and must not overlap"},
      {"cues.json", "{\"mouthCues\": [\n{\"start\": 0, \"end\": 0.2, \"value\": \"a\"}]}", 2,
       "key 'mouthCues[0].value': expected one of \"A\", \"B\", \"C\", \"D\", \"E\", \"F\", "
       "\"G\", \"H\", \"X\", got \"a\""},
      {"cues.json", "{\"metadata\": \"hello.wav\", \"mouthCues\": []}", 1,
       "key 'metadata': expected an object {\"soundFile\", \"duration\"}, got \"hello.wav\""},
      {"cues.json",
       "{\"metadata\": {\n\"duration\": -1},\n\"mouthCues\": [{\"start\": 0, \"end\": 1, "
       "\"value\": \"X\"}]}",
       2, "key 'metadata.duration': expected a time in seconds (0..86400), got -1"},
      {"cues.json", "{\"mouthCues\": [\n{\"start\": 0,", 2, "invalid JSON"},
      // Phoneme lists
      {"list.phonemes", "0 0.1\n", 1,
       "expected START END PHONEME [STRESS] (times in seconds), found 2 column(s)"},
      {"list.phonemes", "0 0.1 a 1 x\n", 1,
       "expected START END PHONEME [STRESS] (times in seconds), found 5 column(s)"},
      {"list.phonemes", "# a comment\nstart 0.1 a\n", 2,
       "column 1: expected a start time in seconds (0..86400), found 'start'"},
      {"list.phonemes", "0 inf a\n", 1,
       "column 2: expected an end time in seconds (0..86400), found 'inf'"},
      {"list.phonemes", "0 90000 a\n", 1,
       "column 2: expected an end time in seconds (0..86400), found '90000'"},
      {"list.phonemes", "0.2 0.1 a\n", 1,
       "column 2: the phone ends at 0.1 s, before it starts (0.2 s)"},
      {"list.phonemes", "0 0.2 a\n0.1 0.3 b\n", 2,
       "column 1: the phone starts at 0.1 s, before the phone of line 1 ends (0.2 s): phones "
       "must be in time order and must not overlap"},
      {"list.phonemes", "0.5 0.6 a\n0.1 0.2 b\n", 2,
       "column 1: the phone starts at 0.1 s, before the phone of line 1 ends (0.6 s): phones "
       "must be in time order and must not overlap"},
      {"list.phonemes", "0 0.1 a 3\n", 1,
       "column 4: expected a stress: 0 (unstressed), 1 (primary) or 2 (secondary), found '3'"},
      {"list.txt", "0 0.1 \xC3\n", 1,
       "column 3: the phoneme '\\xc3' is not UTF-8 text (a file in another encoding?)"},
      {"list.txt", "# nothing but this\n", 0,
       "no phones: expected lines 'START END PHONEME' (times in seconds), found none"},
  };
  return cases;
}
} // namespace

TEST(TimingFiles, MalformedFilesNameTheirFileLineAndColumn)
{
  for (const BadCase& c : badCases())
  {
    SCOPED_TRACE(c.name + ": " + c.text);
    const Failure f = failureOf(c.name, c.text);
    EXPECT_EQ(f.file, c.name);
    EXPECT_EQ(f.line, c.line);
    EXPECT_NE(f.message.find(c.message), std::string::npos) << f.message;
  }
}

TEST(TimingFiles, AMissingFileSaysWhatWasExpected)
{
  for (const auto& [name, expected] : std::vector<std::pair<std::string, std::string>>{
           {"none.pho", "a MBROLA .pho file"},
           {"none.json", "a Rhubarb Lip Sync JSON file"},
           {"none.tsv", "a Rhubarb Lip Sync TSV file"},
           {"none.phonemes", "a phoneme list"}})
  {
    try
    {
      sfae::speech::readTimingFile(name);
      ADD_FAILURE() << name << " does not exist";
    }
    catch (const sfae::InputError& e)
    {
      EXPECT_EQ(e.message(), "no such file (expected " + expected + ")");
    }
  }
}
