// The .fap writer: write-then-read gives the same sequence for every valid fixture (both
// policies) and for awkward doubles; what it refuses, it refuses before touching the file.
#include "sfaeFapFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace sfae;
namespace fs = std::filesystem;

namespace
{
fs::path tempDir()
{
  const fs::path dir = fs::path(SFAE_BINARY_DIR) / "test_tmp" / "fap_writer";
  fs::create_directories(dir);
  return dir;
}

// Record fields as one comparable tuple (the records have no operator==).
std::array<int, 10> detailFields(const FapFrame& f)
{
  return {f.viseme.select1,     f.viseme.select2,        f.viseme.blend,
          f.viseme.def,         f.expression.select1,    f.expression.intensity1,
          f.expression.select2, f.expression.intensity2, f.expression.initFace,
          f.expression.def};
}

void expectSame(const FapSequence& a, const FapSequence& b)
{
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.fps, b.fps);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const FapFrame& x = a.frames[i];
    const FapFrame& y = b.frames[i];
    SCOPED_TRACE("frame index " + std::to_string(i));
    EXPECT_EQ(x.frameNumber, y.frameNumber);
    EXPECT_EQ(x.mask, y.mask);
    EXPECT_EQ(x.defined, y.defined);
    EXPECT_EQ(x.value, y.value);
    EXPECT_EQ(detailFields(x), detailFields(y));
  }
}

std::string slurp(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

FapSequence sample()
{
  FapSequence s;
  s.name = "C:\\tmp\\a name with spaces";
  s.fps = 29.97;
  for (int i = 0; i < 4; ++i)
  {
    FapFrame f;
    f.frameNumber = i * 2 + 1;
    f.set(3, 0.1 * i);
    f.set(48, -1.0 / 3.0 + i);
    f.set(23, 153600.0 - i * 1e-7);
    if (i % 2 == 0)
    {
      f.markSent(1);
      f.viseme = {1, 14, 63, i == 0 ? 1 : 0};
    }
    if (i >= 2)
    {
      f.markSent(2);
      f.expression = {6, 63, 2, 1, 1, 0};
    }
    s.frames.push_back(f);
  }
  return s;
}
} // namespace

TEST(FapWriter, RoundTripsEveryValidFixture)
{
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(SFAE_TEST_DATA))
  {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".fap" || name.rfind("bad_", 0) == 0) continue;
    for (UnmaskedPolicy policy : {UnmaskedPolicy::Zero, UnmaskedPolicy::Hold})
    {
      SCOPED_TRACE(name + (policy == UnmaskedPolicy::Hold ? " (hold)" : " (zero)"));
      FapReadOptions opt;
      opt.unmasked = policy;
      const FapSequence original = readFapFile(entry.path().string(), opt).sequence;
      const fs::path out = tempDir() / name;
      writeFapFile(out.string(), original);
      const FapReadResult again = readFapFile(out.string(), opt);
      expectSame(original, again.sequence);
      EXPECT_EQ(again.sequence.version, "2.1");
      EXPECT_EQ(again.sequence.declaredFrames, static_cast<long long>(original.size()));
      // Gaps in the numbering are the only warning a written file can produce.
      for (const Warning& w : again.warnings)
        EXPECT_NE(w.message.find("gap"), std::string::npos) << w.text();
    }
    ++checked;
  }
  EXPECT_GE(checked, 12);
}

TEST(FapWriter, ExactDoublesRecordsAndSparseNumbers)
{
  const FapSequence s = sample();
  const fs::path out = tempDir() / "sample.fap";
  writeFapFile(out.string(), s);
  const FapSequence back = readFapFile(out.string()).sequence;
  expectSame(s, back);
  EXPECT_EQ(back.value(3, 3), 0.1 * 3); // 0.30000000000000004, not 0.3
}

TEST(FapWriter, WritesTheDocumentedLayout)
{
  FapSequence s;
  s.name = "layout";
  s.fps = 25;
  FapFrame f;
  f.frameNumber = 7;
  f.markSent(1);
  f.viseme = {1, 10, 40, 0};
  f.set(3, 120);
  f.set(49, -5000);
  s.frames.push_back(f);
  std::ostringstream os;
  writeFap(os, s);
  std::string text = os.str();
  // The example of fact sheet §11.1: flags at FAPs 1, 3 and 49, then "7 1 10 40 0 120 -5000".
  std::string mask;
  for (int n = 1; n <= kNumFaps; ++n)
    mask += std::string(n > 1 ? " " : "") + (n == 1 || n == 3 || n == 49 ? "1" : "0");
  EXPECT_NE(text.find("\n2.1 layout 25 1\n" + mask + "\n7 1 10 40 0 120 -5000\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
}

TEST(FapWriter, EmptyNameBecomesUntitled)
{
  FapSequence s;
  s.name = "  ";
  std::ostringstream os;
  writeFap(os, s);
  std::istringstream in(os.str());
  EXPECT_EQ(readFap(in, "x.fap").sequence.name, "untitled");
}

TEST(FapWriter, RefusesWhatCannotBeReadBackAndLeavesTheFileAlone)
{
  const fs::path out = tempDir() / "keep.fap";
  writeFapFile(out.string(), sample());
  const std::string before = slurp(out);

  auto refuses = [&](FapSequence s, const std::string& words)
  {
    try
    {
      writeFapFile(out.string(), s);
      ADD_FAILURE() << "no error for " << words;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(out), before);
  };

  FapSequence s = sample();
  s.frames[1].set(3, std::nan(""));
  refuses(s, "FAP 3");
  s = sample();
  s.frames[2].set(50, 1e12);
  refuses(s, "beyond 1e9");
  s = sample();
  s.fps = 0;
  refuses(s, "fps");
  s = sample();
  s.fps = INFINITY;
  refuses(s, "fps");
  s = sample();
  s.frames[2].frameNumber = s.frames[1].frameNumber;
  refuses(s, "does not increase");
  s = sample();
  s.frames[0].frameNumber = -2;
  refuses(s, "does not increase");
  s = sample();
  s.frames[0].viseme.select1 = 15;
  refuses(s, "viseme_select1 = 15, expected 0..14");
  s = sample();
  s.frames[2].expression.intensity2 = 64;
  refuses(s, "expression_intensity2 = 64, expected 0..63");
  s = sample();
  s.name = "two\nlines";
  refuses(s, "control character");

  // An unsent FAP may hold anything (it is not written).
  s = sample();
  s.frames[0].mask[2] = s.frames[0].defined[2] = false;
  s.frames[0].value[2] = std::nan("");
  s.frames[1].viseme.select1 = 99; // FAP 1 not sent in frame 1
  EXPECT_NO_THROW(writeFapFile(out.string(), s));
}

TEST(FapWriter, MissingDirectoryIsAnError)
{
  EXPECT_THROW(writeFapFile((tempDir() / "no_such_dir" / "x.fap").string(), sample()),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(tempDir() / "no_such_dir"));
}

// The writer writes what the frames sent, not what the decoder held or filled in: a file decoded
// with --unmasked hold writes back as the file it was. A player's pose is kept by writing
// definedAsSent() frames, which read back the same under any policy.
TEST(FapWriter, WritesWhatWasSentNotWhatWasHeld)
{
  const fs::path fixture = fs::path(SFAE_TEST_DATA) / "unmasked_hold.fap";
  FapReadOptions hold;
  hold.unmasked = UnmaskedPolicy::Hold;
  const FapSequence held = readFapFile(fixture.string(), hold).sequence;
  const FapSequence zero = readFapFile(fixture.string()).sequence;
  const fs::path out = tempDir() / "held.fap";
  writeFapFile(out.string(), held);
  expectSame(readFapFile(out.string()).sequence, zero);

  FapSequence shown = held;
  for (FapFrame& f : shown.frames)
    f = f.definedAsSent();
  writeFapFile(out.string(), shown);
  const FapSequence back = readFapFile(out.string()).sequence; // zero policy
  ASSERT_EQ(back.size(), held.size());
  for (std::size_t i = 0; i < back.size(); ++i)
  {
    EXPECT_EQ(back.frames[i].value, held.frames[i].value) << i;
    EXPECT_EQ(back.frames[i].defined, held.frames[i].defined) << i;
  }
  EXPECT_EQ(back.frames[3].viseme.select1, 7) << "the held viseme is written in frame 3";
}
