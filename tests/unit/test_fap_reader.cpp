// The .fap reader on every dialect fixture of tests/data, the decoding policies and fill-ins,
// the malformed fixtures (each error's line and wording) and the FapSequence look-ups.
#include "sfaeFapFile.h"
#include "test_fap_bad_cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

using namespace sfae;

namespace
{
std::string data(const std::string& name)
{
  return std::string(SFAE_TEST_DATA) + "/" + name;
}

FapReadResult read(const std::string& name, FapReadOptions opt = {})
{
  return readFapFile(data(name), opt);
}

bool anyWarningContains(const FapReadResult& r, const std::string& text, int line = -1)
{
  for (const Warning& w : r.warnings)
    if (w.message.find(text) != std::string::npos && (line < 0 || w.line == line)) return true;
  return false;
}
} // namespace

TEST(FapReader, Version20FramesFromOne)
{
  const FapReadResult r = read("v20_frames_from1.fap");
  const FapSequence& s = r.sequence;
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(s.version, "2.0");
  EXPECT_EQ(s.name, "eyes.fap");
  EXPECT_EQ(s.fps, 2.0);
  EXPECT_EQ(s.declaredFrames, 4);
  ASSERT_EQ(s.size(), 4u);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(s.frames[i].frameNumber, i + 1);
  EXPECT_EQ(s.value(2, 19), 1080.0);
  EXPECT_EQ(s.value(2, 25), -100.0);
  EXPECT_EQ(s.value(3, 23), -200.0);
  // Frame 1 is the time origin: 4 frames at 2 fps last 2 s.
  EXPECT_DOUBLE_EQ(s.duration(), 2.0);
  EXPECT_DOUBLE_EQ(s.timeOf(0), 0.0);
  EXPECT_DOUBLE_EQ(s.timeOf(3), 1.5);
  EXPECT_FALSE(s.frames[0].mask[2]); // open_jaw not sent
  EXPECT_TRUE(s.frames[0].mask[18]); // FAP 19 sent
}

TEST(FapReader, WindowsPathNameCrlfTrailingSpaces)
{
  const FapReadResult r = read("v21_windows_path_crlf.fap");
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.sequence.name, "C:\\Users\\someone\\Work\\FACE\\exml2fap\\files\\TempFile");
  EXPECT_EQ(r.sequence.fps, 25.0);
  ASSERT_EQ(r.sequence.size(), 3u);
  EXPECT_EQ(r.sequence.value(2, 3), 315.0);
  EXPECT_EQ(r.sequence.value(2, 49), 56298.0);
  EXPECT_EQ(r.sequence.value(1, 50), -3622.0);
}

TEST(FapReader, NameWithSpaces)
{
  const FapReadResult r = read("name_with_spaces.fap");
  EXPECT_EQ(r.sequence.name, "AU Interpolation_1111.fap");
  EXPECT_EQ(r.sequence.fps, 25.0);
  EXPECT_EQ(r.sequence.declaredFrames, 2);
  ASSERT_EQ(r.sequence.size(), 2u);
  EXPECT_EQ(r.sequence.value(1, 32), 60.0);
}

TEST(FapReader, TabsCommentsAndBlankLinesAnywhere)
{
  const FapReadResult r = read("tabs_comments_blank.fap");
  EXPECT_TRUE(r.warnings.empty());
  const FapSequence& s = r.sequence;
  EXPECT_EQ(s.name, "tabs.fap");
  EXPECT_EQ(s.fps, 10.0);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.value(0, 54), 30.0);
  EXPECT_EQ(s.value(1, 3), 11.0);
  EXPECT_EQ(s.value(2, 3), 12.0);
  EXPECT_FALSE(s.frames[2].mask[52]);
  EXPECT_EQ(s.value(2, 53), 0.0); // not sent in frame 2: zero by default
}

TEST(FapReader, DecimalAndSignedValues)
{
  const FapSequence s = read("decimal_values.fap").sequence;
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.value(0, 3), 12.5);
  EXPECT_EQ(s.value(0, 12), -3.25);
  EXPECT_EQ(s.value(0, 13), 100.0);
  EXPECT_EQ(s.value(0, 48), 7.0);
  EXPECT_EQ(s.value(1, 3), 0.001);
  EXPECT_EQ(s.value(1, 12), 0.0);
  EXPECT_EQ(s.value(1, 13), 15.0);
  EXPECT_EQ(s.value(1, 48), -1234.5678);
}

TEST(FapReader, FrameCountMismatchWarnsAndUsesTheBody)
{
  const FapReadResult r = read("count_mismatch.fap");
  EXPECT_EQ(r.sequence.declaredFrames, 10);
  EXPECT_EQ(r.sequence.size(), 3u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].line, 1);
  EXPECT_EQ(r.warnings[0].file, data("count_mismatch.fap"));
  EXPECT_NE(r.warnings[0].message.find("header declares 10 frame(s), the file holds 3"),
            std::string::npos);
}

TEST(FapReader, HugeDeclaredCountIsNotAllocated)
{
  const FapReadResult r = read("huge_declared_count.fap");
  EXPECT_EQ(r.sequence.declaredFrames, 2000000000);
  EXPECT_EQ(r.sequence.size(), 2u);
  EXPECT_LT(r.sequence.frames.capacity(), 1000u);
  EXPECT_TRUE(anyWarningContains(r, "declares 2000000000", 1));
}

TEST(FapReader, HeaderOnly)
{
  const FapReadResult r = read("header_only.fap");
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_TRUE(r.sequence.empty());
  EXPECT_EQ(r.sequence.duration(), 0.0);
  EXPECT_THROW(r.sequence.frameAtTime(0.0), std::out_of_range);
}

TEST(FapReader, ByteOrderMarkAndUnknownVersion)
{
  const FapReadResult r = read("bom_version_22.fap");
  EXPECT_EQ(r.sequence.version, "2.2");
  EXPECT_EQ(r.sequence.name, "bom");
  EXPECT_EQ(r.sequence.fps, 30.0);
  EXPECT_TRUE(anyWarningContains(r, "version 2.2 is not 2.0 or 2.1", 1));
  EXPECT_EQ(r.sequence.value(0, 3), 5.0);
}

TEST(FapReader, Fap1AndFap2Records)
{
  const FapSequence s = read("records_fap1_fap2.fap").sequence;
  ASSERT_EQ(s.size(), 3u);
  const FapFrame& f0 = s.frames[0];
  EXPECT_TRUE(f0.mask[0]);
  EXPECT_FALSE(f0.mask[1]);
  EXPECT_EQ(f0.viseme.select1, 1);
  EXPECT_EQ(f0.viseme.select2, 10);
  EXPECT_EQ(f0.viseme.blend, 40);
  EXPECT_EQ(f0.viseme.def, 0);
  EXPECT_EQ(f0[3], 120.0);
  const FapFrame& f1 = s.frames[1];
  EXPECT_EQ(f1.viseme.select1, 10);
  EXPECT_EQ(f1.viseme.select2, 13);
  EXPECT_EQ(f1.viseme.blend, 63);
  EXPECT_EQ(f1.viseme.def, 1);
  EXPECT_EQ(f1.expression.select1, 1);
  EXPECT_EQ(f1.expression.intensity1, 45);
  EXPECT_EQ(f1.expression.select2, 6);
  EXPECT_EQ(f1.expression.intensity2, 20);
  EXPECT_EQ(f1.expression.initFace, 0);
  EXPECT_EQ(f1.expression.def, 0);
  EXPECT_EQ(f1[3], 200.0);
  const FapFrame& f2 = s.frames[2];
  EXPECT_FALSE(f2.mask[0]);
  EXPECT_EQ(f2.viseme.select1, 0); // Zero policy: unsent record = silence
  EXPECT_EQ(f2.viseme.blend, 0);
  EXPECT_EQ(f2.expression.select1, 3);
  EXPECT_EQ(f2.expression.intensity1, 63);
  EXPECT_EQ(f2.expression.initFace, 1);
  EXPECT_EQ(f2.expression.def, 1);
  EXPECT_EQ(f2[3], 0.0);
}

TEST(FapReader, GretaMaskOf69Flags)
{
  const FapReadResult r = read("greta_69_flags.fap");
  EXPECT_TRUE(anyWarningContains(r, "69 mask flags (Greta's dialect)", 2));
  EXPECT_TRUE(anyWarningContains(r, "69th mask flag set", 4));
  EXPECT_EQ(r.warnings.size(), 2u); // one of each kind, not one per line
  const FapSequence& s = r.sequence;
  ASSERT_EQ(s.size(), 2u);
  // FAP 1 as one integer: viseme_select1 at full weight.
  EXPECT_TRUE(s.frames[0].mask[0]);
  EXPECT_EQ(s.frames[0].viseme.select1, 0);
  EXPECT_EQ(s.frames[0].viseme.blend, 63);
  EXPECT_EQ(s.value(0, 3), 80.0);
  EXPECT_EQ(s.value(0, 31), 45.0);
  EXPECT_EQ(s.frames[1].viseme.select1, 10);
  EXPECT_EQ(s.frames[1].viseme.select2, 0);
  EXPECT_EQ(s.frames[1].viseme.blend, 63);
  EXPECT_EQ(s.frames[1].expression.select1, 1);
  EXPECT_EQ(s.frames[1].expression.intensity1, 63);
  EXPECT_EQ(s.frames[1].expression.intensity2, 0);
  EXPECT_EQ(s.value(1, 3), 90.0); // the 69th slot's value (0) came after it and was skipped
  EXPECT_EQ(s.value(1, 31), 0.0);
}

TEST(FapReader, GapsStaySparseAndHoldInTime)
{
  const FapReadResult r = read("gaps.fap");
  const FapSequence& s = r.sequence;
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s.frames[2].frameNumber, 5);
  EXPECT_TRUE(anyWarningContains(r, "skip 6 frame(s) in 2 gap(s)", 7));
  EXPECT_DOUBLE_EQ(s.duration(), 11.0 / 25.0);
  EXPECT_EQ(s.frameAtTime(-1.0), 0u);
  EXPECT_EQ(s.frameAtTime(0.0), 0u);
  EXPECT_EQ(s.frameAtTime(1.0 / 25), 1u);
  EXPECT_EQ(s.frameAtTime(3.0 / 25), 1u); // frame 3 absent: frame 1 in effect
  EXPECT_EQ(s.frameAtTime(5.0 / 25), 2u);
  EXPECT_EQ(s.frameAtTime(6.5 / 25), 3u);
  EXPECT_EQ(s.frameAtTime(9.99 / 25), 3u);
  EXPECT_EQ(s.frameAtTime(10.0 / 25), 4u);
  EXPECT_EQ(s.frameAtTime(1e9), 4u);
}

TEST(FapReader, UnmaskedZeroVersusHold)
{
  const FapSequence z = read("unmasked_hold.fap").sequence;
  FapReadOptions hold;
  hold.unmasked = UnmaskedPolicy::Hold;
  const FapSequence h = read("unmasked_hold.fap", hold).sequence;
  ASSERT_EQ(z.size(), 4u);
  ASSERT_EQ(h.size(), 4u);
  for (std::size_t i = 0; i < z.size(); ++i)
    EXPECT_EQ(z.frames[i].mask, h.frames[i].mask) << "the mask is what the file sent";
  EXPECT_EQ(z.value(1, 3), 0.0);
  EXPECT_EQ(h.value(1, 3), 100.0);
  EXPECT_EQ(h.value(1, 4), 60.0);
  EXPECT_EQ(z.value(2, 4), 0.0);
  EXPECT_EQ(h.value(2, 4), 60.0);
  EXPECT_EQ(h.value(2, 3), 300.0);
  // Frame 3 sends nothing.
  EXPECT_EQ(z.value(3, 3), 0.0);
  EXPECT_EQ(z.frames[3].viseme.select1, 0);
  EXPECT_EQ(h.value(3, 3), 300.0);
  EXPECT_EQ(h.value(3, 4), 60.0);
  EXPECT_EQ(h.frames[3].viseme.select1, 7);
  EXPECT_EQ(h.frames[3].viseme.blend, 63);
  // What the decoder holds, kept apart from what was sent: held values and records are defined.
  for (std::size_t i = 0; i < z.size(); ++i)
    EXPECT_EQ(z.frames[i].defined, z.frames[i].mask) << "zero defines only what was sent";
  EXPECT_FALSE(h.frames[1].mask[2]);
  EXPECT_TRUE(h.frames[1].defined[2]) << "open_jaw held in frame 1";
  EXPECT_FALSE(h.frames[0].defined[0]) << "no viseme before the first one sent";
  EXPECT_FALSE(h.frames[1].defined[0]);
  EXPECT_TRUE(h.frames[2].defined[0]);
  EXPECT_FALSE(h.frames[3].mask[0]);
  EXPECT_TRUE(h.frames[3].defined[0]) << "the FAP 1 record held in frame 3";
  EXPECT_FALSE(h.frames[3].defined[1]) << "FAP 2 was never sent";
  EXPECT_FALSE(h.frames[0].defined[4]) << "FAP 5 was never sent";
}

TEST(FapReader, FillInsAreOffByDefault)
{
  const FapSequence s = read("interpolation.fap").sequence;
  EXPECT_EQ(s.value(0, 13), 0.0);
  EXPECT_EQ(s.value(0, 51), 0.0);
  EXPECT_EQ(s.value(0, 32), 0.0);
}

TEST(FapReader, LeftRightFillIn)
{
  FapReadOptions opt;
  opt.interpolateLeftRight = true;
  const FapSequence s = read("interpolation.fap", opt).sequence;
  EXPECT_EQ(s.value(0, 13), 80.0);  // from 12
  EXPECT_EQ(s.value(0, 32), 120.0); // from 31
  EXPECT_EQ(s.value(0, 56), 40.0);  // from 55
  EXPECT_EQ(s.value(0, 51), 0.0);   // no lip fill-in asked for
  EXPECT_FALSE(s.frames[0].mask[12]) << "fill-ins are not marked as sent";
  EXPECT_TRUE(s.frames[0].defined[12]) << "but they are defined: the face shows them";
  EXPECT_FALSE(s.frames[0].defined[50]) << "51 is not filled in";
  EXPECT_EQ(s.value(1, 12), 70.0);  // from 13
  EXPECT_EQ(s.value(1, 11), 50.0);  // from 10
  EXPECT_EQ(s.value(1, 60), 90.0);  // from 59
  EXPECT_EQ(s.value(1, 32), 200.0); // from 31
}

TEST(FapReader, InnerOuterLipFillIn)
{
  FapReadOptions opt;
  opt.interpolateInnerOuterLip = true;
  const FapSequence s = read("interpolation.fap", opt).sequence;
  EXPECT_EQ(s.value(0, 51), -30.0); // inner 4 -> outer 51
  EXPECT_EQ(s.value(0, 59), 80.0);  // 12 -> 59
  EXPECT_EQ(s.value(0, 8), 40.0);   // outer 55 -> inner 8
  EXPECT_TRUE(s.frames[0].defined[50] && s.frames[0].defined[58] && s.frames[0].defined[7]);
  EXPECT_FALSE(s.frames[0].mask[50] || s.frames[0].mask[58] || s.frames[0].mask[7]);
  EXPECT_EQ(s.value(0, 13), 0.0);  // no left/right asked for
  EXPECT_EQ(s.value(1, 60), 70.0); // 13 -> 60
  EXPECT_EQ(s.value(1, 12), 0.0);  // 59 -> 12 is not a rule (one-way)
  EXPECT_EQ(s.value(1, 10), 50.0); // both of 10/57 sent: untouched
  EXPECT_EQ(s.value(1, 57), -20.0);
}

TEST(FapReader, BothFillInsLipsFirst)
{
  FapReadOptions opt;
  opt.interpolateInnerOuterLip = true;
  opt.interpolateLeftRight = true;
  const FapSequence s = read("interpolation.fap", opt).sequence;
  EXPECT_EQ(s.value(0, 60), 80.0); // 12 -> 59 (lips), then 59 -> 60 (left/right)
  EXPECT_EQ(s.value(0, 9), 40.0);  // 55 -> 8 (lips), then 8 -> 9
  EXPECT_EQ(s.value(1, 12), 70.0); // left/right from 13
}

TEST(FapReader, HoldKeepsSentValuesNotFillIns)
{
  FapReadOptions opt;
  opt.unmasked = UnmaskedPolicy::Hold;
  opt.interpolateLeftRight = true;
  const FapSequence s = read("interpolation.fap", opt).sequence;
  EXPECT_EQ(s.value(0, 32), 120.0); // frame 0: filled from 31
  // Frame 1 sends 31 = 200 but not 32. Holding the fill-in would keep 32 at 120; holding the
  // sent value (none, 0) lets the fill-in follow 31.
  EXPECT_EQ(s.value(1, 31), 200.0);
  EXPECT_EQ(s.value(1, 32), 200.0);
  EXPECT_EQ(s.value(1, 12), 80.0); // sent in frame 0, held
}

TEST(FapSequence, FillInsCopyOnlyDefinedValues)
{
  // A value nothing defines is not the decoder's (effectiveFaps ignores it), so it is not copied.
  FapFrame f;
  f[12] = 80; // not defined
  f.set(55, 40);
  interpolateLeftRight(f);
  interpolateInnerOuterLip(f);
  EXPECT_EQ(f[13], 0.0);
  EXPECT_FALSE(f.defined[12]);
  EXPECT_EQ(f[56], 40.0);
  EXPECT_TRUE(f.defined[55]);
  EXPECT_FALSE(f.mask[55]);
  EXPECT_EQ(f[8], 40.0);
  EXPECT_TRUE(f.defined[7]);
}

TEST(FapReader, EveryMalformedFixtureNamesLineAndExpectation)
{
  for (const BadFapCase& c : kBadFapCases)
  {
    SCOPED_TRACE(c.file);
    try
    {
      read(c.file);
      ADD_FAILURE() << "no error";
    }
    catch (const InputError& e)
    {
      EXPECT_EQ(e.file(), data(c.file));
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(e.message().find(c.expected), std::string::npos) << e.what();
      const std::string prefix =
          data(c.file) + (c.line > 0 ? ":" + std::to_string(c.line) : std::string()) + ": ";
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }
}

TEST(FapReader, EveryBadFixtureHasACase)
{
  std::set<std::string> cases;
  for (const BadFapCase& c : kBadFapCases)
    cases.insert(c.file);
  int found = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SFAE_TEST_DATA))
  {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bad_", 0) == 0 && entry.path().extension() == ".fap")
    {
      ++found;
      EXPECT_TRUE(cases.count(name)) << name << " has no entry in test_fap_bad_cases.h";
    }
  }
  EXPECT_EQ(found, int(cases.size()));
}

TEST(FapReader, MissingPathAndDirectory)
{
  try
  {
    readFapFile(data("does_not_exist.fap"));
    ADD_FAILURE() << "no error";
  }
  catch (const InputError& e)
  {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()), data("does_not_exist.fap") + ": no such file (expected a "
                                                                  ".fap file)");
  }
  try
  {
    readFapFile(SFAE_TEST_DATA);
    ADD_FAILURE() << "no error";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(e.message().find("is a directory, expected a .fap file"), std::string::npos);
  }
}

TEST(FapReader, StreamErrorsNameTheGivenFileName)
{
  std::istringstream in("2.1 x 25 1\n" + std::string(68 * 2 - 1, ' ') + "\n");
  // A line of blanks is skipped, so the header is followed by nothing: 0 frames, mismatch warning.
  const FapReadResult r = readFap(in, "memory.fap");
  EXPECT_TRUE(r.sequence.empty());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].text(),
            "memory.fap:1: warning: header declares 1 frame(s), the file holds 0; using the "
            "frames read");
  std::istringstream bad("2.1 x 25 1\n1 0\n");
  try
  {
    readFap(bad, "memory.fap");
    ADD_FAILURE() << "no error";
  }
  catch (const InputError& e)
  {
    EXPECT_EQ(std::string(e.what()),
              "memory.fap:2: mask line has 2 flag(s), expected 68 flags (0/1, one per FAP 1..68)");
  }
}

TEST(FapReader, GarbageNeverCrashes)
{
  // Deterministic pseudo-random bytes and token soups: every outcome must be a sequence or an
  // InputError, nothing else.
  unsigned state = 12345;
  auto next = [&]() { return state = state * 1103515245u + 12345u; };
  const char* words[] = {"2.1",   "x",   "25", "0",    "1",  "-1", "nan",
                         "1e400", "#",   "\t", "\r\n", "\n", " ",  "99999999999",
                         "0.5",   "inf", "+",  "-",    "e",  "1e5"};
  for (int round = 0; round < 300; ++round)
  {
    std::string text;
    if (round % 3 == 0)
      for (int i = 0; i < 200; ++i)
        text += char(next() >> 16);
    else
    {
      text = "2.1 x 25 3\n";
      for (int i = 0; i < 400; ++i)
        text += std::string(words[(next() >> 16) % 20]) + ((next() >> 16) % 4 ? " " : "");
    }
    std::istringstream in(text);
    try
    {
      readFap(in, "fuzz.fap");
    }
    catch (const InputError&)
    {
    }
  }
  SUCCEED();
}

TEST(FapSequence, ValueChecksItsArguments)
{
  const FapSequence s = read("v20_frames_from1.fap").sequence;
  EXPECT_THROW(s.value(0, 1), std::out_of_range);
  EXPECT_THROW(s.value(0, 2), std::out_of_range);
  EXPECT_THROW(s.value(0, 69), std::out_of_range);
  EXPECT_THROW(s.value(4, 3), std::out_of_range);
  EXPECT_EQ(s.value(0, 68), 0.0);
}

TEST(FapSequence, FrameAtTimeOnDenseFrames)
{
  FapSequence s;
  s.fps = 25;
  for (int i = 0; i < 50; ++i)
  {
    s.frames.emplace_back();
    s.frames.back().frameNumber = i;
  }
  EXPECT_DOUBLE_EQ(s.duration(), 2.0);
  for (int k = 0; k < 50; ++k)
  {
    EXPECT_EQ(s.frameAtTime(k / 25.0), std::size_t(k)) << k;
    EXPECT_EQ(s.frameAtTime((k + 0.5) / 25.0), std::size_t(k)) << k;
  }
  EXPECT_EQ(s.frameAtTime(2.0), 49u);
  EXPECT_EQ(s.frameAtTime(std::nan("")), 0u);
}

TEST(FapSequence, ApplyUnmaskedPolicyIsIdempotent)
{
  FapReadOptions hold;
  hold.unmasked = UnmaskedPolicy::Hold;
  FapSequence s = read("unmasked_hold.fap", hold).sequence;
  const FapSequence before = s;
  applyUnmaskedPolicy(s, UnmaskedPolicy::Hold);
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    EXPECT_EQ(s.frames[i].value, before.frames[i].value);
    EXPECT_EQ(s.frames[i].defined, before.frames[i].defined);
  }
  // And Zero undoes Hold's fill.
  applyUnmaskedPolicy(s, UnmaskedPolicy::Zero);
  const FapSequence z = read("unmasked_hold.fap").sequence;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    EXPECT_EQ(s.frames[i].value, z.frames[i].value);
    EXPECT_EQ(s.frames[i].defined, z.frames[i].defined);
  }
}

namespace
{
FapSequence example(const std::string& name)
{
  const std::string path = std::string(SFAE_TEST_DATA) + "/../../examples/fap/" + name;
  const FapReadResult r = readFapFile(path);
  EXPECT_TRUE(r.warnings.empty()) << name;
  return r.sequence;
}

std::set<int> fapsSent(const FapSequence& s)
{
  std::set<int> used;
  for (const FapFrame& f : s.frames)
    for (int i = 0; i < kNumFaps; ++i)
      if (f.mask[i]) used.insert(i + 1);
  return used;
}

/// Every value within the table's range, and no jump between frames larger than `maxStep` of
/// that range (the examples are meant to be smooth); eyelids may move three times as fast
/// (a blink closes in about 80 ms, two frames).
void expectPlausible(const FapSequence& s, double maxStep)
{
  for (std::size_t k = 0; k < s.size(); ++k)
    for (int n = 3; n <= kNumFaps; ++n)
    {
      const FapInfo& info = fap(n);
      EXPECT_GE(s.value(k, n), info.minValue) << info.name << " frame " << k;
      EXPECT_LE(s.value(k, n), info.maxValue) << info.name << " frame " << k;
      if (k == 0) continue;
      const double step = (n >= 19 && n <= 22 ? 3 : 1) * maxStep;
      EXPECT_LE(std::fabs(s.value(k, n) - s.value(k - 1, n)),
                step * (info.maxValue - info.minValue))
          << info.name << " frame " << k;
    }
}
} // namespace

TEST(FapExamples, SmileBuildsUpAndRelaxes)
{
  const FapSequence s = example("smile.fap");
  EXPECT_DOUBLE_EQ(s.duration(), 2.0);
  EXPECT_EQ(fapsSent(s), (std::set<int>{3, 12, 13, 31, 32, 33, 34, 35, 36, 53, 54, 59, 60}));
  expectPlausible(s, 0.05);
  const std::size_t peak = s.frameAtTime(0.9);
  for (int n : {12, 13, 59, 60, 53, 54})
  {
    EXPECT_EQ(s.value(0, n), 0.0);
    EXPECT_EQ(s.value(s.size() - 1, n), 0.0);
    EXPECT_GT(s.value(peak, n), 100.0) << n;
  }
  EXPECT_GT(s.value(peak, 3), 0.0);
  EXPECT_LT(s.value(peak, 3), s.value(peak, 12)); // "a little" jaw
}

TEST(FapExamples, TalkUsesVisemesAndJaw)
{
  const FapSequence s = example("talk.fap");
  EXPECT_EQ(fapsSent(s), (std::set<int>{1, 3}));
  expectPlausible(s, 0.15);
  std::set<int> visemes;
  for (const FapFrame& f : s.frames)
  {
    visemes.insert(f.viseme.select1);
    // A closed-lips viseme at full weight never has the jaw open.
    if (f.viseme.select1 == 1 && f.viseme.blend == 63)
    {
      EXPECT_EQ(f[3], 0.0);
    }
  }
  EXPECT_EQ(visemes, (std::set<int>{0, 1, 4, 7, 10, 12, 14}));
}

TEST(FapExamples, LookAroundMovesEyesLidsAndHead)
{
  const FapSequence s = example("look_around.fap");
  EXPECT_EQ(fapsSent(s), (std::set<int>{19, 20, 21, 22, 23, 24, 25, 26, 48, 49}));
  expectPlausible(s, 0.1); // saccades are fast, but still spread over a few frames
  double maxLid = 0, minYaw = 0, maxYaw = 0;
  for (std::size_t k = 0; k < s.size(); ++k)
  {
    maxLid = std::max(maxLid, s.value(k, 19));
    minYaw = std::min(minYaw, s.value(k, 23));
    maxYaw = std::max(maxYaw, s.value(k, 23));
    EXPECT_EQ(s.value(k, 23), s.value(k, 24)); // both eyes look the same way
  }
  EXPECT_GE(maxLid, 900.0); // blinks close the lid
  EXPECT_LT(minYaw, -10000.0);
  EXPECT_GT(maxYaw, 10000.0);
}

TEST(FapSequence, LargestFrameNumbers)
{
  std::string mask;
  for (int n = 1; n <= kNumFaps; ++n)
    mask += n == 3 ? "1 " : "0 ";
  std::istringstream file("2.1 far 25 2\n" + mask + "\n0 1\n" + mask + "\n2147483647 2\n");
  const FapReadResult r = readFap(file, "far.fap");
  ASSERT_EQ(r.sequence.size(), 2u);
  EXPECT_DOUBLE_EQ(r.sequence.duration(), 2147483648.0 / 25);
  EXPECT_EQ(r.sequence.frameAtTime(1e12), 1u);
  EXPECT_EQ(r.sequence.frameAtTime(1000.0), 0u);
  std::istringstream beyond("2.1 far 25 1\n" + mask + "\n2147483648 2\n");
  EXPECT_THROW(readFap(beyond, "far.fap"), InputError);
}
