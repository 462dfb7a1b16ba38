// What `sfae serve` and `sfae view --serve` share: the server's options on the command line,
// the server with the face standards loaded, and the applying side: due frames (and the frames
// of "say" messages) applied in order onto the face's state, recorded for --record, their
// latency measured, the summary printed when the session ends.
#pragma once

#include "sfaeFapSequence.h"
#include "sfaeLiveServer.h"
#include "sfaeShapeSet.h"
#include "sfaeSpeechOptions.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sfae::app
{

struct LiveOptions
{
  LiveServerOptions server;
  std::string tokenFile, record, voice = "en";
  SpeechOptions speech; ///< the session's fps and the speech of "say" messages

  /// --port (named `portOption`: view says --serve), --bind, --token-file, --record, --voice,
  /// and the speech switches; --fps is the caller's.
  void addTo(CLI::App* cmd, const std::string& portOption);
};

class LiveSession
{
public:
  /// Checks the options (a remote bind needs a token, --record a .fap name), loads the shapes,
  /// binds and starts the server. Throws std::runtime_error / InputError.
  explicit LiveSession(const LiveOptions& options);
  ~LiveSession();

  unsigned short port() const;
  /// "ws://ADDR:PORT/", and whether a token is needed, for the first line a user reads.
  std::string banner() const;

  /// Applies every frame due by now, in order, to the face's state (each one recorded), then
  /// runs `apply` once with the new state (the caller deforms, or poses a viewer). Returns
  /// whether any frame was applied.
  bool poll(const std::function<void(const FapFrame&)>& apply);

  /// After the caller drew the frames of the last poll: their latency to the picture.
  void shown();

  /// The picture formats clients asked for (sfae serve --render); empty when nobody watches.
  std::vector<std::string> pictureFormats() const;
  /// Sends a picture of the face as the last poll left it, as one binary message: a JSON line
  /// (frame number and time on the driver's timeline, size, format) and the file's bytes.
  void sendPicture(const std::string& format, const std::string& bytes, int width, int height);

  /// Stops the server, writes the recording, and returns the summary line.
  std::string finish();

private:
  LiveOptions Options;
  ShapeSet Arkit, Facs, Visemes;
  std::unique_ptr<LiveServer> Server;
  FapFrame Current;
  FapSequence Recording;
  std::vector<DueFrame> Spoken;
  std::vector<double> LatencyMs, ShownMs;
  std::vector<double> Unshown; ///< when the frames of the last poll could first apply
  double Start = 0;
  long long LastNumber = 0;       ///< the newest applied frame's place on the timeline
  std::optional<double> LastTime; ///< and its time on the client's timeline, when it had one
  bool Finished = false;

  void record(const FapFrame& f, long long number);
  void say(const DueFrame& f, double now);
};

} // namespace sfae::app
