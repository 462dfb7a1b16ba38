#include "sfaeFrameWriter.h"

#include <utility>

namespace sfae::app
{

FrameWriter::FrameWriter() : FrameWriter(writeImage) {}

FrameWriter::FrameWriter(Sink sink) : Write(std::move(sink)), Worker([this] { this->work(); }) {}

FrameWriter::~FrameWriter()
{
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Changed.wait(lock, [this] { return !this->HasPending && !this->Busy; });
    this->Stop = true;
  }
  this->Changed.notify_all();
  this->Worker.join();
}

void FrameWriter::rethrowError()
{
  if (this->Error) std::rethrow_exception(std::exchange(this->Error, nullptr));
}

void FrameWriter::submit(RgbImage image, std::string path)
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  this->Changed.wait(lock, [this] { return !this->HasPending || this->Error; });
  this->rethrowError();
  this->Pending = std::move(image);
  this->PendingPath = std::move(path);
  this->HasPending = true;
  lock.unlock();
  this->Changed.notify_all();
}

void FrameWriter::finish()
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  this->Changed.wait(lock, [this] { return !this->HasPending && !this->Busy; });
  this->rethrowError();
}

std::size_t FrameWriter::written() const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return this->Written;
}

void FrameWriter::work()
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  for (;;)
  {
    this->Changed.wait(lock, [this] { return this->HasPending || this->Stop; });
    if (!this->HasPending) return; // stopping with nothing left
    RgbImage image = std::move(this->Pending);
    std::string path = std::move(this->PendingPath);
    this->HasPending = false;
    this->Busy = true;
    lock.unlock();
    this->Changed.notify_all(); // submit() may hand over the next picture now
    std::exception_ptr error;
    try
    {
      this->Write(image, path);
    }
    catch (...)
    {
      error = std::current_exception();
    }
    lock.lock();
    this->Busy = false;
    if (error)
    {
      if (!this->Error) this->Error = error;
    }
    else
      ++this->Written;
    this->Changed.notify_all();
  }
}

} // namespace sfae::app
