#include "sfaeLiveSession.h"

#include "sfaeDiagnostics.h"
#include "sfaeEspeak.h"
#include "sfaeFapFile.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace sfae::app
{
namespace
{
bool isLoopback(const std::string& bind)
{
  return bind == "::1" || bind.rfind("127.", 0) == 0;
}

std::string readToken(const std::string& path)
{
  std::string t = readWholeFile(path, "a token file (one line, the secret)");
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r' || t.back() == ' '))
    t.pop_back();
  if (t.size() < 16 || t.find_first_of(" \t\r\n&?#%+") != std::string::npos)
    throw InputError(path, 1,
                     "expected a token of at least 16 characters, without spaces or any of "
                     "& ? # % +");
  return t;
}

/// The face after a due message: a hold frame keeps what it does not send, any other returns it
/// to neutral (the .fap reader's Hold and Zero policies).
FapFrame applied(const FapFrame& current, const live::LiveMessage& m)
{
  FapFrame f = m.frame;
  fillUnsent(f, current, m.hold ? UnmaskedPolicy::Hold : UnmaskedPolicy::Zero);
  return f;
}

double percentile(std::vector<double> v, double p)
{
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}
} // namespace

void LiveOptions::addTo(CLI::App* cmd, const std::string& portOption)
{
  cmd->add_option(portOption, server.port, "the WebSocket port (default 8642; 0: any free one)");
  cmd->add_option("--bind", server.bind,
                  "the address to listen on (default 127.0.0.1; any other needs --token-file)");
  cmd->add_option("--token-file", tokenFile,
                  "a file holding the secret clients must send (?token= or Authorization: Bearer)");
  cmd->add_option("--record", record, "write every frame applied to this .fap file");
  cmd->add_option("--voice", voice, "the voice of \"say\" messages (default en)");
  speech.addTo(cmd);
}

LiveSession::LiveSession(const LiveOptions& options) : Options(options)
{
  if (!Options.tokenFile.empty()) Options.server.token = readToken(Options.tokenFile);
  if (!isLoopback(Options.server.bind) && Options.server.token.empty())
    throw std::runtime_error("--bind " + Options.server.bind +
                             ": a server others can reach needs --token-file (clients send the "
                             "token with ?token= or Authorization: Bearer)");
  if (!Options.record.empty() && lowercaseExtension(Options.record) != ".fap")
    throw std::runtime_error(Options.record + ": --record writes a .fap file");
  Options.server.fps = Options.speech.fps;
  Arkit = loadShapeSet(ShapeStandard::Arkit);
  Facs = loadShapeSet(ShapeStandard::Facs);
  Visemes = loadShapeSet(ShapeStandard::Visemes);
  live::MessageContext context;
  context.fps = Options.server.fps;
  context.arkit = &Arkit;
  context.facs = &Facs;
  context.visemes = &Visemes;
  Server = std::make_unique<LiveServer>(Options.server, context);
  Recording.fps = Options.server.fps;
  Recording.name = "sfae serve";
  Start = steadySeconds();
  Server->start();
}

LiveSession::~LiveSession()
{
  if (Server) Server->stop();
}

unsigned short LiveSession::port() const
{
  return Server->port();
}

std::string LiveSession::banner() const
{
  return "listening on ws://" + Options.server.bind + ":" + std::to_string(port()) + "/" +
         (Options.server.token.empty() ? "" : " (a token is needed)");
}

void LiveSession::record(const FapFrame& f, long long number)
{
  if (Options.record.empty() || number < 0 || number > 2147483647) return;
  FapFrame r = f;
  r.frameNumber = int(number);
  if (!Recording.frames.empty() && Recording.frames.back().frameNumber >= r.frameNumber)
  {
    // Two frames on one frame of the timeline: the later one is what showed.
    if (Recording.frames.back().frameNumber == r.frameNumber) Recording.frames.back() = r;
    return;
  }
  Recording.frames.push_back(r);
}

void LiveSession::say(const DueFrame& f, double now)
{
  speech::EspeakOptions eo;
  eo.voice = f.message.voice.empty() ? Options.voice : f.message.voice;
  try
  {
    const speech::Speech s = speech::speakWithEspeak(f.message.say, eo);
    const FapSequence seq = Options.speech.animate(s.track, s.audio.duration(), "say", nullptr);
    for (const FapFrame& frame : seq.frames)
    {
      DueFrame d;
      d.message.frame = frame;
      d.arrival = 0; // made here: no client's latency
      d.due = now + frame.frameNumber / seq.fps;
      d.frameNumber = std::llround((d.due - Start) * Options.server.fps);
      Spoken.push_back(d);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "sfae serve: say: " << e.what() << "\n";
  }
}

bool LiveSession::poll(const std::function<void(const FapFrame&)>& apply)
{
  const double now = steadySeconds();
  std::vector<DueFrame> due = Server->takeDue(now);
  const auto firstLater =
      std::find_if(Spoken.begin(), Spoken.end(), [now](const DueFrame& d) { return d.due > now; });
  std::move(Spoken.begin(), firstLater, std::back_inserter(due));
  Spoken.erase(Spoken.begin(), firstLater);
  // Every due frame changes the state and is recorded; the face is posed once, with the last
  // state, so a display slower than the stream shows the newest frame instead of falling behind.
  std::vector<double> since;
  for (const DueFrame& f : due)
  {
    if (f.message.kind == live::LiveMessage::Kind::Say)
    {
      say(f, now);
      continue;
    }
    Current = applied(Current, f.message);
    // What the face holds is what it showed: held values are recorded as sent.
    record(Current.definedAsSent(), f.frameNumber);
    LastNumber = f.frameNumber;
    LastTime = f.message.time;
    // Latency: from when the frame could first apply (its arrival, or its due time when it came
    // early) to the face's new state. Spoken frames were made here: no client's latency.
    if (f.arrival > 0) since.push_back(std::max(f.arrival, f.due));
  }
  const bool any =
      !due.empty() && std::any_of(due.begin(), due.end(),
                                  [](const DueFrame& f)
                                  { return f.message.kind == live::LiveMessage::Kind::Frame; });
  if (!any) return false;
  apply(Current);
  const double done = steadySeconds();
  for (double t : since)
    LatencyMs.push_back((done - t) * 1e3);
  Unshown.insert(Unshown.end(), since.begin(), since.end());
  return any;
}

void LiveSession::shown()
{
  const double now = steadySeconds();
  for (double t : Unshown)
    ShownMs.push_back((now - t) * 1e3);
  Unshown.clear();
}

std::vector<std::string> LiveSession::pictureFormats() const
{
  return Server->pictureFormats();
}

void LiveSession::sendPicture(const std::string& format, const std::string& bytes, int width,
                              int height)
{
  std::ostringstream header;
  header.precision(9);
  header << "{\"frame\": " << LastNumber << ", \"t\": ";
  if (LastTime)
    header << *LastTime;
  else
    header << "null";
  header << ", \"width\": " << width << ", \"height\": " << height << ", \"format\": \"" << format
         << "\"}\n";
  auto message = std::make_shared<std::string>(header.str());
  message->append(bytes);
  Server->sendPicture(format, std::move(message));
}

std::string LiveSession::finish()
{
  if (Finished) return {};
  Finished = true;
  Server->stop();
  const LiveStats st = Server->stats();
  if (!Options.record.empty())
  {
    Recording.declaredFrames = (long long)Recording.frames.size();
    writeFapFile(Options.record, Recording);
  }
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << st.clients << " client(s), " << st.received << " message(s), " << LatencyMs.size()
    << " frame(s) applied, " << st.refused << " refused, " << st.late << " late, " << st.notDriver
    << " from a client not driving, " << st.rateLimited
    << " over the rate; latency from arrival (or due time) to the deformed face: median "
    << percentile(LatencyMs, 0.5) << " ms, 99th percentile " << percentile(LatencyMs, 0.99)
    << " ms";
  if (st.picturesSent || st.picturesSkipped)
    s << "; " << st.picturesSent << " picture(s) sent, " << st.picturesSkipped
      << " skipped for a slow client";
  if (!ShownMs.empty())
    s << "; to the rendered picture: median " << percentile(ShownMs, 0.5) << " ms, 99th percentile "
      << percentile(ShownMs, 0.99) << " ms";
  if (!Options.record.empty())
    s << "; recorded " << Recording.size() << " frames to " << Options.record;
  return s.str();
}

} // namespace sfae::app
