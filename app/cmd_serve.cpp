// sfae serve: the face a live client drives over a WebSocket (examples/docs/live-protocol.md).
// Frames are applied to the deformation as they fall due; --record writes every frame applied
// to a .fap file when the server stops (SIGINT, SIGTERM, --duration).
#include "sfaeCommand.h"
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeEspeak.h"
#include "sfaeFacePipeline.h"
#include "sfaeFapFile.h"
#include "sfaeInterrupt.h"
#include "sfaeLiveServer.h"
#include "sfaeModelOption.h"
#include "sfaeShapeSet.h"
#include "sfaeSpeechOptions.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <thread>

namespace sfae::app
{
namespace
{
struct ServeOptions
{
  LiveServerOptions server;
  std::string tokenFile, record, voice = "en";
  double duration = 0; ///< s; 0: until SIGINT/SIGTERM
  ModelOption model;
  SpeechOptions speech;
};

bool isLoopback(const std::string& bind)
{
  return bind == "127.0.0.1" || bind == "::1" || bind.rfind("127.", 0) == 0;
}

std::string readToken(const std::string& path)
{
  std::string t = readWholeFile(path, "a token file (one line, the secret)");
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r' || t.back() == ' '))
    t.pop_back();
  if (t.size() < 16 || t.find_first_of(" \t\r\n&?#") != std::string::npos)
    throw InputError(path, 1,
                     "expected a token of at least 16 characters without spaces, '&', '?' or '#'");
  return t;
}

/// The frame a due message leaves the face in: a hold frame keeps what it does not send.
FapFrame applied(const FapFrame& current, const live::LiveMessage& m)
{
  if (!m.hold) return m.frame;
  FapFrame f = current;
  for (int n = 1; n <= kNumFaps; ++n)
    if (m.frame.mask[n - 1])
    {
      f.value[n - 1] = m.frame.value[n - 1];
      f.markSent(n);
    }
  if (m.frame.mask[0]) f.viseme = m.frame.viseme;
  if (m.frame.mask[1]) f.expression = m.frame.expression;
  return f;
}

double percentile(std::vector<double> v, double p)
{
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

int run(ServeOptions o)
{
  if (!o.tokenFile.empty()) o.server.token = readToken(o.tokenFile);
  if (!isLoopback(o.server.bind) && o.server.token.empty())
    throw std::runtime_error("--bind " + o.server.bind +
                             ": a server others can reach needs --token-file (the clients send "
                             "the token with ?token= or Authorization: Bearer)");
  if (!o.record.empty() && lowercaseExtension(o.record) != ".fap")
    throw std::runtime_error(o.record + ": --record writes a .fap file");
  o.server.fps = o.speech.fps;
  const std::unique_ptr<FacePipeline> pipeline = o.model.makePipeline();
  const ShapeSet arkit = loadShapeSet(ShapeStandard::Arkit);
  const ShapeSet facs = loadShapeSet(ShapeStandard::Facs);
  const ShapeSet visemes = loadShapeSet(ShapeStandard::Visemes);
  live::MessageContext context;
  context.fps = o.server.fps;
  context.arkit = &arkit;
  context.facs = &facs;
  context.visemes = &visemes;

  installInterruptHandlers();
  LiveServer server(o.server, context);
  server.start();
  std::cout << "sfae serve: listening on ws://" << o.server.bind << ":" << server.port() << "/"
            << (o.server.token.empty() ? "" : " (a token is needed)") << std::endl;

  FapSequence recording;
  recording.fps = o.server.fps;
  recording.name = "sfae serve";
  FapFrame current;
  std::vector<double> latency; // ms, arrival to deformed mesh
  std::vector<DueFrame> spoken; // frames of a "say", due one after another
  const double start = steadySeconds();
  const auto record = [&](const FapFrame& f, long long number)
  {
    if (o.record.empty() || number < 0) return;
    FapFrame r = f;
    r.frameNumber = int(std::min<long long>(number, 2147483647));
    if (!recording.frames.empty() && recording.frames.back().frameNumber >= r.frameNumber)
    {
      if (recording.frames.back().frameNumber == r.frameNumber) recording.frames.back() = r;
      return; // out of order on the session's timeline: not a frame of the stream
    }
    recording.frames.push_back(r);
  };
  while (!interrupted() && (o.duration <= 0 || steadySeconds() - start < o.duration))
  {
    const double now = steadySeconds();
    std::vector<DueFrame> due = server.takeDue(now);
    for (auto it = spoken.begin(); it != spoken.end() && it->due <= now;)
    {
      due.push_back(std::move(*it));
      it = spoken.erase(it);
    }
    for (DueFrame& f : due)
    {
      if (f.message.kind == live::LiveMessage::Kind::Say)
      {
        // The speech's own frames, due from now at the session's rate.
        speech::EspeakOptions eo;
        eo.voice = f.message.voice.empty() ? o.voice : f.message.voice;
        try
        {
          const speech::Speech s = speech::speakWithEspeak(f.message.say, eo);
          const FapSequence seq = o.speech.animate(s.track, s.audio.duration(), "say", nullptr);
          for (const FapFrame& frame : seq.frames)
          {
            DueFrame d;
            d.message.frame = frame;
            d.arrival = f.arrival;
            d.due = now + frame.frameNumber / seq.fps;
            d.frameNumber = std::llround((d.due - start) * o.server.fps);
            spoken.push_back(d);
          }
        }
        catch (const std::exception& e)
        {
          std::cerr << "sfae serve: say: " << e.what() << "\n";
        }
        continue;
      }
      current = applied(current, f.message);
      pipeline->setFrame(current);
      pipeline->update();
      latency.push_back((steadySeconds() - f.arrival) * 1e3);
      record(current, f.frameNumber);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  server.stop();
  const LiveStats st = server.stats();
  if (!o.record.empty())
  {
    recording.declaredFrames = (long long)recording.frames.size();
    writeFapFile(o.record, recording);
  }
  std::cout << std::fixed << std::setprecision(2) << "sfae serve: " << st.clients
            << " client(s), " << st.received << " message(s), " << latency.size()
            << " frame(s) applied, " << st.refused << " refused, " << st.late << " late, "
            << st.notDriver << " from a client not driving, " << st.rateLimited
            << " over the rate; arrival to deformed mesh: median " << percentile(latency, 0.5)
            << " ms, 99th percentile " << percentile(latency, 0.99) << " ms";
  if (!o.record.empty()) std::cout << "; recorded " << recording.size() << " frames to " << o.record;
  std::cout << std::endl;
  return interrupted() ? 130 : 0;
}

CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<ServeOptions>();
      CLI::App* cmd = app.add_subcommand(
          "serve", "a WebSocket server a live client drives the face through (frames as .fap "
                   "lines or JSON, face-standard weights, speech; examples/docs/live-protocol.md)");
      cmd->add_option("--port", opts->server.port, "the port (default 8642; 0: any free one)");
      cmd->add_option("--bind", opts->server.bind,
                      "the address to listen on (default 127.0.0.1; any other needs --token-file)");
      cmd->add_option("--token-file", opts->tokenFile,
                      "a file holding the secret clients must send (?token= or Authorization: "
                      "Bearer)");
      cmd->add_option("--record", opts->record, "write every frame applied to this .fap file");
      cmd->add_option("--fps", opts->speech.fps,
                      "the session's rate: .fap frame numbers, lateness, the recording (default "
                      "25)")
          ->check(CLI::Range(1.0, 1000.0));
      cmd->add_option("--duration", opts->duration, "stop after this many seconds")
          ->check(CLI::Range(0.0, 1e7));
      cmd->add_option("--voice", opts->voice, "the voice of \"say\" messages (default en)");
      opts->model.addTo(cmd);
      opts->speech.addTo(cmd);
      cmd->callback([opts]() { exitStatus() = run(*opts); });
    });
} // namespace
} // namespace sfae::app
