#include "sfaeFaceViewer.h"

#include "sfaeAudioClock.h"
#include "sfaeFacePipeline.h"
#include "sfaeFapFile.h"
#include "sfaeKeyBindings.h"
#include "sfaeOverlays.h"
#include "sfaeViewerInteractor.h"
#include "sfaeViewerWindow.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEFapSliderPanel.h"

#include <vtkActor.h>
#include <vtkButtonWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCellPicker.h>
#include <vtkCoordinate.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkStringArray.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexturedButtonRepresentation2D.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>

#include "sfaeMeshIO.h"

namespace sfae
{

const char* overlayName(Overlay o)
{
  switch (o)
  {
  case Overlay::Ellipsoids:
    return "influence ellipsoids";
  case Overlay::Weights:
    return "weight heatmap";
  case Overlay::Areas:
    return "specific areas";
  case Overlay::FeaturePoints:
    return "feature points";
  case Overlay::Count:
    break;
  }
  return "";
}

// Trackball camera without the style's own character keys: VTK's 'w', 'e', 'f', '3' (wireframe,
// exit, fly-to, stereo) would collide with the viewer's keys, which the viewer handles itself.
class ViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera);
  void OnChar() override {}
};
vtkStandardNewMacro(ViewerStyle);

// A small rounded-looking swatch for the on-screen toggles: dim when off, warm when on.
vtkSmartPointer<vtkImageData> swatch(unsigned char r, unsigned char g, unsigned char b)
{
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(8, 8, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int i = 0; i < 64; ++i, p += 3)
  {
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }
  return img;
}

struct FaceViewer::Internals
{
  FaceViewer* Self = nullptr;
  FacePipeline& Pipeline;
  ViewerOptions Options;
  FaceScene Scene;
  // VTK's X window with one copy per frame instead of three (sfaeViewerWindow.h).
  vtkSmartPointer<vtkRenderWindow> Window = newViewerRenderWindow();
  // Not VTK's own X interactor, which crashed a later viewer: see sfaeViewerInteractor.h.
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor = newViewerInteractor();
  vtkNew<ViewerStyle> Style;
  vtkNew<vtkSFAEFapSliderPanel> Panel;
  vtkNew<vtkTextActor> Status;
  std::string ShownStatus; // what Status and the window title say
  vtkNew<vtkTextActor> Help;
  vtkNew<vtkTextActor> PickInfo;
  vtkNew<vtkSliderWidget> Timeline;
  vtkNew<vtkCallbackCommand> KeyCallback, TimerCallback, PanelCallback, TimelineCallback,
      ClickCallback, DragEndCallback;
  std::unique_ptr<Overlays> Overlay;
  // On-screen toggles, one per overlay (same order as sfae::Overlay), with their labels.
  vtkSmartPointer<vtkButtonWidget> Buttons[int(Overlay::Count)];
  vtkSmartPointer<vtkTextActor> ButtonLabels[int(Overlay::Count)];
  vtkNew<vtkCallbackCommand> ButtonCallback;
  FapSequence Sequence;
  std::string SequenceName;
  bool HasSequence = false;
  bool Playing = false;
  double PlayTime = 0; // seconds into the sequence
  // With a sound, its device is the clock: the time comes from the samples it has consumed.
  std::unique_ptr<AudioClock> Audio;
  double AudioStart = 0;    // where the sequence's time 0 lies in the audio, seconds
  bool LoopRunning = false; // the sound plays only while the event loop shows the face
  std::size_t Frame = 0;
  int SelectedFap = 3;
  bool GroupEllipsoids = false;
  bool OverlayState[int(Overlay::Count)] = {};
  int ExportCount = 0;
  int PressPos[2] = {-1, -1};
  std::chrono::steady_clock::time_point LastTick;
  bool UpdatingTimeline = false;
  bool DragWithoutFxaa = false; // FXAA suspended while a slider is dragged
  double MeasuredFps = 0;

  Internals(FacePipeline& p, const ViewerOptions& o) : Pipeline(p), Options(o) {}

  /// Plays or stops; the sound plays while the face does and the event loop runs.
  void setPlaying(bool on)
  {
    Playing = on;
    if (!Audio) return;
    const bool sound = Playing && LoopRunning;
    if (sound && !Audio->running())
    {
      Audio->seek(AudioStart + PlayTime);
      Audio->resume();
    }
    else if (!sound && Audio->running())
      Audio->pause();
  }

  /// Moves playback to `t` seconds into the sequence, the sound with it.
  void setPlayTime(double t)
  {
    PlayTime = t;
    if (Audio) Audio->seek(AudioStart + t);
  }

  /// The end of the sequence: back to its start when looping (the sound too), else stop there.
  /// Returns whether playback goes on.
  bool wrapAtEnd()
  {
    const double total = Sequence.duration();
    if (PlayTime < total) return true;
    if (Options.loop && total > 0)
    {
      setPlayTime(std::fmod(PlayTime, total));
      return true;
    }
    PlayTime = total;
    setPlaying(false);
    return false;
  }

  /// Shows the frame in effect at PlayTime (renders only when it changed or playback stopped).
  void showPlayTime()
  {
    const std::size_t f = Sequence.frameAtTime(PlayTime);
    if (f != Frame || !Playing)
    {
      showFrame(f);
      refresh();
    }
  }

  /// A tick of playback with a sound: the face goes where the sound's clock is.
  void followAudio()
  {
    if (!HasSequence || !Playing) return;
    PlayTime = Audio->position() - AudioStart;
    wrapAtEnd();
    showPlayTime();
  }

  void applyFrame(const FapFrame& f)
  {
    Pipeline.setFrame(f);
    Panel->SetFrame(f);
  }

  void showFrame(std::size_t index)
  {
    if (!HasSequence || Sequence.empty()) return;
    Frame = std::min(index, Sequence.size() - 1);
    applyFrame(Sequence.frames[Frame]);
    UpdatingTimeline = true;
    vtkSliderRepresentation2D::SafeDownCast(Timeline->GetRepresentation())->SetValue(double(Frame));
    UpdatingTimeline = false;
  }

  std::string status() const
  {
    char buf[256];
    if (HasSequence)
      std::snprintf(buf, sizeof buf, "%s | %s | frame %zu/%zu (#%d) | %.3g fps%s%s%s | %s",
                    Options.modelName.c_str(), SequenceName.c_str(), Frame + 1, Sequence.size(),
                    Sequence.empty() ? 0 : Sequence.frames[Frame].frameNumber, Sequence.fps,
                    Playing ? " | playing" : " | paused", Options.loop ? " | loop" : "",
                    Audio ? " | audio" : "", shadingModeName(Scene.shading()));
    else
      std::snprintf(buf, sizeof buf, "%s | FAP %d %s selected | %s | %s: help",
                    Options.modelName.c_str(), SelectedFap,
                    std::string(fap(SelectedFap).name).c_str(), shadingModeName(Scene.shading()),
                    std::string(viewerKeyLabel(ViewerAction::ToggleHelp)).c_str());
    return buf;
  }

  void syncButtons()
  {
    for (int i = 0; i < int(Overlay::Count); ++i)
      if (Buttons[i])
        vtkTexturedButtonRepresentation2D::SafeDownCast(Buttons[i]->GetRepresentation())
            ->SetState(OverlayState[i] ? 1 : 0);
  }

  void buildButtons()
  {
    // Each toggle is labelled with its key.
    const std::pair<ViewerAction, const char*> labels[int(Overlay::Count)] = {
        {ViewerAction::ToggleEllipsoids, "ellipsoids"},
        {ViewerAction::ToggleWeights, "weights"},
        {ViewerAction::ToggleAreas, "areas"},
        {ViewerAction::ToggleFeaturePoints, "feature points"}};
    const int* size = Window->GetSize();
    for (int i = 0; i < int(Overlay::Count); ++i)
    {
      vtkNew<vtkTexturedButtonRepresentation2D> rep;
      rep->SetNumberOfStates(2);
      rep->SetButtonTexture(0, swatch(105, 108, 120));
      rep->SetButtonTexture(1, swatch(245, 165, 70));
      // Top right, a column of toggles; display coordinates, origin bottom left.
      const double x0 = size[0] - 190, y0 = size[1] - 34 - 26 * i;
      double bounds[6] = {x0, x0 + 18, y0, y0 + 18, 0, 0};
      rep->PlaceWidget(bounds);
      Buttons[i] = vtkSmartPointer<vtkButtonWidget>::New();
      Buttons[i]->SetInteractor(Interactor);
      Buttons[i]->SetRepresentation(rep);
      Buttons[i]->AddObserver(vtkCommand::StateChangedEvent, ButtonCallback);
      Buttons[i]->On();
      ButtonLabels[i] = vtkSmartPointer<vtkTextActor>::New();
      ButtonLabels[i]->SetInput(
          (std::string(viewerKeyLabel(labels[i].first)) + " " + labels[i].second).c_str());
      ButtonLabels[i]->GetTextProperty()->SetFontSize(14);
      ButtonLabels[i]->GetTextProperty()->SetColor(0.92, 0.92, 0.92);
      ButtonLabels[i]->SetDisplayPosition(int(x0 + 26), int(y0 + 1));
      Scene.renderer()->AddActor2D(ButtonLabels[i]);
    }
  }

  static void onButton(vtkObject* caller, unsigned long, void* cd, void*)
  {
    auto* self = static_cast<Internals*>(cd);
    for (int i = 0; i < int(Overlay::Count); ++i)
      if (self->Buttons[i] == caller)
      {
        const int state =
            vtkTexturedButtonRepresentation2D::SafeDownCast(self->Buttons[i]->GetRepresentation())
                ->GetState();
        self->OverlayState[i] = state == 1;
        self->refresh();
      }
  }

  /// Updates the status and overlays; renders unless the caller is a slider widget's
  /// InteractionEvent: vtkSliderWidget renders the window itself right after that event, and a
  /// second render would halve the frame rate of a drag (rendering is most of a frame).
  void refresh(bool render = true)
  {
    syncButtons();
    const std::string s = status();
    // Unchanged during a slider drag: VTK's X window sends its title to the X server on every
    // call, changed or not.
    if (s != ShownStatus)
    {
      ShownStatus = s;
      Status->SetInput(s.c_str());
      Window->SetWindowName(("SFAE - " + s).c_str());
    }
    Overlay->update(OverlayState, SelectedFap, GroupEllipsoids);
    if (render) Window->Render();
  }

  // On llvmpipe FXAA is half the cost of a 1280x720 frame; a drag is a moving picture, so its
  // frames skip it and the picture at release gets it back.
  void suspendFxaaForDrag()
  {
    if (DragWithoutFxaa || !Scene.renderer()->GetUseFXAA()) return;
    Scene.renderer()->UseFXAAOff();
    DragWithoutFxaa = true;
  }
  void restoreFxaaAfterDrag(bool render = true)
  {
    if (!DragWithoutFxaa) return;
    DragWithoutFxaa = false;
    Scene.renderer()->UseFXAAOn();
    if (render) Window->Render();
  }

  // The release of a slider (panel or timeline). The widget holds the mouse focus during the
  // drag, so onClick never sees this release, and FXAA stayed off after every drag until this
  // was observed. The widget renders right after the event, with FXAA back on.
  static void onDragEnd(vtkObject*, unsigned long, void* cd, void*)
  {
    static_cast<Internals*>(cd)->restoreFxaaAfterDrag(false);
  }

  static void onKey(vtkObject*, unsigned long, void* cd, void*)
  {
    auto* self = static_cast<Internals*>(cd);
    FaceViewer& v = *self->Self;
    const char* keysym = self->Interactor->GetKeySym();
    switch (viewerActionOfKey(keysym ? keysym : ""))
    {
    case ViewerAction::Unbound:
      return;
    case ViewerAction::PreviousPage:
      self->Panel->PreviousPage();
      break;
    case ViewerAction::NextPage:
      self->Panel->NextPage();
      break;
    case ViewerAction::ToggleEllipsoids:
      v.toggleOverlay(Overlay::Ellipsoids);
      break;
    case ViewerAction::ToggleGroupEllipsoids:
      v.setGroupEllipsoids(!self->GroupEllipsoids);
      break;
    case ViewerAction::ToggleWeights:
      v.toggleOverlay(Overlay::Weights);
      break;
    case ViewerAction::ToggleAreas:
      v.toggleOverlay(Overlay::Areas);
      break;
    case ViewerAction::ToggleFeaturePoints:
      v.toggleOverlay(Overlay::FeaturePoints);
      break;
    case ViewerAction::PlayPause:
      self->Playing ? v.pause() : v.play();
      break;
    case ViewerAction::StepBack:
      v.step(-1);
      break;
    case ViewerAction::StepForward:
      v.step(1);
      break;
    case ViewerAction::FirstFrame:
      v.setFrameIndex(0);
      break;
    case ViewerAction::ToggleLoop:
      self->Options.loop = !self->Options.loop;
      break;
    case ViewerAction::CameraFront:
      v.setCamera(CameraPreset::Front);
      break;
    case ViewerAction::CameraSide:
      v.setCamera(CameraPreset::Side);
      break;
    case ViewerAction::CameraThreeQuarter:
      v.setCamera(CameraPreset::ThreeQuarter);
      break;
    case ViewerAction::CameraCloseup:
      v.setCamera(CameraPreset::Closeup);
      break;
    case ViewerAction::ResetCamera:
      v.setCamera(self->Scene.camera());
      break;
    case ViewerAction::ResetFaps:
      v.resetToNeutral();
      break;
    case ViewerAction::CycleShading:
      v.setShading(nextShadingMode(self->Scene.shading()));
      break;
    case ViewerAction::ExportMesh:
    {
      const std::string path = v.exportCurrentMesh();
      self->PickInfo->SetInput(("exported " + path + " (.vtk, .ply)").c_str());
      break;
    }
    case ViewerAction::SaveFap:
    {
      char name[64];
      std::snprintf(name, sizeof name, "%s_pose_%d.fap", self->Options.exportPrefix.c_str(),
                    ++self->ExportCount);
      v.saveFap(name);
      self->PickInfo->SetInput((std::string("saved ") + name).c_str());
      break;
    }
    case ViewerAction::ToggleHelp:
      v.toggleHelp();
      break;
    case ViewerAction::Quit:
      self->Interactor->TerminateApp();
      return;
    }
    self->refresh();
  }

  static void onTimer(vtkObject*, unsigned long, void* cd, void*)
  {
    auto* self = static_cast<Internals*>(cd);
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - self->LastTick).count();
    self->LastTick = now;
    if (!self->Playing) return;
    if (self->Audio)
      self->followAudio();
    else
      self->Self->advance(dt);
  }

  static void onPanel(vtkObject*, unsigned long, void* cd, void* call)
  {
    auto* self = static_cast<Internals*>(cd);
    const int n = *static_cast<int*>(call);
    self->setPlaying(false);
    if (n > 2) self->SelectedFap = n;
    self->Pipeline.setFrame(self->Panel->GetFrame());
    self->suspendFxaaForDrag();
    self->refresh(false); // the slider widget renders next
  }

  static void onTimeline(vtkObject*, unsigned long, void* cd, void*)
  {
    auto* self = static_cast<Internals*>(cd);
    if (self->UpdatingTimeline) return;
    auto* rep = vtkSliderRepresentation2D::SafeDownCast(self->Timeline->GetRepresentation());
    self->setPlaying(false);
    self->showFrame(std::size_t(std::lround(rep->GetValue())));
    self->setPlayTime(self->Sequence.timeOf(self->Frame));
    self->suspendFxaaForDrag();
    self->refresh(false); // the timeline widget renders next
  }

  // A click is a press and release at the same spot; anything else is a camera drag.
  static void onClick(vtkObject*, unsigned long event, void* cd, void*)
  {
    auto* self = static_cast<Internals*>(cd);
    int* pos = self->Interactor->GetEventPosition();
    if (event == vtkCommand::LeftButtonPressEvent)
    {
      self->PressPos[0] = pos[0];
      self->PressPos[1] = pos[1];
      return;
    }
    self->restoreFxaaAfterDrag();
    if (std::abs(pos[0] - self->PressPos[0]) <= 2 && std::abs(pos[1] - self->PressPos[1]) <= 2)
    {
      const std::string text = self->Self->pickAt(pos[0], pos[1]);
      if (!text.empty()) self->refresh();
    }
  }
};

FaceViewer::FaceViewer(FacePipeline& pipeline, const ViewerOptions& options)
    : Impl(std::make_unique<Internals>(pipeline, options))
{
  Internals& d = *Impl;
  d.Self = this;
  d.Window->SetSize(options.width, options.height);
  d.Window->SetMultiSamples(0); // llvmpipe: MSAA costs 3-6x; FXAA smooths edges cheaply
  d.Scene.renderer()->UseFXAAOn();
  d.Window->SetOffScreenRendering(options.offscreen ? 1 : 0);
  // Off screen (the window's own Frame() copies on-screen frames itself, sfaeViewerWindow.h), VTK
  // copies each finished frame to the window's back buffer with its depth, the depth through a
  // full-window shader pass: a fifth of a 1280x720 drag frame's CPU on llvmpipe (measured).
  // Nothing reads the window's own depth (picking is on the CPU, screenshots read VTK's
  // framebuffers), so only the colour is copied; the window shows the same bytes.
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(d.Window))
    gl->SetFrameBlitModeToBlitToCurrent();
  d.Scene.setInputConnection(pipeline.outputPort());
  d.Scene.setShading(options.shading);
  d.Scene.attach(d.Window);
  d.Interactor->SetRenderWindow(d.Window);
  d.Interactor->SetInteractorStyle(d.Style);
  d.Overlay = std::make_unique<Overlays>(pipeline, d.Scene);

  // The face sits right of the panel.
  d.Scene.renderer()->SetViewport(0.0, 0.0, 1.0, 1.0);

  auto text = [&](vtkTextActor* a, int size, double x, double y)
  {
    a->GetTextProperty()->SetFontSize(size);
    a->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    a->GetTextProperty()->SetFontFamilyToCourier();
    a->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    a->SetPosition(x, y);
    d.Scene.renderer()->AddActor2D(a);
  };
  text(d.Status, 14, 0.29, 0.015);
  text(d.PickInfo, 14, 0.29, 0.955);
  text(d.Help, 13, 0.30, 0.30);
  d.Help->SetInput(viewerKeyHelpText().c_str());
  d.Help->GetTextProperty()->SetBackgroundColor(0, 0, 0);
  d.Help->GetTextProperty()->SetBackgroundOpacity(0.6);
  d.Help->SetVisibility(0);

  d.KeyCallback->SetClientData(&d);
  d.KeyCallback->SetCallback(&Internals::onKey);
  d.Interactor->AddObserver(vtkCommand::KeyPressEvent, d.KeyCallback);
  d.TimerCallback->SetClientData(&d);
  d.TimerCallback->SetCallback(&Internals::onTimer);
  d.Interactor->AddObserver(vtkCommand::TimerEvent, d.TimerCallback);
  d.PanelCallback->SetClientData(&d);
  d.PanelCallback->SetCallback(&Internals::onPanel);
  d.Panel->AddObserver(vtkSFAEFapSliderPanel::FapChangedEvent, d.PanelCallback);
  d.DragEndCallback->SetClientData(&d);
  d.DragEndCallback->SetCallback(&Internals::onDragEnd);
  d.Panel->AddObserver(vtkCommand::EndInteractionEvent, d.DragEndCallback);
  d.ClickCallback->SetClientData(&d);
  d.ClickCallback->SetCallback(&Internals::onClick);
  d.Interactor->AddObserver(vtkCommand::LeftButtonPressEvent, d.ClickCallback, 1.0);
  d.Interactor->AddObserver(vtkCommand::LeftButtonReleaseEvent, d.ClickCallback, 1.0);

  d.ButtonCallback->SetClientData(&d);
  d.ButtonCallback->SetCallback(&Internals::onButton);

  d.Interactor->Initialize();
  d.buildButtons();
  d.Scene.setCamera(options.camera);
  d.Panel->SetInteractor(d.Interactor);
  d.refresh();
}

FaceViewer::~FaceViewer() = default;

void FaceViewer::setSequence(const FapSequence& sequence, const std::string& name)
{
  Internals& d = *Impl;
  d.Sequence = sequence;
  d.SequenceName = name;
  d.HasSequence = !sequence.empty();
  if (!d.HasSequence) return;
  vtkNew<vtkSliderRepresentation2D> rep;
  rep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedViewport();
  rep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  rep->GetPoint1Coordinate()->SetValue(0.32, 0.085);
  rep->GetPoint2Coordinate()->SetValue(0.97, 0.085);
  rep->SetMinimumValue(0);
  rep->SetMaximumValue(std::max<double>(1, double(sequence.size() - 1)));
  rep->SetLabelFormat("%.0f");
  rep->SetSliderLength(0.01);
  rep->SetSliderWidth(0.025);
  rep->SetTubeWidth(0.005);
  rep->SetEndCapLength(0.004);
  rep->SetTitleHeight(0.02);
  rep->SetLabelHeight(0.018);
  rep->GetSliderProperty()->SetColor(0.4, 0.75, 1.0);
  d.Timeline->SetInteractor(d.Interactor);
  d.Timeline->SetRepresentation(rep);
  d.Timeline->SetAnimationModeToJump();
  d.TimelineCallback->SetClientData(&d);
  d.TimelineCallback->SetCallback(&Internals::onTimeline);
  d.Timeline->AddObserver(vtkCommand::InteractionEvent, d.TimelineCallback);
  d.Timeline->AddObserver(vtkCommand::EndInteractionEvent, d.DragEndCallback);
  d.Timeline->EnabledOn();
  d.setPlayTime(0);
  d.showFrame(0);
  d.setPlaying(true);
  d.refresh();
}

void FaceViewer::setPose(const FapFrame& frame)
{
  Impl->setPlaying(false);
  Impl->applyFrame(frame);
  Impl->refresh();
}

void FaceViewer::run()
{
  Internals& d = *Impl;
  d.LastTick = std::chrono::steady_clock::now();
  // 100 Hz tick: playback picks the frame from elapsed time (or the sound's clock), so it keeps
  // the file's rate.
  const int tick = d.Interactor->CreateRepeatingTimer(10);
  d.LoopRunning = true;
  d.setPlaying(d.Playing);
  d.Interactor->Start();
  d.LoopRunning = false;
  d.setPlaying(d.Playing);
  d.Interactor->DestroyTimer(tick); // a later run() starts its own
}

void FaceViewer::toggleOverlay(Overlay o)
{
  Impl->OverlayState[int(o)] = !Impl->OverlayState[int(o)];
  Impl->refresh();
}

bool FaceViewer::overlayOn(Overlay o) const
{
  return Impl->OverlayState[int(o)];
}

void FaceViewer::selectFap(int fapNumber)
{
  if (fapNumber < 3 || fapNumber > kNumFaps) return;
  Impl->SelectedFap = fapNumber;
  Impl->Panel->SetPage(fap(fapNumber).group);
  Impl->refresh();
}

int FaceViewer::selectedFap() const
{
  return Impl->SelectedFap;
}

void FaceViewer::setGroupEllipsoids(bool wholeGroup)
{
  Impl->GroupEllipsoids = wholeGroup;
  Impl->refresh();
}

void FaceViewer::play()
{
  if (!Impl->HasSequence) return;
  Impl->LastTick = std::chrono::steady_clock::now();
  Impl->setPlaying(true);
}

void FaceViewer::pause()
{
  Impl->setPlaying(false);
}
bool FaceViewer::playing() const
{
  return Impl->Playing;
}

void FaceViewer::step(int frames)
{
  Internals& d = *Impl;
  if (!d.HasSequence) return;
  d.setPlaying(false);
  const long n = long(d.Sequence.size());
  long f = long(d.Frame) + frames;
  f = d.Options.loop ? ((f % n) + n) % n : std::clamp(f, 0L, n - 1);
  d.showFrame(std::size_t(f));
  d.setPlayTime(d.Sequence.timeOf(d.Frame));
  d.refresh();
}

void FaceViewer::setFrameIndex(std::size_t index)
{
  Internals& d = *Impl;
  if (!d.HasSequence) return;
  d.showFrame(index);
  d.setPlayTime(d.Sequence.timeOf(d.Frame));
  d.refresh();
}

std::size_t FaceViewer::frameIndex() const
{
  return Impl->Frame;
}

void FaceViewer::advance(double seconds)
{
  Internals& d = *Impl;
  if (!d.HasSequence || !d.Playing) return;
  d.setPlayTime(d.PlayTime + seconds);
  d.wrapAtEnd();
  d.showPlayTime();
}

void FaceViewer::setAudio(const WavAudio& audio, double startTime)
{
  Internals& d = *Impl;
  d.Audio.reset(); // the device goes first: SDL's dummy driver has only one
  d.Audio = std::make_unique<AudioClock>(audio);
  d.AudioStart = startTime;
  d.Audio->seek(d.AudioStart + d.PlayTime);
  d.setPlaying(d.Playing);
  d.refresh();
}

AudioClock* FaceViewer::audioClock() const
{
  return Impl->Audio.get();
}

double FaceViewer::playbackTime() const
{
  return Impl->PlayTime;
}

void FaceViewer::resetToNeutral()
{
  Impl->setPlaying(false);
  Impl->applyFrame(FapFrame{});
  Impl->refresh();
}

void FaceViewer::setCamera(CameraPreset preset)
{
  Impl->Scene.setCamera(preset);
  Impl->Window->Render();
}

void FaceViewer::setShading(ShadingMode mode)
{
  Impl->Scene.setShading(mode);
  Impl->refresh();
}

ShadingMode FaceViewer::shading() const
{
  return Impl->Scene.shading();
}

std::string FaceViewer::exportCurrentMesh()
{
  Internals& d = *Impl;
  char base[256];
  std::snprintf(base, sizeof base, "%s_%d", d.Options.exportPrefix.c_str(), ++d.ExportCount);
  vtkPolyData* mesh = d.Pipeline.update();
  for (const char* ext : {".vtp", ".vtk", ".ply"})
    writeMesh(mesh, std::string(base) + ext);
  return std::string(base) + ".vtp";
}

void FaceViewer::saveFap(const std::string& path)
{
  FapSequence seq;
  seq.name = "sfae-view";
  seq.fps = Impl->HasSequence ? Impl->Sequence.fps : 25.0;
  // What the face shows, held values and fill-ins included: the writer writes only what is
  // marked sent, and the saved file must give back this pose whatever options read it.
  FapFrame f = Impl->Panel->GetFrame().definedAsSent();
  f.frameNumber = 0;
  seq.frames.push_back(f);
  writeFapFile(path, seq);
}

std::string FaceViewer::pickAt(int x, int y)
{
  Internals& d = *Impl;
  const Overlays::PickResult r = d.Overlay->pick(x, y);
  if (r.vertex < 0) return {};
  if (r.featurePointFap > 0) selectFap(r.featurePointFap);
  d.PickInfo->SetInput(r.description.c_str());
  return r.description;
}

std::string FaceViewer::statusText() const
{
  return Impl->status();
}

void FaceViewer::toggleHelp()
{
  Impl->Help->SetVisibility(!Impl->Help->GetVisibility());
  Impl->Window->Render();
}

void FaceViewer::render()
{
  Impl->refresh();
}

vtkRenderWindow* FaceViewer::window() const
{
  return Impl->Window;
}
vtkRenderWindowInteractor* FaceViewer::interactor() const
{
  return Impl->Interactor;
}
vtkSFAEFapSliderPanel* FaceViewer::panel() const
{
  return Impl->Panel;
}
FaceScene& FaceViewer::scene()
{
  return Impl->Scene;
}

} // namespace sfae
