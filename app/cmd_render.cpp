// sfae render: headless pictures of the face, one per frame of a FAP file, or one posed frame;
// or the frames of a FAP file as an H.264 MP4, with the sound of a WAV file (sfaeVideoEncoder.h).
#include "sfaeAudioOption.h"
#include "sfaeCommand.h"
#include "sfaeEffectSwitches.h"
#include "sfaeFacePipeline.h"
#include "sfaeFaceScene.h"
#include "sfaeFrameOptions.h"
#include "sfaeFrameWriter.h"
#include "sfaeImageOutput.h"
#include "sfaeInterrupt.h"
#include "sfaeLookOptions.h"
#include "sfaeModelOption.h"
#include "sfaeOffscreenRenderer.h"
#include "sfaeOverlays.h"
#include "sfaeProgress.h"
#include "sfaeVideoEncoder.h"

#include <vtkNew.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace sfae::app
{
namespace
{
struct RenderOptions
{
  FrameOptions frame;
  ModelOption model;
  std::string out;
  std::string size = "1280x720";
  LookOptions look;
  std::string format; ///< png when not given (and not allowed with an .mp4)
  std::string antialias = "fxaa";
  std::vector<std::string> overlays;
  int selectFap = 3;
  EffectSwitches effects;
  AudioOption audio;
};

/// Thrown inside the MP4's atomic write when a signal stops the run: the temporary goes.
struct Interrupted
{
};

/// Removes a file of ours when it goes out of scope, however the scope is left.
struct RemovedAtExit
{
  std::string path;
  ~RemovedAtExit()
  {
    std::error_code ec;
    if (!path.empty()) fs::remove(path, ec);
  }
};

void parseSize(const std::string& s, int& w, int& h)
{
  unsigned a = 0, b = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%u%c%u%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X') ||
      a < 16 || b < 16 || a > 8192 || b > 8192)
    throw std::runtime_error("--size " + s +
                             ": expected WIDTHxHEIGHT between 16 and 8192, e.g. 1280x720");
  w = int(a);
  h = int(b);
}

int run(const RenderOptions& o)
{
  int w = 0, h = 0;
  parseSize(o.size, w, h);
  const CameraPreset preset = o.look.cameraPreset();
  const ShadingMode shading = o.look.shadingMode();
  bool overlay[4] = {false, false, false, false};
  for (const auto& name : o.overlays)
  {
    const char* names[4] = {"ellipsoids", "weights", "areas", "fps"};
    bool found = false;
    for (int i = 0; i < 4; ++i)
      if (name == names[i]) overlay[i] = found = true;
    if (!found)
      throw std::runtime_error("--overlay " + name +
                               ": expected ellipsoids, weights, areas or fps");
  }
  const bool video = lowercaseExtension(o.out) == ".mp4";
  if (o.audio.given() && !video)
  {
    std::cerr << "sfae: error: --audio " << o.audio.file
              << ": sound goes into a video only: give an --out ending in .mp4\n";
    return 2;
  }
  if (video && !o.format.empty())
  {
    std::cerr << "sfae: error: --format " << o.format
              << ": an .mp4 output is H.264 video; --format chooses the image type of frames\n";
    return 2;
  }
  if (video && o.frame.streamFile().empty())
  {
    std::cerr << "sfae: error: " << o.out
              << ": a video needs a stream to play: give --fap FILE (or --anim FILE)\n";
    return 2;
  }
  const std::string format = o.format.empty() ? "png" : o.format;
  if (format != "png" && format != "exr" && format != "tif")
    throw std::runtime_error("--format " + format + ": expected png, exr or tif");
  if (o.out.empty()) throw std::runtime_error("--out is required");
  // 4:2:0 chroma is a sample per 2x2 pixels; x264 refuses an odd width or height.
  if (video && (w % 2 || h % 2))
    throw std::runtime_error("--size " + o.size +
                             ": an .mp4 needs an even width and height (H.264 in yuv420p), e.g. " +
                             std::to_string(w + w % 2) + "x" + std::to_string(h + h % 2));

  std::vector<Warning> warnings;
  StreamSpan span;
  const FapSequence seq = o.frame.resolve(&warnings, &span);
  WavAudio audio;
  if (o.audio.given())
    audio = o.audio.load(
        span.fileDuration, seq.fps, "the video keeps the stream's length and cuts the audio",
        "the video keeps the stream's length and pads the audio with silence", warnings);
  for (const auto& wr : warnings)
    std::cerr << wr.text() << "\n";
  std::string ffmpeg;
  if (video)
  {
    ffmpeg = findOnPath("ffmpeg");
    if (ffmpeg.empty())
      throw std::runtime_error(o.out +
                               ": cannot encode the video: no ffmpeg on the PATH (Debian: apt-get "
                               "install ffmpeg)");
    const fs::path target(o.out);
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(parent, ec))
      throw std::runtime_error(o.out + ": output directory '" + parent.string() +
                               "' does not exist");
  }

  // Where the pictures go: a directory for a file's frames, a file for one posed frame, or the
  // frames of a video (checked above). A file's run has one picture per frame time (1/fps) from
  // the first selected frame to the last, named by frame number: a gap in the numbering repeats
  // the picture of the frame before it, the frame in effect there (FapSequence::frameAtTime), so
  // the pictures play at the file's rate.
  const bool many = !o.frame.streamFile().empty() && !video;
  std::string dirName;
  if (many)
  {
    const fs::path dir(o.out);
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
    {
      const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
      if (!fs::is_directory(parent, ec))
        throw std::runtime_error(o.out + ": cannot create the output directory: '" +
                                 parent.string() + "' does not exist");
      if (!fs::create_directory(dir, ec) && !fs::is_directory(dir))
        throw std::runtime_error(o.out + ": cannot create the output directory: " + ec.message());
    }
    dirName = dir.string();
  }
  else if (!video)
  {
    const std::string ext = fs::path(o.out).extension().string();
    if (!isSupportedImageExtension(ext))
      throw std::runtime_error(o.out +
                               ": expected an image file name ending in .png, .tif or .exr");
  }
  const auto pathOf = [&](int frameNumber)
  {
    if (!many) return o.out;
    char name[64];
    std::snprintf(name, sizeof name, "frame_%05d.%s", frameNumber, format.c_str());
    return (fs::path(dirName) / name).string();
  };
  // Pictures in all: the frame-number span (in 64 bits: numbers reach INT_MAX).
  const long long pictures =
      many || video ? (long long)seq.frames.back().frameNumber - seq.frames.front().frameNumber + 1
                    : 1;

  // The model and the calibration are checked before the display: bad input gets its own
  // message even where there is no X.
  std::unique_ptr<FacePipeline> pipeline = o.model.makePipeline();
  o.effects.applyTo(*pipeline);

  // Say how to get a display instead of aborting in GLX.
  if (const std::string missing = missingDisplay("sfae render ..."); !missing.empty())
  {
    std::cerr << "sfae: error: " << missing << "\n";
    return 2;
  }

  // "--antialias off" trades FXAA's smooth edges for speed when pictures are only a preview.
  OffscreenRenderer renderer(pipeline->outputPort(), w, h, shading, o.antialias == "fxaa");
  FaceScene& scene = renderer.scene();
  Overlays overlays(*pipeline, scene);
  if (!seq.frames.empty()) pipeline->setFrame(seq.frames.front());
  // One camera for the whole run, placed on the first frame, so the head moves in the picture.
  scene.setCamera(preset);

  installInterruptHandlers();
  ProgressBar bar("render", long(pictures));
  // Renders every picture into `writer`, which encodes frame k while frame k+1 renders.
  const auto renderAll = [&](FrameWriter& writer)
  {
    for (std::size_t i = 0; i < seq.frames.size() && !interrupted(); ++i)
    {
      pipeline->setFrame(seq.frames[i]);
      overlays.update(overlay, o.selectFap, false);
      RgbImage picture = renderer.render();
      // This frame holds until the next stored one: its own picture, then one per missing
      // number.
      const int first = seq.frames[i].frameNumber;
      const int last = i + 1 < seq.frames.size() ? seq.frames[i + 1].frameNumber - 1 : first;
      for (long long k = first; k <= last && !interrupted(); ++k)
      {
        writer.submit(k == last ? std::move(picture) : picture, pathOf(int(k)));
        bar.update(long(writer.written()));
      }
    }
    writer.finish();
    bar.update(long(writer.written()));
    bar.finish();
    return writer.written();
  };

  std::size_t done = 0;
  if (!video)
  {
    FrameWriter writer;
    done = renderAll(writer);
    if (interrupted())
    {
      std::cerr << "sfae: interrupted (signal " << interruptSignal() << ") after " << done << " of "
                << pictures << " frames; every written file is complete\n";
      return 130;
    }
    std::cout << "wrote " << done << (done == 1 ? " image" : " images") << " (" << w << "x" << h
              << ") to " << o.out << "\n";
    return 0;
  }

  // The video is written under a temporary name and renamed when ffmpeg has finished it; on an
  // error or a signal ffmpeg is stopped and the temporary removed, so no partial file is left.
  const double seconds = double(pictures) / seq.fps;
  try
  {
    writeFileAtomically(o.out,
                        [&](const std::string& tmp)
                        {
                          VideoSettings settings;
                          settings.width = w;
                          settings.height = h;
                          settings.fps = seq.fps;
                          RemovedAtExit soundtrack;
                          if (o.audio.given())
                          {
                            // The stretch of the audio under the selected frames, cut or padded to
                            // the video's length, for ffmpeg to encode as it is.
                            const fs::path t(tmp);
                            soundtrack.path =
                                (t.parent_path() / (t.stem().string() + ".audio.wav")).string();
                            writeWav(soundtrack.path, audioSegment(audio, span.start, seconds));
                            settings.audioFile = soundtrack.path;
                            settings.audioSampleRate = audio.sampleRate;
                          }
                          VideoEncoder encoder(ffmpeg, tmp, settings, o.out);
                          {
                            FrameWriter writer([&encoder](const RgbImage& image, const std::string&)
                                               { encoder.writeFrame(image); });
                            done = renderAll(writer);
                          }
                          if (interrupted()) throw Interrupted{};
                          encoder.finish();
                          // A signal during ffmpeg's last seconds still means "stop": nothing is
                          // kept.
                          if (interrupted()) throw Interrupted{};
                        });
  }
  catch (const Interrupted&)
  {
    std::cerr << "sfae: interrupted (signal " << interruptSignal() << ") after " << done << " of "
              << pictures << " frames; no video was written\n";
    return 130;
  }
  char summary[160];
  std::snprintf(summary, sizeof summary, " (%zu frames, %dx%d, %s fps, %.2f s%s)", done, w, h,
                frameRateText(seq.fps).c_str(), seconds, o.audio.given() ? ", with sound" : "");
  std::cout << "wrote " << o.out << summary << "\n";
  return 0;
}

CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<RenderOptions>();
      CLI::App* cmd =
          app.add_subcommand("render", "render the face to images (headless, needs X or Xvfb)");
      opts->frame.addTo(cmd, true);
      opts->model.addTo(cmd);
      cmd->add_option("--out", opts->out,
                      "output directory (with --fap), image file, or video file (.mp4)")
          ->required();
      cmd->add_option("--size", opts->size, "image size WIDTHxHEIGHT (default 1280x720)");
      opts->look.addTo(cmd);
      cmd->add_option("--format", opts->format, "png (default), exr or tif, for --fap runs");
      cmd->add_option("--antialias", opts->antialias,
                      "fxaa (default: smooth edges) or off (faster pictures)")
          ->check(CLI::IsMember({"fxaa", "off"}));
      cmd->add_option("--overlay", opts->overlays, "ellipsoids, weights, areas, fps (repeatable)")
          ->delimiter(',');
      cmd->add_option("--select-fap", opts->selectFap, "FAP whose ellipsoid/weights are shown")
          ->check(CLI::Range(3, 68));
      opts->effects.addTo(cmd);
      opts->audio.addTo(cmd, "a WAV file to put in an .mp4 --out as its sound (AAC)");
      cmd->callback([opts]() { exitStatus() = run(*opts); });
    });
} // namespace
} // namespace sfae::app
