// The viewer's audio clock (widgets/sfaeAudioClock.h) on SDL's dummy driver, which consumes
// samples at the real rate without a sound device: its time advances at the sample rate, holds
// while paused, starts where it was sought, goes on into silence past the recording, and a
// driver that does not open falls back to the dummy one, saying so.
#include "sfaeAudioClock.h"
#include "sfaeWavFile.h"

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace
{
using Clock = std::chrono::steady_clock;

sfae::WavAudio tone(double seconds, int rate = 22050, int channels = 1)
{
  sfae::WavAudio a;
  a.sampleRate = rate;
  a.channels = channels;
  a.samples.assign(std::size_t(seconds * rate) * channels, 0);
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    a.samples[i] = std::int16_t((i % 50) * 400 - 10000);
  return a;
}

void sleepFor(double seconds)
{
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

double since(Clock::time_point t)
{
  return std::chrono::duration<double>(Clock::now() - t).count();
}

class AudioClockTest : public ::testing::Test
{
protected:
  void SetUp() override { ::setenv("SDL_AUDIODRIVER", "dummy", 1); }
};

} // namespace

TEST_F(AudioClockTest, AdvancesAtTheSampleRate)
{
  for (const int rate : {22050, 44100, 48000})
  {
    SCOPED_TRACE(rate);
    sfae::AudioClock clock(tone(3, rate, 2));
    EXPECT_EQ(clock.driver(), "dummy");
    EXPECT_NEAR(clock.duration(), 3.0, 1e-9);
    EXPECT_FALSE(clock.running());
    sleepFor(0.1);
    EXPECT_EQ(clock.position(), 0.0) << "a clock that was not started stays at 0";
    const auto start = Clock::now();
    clock.resume();
    EXPECT_TRUE(clock.running());
    double last = 0;
    for (int i = 0; i < 40; ++i) // the time never goes back
    {
      sleepFor(0.02);
      const double p = clock.position();
      EXPECT_GE(p, last);
      last = p;
    }
    sleepFor(0.4);
    const double wall = since(start), played = clock.position();
    // The device's time is the wall clock's within a buffer and the wait for its thread, and
    // its rate within 3 % (the dummy driver sleeps whole milliseconds per buffer).
    EXPECT_NEAR(played, wall, 0.03 * wall + clock.bufferSeconds() + 0.03)
        << "wall " << wall << " s, played " << played << " s";
  }
}

TEST_F(AudioClockTest, PauseHoldsTheTimeAndSeekSetsIt)
{
  sfae::AudioClock clock(tone(2));
  clock.resume();
  sleepFor(0.3);
  clock.pause();
  EXPECT_FALSE(clock.running());
  const double held = clock.position();
  EXPECT_GT(held, 0.15);
  sleepFor(0.3);
  EXPECT_EQ(clock.position(), held);
  // Resumed, it goes on from where it stopped.
  clock.resume();
  sleepFor(0.2);
  EXPECT_GT(clock.position(), held + 0.1);
  EXPECT_LT(clock.position(), held + 0.35);

  clock.seek(1.25);
  EXPECT_NEAR(clock.position(), 1.25, 1.0 / 22050);
  sleepFor(0.2);
  EXPECT_GT(clock.position(), 1.25 + 0.1);
  EXPECT_LT(clock.position(), 1.25 + 0.35);
  clock.pause();
  clock.seek(0.5);
  EXPECT_NEAR(clock.position(), 0.5, 1.0 / 22050);
  sleepFor(0.1);
  EXPECT_NEAR(clock.position(), 0.5, 1.0 / 22050) << "a paused clock stays where it was sought";
  clock.seek(-3);
  EXPECT_EQ(clock.position(), 0.0);
}

TEST_F(AudioClockTest, GoesOnIntoSilencePastTheRecording)
{
  sfae::AudioClock clock(tone(0.2));
  clock.seek(0.1);
  clock.resume();
  sleepFor(0.5);
  EXPECT_GT(clock.position(), 0.45) << "the clock keeps going after the sound ends";
}

// In a child process: the fallback changes SDL's driver for the rest of the process and says so
// once per process.
TEST(AudioClock, ADriverThatDoesNotOpenFallsBackToTheDummyOneAndSaysSo)
{
  const auto dir = sfae::test::scratchDir("audio_fallback");
  const auto errFile = dir / "stderr.txt";
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    const int fd = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::setenv("SDL_AUDIODRIVER", "no-such-driver", 1);
    int status = 0;
    try
    {
      // One after the other (the dummy driver has one device); the second must not say it again.
      for (int i = 0; i < 2 && status == 0; ++i)
      {
        sfae::AudioClock clock(tone(1));
        clock.resume();
        sleepFor(0.2);
        if (clock.driver() != "dummy" || clock.position() < 0.1) status = 2;
      }
    }
    catch (...)
    {
      status = 3;
    }
    ::_exit(status);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: not on the dummy driver or not running, 3: threw";
  const std::string err = sfae::test::slurpFile(errFile);
  const std::string said = "sfae: no sound device (";
  const auto at = err.find(said);
  EXPECT_NE(at, std::string::npos) << err;
  EXPECT_NE(err.find("the audio clock runs on SDL's dummy driver, without sound"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find(said, at + 1), std::string::npos) << "said more than once: " << err;
}
