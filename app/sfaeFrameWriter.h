// Writes the frames of a batch render on a worker thread, so encoding frame k (PNG deflate is a
// fifth of a frame's cost; an MP4 frame goes down ffmpeg's pipe) runs while the renderer draws
// frame k+1.
#pragma once

#include "sfaeImageOutput.h"

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace sfae::app
{

class FrameWriter
{
public:
  /// What the worker does with each picture: writeImage(image, path) unless told otherwise.
  using Sink = std::function<void(const RgbImage& image, const std::string& path)>;
  FrameWriter();
  explicit FrameWriter(Sink sink);
  /// Waits for the frame in hand; an error it hit is not reported from here (call finish()).
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Hands a picture over; blocks while the previous one is still being written (one frame in
  /// flight bounds memory). Rethrows the error of an earlier write, so a failure stops the run
  /// at the next frame with the message of the file that failed.
  void submit(RgbImage image, std::string path);
  /// Waits until every submitted picture is on disk; rethrows the first error.
  void finish();
  /// Pictures completely written so far.
  std::size_t written() const;

private:
  void work();
  void rethrowError();

  Sink Write;
  mutable std::mutex Mutex;
  std::condition_variable Changed;
  RgbImage Pending;
  std::string PendingPath;
  bool HasPending = false, Busy = false, Stop = false;
  std::size_t Written = 0;
  std::exception_ptr Error;
  std::thread Worker;
};

} // namespace sfae::app
