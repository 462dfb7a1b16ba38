// The WebSocket side of `sfae serve` (examples/docs/live-protocol.md): it accepts clients (on
// 127.0.0.1 unless told otherwise, a token checked in the handshake when one is set), reads
// their messages within the size and rate limits, answers what it refuses, lets one client
// drive at a time, and hands the frames it accepts, each with the time it is due, to the loop
// that applies them (takeDue), and sends rendered pictures to the clients that asked for them.
// Boost.Beast over Asio: one thread and io_context per connection, reads and writes asynchronous
// on it, so pictures are written while the connection reads.
#pragma once

#include "sfaeLiveMessage.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sfae::app
{

struct LiveServerOptions
{
  std::string bind = "127.0.0.1";
  unsigned short port = 8642; ///< 0: any free port (port() says which)
  std::string token;          ///< required of clients when not empty
  double fps = 25;            ///< the session's rate (.fap frame numbers, lateness)
  std::size_t maxBytes = 64 * 1024;
  double maxRate = 240;    ///< messages a second per client
  double driverIdle = 2.0; ///< s without a frame after which another client may drive
  double maxAhead = 1.0;   ///< s a frame may arrive before it is due
  std::size_t maxQueued = 120;
  int maxClients = 16;
  /// "WxH" when the server renders the face and sends the pictures clients ask for; empty: it
  /// renders none and refuses {"pictures": ...}.
  std::string pictureSize;
};

/// A frame the server accepted, for the applying loop.
struct DueFrame
{
  live::LiveMessage message;
  double due = 0;     ///< s on the server's clock (steadySeconds) when it applies
  double arrival = 0; ///< s on the server's clock when it arrived
  /// The frame's place on the session's timeline (what --record numbers it): the client's time
  /// times fps for a timed frame, the arrival's for an untimed one.
  long long frameNumber = 0;
};

struct LiveStats
{
  std::uint64_t received = 0, applied = 0, refused = 0, late = 0, notDriver = 0, rateLimited = 0,
                ahead = 0, clients = 0, rejectedHandshakes = 0, picturesSent = 0,
                picturesSkipped = 0;
};

/// Seconds on the steady clock the server measures with.
double steadySeconds();

class LiveServer
{
public:
  /// Binds and listens (throws std::runtime_error naming the address when it cannot); start()
  /// begins accepting.
  LiveServer(const LiveServerOptions& options, const live::MessageContext& context);
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  unsigned short port() const { return Port; }
  void start();
  /// Stops accepting, closes every connection and joins the threads. Idempotent.
  void stop();

  /// The accepted frames due by `now`, in order of their due time; frames whose time passed by
  /// more than a frame before they arrived were dropped on arrival (LiveStats::late).
  std::vector<DueFrame> takeDue(double now);
  LiveStats stats() const;

  /// The picture formats clients asked for ("jpeg", "png"); empty when nobody wants pictures.
  std::vector<std::string> pictureFormats() const;
  /// Sends a rendered picture (one binary message) to every client that asked for `format`. A
  /// client still taking an earlier picture gets this one in place of any not yet started, so a
  /// slow client skips pictures instead of piling them up.
  void sendPicture(const std::string& format, std::shared_ptr<const std::string> message);

private:
  struct Impl;
  std::unique_ptr<Impl> I;
  unsigned short Port = 0;
};

} // namespace sfae::app
