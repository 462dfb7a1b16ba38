// `sfae render --out X.mp4 [--audio X.wav]` as a user runs it under Xvfb, checked with Debian's
// ffprobe and ffmpeg: one H.264 video stream of the stream's size, frame count and rate, one AAC
// stream, the stream's duration; a frame decoded back looks like the PNG render of the same frame
// (rows the right way up); SIGINT leaves neither the video nor a temporary, and ffmpeg stopped;
// a bad --audio file is named and nothing is written.
#include "../unit/cli_runner.h"
#include "sfaeFapFile.h"
#include "sfaeWavFile.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using sfae::test::runSfae;
using sfae::test::shellQuote;

namespace
{

const std::string kTalk = std::string(SFAE_TEST_DATA) + "/../../examples/fap/talk.fap";

/// Stdout of a shell command (stderr left to the test's log).
std::string output(const std::string& command)
{
  std::string out;
  if (std::FILE* p = ::popen(command.c_str(), "r"))
  {
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, p)) > 0)
      out.append(buffer, n);
    ::pclose(p);
  }
  return out;
}

/// A tone of `seconds` at 22,050 Hz, written with the project's own writer.
fs::path writeTone(const fs::path& path, double seconds)
{
  sfae::WavAudio a;
  a.sampleRate = 22050;
  a.samples.resize(std::size_t(std::lround(seconds * a.sampleRate)));
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    a.samples[i] = std::int16_t(9000 * std::sin(2 * M_PI * 330 * double(i) / a.sampleRate));
  sfae::writeWav(path.string(), a);
  return path;
}

struct Rgb
{
  int w = 0, h = 0;
  std::vector<unsigned char> pixels; ///< rows top to bottom
};

Rgb readRgb(const fs::path& p)
{
  Rgb img;
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return img;
  img.w = in->spec().width;
  img.h = in->spec().height;
  img.pixels.resize(std::size_t(img.w) * img.h * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, img.pixels.data());
  in->close();
  return img;
}

/// Mean absolute difference per channel, 0..255; `flipB` compares with b upside down.
double meanDifference(const Rgb& a, const Rgb& b, bool flipB = false)
{
  if (a.w != b.w || a.h != b.h || a.pixels.empty()) return 255;
  const std::size_t row = std::size_t(a.w) * 3;
  double sum = 0;
  for (int y = 0; y < a.h; ++y)
    for (std::size_t x = 0; x < row; ++x)
      sum += std::abs(int(a.pixels[y * row + x]) -
                      int(b.pixels[std::size_t(flipB ? a.h - 1 - y : y) * row + x]));
  return sum / double(a.pixels.size());
}

double rate(const std::string& ratio) // "25/1"
{
  double n = 0, d = 1;
  std::sscanf(ratio.c_str(), "%lf/%lf", &n, &d);
  return d != 0 ? n / d : 0;
}

std::vector<std::string> filesIn(const fs::path& dir)
{
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  return names;
}

} // namespace

TEST(RenderVideo, Mp4WithSoundHasTheStreamsFramesRateAndDuration)
{
  const fs::path dir = sfae::test::scratchDir("video_probe");
  const sfae::FapReadResult talk = sfae::readFapFile(kTalk);
  const double fps = talk.sequence.fps;
  const long frames =
      talk.sequence.frames.back().frameNumber - talk.sequence.frames.front().frameNumber + 1;
  const double seconds = frames / fps;
  // Half a second more sound than stream: cut, with a warning.
  const fs::path wav = writeTone(dir / "talk.wav", seconds + 0.5);
  fs::create_directories(dir / "out");
  const fs::path mp4 = dir / "out" / "talk.mp4";
  const auto r =
      runSfae("render --fap " + shellQuote(kTalk) + " --audio " + shellQuote(wav.string()) +
              " --size 320x240 --out " + shellQuote(mp4.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("talk.wav: warning: the audio lasts"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cuts the audio"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("wrote " + mp4.string()), std::string::npos) << r.out;
  EXPECT_EQ(filesIn(dir / "out"), std::vector<std::string>{"talk.mp4"}) << "a temporary was left";

  const auto probe = nlohmann::json::parse(
      output("ffprobe -v error -count_frames -show_streams -show_format -of json " +
             shellQuote(mp4.string())),
      nullptr, false);
  ASSERT_TRUE(probe.is_object() && probe.contains("streams")) << probe.dump();
  int videos = 0, audios = 0;
  for (const auto& s : probe["streams"])
  {
    const std::string type = s.value("codec_type", "");
    if (type == "video")
    {
      ++videos;
      EXPECT_EQ(s.value("codec_name", ""), "h264");
      EXPECT_EQ(s.value("pix_fmt", ""), "yuv420p");
      EXPECT_EQ(s.value("width", 0), 320);
      EXPECT_EQ(s.value("height", 0), 240);
      EXPECT_EQ(std::stol(s.value("nb_read_frames", "0")), frames);
      EXPECT_DOUBLE_EQ(rate(s.value("r_frame_rate", "")), fps);
      EXPECT_DOUBLE_EQ(rate(s.value("avg_frame_rate", "")), fps);
      EXPECT_NEAR(std::stod(s.value("duration", "0")), seconds, 1 / fps);
    }
    else if (type == "audio")
    {
      ++audios;
      EXPECT_EQ(s.value("codec_name", ""), "aac");
      EXPECT_EQ(s.value("sample_rate", ""), "22050");
      EXPECT_NEAR(std::stod(s.value("duration", "0")), seconds, 1 / fps);
    }
  }
  EXPECT_EQ(videos, 1);
  EXPECT_EQ(audios, 1);
  EXPECT_NEAR(std::stod(probe["format"].value("duration", "0")), seconds, 1 / fps);
}

TEST(RenderVideo, AFrameDecodedBackLooksLikeItsPngRender)
{
  const fs::path dir = sfae::test::scratchDir("video_frame");
  const fs::path mp4 = dir / "talk.mp4", pngs = dir / "frames";
  ASSERT_EQ(runSfae("render --fap " + shellQuote(kTalk) + " --size 320x240 --out " +
                    shellQuote(mp4.string()))
                .status,
            0);
  ASSERT_EQ(runSfae("render --fap " + shellQuote(kTalk) + " --size 320x240 --out " +
                    shellQuote(pngs.string()))
                .status,
            0);
  for (const int frame : {0, 30, 59})
  {
    SCOPED_TRACE(frame);
    const fs::path decoded = dir / ("decoded_" + std::to_string(frame) + ".png");
    output("ffmpeg -v error -y -i " + shellQuote(mp4.string()) + " -vf 'select=eq(n\\," +
           std::to_string(frame) + ")' -frames:v 1 " + shellQuote(decoded.string()));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", frame);
    const Rgb video = readRgb(decoded), picture = readRgb(pngs / name);
    ASSERT_EQ(video.w, 320);
    ASSERT_EQ(video.h, 240);
    // H.264 at CRF 18 in 4:2:0 is lossy: close, not equal; upside down it is far off.
    EXPECT_LT(meanDifference(video, picture), 4.0);
    EXPECT_GT(meanDifference(video, picture, true), 10.0) << "the test would not see a flip";
  }
}

TEST(RenderVideo, SigintLeavesNoVideoNoTemporaryAndNoFfmpeg)
{
  const fs::path dir = sfae::test::scratchDir("video_sigint");
  sfae::FapSequence seq;
  for (int i = 0; i < 3000; ++i)
  {
    sfae::FapFrame f;
    f.frameNumber = i;
    f.set(3, 400.0 * std::sin(i * 0.1));
    seq.frames.push_back(f);
  }
  const fs::path fap = dir / "long.fap";
  sfae::writeFapFile(fap.string(), seq);
  const fs::path wav = writeTone(dir / "long.wav", 3000 / 25.0);
  fs::create_directories(dir / "out");
  const fs::path mp4 = dir / "out" / "long.mp4";
  const pid_t pid = sfae::test::spawnSfae({"render", "--fap", fap.string(), "--audio", wav.string(),
                                           "--size", "320x240", "--out", mp4.string()},
                                          dir / "stderr.txt");
  // Mid-render: once ffmpeg has written part of the temporary.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::string temporary;
  while (std::chrono::steady_clock::now() < deadline)
  {
    for (const auto& name : filesIn(dir / "out"))
      if (name.find(".tmp") != std::string::npos && name.size() > 4 &&
          name.substr(name.size() - 4) == ".mp4" && fs::file_size(dir / "out" / name) > 10000)
        temporary = name;
    if (!temporary.empty() || ::waitpid(pid, nullptr, WNOHANG) == pid) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(temporary.empty()) << sfae::test::slurpFile(dir / "stderr.txt");
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string err = sfae::test::slurpFile(dir / "stderr.txt");
  ASSERT_TRUE(WIFEXITED(status)) << err;
  EXPECT_EQ(WEXITSTATUS(status), 130) << err;
  EXPECT_NE(err.find("sfae: interrupted (signal 2) after "), std::string::npos) << err;
  EXPECT_NE(err.find("no video was written"), std::string::npos) << err;
  EXPECT_TRUE(filesIn(dir / "out").empty())
      << "left behind: " << (filesIn(dir / "out").empty() ? "" : filesIn(dir / "out")[0]);
  // No process is still writing the temporary (ffmpeg was stopped, not orphaned).
  for (const auto& e : fs::directory_iterator("/proc"))
  {
    const std::string cmdline = sfae::test::slurpFile(e.path() / "cmdline");
    EXPECT_EQ(cmdline.find(temporary), std::string::npos)
        << "process " << e.path().filename() << " still names " << temporary;
  }
}

TEST(RenderVideo, ABadAudioFileIsNamedAndNothingIsWritten)
{
  const fs::path dir = sfae::test::scratchDir("video_bad_audio");
  const fs::path bad = dir / "speech.wav";
  std::ofstream(bad) << "this is not a WAV file, only some text\n";
  fs::create_directories(dir / "out");
  const auto r =
      runSfae("render --fap " + shellQuote(kTalk) + " --audio " + shellQuote(bad.string()) +
              " --size 320x240 --out " + shellQuote((dir / "out" / "talk.mp4").string()));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("sfae: error: " + bad.string() + ": not a WAV file"), std::string::npos)
      << r.err;
  EXPECT_TRUE(filesIn(dir / "out").empty());
  // A missing one likewise.
  const auto missing = runSfae("render --fap " + shellQuote(kTalk) + " --audio " +
                               shellQuote((dir / "none.wav").string()) + " --out " +
                               shellQuote((dir / "out" / "talk.mp4").string()));
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("none.wav: no such file (expected a WAV file)"), std::string::npos)
      << missing.err;
  EXPECT_TRUE(filesIn(dir / "out").empty());
}
