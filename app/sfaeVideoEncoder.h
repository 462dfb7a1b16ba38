// H.264 MP4 output of `sfae render`: the rendered frames go as raw RGB down a pipe into Debian's
// ffmpeg program (a child process), which encodes them (libx264, yuv420p, BT.709) and muxes an
// AAC track from a WAV file. ffmpeg's messages are kept and shown only when it fails.
#pragma once

#include "sfaeImageOutput.h"

#include <sys/types.h>

#include <csignal>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sfae::app
{

/// The full name of `program` in a folder of PATH (executable, a regular file), "" when none.
std::string findOnPath(const std::string& program);

/// A frame rate as ffmpeg reads it: "25", "30000/1001", "12.5".
std::string frameRateText(double fps);

struct VideoSettings
{
  int width = 0, height = 0; ///< even: 4:2:0 chroma halves both
  double fps = 25;
  std::string audioFile; ///< a WAV file to mux as AAC ("" for a silent video)
  int audioSampleRate = 0;
};

/// One ffmpeg process writing one MP4 file. The caller writes to a temporary name and renames it
/// when finish() returns: an encode that is abandoned (destroyed before finish(), an error, an
/// interrupt) kills ffmpeg and leaves the temporary to its owner to remove.
class VideoEncoder
{
public:
  /// Starts `ffmpeg` writing `path`; messages name `shownAs`. Throws std::runtime_error when the
  /// process cannot be started.
  VideoEncoder(const std::string& ffmpeg, const std::string& path, const VideoSettings& settings,
               const std::string& shownAs);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Sends one frame (rows bottom to top, as VTK reads them back; the video's first row is the
  /// top one). Throws std::runtime_error, with what ffmpeg said, when ffmpeg has stopped.
  void writeFrame(const RgbImage& image);
  /// Ends the input and waits for ffmpeg to write the file; throws when it failed.
  void finish();

  /// The ffmpeg command line, for messages and tests.
  const std::vector<std::string>& arguments() const { return Arguments; }

private:
  void closeInput();
  int wait();
  void kill();
  [[noreturn]] void fail(const std::string& what);

  std::string ShownAs;
  VideoSettings Settings;
  std::vector<std::string> Arguments;
  pid_t Pid = -1;
  int Input = -1;
  std::thread ErrorReader;
  mutable std::mutex ErrorMutex;
  std::string ErrorText;
  std::vector<unsigned char> Flipped;
  struct sigaction PreviousSigpipe;
};

} // namespace sfae::app
