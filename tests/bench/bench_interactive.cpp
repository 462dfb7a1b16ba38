// Figure 4: the interactive frame rate. The viewer (sfae::FaceViewer, the full pipeline, the FAP
// slider panel, FXAA, multisampling off) in a 1280x720 window under Xvfb; a scripted drag of the
// open_jaw slider back and forth, one mouse move per displayed frame (each move changes the FAP,
// re-runs the pipeline and renders). The drags alternate between Gouraud (the default) and Phong
// shading in an ABBA order (G P P G G P ...), so both modes see the same machine and each gets as
// many opening as closing drags. Reports the frames per second of each drag and the median of
// each mode.
//
//   sfae_bench_interactive [--quick] [--offscreen] [--drags-only] [--moves N]
//   [--drags N] [--json FILE]
#include "bench_common.h"

#include "sfaeFacePipeline.h"
#include "sfaeFaceViewer.h"
#include "sfaeShading.h"
#include "vtkSFAEFapSliderPanel.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace
{
struct Options
{
  int moves = 120; // mouse moves (frames) per drag
  int drags = 7;   // timed drags per shading mode; the median of each is reported
  bool offscreen = false;
  bool dragsOnly = false; // skip the re-render figures (for profiling a drag)
  std::string json;
};

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string
    {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--quick")
      o.moves = 10, o.drags = 1;
    else if (a == "--offscreen")
      o.offscreen = true;
    else if (a == "--drags-only")
      o.dragsOnly = true;
    else if (a == "--moves")
      o.moves = std::max(2, std::atoi(next().c_str()));
    else if (a == "--drags")
      o.drags = std::max(1, std::atoi(next().c_str()));
    else if (a == "--json")
      o.json = next();
    else
      throw std::runtime_error(
          "unknown option " + a +
          " (expected --quick, --offscreen, --drags-only, --moves N, --drags N, --json FILE)");
  }
  return o;
}

// CPU seconds of this process (all threads: llvmpipe rasterises on its own threads), so the
// cost of a frame can be read apart from what other processes take from the cores.
double cpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct RenderCounter
{
  long renders = 0;
  static void onEnd(vtkObject*, unsigned long, void* cd, void*)
  {
    ++static_cast<RenderCounter*>(cd)->renders;
  }
};

// One drag of the knob of slider `row` from t0 to t1 of its travel in `moves` steps; returns
// the seconds it took from the first move to the release.
double drag(sfae::FaceViewer& viewer, int row, double t0, double t1, int moves)
{
  vtkRenderWindowInteractor* iren = viewer.interactor();
  int from[2], to[2];
  viewer.panel()->GetKnobDisplayPosition(row, t0, from);
  viewer.panel()->GetKnobDisplayPosition(row, t1, to);
  iren->SetEventInformation(from[0], from[1], 0, 0);
  iren->MouseMoveEvent();
  iren->LeftButtonPressEvent();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 1; k <= moves; ++k)
  {
    const int x = from[0] + (to[0] - from[0]) * k / moves;
    iren->SetEventInformation(x, from[1], 0, 0);
    iren->MouseMoveEvent();
  }
  iren->LeftButtonReleaseEvent();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
// Median renders per second of `runs` runs of `renders` back-to-back Render() calls.
double rerenderRate(vtkRenderWindow* window, int runs, int renders)
{
  std::vector<double> rates;
  for (int r = 0; r < runs; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < renders; ++k)
      window->Render();
    rates.push_back(
        renders / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return sfaebench::median(rates);
}
// The scene's background (FaceScene's BackgroundCache prop): part of every frame.
bool isBackground(vtkProp* p)
{
  return p->IsA("BackgroundCache") != 0;
}
// rerenderRate with only the props `show` accepts visible. The widgets make their
// representations visible again as they render, so the props are hidden before every render.
double rerenderRateShowing(vtkRenderWindow* window, int runs, int renders,
                           std::function<bool(vtkProp*)> show)
{
  struct Hide
  {
    vtkRenderWindow* window;
    std::function<bool(vtkProp*)> show;
    static void onStart(vtkObject*, unsigned long, void* cd, void*)
    {
      auto* h = static_cast<Hide*>(cd);
      vtkRendererCollection* renderers = h->window->GetRenderers();
      renderers->InitTraversal();
      while (vtkRenderer* r = renderers->GetNextItem())
      {
        vtkPropCollection* props = r->GetViewProps();
        props->InitTraversal();
        while (vtkProp* p = props->GetNextProp())
          if (!h->show(p)) p->VisibilityOff();
      }
    }
  } hide{window, std::move(show)};
  // What is visible now is put back afterwards (the overlays stay off, the face on).
  std::vector<std::pair<vtkSmartPointer<vtkProp>, int>> visible;
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* r = renderers->GetNextItem())
  {
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp())
      visible.emplace_back(p, p->GetVisibility());
  }
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&hide);
  cb->SetCallback(&Hide::onStart);
  const unsigned long tag = window->AddObserver(vtkCommand::StartEvent, cb);
  const double rate = rerenderRate(window, runs, renders);
  window->RemoveObserver(tag);
  for (const auto& [p, v] : visible)
    p->SetVisibility(v);
  return rate;
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    const Options o = parse(argc, argv);
    if (!std::getenv("DISPLAY") || !*std::getenv("DISPLAY"))
    {
      std::cerr << "sfae_bench_interactive: no X display; run it under xvfb-run -a -s \"-screen 0 "
                   "1280x1024x24\"\n";
      return 2;
    }
    sfae::FacePipeline pipeline;
    sfae::ViewerOptions vo;
    vo.width = 1280;
    vo.height = 720;
    vo.offscreen = o.offscreen;
    sfae::FaceViewer viewer(pipeline, vo);
    viewer.panel()->SetPage(2); // jaw, chin, inner lips: open_jaw is row 0
    RenderCounter counter;
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(&counter);
    cb->SetCallback(&RenderCounter::onEnd);
    viewer.window()->AddObserver(vtkCommand::EndEvent, cb);

    // Per shading mode: the drags' frame rates and CPU per frame, then the re-render figures.
    struct Mode
    {
      sfae::ShadingMode shading;
      std::vector<double> fps, cpuPerFrame;
      long renders = 0, moves = 0;
      double renderMed = 0, faceMed = 0;
    };
    Mode modes[2] = {{sfae::ShadingMode::Gouraud, {}, {}}, {sfae::ShadingMode::Phong, {}, {}}};
    // A press on the tube away from the knob makes the knob jump there and does not drag it
    // (vtkSliderWidget's Jump mode), so every drag starts where the knob is: first a press at
    // t = 0.1 puts it there, then the drags go back and forth.
    drag(viewer, 0, 0.1, 0.1, 1);
    // Warm-up of each mode: shaders compiled, buffers allocated, caches warm; there and back.
    for (Mode& m : modes)
    {
      viewer.setShading(m.shading);
      drag(viewer, 0, 0.1, 0.9, std::max(4, o.moves / 4));
      drag(viewer, 0, 0.9, 0.1, std::max(4, o.moves / 4));
    }
    for (int d = 0; d < 2 * o.drags; ++d)
    {
      Mode& m = modes[(d + 1) / 2 % 2]; // G P P G G P ...
      if (viewer.shading() != m.shading) viewer.setShading(m.shading);
      const long before = counter.renders;
      const double cpu0 = cpuSeconds();
      // Back and forth, so the face opens and closes.
      const double s =
          d % 2 ? drag(viewer, 0, 0.9, 0.1, o.moves) : drag(viewer, 0, 0.1, 0.9, o.moves);
      m.fps.push_back(o.moves / s);
      m.cpuPerFrame.push_back((cpuSeconds() - cpu0) / o.moves);
      m.renders += counter.renders - before;
      m.moves += o.moves;
    }
    // The re-render figures are frames of a drag: the viewer skips FXAA while a slider moves.
    viewer.scene().renderer()->UseFXAAOff();
    for (Mode& m : modes)
    {
      if (o.dragsOnly) break;
      viewer.setShading(m.shading);
      // The same window re-rendered with nothing changed: the renderer's share of a frame.
      m.renderMed = rerenderRate(viewer.window(), o.drags, o.moves);
      // The face alone (the 3D actors, over the background).
      m.faceMed =
          rerenderRateShowing(viewer.window(), o.drags, o.moves,
                              [](vtkProp* p) { return p->IsA("vtkActor") || isBackground(p); });
    }
    viewer.setShading(sfae::ShadingMode::Gouraud);
    // Nothing shown: what a displayed frame costs with nothing in it (background, VTK's
    // framebuffer blits, the swap to the X server), the ceiling of any frame rate in this window.
    const double emptyMed =
        o.dragsOnly ? 0.0 : rerenderRateShowing(viewer.window(), o.drags, o.moves, isBackground);
    std::printf("interactive: %s, 1280x720, %s, %d drags of %d moves per shading mode:",
                sfaebench::machineLine().c_str(), o.offscreen ? "offscreen" : "Xvfb window",
                o.drags, o.moves);
    for (const Mode& m : modes)
      std::printf(" %s median %.1f fps (%.2f renders per move, %.1f ms CPU per frame; re-render "
                  "alone %.1f fps, the face alone %.1f fps);",
                  sfae::shadingModeName(m.shading), sfaebench::median(m.fps),
                  m.moves ? double(m.renders) / m.moves : 0.0,
                  sfaebench::median(m.cpuPerFrame) * 1e3, m.renderMed, m.faceMed);
    std::printf(" empty window %.1f fps\n", emptyMed);
    if (!o.json.empty())
    {
      std::ofstream out(o.json);
      out << "{";
      // Gouraud, the default, keeps the unsuffixed keys; Phong's have the suffix _phong.
      for (const Mode& m : modes)
      {
        const std::string sfx = m.shading == sfae::ShadingMode::Gouraud ? "" : "_phong";
        out << "\"fps_median" << sfx << "\": " << sfaebench::median(m.fps) << ", \"fps" << sfx
            << "\": [";
        for (size_t i = 0; i < m.fps.size(); ++i)
          out << (i ? ", " : "") << m.fps[i];
        out << "], \"renders_per_move" << sfx
            << "\": " << (m.moves ? double(m.renders) / m.moves : 0.0)
            << ", \"render_only_fps_median" << sfx << "\": " << m.renderMed
            << ", \"face_only_fps_median" << sfx << "\": " << m.faceMed << ", \"cpu_ms_per_frame"
            << sfx << "\": " << sfaebench::median(m.cpuPerFrame) * 1e3 << ", ";
      }
      out << "\"empty_window_fps_median\": " << emptyMed << ", \"width\": 1280, \"height\": 720"
          << ", \"offscreen\": " << (o.offscreen ? "true" : "false") << ", \"machine\": \""
          << sfaebench::machineLine() << "\"}\n";
      if (!out) throw std::runtime_error(o.json + ": cannot write");
    }
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "sfae_bench_interactive: error: " << e.what() << "\n";
    return 1;
  }
}
