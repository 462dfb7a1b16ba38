// sfae view: the interactive viewer (falls back to a rendered picture when there is no display).
#include "sfaeAudioOption.h"
#include "sfaeCommand.h"
#include "sfaeFacePipeline.h"
#include "sfaeFaceViewer.h"
#include "sfaeFrameOptions.h"
#include "sfaeImageOutput.h"
#include "sfaeInterrupt.h"
#include "sfaeKeyBindings.h"
#include "sfaeLiveSession.h"
#include "sfaeLookOptions.h"
#include "sfaeModelOption.h"
#include "vtkSFAEFapSliderPanel.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

namespace sfae::app
{
namespace
{
struct ViewOptions
{
  FrameOptions frame;
  ModelOption model;
  std::string size = "1280x720";
  LookOptions look;
  bool noLoop = false;
  std::string exportPrefix = "sfae_export";
  std::string screenshot;
  std::vector<std::string> overlays;
  int selectFap = 0;
  int page = 0;
  bool help = false;
  AudioOption audio;
  LiveOptions live;
  bool serve = false; ///< --serve PORT was given
};

int run(const ViewOptions& o)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    std::cerr << "sfae: error: no X display (DISPLAY is not set); the viewer needs one.\n"
                 "  For pictures without a screen use: xvfb-run -a sfae render --out face.png\n";
    return 2;
  }
  int w = 1280, h = 720;
  char x = 0;
  if (std::sscanf(o.size.c_str(), "%d%c%d", &w, &x, &h) != 3 || w < 320 || h < 240)
    throw std::runtime_error("--size " + o.size + ": expected WIDTHxHEIGHT, at least 320x240");
  const CameraPreset preset = o.look.cameraPreset();
  const ShadingMode shading = o.look.shadingMode();
  if (o.audio.given() && o.frame.streamFile().empty())
  {
    std::cerr << "sfae: error: --audio " << o.audio.file
              << ": the sound plays with a stream: give --fap FILE (or --anim FILE)\n";
    return 2;
  }
  std::vector<Warning> warnings;
  FapSequence seq;
  StreamSpan span;
  if (o.frame.posed()) seq = o.frame.resolve(&warnings, &span);
  WavAudio audio;
  if (o.audio.given())
    audio =
        o.audio.load(span.fileDuration, seq.fps,
                     "playback keeps the stream's length; the rest of the sound is not heard",
                     "playback keeps the stream's length, silent after the sound ends", warnings);
  for (const auto& wr : warnings)
    std::cerr << wr.text() << "\n";

  std::unique_ptr<FacePipeline> pipeline = o.model.makePipeline();
  ViewerOptions vo;
  vo.width = w;
  vo.height = h;
  vo.camera = preset;
  vo.shading = shading;
  vo.loop = !o.noLoop;
  vo.modelName = o.model.displayName();
  vo.exportPrefix = o.exportPrefix;
  FaceViewer viewer(*pipeline, vo);
  if (!o.frame.streamFile().empty())
    viewer.setSequence(seq, std::filesystem::path(o.frame.streamFile()).filename().string());
  if (o.audio.given())
    viewer.setAudio(audio, span.start);
  else if (!seq.empty())
    viewer.setPose(seq.frames.front()); // posed from --set / --viseme / --expression
  if (o.selectFap) viewer.selectFap(o.selectFap);
  if (o.page) viewer.panel()->SetPage(o.page);
  for (const auto& name : o.overlays)
  {
    const char* names[4] = {"ellipsoids", "weights", "areas", "fps"};
    bool found = false;
    for (int i = 0; i < 4; ++i)
      if (name == names[i])
      {
        viewer.toggleOverlay(Overlay(i));
        found = true;
      }
    if (name == "group")
    {
      viewer.setGroupEllipsoids(true);
      found = true;
    }
    if (!found)
      throw std::runtime_error("--overlay " + name +
                               ": expected ellipsoids, group, weights, areas or fps");
  }
  if (o.help) viewer.toggleHelp();
  if (!o.screenshot.empty())
  {
    // Scripted use and documentation: one picture of the window as it opens, then exit.
    viewer.render();
    writeScreenshot(viewer.window(), o.screenshot);
    std::cout << "wrote " << o.screenshot << "\n";
    return 0;
  }
  struct Tick
  {
    LiveSession* session;
    FaceViewer* viewer;
  };
  std::unique_ptr<LiveSession> live;
  std::unique_ptr<Tick> tick;
  vtkNew<vtkCallbackCommand> onTick;
  if (o.serve)
  {
    // A live client poses the face: the viewer's own playback tick (every 10 ms while the
    // window is open) applies what is due and draws it.
    // Ctrl-C / SIGTERM end the window like its quit key, so --record is written.
    installInterruptHandlers();
    live = std::make_unique<LiveSession>(o.live);
    std::cout << "sfae view: " << live->banner() << std::endl;
    tick = std::make_unique<Tick>(Tick{live.get(), &viewer});
    onTick->SetClientData(tick.get());
    onTick->SetCallback(
        [](vtkObject*, unsigned long, void* cd, void*)
        {
          auto* t = static_cast<Tick*>(cd);
          if (interrupted())
          {
            t->viewer->interactor()->TerminateApp();
            return;
          }
          // setPose draws the new pose itself.
          if (t->session->poll([t](const FapFrame& f) { t->viewer->setPose(f); }))
            t->session->shown();
        });
    viewer.interactor()->AddObserver(vtkCommand::TimerEvent, onTick);
  }
  std::cout << "sfae view: press " << sfae::viewerKeyLabel(sfae::ViewerAction::ToggleHelp)
            << " in the window for the keys\n";
  viewer.run();
  if (live) std::cout << "sfae view: " << live->finish() << std::endl;
  return 0;
}

CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<ViewOptions>();
      CLI::App* cmd =
          app.add_subcommand("view", "interactive viewer with FAP sliders, overlays and playback");
      opts->frame.addTo(cmd, true);
      opts->model.addTo(cmd);
      cmd->add_option("--size", opts->size, "window size WIDTHxHEIGHT (default 1280x720)");
      opts->look.addTo(cmd);
      cmd->add_flag("--no-loop", opts->noLoop, "stop at the end of the FAP file");
      cmd->add_option("--export-prefix", opts->exportPrefix,
                      "file prefix of the export key (" +
                          std::string(sfae::viewerKeyLabel(sfae::ViewerAction::ExportMesh)) + ")");
      cmd->add_option("--screenshot", opts->screenshot,
                      "save the opening window as an image and exit");
      cmd->add_option("--overlay", opts->overlays,
                      "overlays on at start: ellipsoids, group, weights, areas, fps")
          ->delimiter(',');
      cmd->add_option("--select-fap", opts->selectFap, "FAP selected at start")
          ->check(CLI::Range(3, 68));
      cmd->add_option("--page", opts->page, "slider page (FAP group) at start")
          ->check(CLI::Range(1, 10));
      cmd->add_flag("--help-overlay", opts->help, "show the key help at start");
      opts->audio.addTo(cmd, "a WAV file to play with --fap: the face follows its clock");
      opts->live.addTo(cmd, "--serve");
      cmd->callback(
          [opts, cmd]()
          {
            opts->serve = cmd->count("--serve") > 0;
            exitStatus() = run(*opts);
          });
    });
} // namespace
} // namespace sfae::app
