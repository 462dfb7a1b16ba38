#include "sfaeVideoEncoder.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace sfae::app
{
namespace
{

// What ffmpeg said is kept to this many of its last bytes: enough for its error, bounded when
// it prints a warning per frame.
constexpr std::size_t kKeptErrorBytes = 16384;
// The sample rates AAC (ffmpeg's encoder) takes; other rates are resampled to 48 kHz.
constexpr int kAacRates[] = {96000, 88200, 64000, 48000, 44100, 32000, 24000,
                             22050, 16000, 12000, 11025, 8000,  7350};

std::string statusText(int status)
{
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

void closeFd(int& fd)
{
  if (fd >= 0) ::close(fd);
  fd = -1;
}

} // namespace

std::string findOnPath(const std::string& program)
{
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (std::size_t at = 0; at <= dirs.size();)
  {
    const std::size_t end = std::min(dirs.find(':', at), dirs.size());
    const std::string dir = end == at ? "." : dirs.substr(at, end - at);
    const std::string candidate = dir + "/" + program;
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    at = end + 1;
  }
  return "";
}

std::string frameRateText(double fps)
{
  char text[64];
  const double whole = std::round(fps);
  const double ntsc = std::round(fps * 1.001);
  if (std::abs(fps - whole) < 1e-9)
    std::snprintf(text, sizeof text, "%.0f", whole);
  else if (std::abs(fps * 1.001 - ntsc) < 1e-6 && ntsc >= 1)
    std::snprintf(text, sizeof text, "%.0f/1001", ntsc * 1000); // 29.97: 30000/1001
  else
    std::snprintf(text, sizeof text, "%.10g", fps);
  return text;
}

VideoEncoder::VideoEncoder(const std::string& ffmpeg, const std::string& path,
                           const VideoSettings& settings, const std::string& shownAs)
    : ShownAs(shownAs), Settings(settings)
{
  const std::string size = std::to_string(settings.width) + "x" + std::to_string(settings.height);
  Arguments = {ffmpeg, "-hide_banner", "-nostdin", "-nostats", "-loglevel", "error", "-y",
               // The frames: raw RGB at the stream's rate, from our pipe.
               "-f", "rawvideo", "-pixel_format", "rgb24", "-video_size", size, "-framerate",
               frameRateText(settings.fps), "-i", "pipe:0"};
  if (!settings.audioFile.empty()) Arguments.insert(Arguments.end(), {"-i", settings.audioFile});
  Arguments.insert(Arguments.end(), {"-map", "0:v:0"});
  if (!settings.audioFile.empty()) Arguments.insert(Arguments.end(), {"-map", "1:a:0"});
  // yuv420p is what every player opens; the matrix is BT.709, and the file says so, so players
  // turn it back into the rendered colours (untagged, many would assume BT.601 for small sizes).
  Arguments.insert(Arguments.end(),
                   {"-vf", "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p", "-c:v",
                    "libx264", "-preset", "fast", "-crf", "18", "-colorspace", "bt709",
                    "-color_primaries", "bt709", "-color_trc", "bt709", "-color_range", "tv"});
  if (!settings.audioFile.empty())
  {
    Arguments.insert(Arguments.end(), {"-c:a", "aac", "-b:a", "160k"});
    bool aacRate = false;
    for (const int r : kAacRates)
      aacRate = aacRate || r == settings.audioSampleRate;
    if (!aacRate) Arguments.insert(Arguments.end(), {"-ar", "48000"});
  }
  // The index first, so a player can start before the whole file has arrived.
  Arguments.insert(Arguments.end(), {"-movflags", "+faststart", "-f", "mp4", path});

  std::vector<char*> argv;
  for (auto& a : Arguments)
    argv.push_back(a.data());
  argv.push_back(nullptr);

  int input[2] = {-1, -1}, errors[2] = {-1, -1}, execStatus[2] = {-1, -1};
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (::pipe2(input, O_CLOEXEC) != 0 || ::pipe2(errors, O_CLOEXEC) != 0 ||
      ::pipe2(execStatus, O_CLOEXEC) != 0 || null < 0)
  {
    const int e = errno;
    for (int fd : {input[0], input[1], errors[0], errors[1], execStatus[0], execStatus[1], null})
      if (fd >= 0) ::close(fd);
    throw std::runtime_error(shownAs + ": cannot start ffmpeg: " + std::strerror(e));
  }
  // A write to a pipe whose reader has gone must be an error (EPIPE) we report, not the signal
  // that ends sfae without a word.
  struct sigaction ignore = {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGPIPE, &ignore, &PreviousSigpipe);
  const pid_t parent = ::getpid();
  Pid = ::fork();
  if (Pid == 0)
  {
    // Only async-signal-safe calls from here to exec: the parent has other threads.
    // A process group of its own: Ctrl-C at the terminal reaches sfae alone, which then stops
    // ffmpeg itself, instead of ffmpeg finishing a file nobody will keep.
    ::setpgid(0, 0);
    // And ffmpeg dies with sfae, whatever killed it.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::dup2(input[0], 0);
    ::dup2(null, 1);
    ::dup2(errors[1], 2);
    struct sigaction dfl = {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    for (int sig : {SIGPIPE, SIGINT, SIGTERM})
      ::sigaction(sig, &dfl, nullptr);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execv(argv[0], argv.data());
    const int e = errno;
    [[maybe_unused]] const ssize_t n = ::write(execStatus[1], &e, sizeof e);
    ::_exit(127);
  }
  const int forkErrno = errno;
  ::close(input[0]);
  ::close(errors[1]);
  ::close(execStatus[1]);
  ::close(null);
  Input = input[1];
  if (Pid < 0)
  {
    ::close(Input);
    ::close(errors[0]);
    ::close(execStatus[0]);
    ::sigaction(SIGPIPE, &PreviousSigpipe, nullptr);
    throw std::runtime_error(shownAs + ": cannot start ffmpeg: " + std::strerror(forkErrno));
  }
  // The exec's outcome: end of file when it succeeded (the pipe closes on exec), else its errno.
  int execErrno = 0;
  ssize_t got = 0;
  while ((got = ::read(execStatus[0], &execErrno, sizeof execErrno)) < 0 && errno == EINTR)
  {
  }
  ::close(execStatus[0]);
  if (got > 0)
  {
    ::close(errors[0]);
    closeFd(Input);
    int status = 0;
    ::waitpid(Pid, &status, 0);
    Pid = -1;
    ::sigaction(SIGPIPE, &PreviousSigpipe, nullptr);
    throw std::runtime_error(shownAs + ": cannot run " + ffmpeg + ": " + std::strerror(execErrno));
  }
  const int errorFd = errors[0];
  ErrorReader = std::thread(
      [this, errorFd]
      {
        char buffer[4096];
        for (;;)
        {
          const ssize_t n = ::read(errorFd, buffer, sizeof buffer);
          if (n < 0 && errno == EINTR) continue;
          if (n <= 0) break;
          std::lock_guard<std::mutex> lock(ErrorMutex);
          ErrorText.append(buffer, std::size_t(n));
          if (ErrorText.size() > 2 * kKeptErrorBytes)
            ErrorText.erase(0, ErrorText.size() - kKeptErrorBytes);
        }
        ::close(errorFd);
      });
}

VideoEncoder::~VideoEncoder()
{
  kill();
  ::sigaction(SIGPIPE, &PreviousSigpipe, nullptr);
}

void VideoEncoder::closeInput()
{
  closeFd(Input);
}

int VideoEncoder::wait()
{
  int status = 0;
  while (::waitpid(Pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  Pid = -1;
  if (ErrorReader.joinable()) ErrorReader.join(); // ffmpeg's stderr closed with it
  return status;
}

void VideoEncoder::kill()
{
  closeInput();
  if (Pid > 0)
  {
    ::kill(Pid, SIGKILL);
    wait();
  }
  if (ErrorReader.joinable()) ErrorReader.join();
}

void VideoEncoder::fail(const std::string& what)
{
  std::string said;
  {
    std::lock_guard<std::mutex> lock(ErrorMutex);
    said = ErrorText;
  }
  while (!said.empty() && (said.back() == '\n' || said.back() == '\r'))
    said.pop_back();
  throw std::runtime_error(ShownAs + ": " + what + (said.empty() ? "" : ":\n" + said));
}

void VideoEncoder::writeFrame(const RgbImage& image)
{
  if (image.width != Settings.width || image.height != Settings.height ||
      image.pixels.size() != std::size_t(image.width) * image.height * 3)
    throw std::runtime_error(ShownAs + ": internal error: a frame of another size");
  if (Input < 0) throw std::runtime_error(ShownAs + ": internal error: the encoder was finished");
  const std::size_t row = std::size_t(image.width) * 3;
  Flipped.resize(image.pixels.size());
  for (int y = 0; y < image.height; ++y)
    std::memcpy(&Flipped[std::size_t(image.height - 1 - y) * row], &image.pixels[y * row], row);
  for (std::size_t done = 0; done < Flipped.size();)
  {
    const ssize_t n = ::write(Input, Flipped.data() + done, Flipped.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
    {
      const int e = errno;
      closeInput();
      const int status = wait();
      fail(e == EPIPE ? "ffmpeg stopped during the encode (" + statusText(status) + ")"
                      : std::string("writing to ffmpeg failed: ") + std::strerror(e));
    }
    done += std::size_t(n);
  }
}

void VideoEncoder::finish()
{
  closeInput();
  if (Pid <= 0) throw std::runtime_error(ShownAs + ": internal error: no ffmpeg to finish");
  const int status = wait();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    fail("ffmpeg failed (" + statusText(status) + ")");
}

} // namespace sfae::app
