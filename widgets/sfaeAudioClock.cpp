#include "sfaeAudioClock.h"

#define SDL_MAIN_HANDLED
#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <mutex>
#include <stdexcept>

namespace sfae
{
namespace
{

using Clock = std::chrono::steady_clock;

/// About 40-60 ms: a power of two (SDL 2.26's dummy driver overruns its buffer for other
/// lengths), and long enough that its wait between requests, rounded down to whole milliseconds
/// and overshot by the scheduler, stays within about 1 % of the buffer's real length.
Uint16 bufferFrames(int rate)
{
  int n = 256;
  while (n < rate / 25 && n < 16384)
    n *= 2;
  return Uint16(n);
}

} // namespace

struct AudioClock::Device
{
  WavAudio Audio;
  SDL_AudioDeviceID Id = 0;
  SDL_AudioSpec Spec{};
  std::string Driver;

  mutable std::mutex Mutex;
  long long Cursor = 0;       ///< the next sample frame the device gets
  long long LastStart = 0;    ///< the first frame of the buffer the device last took
  long long LastCount = 0;    ///< its frames
  Clock::time_point LastTime; ///< when it took it
  bool Fresh = true; ///< no buffer taken since the last seek or resume: the time is Cursor's
  bool Running = false;

  static void feed(void* self, Uint8* stream, int bytes)
  {
    static_cast<Device*>(self)->fill(reinterpret_cast<std::int16_t*>(stream), bytes);
  }

  void fill(std::int16_t* out, int bytes)
  {
    const auto ch = std::size_t(Audio.channels);
    const long long frames = bytes / static_cast<long long>(sizeof(std::int16_t) * ch);
    const long long have = static_cast<long long>(Audio.frameCount());
    std::lock_guard<std::mutex> lock(Mutex);
    const long long from = std::min(Cursor, have);
    const long long copied = std::clamp(have - from, 0LL, frames);
    if (copied > 0)
      std::memcpy(out, &Audio.samples[std::size_t(from) * ch],
                  std::size_t(copied) * ch * sizeof(std::int16_t));
    std::memset(out + copied * ch, 0, std::size_t(frames - copied) * ch * sizeof(std::int16_t));
    LastStart = Cursor;
    LastCount = frames;
    LastTime = Clock::now();
    Cursor += frames;
    Fresh = false;
  }

  /// Opens the default output device of the driver SDL picks; "" on success, else SDL's reason.
  std::string open()
  {
    if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) return SDL_GetError();
    SDL_AudioSpec want{};
    want.freq = Audio.sampleRate;
    want.format = AUDIO_S16SYS;
    want.channels = Uint8(Audio.channels);
    want.samples = bufferFrames(Audio.sampleRate);
    want.callback = &Device::feed;
    want.userdata = this;
    // No changes allowed: SDL converts rate, format and channels for the device, so the
    // samples go in as they are.
    Id = SDL_OpenAudioDevice(nullptr, 0, &want, &Spec, 0);
    if (Id == 0)
    {
      const std::string why = SDL_GetError();
      SDL_QuitSubSystem(SDL_INIT_AUDIO);
      return why.empty() ? "no audio device" : why;
    }
    const char* driver = SDL_GetCurrentAudioDriver();
    Driver = driver ? driver : "";
    return "";
  }
};

AudioClock::AudioClock(WavAudio audio) : D(std::make_unique<Device>())
{
  if (audio.sampleRate <= 0 || audio.channels <= 0 || audio.channels > 8)
    throw std::runtime_error("the audio clock needs 1 to 8 channels at a positive sample rate");
  D->Audio = std::move(audio);
  const std::string why = D->open();
  if (!why.empty())
  {
    // Override: SDL_AUDIODRIVER in the environment (a driver that failed) would win otherwise.
    SDL_SetHintWithPriority(SDL_HINT_AUDIODRIVER, "dummy", SDL_HINT_OVERRIDE);
    const std::string dummyWhy = D->open();
    if (!dummyWhy.empty())
      throw std::runtime_error("no audio device (" + why +
                               "), and SDL's dummy driver failed too (" + dummyWhy + ")");
    static std::once_flag said;
    std::call_once(said,
                   [&why]
                   {
                     std::cerr << "sfae: no sound device (" << why
                               << "): the audio clock runs on SDL's dummy driver, without "
                                  "sound\n";
                   });
  }
}

AudioClock::~AudioClock()
{
  SDL_CloseAudioDevice(D->Id); // waits for a callback in progress
  SDL_QuitSubSystem(SDL_INIT_AUDIO);
}

void AudioClock::resume()
{
  {
    std::lock_guard<std::mutex> lock(D->Mutex);
    if (D->Running) return;
    D->Running = true;
    D->Fresh = true;
  }
  SDL_PauseAudioDevice(D->Id, 0);
}

void AudioClock::pause()
{
  // After this returns no callback runs (SDL locks the device to pause it), so the time is
  // taken where it stopped.
  SDL_PauseAudioDevice(D->Id, 1);
  const double at = position();
  std::lock_guard<std::mutex> lock(D->Mutex);
  D->Running = false;
  // Up to the next whole sample, never down: the clock must not step back behind a time already
  // read while it ran (rounding to the nearest sample did, by up to half a sample).
  D->Cursor = (long long)std::ceil(at * D->Audio.sampleRate);
  D->Fresh = true;
}

bool AudioClock::running() const
{
  std::lock_guard<std::mutex> lock(D->Mutex);
  return D->Running;
}

void AudioClock::seek(double seconds)
{
  std::lock_guard<std::mutex> lock(D->Mutex);
  D->Cursor = std::llround(std::max(0.0, seconds) * D->Audio.sampleRate);
  D->Fresh = true;
}

double AudioClock::position() const
{
  std::lock_guard<std::mutex> lock(D->Mutex);
  const double rate = D->Audio.sampleRate;
  if (D->Fresh) return double(D->Cursor) / rate;
  const double since = std::chrono::duration<double>(Clock::now() - D->LastTime).count();
  const double played = std::min(since * rate, double(D->LastCount));
  return (double(D->LastStart) + std::max(0.0, played)) / rate;
}

double AudioClock::duration() const
{
  return D->Audio.duration();
}

std::string AudioClock::driver() const
{
  return D->Driver;
}

double AudioClock::bufferSeconds() const
{
  return D->Spec.freq > 0 ? double(D->Spec.samples) / D->Spec.freq : 0;
}

} // namespace sfae
