// sfae serve: the face a live client drives over a WebSocket (examples/docs/live-protocol.md),
// headless: frames are applied to the deformation as they fall due; with --render the face is
// drawn off screen and the pictures go back to the clients that ask for them; --record writes
// every frame applied to a .fap file when the server stops (SIGINT, SIGTERM, --duration).
#include "sfaeCommand.h"
#include "sfaeFacePipeline.h"
#include "sfaeInterrupt.h"
#include "sfaeLiveRenderer.h"
#include "sfaeLiveSession.h"
#include "sfaeModelOption.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

namespace sfae::app
{
namespace
{
struct ServeOptions
{
  LiveOptions live;
  double duration = 0; ///< s; 0: until SIGINT/SIGTERM
  ModelOption model;
  LookOptions look;
};

int run(const ServeOptions& o)
{
  const std::unique_ptr<FacePipeline> pipeline = o.model.makePipeline();
  std::unique_ptr<LiveRenderer> renderer;
  if (!o.live.server.pictureSize.empty())
    renderer = std::make_unique<LiveRenderer>(*pipeline, o.live.server.pictureSize, o.look);
  installInterruptHandlers();
  LiveSession session(o.live);
  std::cout << "sfae serve: " << session.banner() << std::endl;
  const auto start = std::chrono::steady_clock::now();
  const auto apply = [&](const FapFrame& f)
  {
    pipeline->setFrame(f);
    pipeline->update();
  };
  // After a poll moved the face: drawn only while someone watches, encoded once per format.
  const auto sendPictures = [&]
  {
    const std::vector<std::string> formats = session.pictureFormats();
    if (formats.empty()) return;
    const RgbImage picture = renderer->render();
    for (const std::string& format : formats)
      session.sendPicture(format, encodePicture(picture, format), picture.width, picture.height);
    session.shown();
  };
  while (!interrupted() &&
         (o.duration <= 0 ||
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
              o.duration))
  {
    if (session.poll(apply) && renderer) sendPictures();
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  std::cout << "sfae serve: " << session.finish() << std::endl;
  return interrupted() ? 130 : 0;
}

CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<ServeOptions>();
      CLI::App* cmd = app.add_subcommand(
          "serve", "a WebSocket server through which a live client drives the face (frames as "
                   ".fap lines or JSON, face-standard weights, speech; "
                   "examples/docs/live-protocol.md)");
      opts->live.addTo(cmd, "--port");
      cmd->add_option("--fps", opts->live.speech.fps,
                      "the session's rate: .fap frame numbers, lateness, the recording (default "
                      "25)")
          ->check(CLI::Range(1.0, 1000.0));
      cmd->add_option("--duration", opts->duration, "stop after this many seconds")
          ->check(CLI::Range(0.0, 1e7));
      cmd->add_option("--render", opts->live.server.pictureSize,
                      "draw the face off screen at WIDTHxHEIGHT and send the pictures to the "
                      "clients that ask ({\"pictures\": \"jpeg\"} or \"png\"); needs X (xvfb-run)");
      opts->look.addTo(cmd);
      opts->model.addTo(cmd);
      cmd->callback([opts]() { exitStatus() = run(*opts); });
    });
} // namespace
} // namespace sfae::app
