// `sfae view`: the interactive window. A FaceScene with the full pipeline, the FAP slider panel,
// inspection overlays, picking, playback of a FAP sequence, export and a help overlay.
#pragma once

#include "SFAEWidgetsModule.h"
#include "sfaeFaceScene.h"
#include "sfaeFapSequence.h"

#include <memory>
#include <string>

class vtkRenderWindow;
class vtkRenderWindowInteractor;
class vtkSFAEFapSliderPanel;

namespace sfae
{
class AudioClock;
class FacePipeline;
struct WavAudio;

enum class Overlay
{
  Ellipsoids,    ///< influence ellipsoid of the selected FAP (or its whole group)
  Weights,       ///< mesh coloured by W * W'k of the selected FAP
  Areas,         ///< specific areas in distinct colours, with a legend
  FeaturePoints, ///< markers with their codes
  Count
};
const char* overlayName(Overlay o);

struct ViewerOptions
{
  int width = 1280, height = 720;
  CameraPreset camera = CameraPreset::Front;
  ShadingMode shading = ShadingMode::Gouraud;
  bool offscreen = false; ///< render into an offscreen buffer (tests)
  bool loop = true;       ///< playback loops
  std::string modelName = "built-in face";
  std::string exportPrefix = "sfae_export"; ///< export key writes <prefix>_<n>.vtp/.vtk/.ply
};

class SFAEWIDGETS_EXPORT FaceViewer
{
public:
  FaceViewer(FacePipeline& pipeline, const ViewerOptions& options);
  ~FaceViewer();
  FaceViewer(const FaceViewer&) = delete;
  FaceViewer& operator=(const FaceViewer&) = delete;

  /// Plays this sequence (the viewer keeps a copy).
  void setSequence(const FapSequence& sequence, const std::string& name);
  /// Poses the face (and the sliders) with one frame, stopping playback.
  void setPose(const FapFrame& frame);
  /// Runs the event loop until the window closes.
  void run();

  // What the keys and on-screen controls do, callable from tests and scripts.
  void toggleOverlay(Overlay o);
  bool overlayOn(Overlay o) const;
  void selectFap(int fapNumber);
  int selectedFap() const;
  void setGroupEllipsoids(bool wholeGroup);
  void play();
  void pause();
  bool playing() const;
  void step(int frames);
  void setFrameIndex(std::size_t index);
  std::size_t frameIndex() const;
  /// Advances playback as if `seconds` of wall-clock time had passed (the timer's work without
  /// a sound; with one, the sound moves there too).
  void advance(double seconds);
  /// Plays `audio` with the sequence and takes the playback time from its device
  /// (sfaeAudioClock.h) instead of the wall clock; `startTime` is where the sequence's first
  /// frame lies in the audio (seconds). The sound plays while playback runs in the event loop
  /// (run()), and follows every pause, step, seek and loop. Throws std::runtime_error when no
  /// audio device (not even SDL's dummy driver) opens.
  void setAudio(const WavAudio& audio, double startTime = 0);
  /// The sound's clock, or null without setAudio().
  AudioClock* audioClock() const;
  /// Seconds into the sequence that playback has reached.
  double playbackTime() const;
  void resetToNeutral();
  void setCamera(CameraPreset preset);
  /// Shades the face and the overlays (the m key cycles gouraud, phong, flat).
  void setShading(ShadingMode mode);
  ShadingMode shading() const;
  /// Writes the current deformed mesh as <prefix>_<n>.vtp, .vtk and .ply; returns the .vtp path.
  std::string exportCurrentMesh();
  /// Saves the slider values as a one-frame .fap file.
  void saveFap(const std::string& path);
  /// Picks the surface at display position (x, y); returns the description it shows.
  std::string pickAt(int x, int y);
  std::string statusText() const;
  void toggleHelp();
  void render();

  vtkRenderWindow* window() const;
  vtkRenderWindowInteractor* interactor() const;
  vtkSFAEFapSliderPanel* panel() const;
  FaceScene& scene();

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace sfae
