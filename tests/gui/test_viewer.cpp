// The viewer under Xvfb: sliders drive the mesh and the picture, overlays change the pixels they
// should, playback keeps the file's rate, export reads back equal, the neutral frame matches its
// baseline.
#include "sfaeAudioClock.h"
#include "sfaeFacePipeline.h"
#include "sfaeFaceViewer.h"
#include "sfaeFapFile.h"
#include "sfaeKeyBindings.h"
#include "sfaeMeshIO.h"
#include "sfaeWavFile.h"
#include "vtkSFAEFapSliderPanel.h"

#include "viewer_keys.h"
#include "window_shot.h"

#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTesting.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string_view>
#include <thread>

namespace fs = std::filesystem;
using namespace sfae;

using sfae::test::grab;
using sfae::test::Shot;

namespace
{

ViewerOptions testOptions()
{
  ViewerOptions o;
  o.width = 960;
  o.height = 540;
  o.offscreen = true;
  o.exportPrefix = (fs::path(SFAE_BINARY_DIR) / "Testing" / "viewer_export").string();
  fs::create_directories(fs::path(SFAE_BINARY_DIR) / "Testing");
  return o;
}
} // namespace

TEST(Viewer, RecordedSliderDragChangesMeshAndPicture)
{
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, testOptions());
  viewer.panel()->SetPage(2);
  const Shot before = grab(viewer.window());
  vtkNew<vtkPoints> neutral;
  neutral->DeepCopy(pipeline.update()->GetPoints());

  int from[2], to[2];
  viewer.panel()->GetKnobDisplayPosition(0, 0.0, from); // open_jaw
  viewer.panel()->GetKnobDisplayPosition(0, 0.6, to);
  std::ostringstream log;
  log << "# StreamVersion 1.1\n";
  log << "MouseMoveEvent " << from[0] << " " << from[1] << " 0 0 0 0 0\n";
  log << "LeftButtonPressEvent " << from[0] << " " << from[1] << " 0 0 0 0 0\n";
  for (int x = from[0]; x <= to[0]; x += 5)
    log << "MouseMoveEvent " << x << " " << from[1] << " 0 0 0 0 0\n";
  log << "LeftButtonReleaseEvent " << to[0] << " " << to[1] << " 0 0 0 0 0\n";
  sfae::test::playEvents(viewer, log.str());

  EXPECT_NEAR(viewer.panel()->GetFrame()[3], 0.6 * 1080, 30);
  vtkPolyData* out = pipeline.update();
  double maxMove = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    out->GetPoint(i, a);
    neutral->GetPoint(i, b);
    maxMove = std::max(maxMove, std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
  }
  EXPECT_GT(maxMove, 0.5); // the jaw opened by centimetres
  const Shot after = grab(viewer.window());
  EXPECT_GT(after.diff(before, 0.35, 0.1, 0.95, 0.6), 1.0); // the lower face changed
}

TEST(Viewer, EachOverlayTogglesAndChangesPixels)
{
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, testOptions());
  viewer.selectFap(53); // stretch_l_cornerlip_o: an ellipsoid and a weight field
  const Shot base = grab(viewer.window());
  for (Overlay o : {Overlay::Ellipsoids, Overlay::Weights, Overlay::Areas, Overlay::FeaturePoints})
  {
    SCOPED_TRACE(overlayName(o));
    viewer.toggleOverlay(o);
    EXPECT_TRUE(viewer.overlayOn(o));
    const Shot on = grab(viewer.window());
    // Where: the face occupies the middle of the window, right of the slider panel; every
    // overlay changes at least a thousand of its pixels (the ellipsoid of a lip corner is small).
    EXPECT_GT(on.diff(base, 0.35, 0.05, 0.95, 0.95), 0.1);
    EXPECT_GT(on.changed(base), 1000);
    viewer.toggleOverlay(o);
    EXPECT_FALSE(viewer.overlayOn(o));
    const Shot off = grab(viewer.window());
    EXPECT_LT(off.diff(base), 0.05);
  }
}

TEST(Viewer, PlaybackAdvancesAtTheFileRate)
{
  FapSequence seq;
  seq.fps = 10;
  for (int i = 0; i < 30; ++i)
  {
    FapFrame f;
    f.frameNumber = i;
    f.set(3, 20.0 * i);
    seq.frames.push_back(f);
  }
  FacePipeline pipeline;
  ViewerOptions o = testOptions();
  o.loop = false;
  FaceViewer viewer(pipeline, o);
  viewer.setSequence(seq, "ramp");
  EXPECT_TRUE(viewer.playing());
  EXPECT_EQ(viewer.frameIndex(), 0u);
  viewer.advance(0.55); // 5.5 frames at 10 fps
  EXPECT_EQ(viewer.frameIndex(), 5u);
  EXPECT_DOUBLE_EQ(viewer.panel()->GetFrame()[3], 100.0); // sliders show the frame's values
  viewer.advance(1.0);
  EXPECT_EQ(viewer.frameIndex(), 15u);
  viewer.advance(10.0);
  EXPECT_EQ(viewer.frameIndex(), 29u);
  EXPECT_FALSE(viewer.playing()); // no loop: stops at the end
  viewer.step(-3);
  EXPECT_EQ(viewer.frameIndex(), 26u);
  EXPECT_NE(viewer.statusText().find("frame 27/30"), std::string::npos);

  // Wall-clock playback through the event loop: about one second at 10 fps. One observer runs
  // before the viewer's own tick and notes the time the tick starts (when the viewer reads its
  // clock); one runs after it and notes the frame that tick chose. The tick's render is left
  // out, so a slow build (the sanitizers) or a loaded machine still compares like with like.
  viewer.setFrameIndex(0);
  viewer.play();
  struct Watch
  {
    FaceViewer* viewer;
    std::chrono::steady_clock::time_point start, tickStart, last;
    std::size_t frameAtLast = 0;
  } watch{&viewer, std::chrono::steady_clock::now(), {}, {}, 0};
  vtkNew<vtkCallbackCommand> before, after;
  before->SetClientData(&watch);
  before->SetCallback([](vtkObject*, unsigned long, void* cd, void*)
                      { static_cast<Watch*>(cd)->tickStart = std::chrono::steady_clock::now(); });
  after->SetClientData(&watch);
  after->SetCallback(
      [](vtkObject* caller, unsigned long, void* cd, void*)
      {
        auto* w = static_cast<Watch*>(cd);
        w->last = w->tickStart;
        w->frameAtLast = w->viewer->frameIndex();
        if (std::chrono::steady_clock::now() - w->start > std::chrono::milliseconds(1000))
          static_cast<vtkRenderWindowInteractor*>(caller)->TerminateApp();
      });
  viewer.interactor()->AddObserver(vtkCommand::TimerEvent, before, 10.0);
  viewer.interactor()->AddObserver(vtkCommand::TimerEvent, after, -1.0);
  viewer.run();
  const double elapsed = std::chrono::duration<double>(watch.last - watch.start).count();
  EXPECT_GT(elapsed, 0.5);
  EXPECT_NEAR(double(watch.frameAtLast), elapsed * 10, 2.5);
}

namespace
{
/// open_jaw rising 20 per frame at 10 fps.
FapSequence rampSequence(int frames)
{
  FapSequence seq;
  seq.fps = 10;
  for (int i = 0; i < frames; ++i)
  {
    FapFrame f;
    f.frameNumber = i;
    f.set(3, 20.0 * i);
    seq.frames.push_back(f);
  }
  return seq;
}

WavAudio toneOf(double seconds)
{
  WavAudio a;
  a.sampleRate = 22050;
  a.samples.resize(std::size_t(seconds * a.sampleRate));
  for (std::size_t i = 0; i < a.samples.size(); ++i)
    a.samples[i] = std::int16_t(8000 * std::sin(i * 0.125));
  return a;
}

/// Runs the viewer's event loop for about `seconds` of wall-clock time. `before` runs before
/// each of the viewer's ticks, `after` after it (the tick's render left out); each gets the
/// seconds since the loop started.
void runFor(FaceViewer& viewer, double seconds, std::function<void(double)> before,
            std::function<void(double)> after)
{
  struct Hooks
  {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    double seconds;
    std::function<void(double)> before, after;
    double now() const
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } hooks{std::chrono::steady_clock::now(), seconds, std::move(before), std::move(after)};
  vtkNew<vtkCallbackCommand> first, last;
  first->SetClientData(&hooks);
  first->SetCallback(
      [](vtkObject*, unsigned long, void* cd, void*)
      {
        auto* h = static_cast<Hooks*>(cd);
        if (h->before) h->before(h->now());
      });
  last->SetClientData(&hooks);
  last->SetCallback(
      [](vtkObject* caller, unsigned long, void* cd, void*)
      {
        auto* h = static_cast<Hooks*>(cd);
        if (h->after) h->after(h->now());
        if (h->now() > h->seconds) static_cast<vtkRenderWindowInteractor*>(caller)->TerminateApp();
      });
  const unsigned long a = viewer.interactor()->AddObserver(vtkCommand::TimerEvent, first, 10.0);
  const unsigned long b = viewer.interactor()->AddObserver(vtkCommand::TimerEvent, last, -1.0);
  viewer.run();
  viewer.interactor()->RemoveObserver(a);
  viewer.interactor()->RemoveObserver(b);
}
} // namespace

// With a sound, the viewer's clock is its audio device (SDL's dummy driver here, which takes the
// samples at the real rate without a sound card): every tick shows the frame in effect at the
// time the device has played, the sound starts with the event loop and stops with it.
TEST(Viewer, PlaybackFollowsTheAudioClock)
{
  ::setenv("SDL_AUDIODRIVER", "dummy", 1);
  const FapSequence seq = rampSequence(30);
  FacePipeline pipeline;
  ViewerOptions o = testOptions();
  o.loop = false;
  FaceViewer viewer(pipeline, o);
  viewer.setSequence(seq, "ramp");
  viewer.setAudio(toneOf(3.0));
  AudioClock* clock = viewer.audioClock();
  ASSERT_NE(clock, nullptr);
  EXPECT_EQ(clock->driver(), "dummy");
  EXPECT_NE(viewer.statusText().find("| audio"), std::string::npos) << viewer.statusText();
  EXPECT_TRUE(viewer.playing());
  EXPECT_FALSE(clock->running()) << "the sound waits for the event loop";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(clock->position(), 0.0);

  // The clock is read inside the tick, between the two observers: the frame shown is the one in
  // effect somewhere between the clock's time before and after.
  double before = 0, wallAtEnd = 0;
  int ticks = 0, wrong = 0;
  runFor(
      viewer, 1.0, [&](double) { before = clock->position(); },
      [&](double wall)
      {
        const double after = clock->position();
        const std::size_t f = viewer.frameIndex();
        ++ticks;
        if ((f < seq.frameAtTime(before) || f > seq.frameAtTime(after) ||
             viewer.playbackTime() < before || viewer.playbackTime() > after) &&
            ++wrong <= 3)
          ADD_FAILURE() << "tick " << ticks << ": frame " << f << ", playback time "
                        << viewer.playbackTime() << ", clock " << before << " .. " << after;
        wallAtEnd = wall;
      });
  EXPECT_GT(ticks, 20);
  EXPECT_FALSE(clock->running()) << "the sound stops with the event loop";
  const double played = clock->position();
  // The device's time against the wall clock: at most a buffer and a scheduling delay behind,
  // and the rate within a few percent.
  EXPECT_GT(played, 0.5);
  EXPECT_NEAR(played, wallAtEnd, 0.05 * wallAtEnd + clock->bufferSeconds() + 0.05);
  EXPECT_EQ(viewer.frameIndex(), seq.frameAtTime(viewer.playbackTime()));
  // The last tick read the clock before its render; the loop ended after it.
  EXPECT_LE(viewer.playbackTime(), played);
  EXPECT_GT(viewer.playbackTime(), played - 0.2);
  const std::size_t shown = viewer.frameIndex();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(clock->position(), played) << "the clock holds while the loop is not running";
  EXPECT_EQ(viewer.frameIndex(), shown);
}

// Pausing stops the sound and the face together, and playing goes on from there; a seek (a
// frame chosen, a step, the first frame) moves the sound to the frame's time; at the end the
// sound loops back with the face, or stops with it.
TEST(Viewer, PauseSeekAndLoopMoveTheSoundWithTheFace)
{
  ::setenv("SDL_AUDIODRIVER", "dummy", 1);
  const FapSequence seq = rampSequence(30);
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, testOptions()); // loops
  viewer.setSequence(seq, "ramp");
  viewer.setAudio(toneOf(3.0));
  AudioClock* clock = viewer.audioClock();
  ASSERT_NE(clock, nullptr);

  // Paused inside the loop at 0.4 s, played again at 0.8 s.
  double pausedAt = -1;
  std::size_t pausedFrame = 0;
  int heldTicks = 0;
  runFor(viewer, 1.2, nullptr,
         [&](double wall)
         {
           if (pausedAt < 0 && wall > 0.4)
           {
             viewer.pause();
             pausedAt = clock->position();
             pausedFrame = viewer.frameIndex();
             EXPECT_FALSE(clock->running());
           }
           else if (pausedAt >= 0 && wall < 0.8)
           {
             ++heldTicks;
             EXPECT_EQ(clock->position(), pausedAt) << "paused, the sound's clock holds";
             EXPECT_EQ(viewer.frameIndex(), pausedFrame) << "paused, the face holds";
           }
           else if (pausedAt >= 0 && !viewer.playing())
           {
             viewer.play();
             EXPECT_TRUE(clock->running());
           }
         });
  EXPECT_GT(heldTicks, 10);
  EXPECT_GT(pausedAt, 0.2);
  // 0.4 s after the play: from where it paused, not from where the wall clock would be.
  EXPECT_NEAR(clock->position(), pausedAt + 0.4, 0.15);
  EXPECT_EQ(viewer.frameIndex(), seq.frameAtTime(viewer.playbackTime()));

  // Seeks with the keys, outside the loop (the sound is paused, its time set).
  sfae::test::pressKey(viewer, "space", ' ');
  EXPECT_FALSE(viewer.playing());
  viewer.setFrameIndex(20);
  EXPECT_DOUBLE_EQ(clock->position(), 2.0);
  sfae::test::pressKey(viewer, "Left");
  EXPECT_EQ(viewer.frameIndex(), 19u);
  EXPECT_NEAR(clock->position(), 1.9, 1.0 / 22050);
  sfae::test::pressKey(viewer, "Right");
  sfae::test::pressKey(viewer, "Right");
  EXPECT_NEAR(clock->position(), 2.1, 1.0 / 22050);
  sfae::test::pressKey(viewer, "Home");
  EXPECT_EQ(clock->position(), 0.0);
  viewer.advance(0.5); // paused: no change
  EXPECT_EQ(clock->position(), 0.0);

  // Looping: from 2.8 s of a 3 s stream, 0.5 s later both are back near 0.3 s.
  viewer.setFrameIndex(28);
  viewer.play();
  runFor(viewer, 0.5, nullptr, nullptr);
  EXPECT_LT(viewer.frameIndex(), 8u);
  EXPECT_GT(clock->position(), 0.05);
  EXPECT_LT(clock->position(), 0.75);
  EXPECT_EQ(viewer.frameIndex(), seq.frameAtTime(viewer.playbackTime()));

  // Without looping, the sound stops at the end with the face.
  sfae::test::pressKey(viewer, "l", 'l');
  viewer.setFrameIndex(28);
  viewer.play();
  runFor(viewer, 0.5, nullptr, nullptr);
  EXPECT_FALSE(viewer.playing());
  EXPECT_EQ(viewer.frameIndex(), 29u);
  EXPECT_FALSE(clock->running());

  // A sound that starts before the stream (a --frames selection): its time is the stream's
  // plus the offset.
  viewer.setAudio(toneOf(5.0), 1.5);
  viewer.setFrameIndex(5);
  EXPECT_DOUBLE_EQ(viewer.audioClock()->position(), 2.0);
}

// Viewers that are built, rendered and destroyed without running their event loops (a program
// that exports only) must not break the event loop of a later viewer in the same process, and a
// viewer's loop must run again after it ended. VTK 9.1's X interactor kept destroyed interactors
// on its list of live ones (the next loop crashed on them) and dropped a finished one from it
// (its second loop returned at once). Two viewers are destroyed so that at least one freed
// interactor is not reused at the same address.
TEST(Viewer, EventLoopRunsAfterOtherViewersWereDestroyedAndRunsTwice)
{
  {
    FacePipeline pipelineA, pipelineB;
    FaceViewer a(pipelineA, testOptions()), b(pipelineB, testOptions());
    a.window()->Render();
    b.window()->Render();
  }
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, testOptions());
  int ticks = 0;
  vtkNew<vtkCallbackCommand> stop;
  stop->SetClientData(&ticks);
  stop->SetCallback(
      [](vtkObject* caller, unsigned long, void* cd, void*)
      {
        if (++*static_cast<int*>(cd) % 3 == 0)
          static_cast<vtkRenderWindowInteractor*>(caller)->TerminateApp();
      });
  viewer.interactor()->AddObserver(vtkCommand::TimerEvent, stop, -1.0);
  viewer.run();
  EXPECT_EQ(ticks, 3) << "the viewer's event loop ran its timer and ended";
  viewer.run();
  EXPECT_EQ(ticks, 6) << "the same viewer's event loop ran a second time";
}

TEST(Viewer, ExportedFilesReadBackEqual)
{
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, testOptions());
  viewer.panel()->SetFapValue(53, 200);
  pipeline.setFap(53, 200);
  const std::string vtp = viewer.exportCurrentMesh();
  vtkPolyData* mesh = pipeline.update();
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(vtp.c_str());
  r->Update();
  vtkPolyData* back = r->GetOutput();
  ASSERT_EQ(back->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  ASSERT_EQ(back->GetNumberOfPolys(), mesh->GetNumberOfPolys());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); i += 7)
  {
    double a[3], b[3];
    mesh->GetPoint(i, a);
    back->GetPoint(i, b);
    ASSERT_EQ(a[0], b[0]);
    ASSERT_EQ(a[1], b[1]);
    ASSERT_EQ(a[2], b[2]);
  }
  for (const char* name :
       {"FeaturePoint", "SpecificArea", "Part", "BaseColor", "Normals", "Displacement"})
  {
    SCOPED_TRACE(name);
    vtkDataArray* a = mesh->GetPointData()->GetArray(name);
    vtkDataArray* b = back->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); i += 11)
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
        ASSERT_EQ(a->GetComponent(i, c), b->GetComponent(i, c));
  }
  EXPECT_NE(back->GetFieldData()->GetAbstractArray("SpecificAreaNames"), nullptr);
  const std::string base = vtp.substr(0, vtp.size() - 4);
  vtkNew<vtkPolyDataReader> lr;
  lr->SetFileName((base + ".vtk").c_str());
  lr->Update();
  EXPECT_EQ(lr->GetOutput()->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_NE(lr->GetOutput()->GetPointData()->GetArray("FeaturePoint"), nullptr);
  vtkNew<vtkPLYReader> pr;
  pr->SetFileName((base + ".ply").c_str());
  pr->Update();
  EXPECT_EQ(pr->GetOutput()->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_EQ(pr->GetOutput()->GetNumberOfPolys(), mesh->GetNumberOfPolys());
}

namespace
{
/// Height of feature point `code` (group * 100 + index) in the pipeline's current output.
double featurePointY(FacePipeline& pipeline, int code)
{
  vtkPolyData* mesh = pipeline.update();
  vtkDataArray* fp = mesh->GetPointData()->GetArray("FeaturePoint");
  for (vtkIdType i = 0; fp && i < fp->GetNumberOfTuples(); ++i)
    if (int(fp->GetComponent(i, 0)) == code) return mesh->GetPoint(i)[1];
  ADD_FAILURE() << "no feature point " << code;
  return 0;
}
} // namespace

// The viewer playing a file shows what the decoding options say (sfae view --unmasked hold): in
// unmasked_hold.fap frame 1 leaves open_jaw unmasked, and frame 3 sends nothing after frame 2's
// viseme. Its 's' key saves what it shows, held values included.
TEST(Viewer, PlaysWhatTheDecodingOptionsSay)
{
  const std::string file = std::string(SFAE_TEST_DATA) + "/unmasked_hold.fap";
  FapReadOptions hold;
  hold.unmasked = UnmaskedPolicy::Hold;
  double chin[2][2] = {}; // [zero, hold][frame 0, frame 1]
  for (int held = 0; held < 2; ++held)
  {
    FacePipeline pipeline;
    ViewerOptions o = testOptions();
    FaceViewer viewer(pipeline, o);
    viewer.setSequence(readFapFile(file, held ? hold : FapReadOptions{}).sequence, "hold");
    viewer.pause();
    for (int k = 0; k < 2; ++k)
    {
      viewer.setFrameIndex(std::size_t(k));
      chin[held][k] = featurePointY(pipeline, 201);
    }
    if (held)
    {
      viewer.setFrameIndex(3);
      const fs::path saved = fs::path(SFAE_BINARY_DIR) / "test_tmp" / "viewer_hold_pose.fap";
      fs::create_directories(saved.parent_path());
      viewer.saveFap(saved.string());
      const FapSequence back = readFapFile(saved.string()).sequence; // read with zero
      ASSERT_EQ(back.size(), 1u);
      EXPECT_EQ(back.value(0, 3), 300.0) << "the held jaw is saved";
      EXPECT_EQ(back.value(0, 4), 60.0);
      EXPECT_TRUE(back.frames[0].mask[0]);
      EXPECT_EQ(back.frames[0].viseme.select1, 7) << "the held viseme is saved";
    }
  }
  EXPECT_LT(chin[0][0], chin[0][1] - 0.1) << "zero: the jaw closes in frame 1";
  EXPECT_NEAR(chin[1][1], chin[1][0], 1e-3) << "hold: the jaw stays open in frame 1";
}

TEST(Viewer, NeutralFrameMatchesBaseline)
{
  FacePipeline pipeline;
  ViewerOptions o = testOptions();
  o.width = 640;
  o.height = 480;
  FaceViewer viewer(pipeline, o);
  viewer.panel()->SetEnabled(false);
  viewer.render();
  vtkNew<vtkTesting> t;
  const std::string baseline = std::string(SFAE_TEST_DATA) + "/baseline/viewer_neutral.png";
  const std::string tmp = (fs::path(SFAE_BINARY_DIR) / "Testing").string();
  t->AddArgument("-V");
  t->AddArgument(baseline.c_str());
  t->AddArgument("-T");
  t->AddArgument(tmp.c_str());
  t->SetRenderWindow(viewer.window());
  EXPECT_EQ(t->RegressionTest(0.15), vtkTesting::PASSED)
      << "rendered image in " << tmp << "/viewer_neutral.png";
}

TEST(Viewer, KeysDriveOverlaysPagesAndCamera)
{
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, testOptions());
  auto press = [&](const char* keysym, int code) { sfae::test::pressKey(viewer, keysym, code); };

  press("w", 'w');
  EXPECT_TRUE(viewer.overlayOn(Overlay::Weights));
  press("a", 'a');
  EXPECT_TRUE(viewer.overlayOn(Overlay::Areas));
  press("e", 'e'); // VTK's own style would exit here
  EXPECT_TRUE(viewer.overlayOn(Overlay::Ellipsoids));
  press("f", 'f');
  EXPECT_TRUE(viewer.overlayOn(Overlay::FeaturePoints));
  press("w", 'w');
  EXPECT_FALSE(viewer.overlayOn(Overlay::Weights));
  const int page = viewer.panel()->GetPage();
  press("Next", 0);
  EXPECT_EQ(viewer.panel()->GetPage(), page % 10 + 1);
  press("Prior", 0);
  EXPECT_EQ(viewer.panel()->GetPage(), page);
  press("2", '2');
  EXPECT_EQ(viewer.scene().camera(), CameraPreset::Side);
  press("3", '3');
  EXPECT_EQ(viewer.scene().camera(), CameraPreset::ThreeQuarter);
}

// Every key of the key table (widgets/sfaeKeyBindings.cpp), through the interactor as a key
// press: each reaches the handler, renders and does what its action says; a key outside the
// table does nothing, not even a render.
TEST(Viewer, EveryKeyOfTheTableDoesItsAction)
{
  FapSequence seq;
  seq.fps = 10;
  for (int i = 0; i < 5; ++i)
  {
    FapFrame f;
    f.frameNumber = i;
    f.set(3, 20.0 * (i + 1));
    seq.frames.push_back(f);
  }
  const fs::path dir = fs::path(SFAE_BINARY_DIR) / "Testing" / "viewer_keys";
  fs::remove_all(dir);
  fs::create_directories(dir);
  FacePipeline pipeline;
  ViewerOptions o = testOptions();
  o.exportPrefix = (dir / "keys").string();
  FaceViewer viewer(pipeline, o);
  viewer.setSequence(seq, "ramp");
  int renders = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&renders);
  counter->SetCallback([](vtkObject*, unsigned long, void* cd, void*)
                       { ++*static_cast<int*>(cd); });
  viewer.window()->AddObserver(vtkCommand::StartEvent, counter);
  auto press = [&](std::string_view keysym) { sfae::test::pressKey(viewer, keysym); };

  auto files = [&](const char* ext)
  {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
      n += e.path().extension() == ext;
    return n;
  };
  auto looping = [&] { return viewer.statusText().find(" | loop") != std::string::npos; };

  int pressed = 0;
  for (const KeyBinding& row : viewerKeyBindings())
    for (const BoundKey& k : row.keys)
    {
      if (k.keysym.empty()) continue;
      SCOPED_TRACE(std::string(k.keysym));
      ++pressed;
      const int page = viewer.panel()->GetPage();
      const bool playing = viewer.playing(), loop = looping();
      const long frame = long(viewer.frameIndex()), frames = long(seq.size());
      const ShadingMode shading = viewer.shading();
      const int vtps = files(".vtp"), faps = files(".fap");
      auto overlay = [&](Overlay ov) { return viewer.overlayOn(ov); };
      const bool overlays[] = {overlay(Overlay::Ellipsoids), overlay(Overlay::Weights),
                               overlay(Overlay::Areas), overlay(Overlay::FeaturePoints)};
      vtkCamera* camera = viewer.scene().renderer()->GetActiveCamera();
      double preset[3];
      camera->GetPosition(preset);
      if (k.action == ViewerAction::ResetCamera) camera->Azimuth(30); // a drag, undone by r
      renders = 0;
      press(k.keysym);
      if (k.action == ViewerAction::Quit)
        EXPECT_EQ(renders, 0);
      else
        EXPECT_GT(renders, 0) << "the key did not reach the handler";
      auto toggled = [&](Overlay ov) { EXPECT_NE(viewer.overlayOn(ov), overlays[int(ov)]); };
      auto stepped = [&](long by)
      {
        const long f = frame + by;
        EXPECT_EQ(long(viewer.frameIndex()),
                  loop ? (f + frames) % frames : std::clamp(f, 0L, frames - 1));
        EXPECT_FALSE(viewer.playing());
      };
      switch (k.action)
      {
      case ViewerAction::Unbound:
        ADD_FAILURE() << "a key of the table without an action";
        break;
      case ViewerAction::PreviousPage:
        EXPECT_EQ(viewer.panel()->GetPage(), (page + 8) % 10 + 1);
        break;
      case ViewerAction::NextPage:
        EXPECT_EQ(viewer.panel()->GetPage(), page % 10 + 1);
        break;
      case ViewerAction::ToggleEllipsoids:
        toggled(Overlay::Ellipsoids);
        break;
      case ViewerAction::ToggleGroupEllipsoids:
        break; // no getter: the render above is what is seen
      case ViewerAction::ToggleWeights:
        toggled(Overlay::Weights);
        break;
      case ViewerAction::ToggleAreas:
        toggled(Overlay::Areas);
        break;
      case ViewerAction::ToggleFeaturePoints:
        toggled(Overlay::FeaturePoints);
        break;
      case ViewerAction::PlayPause:
        EXPECT_NE(viewer.playing(), playing);
        break;
      case ViewerAction::StepBack:
        stepped(-1);
        break;
      case ViewerAction::StepForward:
        stepped(1);
        break;
      case ViewerAction::FirstFrame:
        EXPECT_EQ(viewer.frameIndex(), 0u);
        break;
      case ViewerAction::ToggleLoop:
        EXPECT_NE(looping(), loop);
        break;
      case ViewerAction::CameraFront:
        EXPECT_EQ(viewer.scene().camera(), CameraPreset::Front);
        break;
      case ViewerAction::CameraSide:
        EXPECT_EQ(viewer.scene().camera(), CameraPreset::Side);
        break;
      case ViewerAction::CameraThreeQuarter:
        EXPECT_EQ(viewer.scene().camera(), CameraPreset::ThreeQuarter);
        break;
      case ViewerAction::CameraCloseup:
        EXPECT_EQ(viewer.scene().camera(), CameraPreset::Closeup);
        break;
      case ViewerAction::ResetCamera:
      {
        double back[3];
        camera->GetPosition(back);
        for (int i = 0; i < 3; ++i)
          EXPECT_NEAR(back[i], preset[i], 1e-6);
        break;
      }
      case ViewerAction::ResetFaps:
        EXPECT_EQ(viewer.panel()->GetFrame()[3], 0.0);
        EXPECT_FALSE(viewer.playing());
        break;
      case ViewerAction::CycleShading:
        EXPECT_EQ(viewer.shading(), nextShadingMode(shading));
        break;
      case ViewerAction::ExportMesh:
        EXPECT_EQ(files(".vtp"), vtps + 1);
        break;
      case ViewerAction::SaveFap:
        EXPECT_EQ(files(".fap"), faps + 1);
        break;
      case ViewerAction::ToggleHelp:
        break; // no getter: the render above is what is seen
      case ViewerAction::Quit:
        EXPECT_TRUE(viewer.interactor()->GetDone());
        viewer.interactor()->SetDone(false);
        break;
      }
    }
  EXPECT_GE(pressed, 20);

  for (const char* other : {"E", "F1", "Tab", "z"})
  {
    SCOPED_TRACE(other);
    renders = 0;
    press(other);
    EXPECT_EQ(renders, 0);
    EXPECT_FALSE(viewer.interactor()->GetDone());
  }
}

TEST(Viewer, PickingShowsAreaAndSelectsTheFapOfAFeaturePoint)
{
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, testOptions());
  viewer.render();
  vtkPolyData* face = pipeline.update();
  auto* fp = face->GetPointData()->GetArray("FeaturePoint");
  vtkIdType corner = -1;
  for (vtkIdType i = 0; i < fp->GetNumberOfTuples(); ++i)
    if (fp->GetComponent(i, 0) == 803) corner = i;
  ASSERT_GE(corner, 0);
  double p[3];
  face->GetPoint(corner, p);
  vtkRenderer* ren = viewer.scene().renderer();
  ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
  ren->WorldToDisplay();
  double* d = ren->GetDisplayPoint();
  const std::string text = viewer.pickAt(int(std::lround(d[0])), int(std::lround(d[1])));
  EXPECT_NE(text.find("FP 8.3"), std::string::npos) << text;
  EXPECT_NE(text.find("stretch_l_cornerlip_o"), std::string::npos) << text;
  EXPECT_EQ(viewer.selectedFap(), 53);
  EXPECT_EQ(viewer.panel()->GetPage(), 8);
  // The forehead: an area name, FAPs of the brows among its influences.
  const std::string miss = viewer.pickAt(2, 2); // background
  EXPECT_TRUE(miss.empty());
}

TEST(Viewer, OnScreenTogglesSwitchOverlays)
{
  FacePipeline pipeline;
  FaceViewer viewer(pipeline, testOptions());
  viewer.render();
  const int* size = viewer.window()->GetSize();
  auto click = [&](int x, int y)
  {
    std::ostringstream log;
    log << "# StreamVersion 1.1\n";
    log << "MouseMoveEvent " << x << " " << y << " 0 0 0 0 0\n";
    log << "LeftButtonPressEvent " << x << " " << y << " 0 0 0 0 0\n";
    log << "LeftButtonReleaseEvent " << x << " " << y << " 0 0 0 0 0\n";
    sfae::test::playEvents(viewer, log.str());
  };
  // The toggles stand in a column at the top right, 26 px apart (areas is the third).
  const int x = size[0] - 190 + 9, yAreas = size[1] - 34 - 26 * 2 + 9;
  click(x, yAreas);
  EXPECT_TRUE(viewer.overlayOn(Overlay::Areas));
  EXPECT_FALSE(viewer.overlayOn(Overlay::Weights));
  click(x, yAreas);
  EXPECT_FALSE(viewer.overlayOn(Overlay::Areas));
  viewer.toggleOverlay(Overlay::Weights); // a key press shows on the toggle too
  click(x, size[1] - 34 - 26 + 9);
  EXPECT_FALSE(viewer.overlayOn(Overlay::Weights));
}

// On screen the viewer's window copies each frame straight from VTK's render framebuffer to the
// X window (sfaeViewerWindow.h): the window must show exactly the rendered bytes, and a read of
// the window's front buffer must still give the frame on screen.
TEST(Viewer, TheOnScreenWindowShowsTheRenderedBytes)
{
  FacePipeline pipeline;
  ViewerOptions o = testOptions();
  o.offscreen = false;
  o.width = 640;
  o.height = 360;
  FaceViewer viewer(pipeline, o);
  vtkRenderWindow* win = viewer.window();
  FapFrame f;
  f.set(3, 500); // open_jaw: a picture unlike the first one
  pipeline.setFrame(f);
  win->Render();
  auto read = [&](bool front)
  {
    vtkNew<vtkWindowToImageFilter> g;
    g->SetInput(win);
    g->SetInputBufferTypeToRGB();
    g->SetReadFrontBuffer(front);
    g->ShouldRerenderOff();
    g->Update();
    const auto* p = static_cast<const unsigned char*>(g->GetOutput()->GetScalarPointer());
    return std::vector<unsigned char>(p, p + 3 * size_t(o.width) * o.height);
  };
  const std::vector<unsigned char> back = read(false), front = read(true);
  EXPECT_EQ(back, front) << "the front buffer reads the frame on screen";
  // What the X server holds for the window (rows from the top, 24-bit TrueColor).
  auto* display = static_cast<Display*>(win->GetGenericDisplayId());
  const auto xwin = reinterpret_cast<Window>(win->GetGenericWindowId());
  ASSERT_NE(display, nullptr);
  XSync(display, False);
  XImage* img = XGetImage(display, xwin, 0, 0, o.width, o.height, AllPlanes, ZPixmap);
  ASSERT_NE(img, nullptr);
  long differing = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x)
    {
      const unsigned long px = XGetPixel(img, x, o.height - 1 - y);
      const unsigned char* v = &back[3 * (size_t(y) * o.width + x)];
      const unsigned char rgb[3] = {static_cast<unsigned char>((px >> 16) & 0xff),
                                    static_cast<unsigned char>((px >> 8) & 0xff),
                                    static_cast<unsigned char>(px & 0xff)};
      differing += rgb[0] != v[0] || rgb[1] != v[1] || rgb[2] != v[2];
    }
  XDestroyImage(img);
  EXPECT_EQ(differing, 0) << "the X window shows the rendered picture";
  long lit = 0;
  for (size_t i = 0; i < back.size(); i += 3)
    lit += back[i] > 150; // the skin
  EXPECT_GT(lit, 10000) << "the face is in the picture";
}
