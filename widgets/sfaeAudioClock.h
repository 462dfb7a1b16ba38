// The sound of a FAP stream as the viewer's clock: a WAV's samples played through an SDL2 audio
// device (an audio callback feeds them), and the playback time taken from the samples the device
// has consumed, so the face follows the sound rather than the wall clock.
//
// The time is the start of the buffer the device last asked for plus the time since it asked,
// never more than that buffer's length: between two requests it moves smoothly (a buffer is
// 40-60 ms, longer than a frame), and when the device stops consuming, the clock stops with it.
// Past the end of the recording the device plays silence and the clock goes on, so a stream
// longer than its sound keeps its own length.
//
// Where no sound device opens (a headless machine, no sound server), SDL's "dummy" driver takes
// the samples at the real rate without playing them; the clock then works the same, silently,
// and says so once on stderr. SDL_AUDIODRIVER chooses the driver as SDL documents.
#pragma once

#include "SFAEWidgetsModule.h"
#include "sfaeWavFile.h"

#include <memory>
#include <string>

namespace sfae
{

class SFAEWIDGETS_EXPORT AudioClock
{
public:
  /// Opens an audio device for `audio`, paused at time 0. Throws std::runtime_error when not even
  /// the dummy driver opens, or the audio has no channels or rate.
  explicit AudioClock(WavAudio audio);
  ~AudioClock();
  AudioClock(const AudioClock&) = delete;
  AudioClock& operator=(const AudioClock&) = delete;

  /// Starts (or goes on) playing from position().
  void resume();
  /// Stops the device; position() holds where it was.
  void pause();
  bool running() const;
  /// Moves the playback to `seconds` from the start of the audio (negative: 0).
  void seek(double seconds);
  /// Seconds of the audio played so far (beyond duration() when it went on into silence).
  double position() const;
  double duration() const;

  /// The SDL audio driver in use ("pulseaudio", "alsa", "dummy", ...).
  std::string driver() const;
  /// The device's buffer: how far apart its requests for samples are, in seconds.
  double bufferSeconds() const;

private:
  struct Device;
  std::unique_ptr<Device> D;
};

} // namespace sfae
