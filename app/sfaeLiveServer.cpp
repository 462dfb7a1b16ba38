#include "sfaeLiveServer.h"

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include <sys/socket.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace sfae::app
{
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

double steadySeconds()
{
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

namespace
{
/// `s` as a JSON string. Client bytes that are not UTF-8 (quoted in an error) become U+FFFD.
std::string jsonString(const std::string& s)
{
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// The token a handshake carries: "?token=" in the target or "Authorization: Bearer".
std::string tokenOf(const http::request<http::empty_body>& req)
{
  const auto auth = req[http::field::authorization];
  if (auth.substr(0, 7) == "Bearer ") return std::string(auth.substr(7));
  const std::string target(req.target());
  const auto q = target.find('?');
  if (q == std::string::npos) return {};
  std::istringstream query(target.substr(q + 1));
  for (std::string pair; std::getline(query, pair, '&');)
    if (pair.rfind("token=", 0) == 0) return pair.substr(6);
  return {};
}

/// Compares without stopping at the first difference (no timing hint of how much matched).
bool sameToken(const std::string& a, const std::string& b)
{
  unsigned diff = unsigned(a.size() ^ b.size());
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i)
    diff |= unsigned((i < a.size() ? a[i] : 0) ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}
} // namespace

namespace
{
/// One client's connection after its handshake. Every operation on its stream runs on its own
/// io_context, driven by the connection's thread; other threads hand it pictures with post().
struct Connection : std::enable_shared_from_this<Connection>
{
  struct Outgoing
  {
    enum class Type
    {
      Text,
      Picture,
      Close
    } type;
    std::shared_ptr<const std::string> data;
  };

  int id = 0; ///< set once, before the connection's thread starts
  net::io_context io;
  std::optional<websocket::stream<tcp::socket>> ws;
  beast::flat_buffer buffer;
  std::deque<Outgoing> out; ///< out.front() is being written while `writing`
  bool writing = false, closing = false;
  /// A client that sends without reading its replies is not read from while this many wait:
  /// what waits for it stays bounded, as a blocking write would keep it.
  static constexpr std::size_t kMaxWaiting = 64;
  bool readPaused = false;
  std::function<void()> resumeReading;
  std::uint64_t count = 0; ///< messages read
  double bucket = 0, last = 0;
  /// What this client asked for; read by other threads, written on `io`.
  std::atomic<int> pictures{0}; ///< 0: none, 1: jpeg, 2: png

  void send(Outgoing o)
  {
    if (closing) return;
    if (o.type == Outgoing::Type::Picture)
    {
      // At most one picture waits: a newer one takes the place of one not yet started.
      for (auto it = out.begin() + (writing ? 1 : 0); it != out.end(); ++it)
        if (it->type == Outgoing::Type::Picture)
        {
          it->data = std::move(o.data);
          ++skipped;
          return;
        }
    }
    if (o.type == Outgoing::Type::Close) closing = true;
    out.push_back(std::move(o));
    if (!writing) writeNext();
  }

  void writeNext()
  {
    if (out.empty())
    {
      writing = false;
      return;
    }
    writing = true;
    auto self = shared_from_this();
    const Outgoing& o = out.front();
    if (o.type == Outgoing::Type::Close)
    {
      ws->async_close(websocket::close_reason(websocket::close_code::too_big, *o.data),
                      [self](beast::error_code) { self->out.clear(); });
      return;
    }
    ws->binary(o.type == Outgoing::Type::Picture);
    ws->async_write(net::buffer(*o.data),
                    [self](beast::error_code ec, std::size_t)
                    {
                      if (ec)
                      {
                        self->out.clear();
                        self->writing = false;
                        return; // the read side sees the connection end too
                      }
                      if (self->out.front().type == Outgoing::Type::Picture) ++self->sent;
                      self->out.pop_front();
                      if (self->readPaused && self->out.size() < kMaxWaiting / 2)
                      {
                        self->readPaused = false;
                        self->resumeReading();
                      }
                      self->writeNext();
                    });
  }

  std::uint64_t sent = 0, skipped = 0; ///< pictures, on `io`
};
} // namespace

struct LiveServer::Impl
{
  LiveServerOptions options;
  live::MessageContext context;
  net::io_context io;
  tcp::acceptor acceptor{io};
  std::thread acceptThread;
  std::atomic<bool> stopping{false};

  mutable std::mutex mutex; // everything below
  std::deque<DueFrame> queue;
  LiveStats stats;
  std::map<int, int> sockets;                      // connection id -> native handle, for stop()
  std::map<int, std::shared_ptr<Connection>> open; // after the handshake, for pictures
  struct Session
  {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> done;
  };
  std::vector<Session> sessions;
  int nextId = 1;
  int driver = 0; ///< connection id of the client that drives, 0: none
  double driverLast = 0;
  bool haveOffset = false;
  double offset = 0; ///< server time - client time, fixed by the driver's first timed frame
  double sessionStart = 0;

  /// What the server answers a message with ("" for none), after queueing what it accepts.
  std::string handle(Connection& c, const std::string& text, double arrival)
  {
    const int id = c.id;
    const std::uint64_t count = c.count;
    live::LiveMessage m;
    try
    {
      m = live::parseLiveMessage(text, context);
    }
    catch (const live::MessageError& e)
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++stats.refused;
      return refusal(e.what(), count);
    }
    if (m.kind == live::LiveMessage::Kind::Pictures)
    {
      // Any client may watch; only the driver's frames move the face.
      if (options.pictureSize.empty())
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++stats.refused;
        return refusal("this server renders no pictures (start sfae serve with --render WxH)",
                       count);
      }
      c.pictures = m.pictures.empty() ? 0 : m.pictures == "jpeg" ? 1 : 2;
      return {};
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (driver != 0 && driver != id && arrival - driverLast < options.driverIdle)
    {
      ++stats.notDriver;
      return refusal("another client drives: frames are taken from one client at a time", count);
    }
    if (driver != id)
    {
      driver = id;
      haveOffset = false;
    }
    driverLast = arrival;
    DueFrame f;
    f.arrival = arrival;
    if (m.time)
    {
      if (!haveOffset)
      {
        offset = arrival - *m.time;
        haveOffset = true;
      }
      f.due = *m.time + offset;
      f.frameNumber = std::llround(*m.time * options.fps);
    }
    else
    {
      f.due = arrival;
      f.frameNumber = std::llround((arrival - sessionStart) * options.fps);
    }
    if (arrival - f.due > 1.0 / options.fps)
    {
      ++stats.late;
      return {}; // late: dropped without a word, as a player drops a late frame
    }
    if (f.due - arrival > options.maxAhead || queue.size() >= options.maxQueued)
    {
      ++stats.ahead;
      return refusal("a frame more than " + std::to_string(options.maxAhead) +
                         " s ahead of its time, or too many waiting: send frames as they are due",
                     count);
    }
    f.message = std::move(m);
    // In order of due time; a frame due with one already queued goes after it.
    const auto at = std::upper_bound(queue.begin(), queue.end(), f.due,
                                     [](double d, const DueFrame& q) { return d < q.due; });
    queue.insert(at, std::move(f));
    return {};
  }

  std::string refusal(const std::string& what, std::uint64_t count)
  {
    return "{\"error\": " + jsonString(what) + ", \"message\": " + std::to_string(count) + "}";
  }

  static Connection::Outgoing text(std::string s)
  {
    return {Connection::Outgoing::Type::Text, std::make_shared<const std::string>(std::move(s))};
  }

  void readNext(const std::shared_ptr<Connection>& c)
  {
    c->buffer.clear();
    c->ws->async_read(c->buffer, [this, c](beast::error_code ec, std::size_t) { onRead(c, ec); });
  }

  void onRead(const std::shared_ptr<Connection>& c, beast::error_code ec)
  {
    if (ec == websocket::error::message_too_big)
    {
      // The one message that ends a connection: it is never buffered whole.
      c->send({Connection::Outgoing::Type::Close,
               std::make_shared<const std::string>("a message over " +
                                                   std::to_string(options.maxBytes) + " bytes")});
      return;
    }
    if (ec) return; // closed, vanished, or the server stops
    ++c->count;
    const double now = steadySeconds();
    c->bucket = std::min(options.maxRate, c->bucket + (now - c->last) * options.maxRate);
    c->last = now;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++stats.received;
    }
    std::string reply;
    if (c->bucket < 1)
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++stats.rateLimited;
      reply = refusal("more than " + std::to_string(int(options.maxRate)) + " messages a second",
                      c->count);
    }
    else
    {
      c->bucket -= 1;
      reply = handle(*c, beast::buffers_to_string(c->buffer.data()), now);
    }
    if (!reply.empty()) c->send(text(std::move(reply)));
    if (c->out.size() >= Connection::kMaxWaiting)
      c->readPaused = true; // read again when its replies drain (writeNext)
    else
      readNext(c);
  }

  void session(tcp::socket socket, const std::shared_ptr<Connection>& c)
  {
    try
    {
      beast::flat_buffer buffer;
      http::request_parser<http::empty_body> parser;
      parser.header_limit(8192);
      http::read(socket, buffer, parser);
      const auto& req = parser.get();
      if (!websocket::is_upgrade(req) ||
          (!options.token.empty() && !sameToken(tokenOf(req), options.token)))
      {
        const bool upgrade = websocket::is_upgrade(req);
        http::response<http::string_body> res{
            upgrade ? http::status::unauthorized : http::status::bad_request, req.version()};
        res.set(http::field::content_type, "text/plain");
        res.body() = upgrade ? "sfae serve: a token is needed (?token= or Authorization: Bearer)\n"
                             : "sfae serve: a WebSocket server (ws://)\n";
        res.prepare_payload();
        http::write(socket, res);
        std::lock_guard<std::mutex> lock(mutex);
        ++stats.rejectedHandshakes;
      }
      else
      {
        c->ws.emplace(std::move(socket));
        c->ws->read_message_max(options.maxBytes);
        c->ws->accept(req);
        c->bucket = options.maxRate;
        c->last = steadySeconds();
        std::ostringstream hello;
        hello << "{\"sfae\": \"0.1.0\", \"protocol\": 1, \"fps\": " << options.fps
              << ", \"pictures\": "
              << (options.pictureSize.empty() ? "null" : jsonString(options.pictureSize)) << "}";
        c->send(text(hello.str()));
        {
          std::lock_guard<std::mutex> lock(mutex);
          open[c->id] = c;
        }
        c->resumeReading = [this, w = std::weak_ptr<Connection>(c)]
        {
          if (auto c = w.lock()) readNext(c);
        };
        readNext(c);
        c->io.run();
      }
    }
    catch (const std::exception&)
    {
      // A client that vanished or spoke no HTTP: its connection ends, the server goes on.
    }
    std::lock_guard<std::mutex> lock(mutex);
    stats.picturesSent += c->sent;
    stats.picturesSkipped += c->skipped;
    open.erase(c->id);
    sockets.erase(c->id);
    if (driver == c->id) driver = 0;
  }

  void acceptLoop()
  {
    while (!stopping)
    {
      beast::error_code ec;
      // The socket lives on the connection's own io_context, which its thread runs.
      auto conn = std::make_shared<Connection>();
      tcp::socket socket(conn->io);
      acceptor.accept(socket, ec);
      if (ec || stopping) break;
      std::lock_guard<std::mutex> lock(mutex);
      if (int(sockets.size()) >= options.maxClients)
      {
        socket.close(ec);
        ++stats.rejectedHandshakes;
        continue;
      }
      // Threads of connections that ended are joined here, so a long run does not pile them up.
      for (auto it = sessions.begin(); it != sessions.end();)
        if (*it->done)
        {
          it->thread.join();
          it = sessions.erase(it);
        }
        else
          ++it;
      const int id = nextId++;
      conn->id = id;
      sockets[id] = socket.native_handle();
      ++stats.clients;
      auto done = std::make_shared<std::atomic<bool>>(false);
      sessions.push_back({std::thread(
                              [this, conn, done, s = std::move(socket)]() mutable
                              {
                                session(std::move(s), conn);
                                *done = true;
                              }),
                          done});
    }
  }
};

LiveServer::LiveServer(const LiveServerOptions& options, const live::MessageContext& context)
    : I(std::make_unique<Impl>())
{
  I->options = options;
  I->context = context;
  I->context.maxBytes = options.maxBytes;
  beast::error_code ec;
  const auto address = net::ip::make_address(options.bind, ec);
  if (ec) throw std::runtime_error("--bind " + options.bind + ": not an IP address");
  const tcp::endpoint endpoint(address, options.port);
  I->acceptor.open(endpoint.protocol(), ec);
  if (!ec) I->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) I->acceptor.bind(endpoint, ec);
  if (!ec) I->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("cannot listen on " + options.bind + ":" +
                             std::to_string(options.port) + ": " + ec.message());
  Port = I->acceptor.local_endpoint().port();
  I->sessionStart = steadySeconds();
}

LiveServer::~LiveServer()
{
  stop();
}

void LiveServer::start()
{
  I->acceptThread = std::thread([this] { I->acceptLoop(); });
}

void LiveServer::stop()
{
  if (I->stopping.exchange(true)) return;
  beast::error_code ec;
  // Unblock accept() and every session's read: shutdown() is safe from another thread.
  ::shutdown(I->acceptor.native_handle(), SHUT_RDWR);
  I->acceptor.close(ec);
  if (I->acceptThread.joinable()) I->acceptThread.join();
  std::vector<Impl::Session> sessions;
  {
    std::lock_guard<std::mutex> lock(I->mutex);
    for (const auto& [id, fd] : I->sockets)
      ::shutdown(fd, SHUT_RDWR);
    sessions.swap(I->sessions);
  }
  for (Impl::Session& s : sessions)
    if (s.thread.joinable()) s.thread.join();
}

std::vector<DueFrame> LiveServer::takeDue(double now)
{
  std::lock_guard<std::mutex> lock(I->mutex);
  std::vector<DueFrame> out;
  while (!I->queue.empty() && I->queue.front().due <= now)
  {
    out.push_back(std::move(I->queue.front()));
    I->queue.pop_front();
  }
  I->stats.applied += out.size();
  return out;
}

LiveStats LiveServer::stats() const
{
  std::lock_guard<std::mutex> lock(I->mutex);
  return I->stats;
}

std::vector<std::string> LiveServer::pictureFormats() const
{
  std::lock_guard<std::mutex> lock(I->mutex);
  bool jpeg = false, png = false;
  for (const auto& [id, c] : I->open)
  {
    jpeg = jpeg || c->pictures == 1;
    png = png || c->pictures == 2;
  }
  std::vector<std::string> formats;
  if (jpeg) formats.push_back("jpeg");
  if (png) formats.push_back("png");
  return formats;
}

void LiveServer::sendPicture(const std::string& format, std::shared_ptr<const std::string> message)
{
  const int want = format == "jpeg" ? 1 : format == "png" ? 2 : 0;
  std::lock_guard<std::mutex> lock(I->mutex);
  for (const auto& [id, c] : I->open)
    if (c->pictures == want)
      // The handler holds the connection weakly: one posted after its loop ended stays in its
      // io_context until the connection goes, and must not keep it alive from there.
      net::post(c->io,
                [w = std::weak_ptr<Connection>(c), message]
                {
                  if (auto c = w.lock()) c->send({Connection::Outgoing::Type::Picture, message});
                });
}

} // namespace sfae::app
