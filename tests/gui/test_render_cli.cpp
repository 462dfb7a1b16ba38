// `sfae render` as a user runs it under Xvfb: one readable image per frame, the right size, a
// posed frame differs from the neutral one, and a clear error without a display.
#include "../unit/cli_runner.h"
#include "sfaeFapFile.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using sfae::test::runSfae;
using sfae::test::shellQuote;

namespace
{
struct Image
{
  int w = 0, h = 0, channels = 0;
  std::vector<unsigned char> pixels;
};

Image readImage(const fs::path& p)
{
  Image img;
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return img;
  const OIIO::ImageSpec& spec = in->spec();
  img.w = spec.width;
  img.h = spec.height;
  img.channels = spec.nchannels;
  img.pixels.resize(size_t(img.w) * img.h * img.channels);
  in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, img.pixels.data());
  in->close();
  return img;
}
} // namespace

TEST(RenderCli, OneImagePerFrameOfAFapFile)
{
  const fs::path dir = sfae::test::scratchDir("render_fap") / "frames";
  const std::string fap = std::string(SFAE_TEST_DATA) + "/../../examples/fap/smile.fap";
  const auto r = runSfae("render --fap " + shellQuote(fap) +
                         " --frames 0:11 --size 320x240 --out " + shellQuote(dir.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir))
  {
    ASSERT_EQ(e.path().extension(), ".png") << e.path(); // no temporary left behind
    const Image img = readImage(e.path());
    EXPECT_EQ(img.w, 320);
    EXPECT_EQ(img.h, 240);
    EXPECT_EQ(img.channels, 3);
    ++count;
  }
  EXPECT_EQ(count, 12);
  // The smile builds up: the last frame differs from the first.
  const Image a = readImage(dir / "frame_00000.png"), b = readImage(dir / "frame_00011.png");
  long diff = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    diff += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
  EXPECT_GT(diff, 1000);
}

namespace
{
long difference(const Image& a, const Image& b)
{
  if (a.pixels.size() != b.pixels.size()) return -1;
  long diff = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    diff += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
  return diff;
}

/// `sfae render --fap FIXTURE <options>` into a fresh directory; its path.
fs::path renderFixture(const std::string& name, const std::string& fixture,
                       const std::string& options)
{
  const fs::path dir = sfae::test::scratchDir(name) / "frames";
  const auto r = runSfae("render --fap " + shellQuote(std::string(SFAE_TEST_DATA) + "/" + fixture) +
                         " --size 320x240 --camera closeup --antialias off " + options + " --out " +
                         shellQuote(dir.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  return dir;
}
} // namespace

// unmasked_hold.fap: frame 1 does not send open_jaw (frame 0 sent 100), frame 3 sends nothing
// (frame 2 sent viseme 7 and open_jaw 300). With --unmasked hold the jaw stays open and the
// viseme on; with the default (zero) the face closes: different pictures.
TEST(RenderCli, UnmaskedHoldChangesThePicture)
{
  const fs::path zero = renderFixture("render_zero", "unmasked_hold.fap", "");
  const fs::path hold = renderFixture("render_hold", "unmasked_hold.fap", "--unmasked hold");
  EXPECT_EQ(difference(readImage(zero / "frame_00000.png"), readImage(hold / "frame_00000.png")), 0)
      << "frame 0 sends everything it shows";
  EXPECT_GT(difference(readImage(zero / "frame_00001.png"), readImage(hold / "frame_00001.png")),
            1000)
      << "the held jaw shows";
  EXPECT_GT(difference(readImage(zero / "frame_00003.png"), readImage(hold / "frame_00003.png")),
            1000)
      << "the held viseme and jaw show";
  EXPECT_EQ(difference(readImage(hold / "frame_00002.png"), readImage(hold / "frame_00003.png")), 0)
      << "held, frame 3 is frame 2";
}

// interpolation.fap frame 0 sends the left inner corner's raise and no right-side or outer FAP:
// each fill-in option adds motion, so a different picture.
TEST(RenderCli, FillInOptionsChangeThePicture)
{
  auto frame0 = [](const std::string& name, const std::string& options)
  {
    return readImage(renderFixture(name, "interpolation.fap", "--frames 0 " + options) /
                     "frame_00000.png");
  };
  const Image plain = frame0("render_plain", "");
  EXPECT_GT(difference(plain, frame0("render_lr", "--interpolate-lr")), 1000);
  EXPECT_GT(difference(plain, frame0("render_lips", "--interpolate-lips")), 1000);
}

// gaps.fap stores frames 0, 1, 5, 6 and 10 (open_jaw 0, 10, 50, 60, 100). A gap holds the frame
// before it (FapSequence::frameAtTime; Xface would show the neutral face there): one picture per
// frame number, those of the gap equal to the frame before it.
TEST(RenderCli, AGapInFrameNumbersHoldsThePreviousFrame)
{
  const fs::path dir = renderFixture("render_gaps", "gaps.fap", "");
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir))
    count += e.path().extension() == ".png";
  EXPECT_EQ(count, 11) << "frames 0..10, gaps included";
  auto frame = [&](int n)
  {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", n);
    return readImage(dir / name);
  };
  for (int n : {2, 3, 4})
    EXPECT_EQ(difference(frame(n), frame(1)), 0) << "frame " << n << " holds frame 1";
  for (int n : {7, 8, 9})
    EXPECT_EQ(difference(frame(n), frame(6)), 0) << "frame " << n << " holds frame 6";
  EXPECT_GT(difference(frame(5), frame(4)), 0) << "frame 5 is stored: the jaw moves on";
  EXPECT_GT(difference(frame(10), frame(9)), 0);
  // A range of stored frames (indices 1..2 = frame numbers 1 and 5) covers the gap between them.
  const fs::path part = renderFixture("render_gaps_part", "gaps.fap", "--frames 1:2");
  count = 0;
  for (const auto& e : fs::directory_iterator(part))
    count += e.path().extension() == ".png";
  EXPECT_EQ(count, 5) << "frame numbers 1..5";
}

// TIFF and EXR go through the OpenImageIO plugin (app/oiio/sfaeOiioEncoder.h), which sfae opens
// only for them: a copy of sfae with no lib/libsfae_oiio.so beside its bin/ still writes PNGs,
// and a TIFF gets one clear error, exit status 1 and no file.
TEST(RenderCli, TiffAndExrNeedThePluginAndPngDoesNot)
{
  const fs::path dir = sfae::test::scratchDir("render_plugin");
  fs::create_directories(dir / "bin");
  const fs::path exe = dir / "bin" / "sfae";
  fs::copy_file(SFAE_EXE, exe, fs::copy_options::overwrite_existing);
  const auto run = [&](const std::string& out)
  {
    const std::string cmd = shellQuote(exe.string()) + " render --size 120x100 --out " +
                            shellQuote((dir / out).string()) + " 2>" +
                            shellQuote((dir / "err.txt").string()) + " >/dev/null </dev/null";
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  };
  ASSERT_EQ(run("face.png"), 0);
  EXPECT_EQ(readImage(dir / "face.png").w, 120);
  EXPECT_EQ(run("face.tif"), 1);
  std::ifstream err(dir / "err.txt");
  const std::string message((std::istreambuf_iterator<char>(err)), {});
  EXPECT_NE(message.find("cannot load the TIFF/EXR writer"), std::string::npos) << message;
  EXPECT_NE(message.find("libsfae_oiio.so"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir / "face.tif"));
  std::size_t leftovers = 0;
  for (const auto& e : fs::directory_iterator(dir))
    leftovers += e.path().filename().string().rfind("face.tif", 0) == 0;
  EXPECT_EQ(leftovers, 0u) << "no temporary file left behind";
}

TEST(RenderCli, PosedFrameAndFormats)
{
  const fs::path dir = sfae::test::scratchDir("render_set");
  ASSERT_EQ(
      runSfae("render --out " + shellQuote((dir / "n.png").string()) + " --size 200x200").status,
      0);
  const auto r = runSfae("render --set 3=600 --out " + shellQuote((dir / "jaw.tif").string()) +
                         " --size 200x200 --camera side");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(readImage(dir / "jaw.tif").w, 200);
  const auto exr = runSfae("render --expression joy --out " +
                           shellQuote((dir / "joy.exr").string()) + " --size 200x160");
  ASSERT_EQ(exr.status, 0) << exr.err;
  EXPECT_EQ(readImage(dir / "joy.exr").h, 160);
  auto bad = runSfae("render --out " + shellQuote((dir / "x.png").string()) + " --camera top");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("expected front, side, three-quarter, closeup or forehead"),
            std::string::npos);
  bad = runSfae("render --out " + shellQuote((dir / "x.png").string()) + " --size 12x12");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("WIDTHxHEIGHT"), std::string::npos);
}

TEST(RenderCli, AntialiasOffKeepsThePictureButHardensItsEdges)
{
  // FXAA only touches pixels on contrast edges: with it off, the same frame differs along the
  // silhouette and feature lines, and nowhere by much on average.
  const fs::path dir = sfae::test::scratchDir("render_aa");
  for (const char* aa : {"fxaa", "off"})
    ASSERT_EQ(runSfae("render --set 3=300 --size 320x320 --antialias " + std::string(aa) +
                      " --out " + shellQuote((dir / (std::string(aa) + ".png")).string()))
                  .status,
              0);
  const Image smooth = readImage(dir / "fxaa.png"), hard = readImage(dir / "off.png");
  ASSERT_EQ(smooth.pixels.size(), hard.pixels.size());
  long changed = 0, total = 0;
  for (size_t i = 0; i < smooth.pixels.size(); ++i)
  {
    const int d = std::abs(int(smooth.pixels[i]) - int(hard.pixels[i]));
    changed += d > 2;
    total += d;
  }
  EXPECT_GT(changed, 200) << "FXAA on and off gave the same picture";
  EXPECT_LT(double(total) / smooth.pixels.size(), 2.0) << "more than the edges changed";
  EXPECT_EQ(runSfae("render --antialias msaa --out " + shellQuote((dir / "x.png").string())).status,
            2);
}

TEST(RenderCli, NoDisplayIsAClearError)
{
  const fs::path dir = sfae::test::scratchDir("render_nodisplay");
  const std::string cmd = "env -u DISPLAY " + shellQuote(SFAE_EXE) + " render --out " +
                          shellQuote((dir / "x.png").string()) + " 2>" +
                          shellQuote((dir / "err.txt").string());
  const int raw = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  const std::string err = sfae::test::slurpFile(dir / "err.txt");
  EXPECT_NE(err.find("no X display"), std::string::npos) << err;
  EXPECT_NE(err.find("xvfb-run"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}
