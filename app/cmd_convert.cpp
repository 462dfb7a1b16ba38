// sfae convert: between MPEG-4 FAP files and the animation files of face trackers and lip-sync
// tools.
//   face-capture CSV (OpenFace 2, Live Link Face) -> .fap, resampled to --fps
//   phoneme timings (MBROLA .pho, Rhubarb Lip Sync JSON/TSV, a plain phoneme list) -> .fap,
//     through the coarticulation of sfae speak
//   .fap -> Live Link Face CSV (each frame fitted to ARKit's 52 shapes, head and eye angles)
#include "sfaeCaptureCsv.h"
#include "sfaeCommand.h"
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeFapFile.h"
#include "sfaeFrameOptions.h"
#include "sfaeHighLevelFaps.h"
#include "sfaeSpeechOptions.h"
#include "sfaeTimingFiles.h"

#include <filesystem>
#include <iostream>
#include <memory>

namespace sfae::app
{
namespace
{
namespace fs = std::filesystem;

struct ConvertOptions
{
  std::string in, out;
  double fps = 25;
  double inputFps = 0;
  FrameOptions decoding; ///< how a .fap input is decoded
  SpeechOptions speech;  ///< how a timing file becomes FAPs
};

int run(const ConvertOptions& o)
{
  const std::string inExt = lowercaseExtension(o.in), outExt = lowercaseExtension(o.out);
  std::vector<Warning> warnings;
  if (inExt == ".csv")
  {
    if (outExt != ".fap")
      throw std::runtime_error(o.out + ": a capture CSV converts to a .fap file (--out X.fap)");
    CaptureReadOptions co;
    co.fps = o.fps;
    co.inputFps = o.inputFps;
    CaptureFormat format{};
    const FapSequence seq = readCaptureCsv(o.in, co, &warnings, &format);
    for (const Warning& w : warnings)
      std::cerr << w.text() << "\n";
    writeFapFile(o.out, seq);
    std::cout << "wrote " << o.out << " (" << seq.size() << " frames at " << seq.fps
              << " fps, from "
              << (format == CaptureFormat::OpenFace ? "OpenFace" : "Live Link Face") << ")\n";
    return 0;
  }
  if (speech::isTimingFile(o.in))
  {
    if (outExt != ".fap")
      throw std::runtime_error(o.out + ": phoneme timings convert to a .fap file (--out X.fap)");
    const speech::PhonemeTrack track = speech::readTimingFile(o.in, &warnings);
    SpeechOptions so = o.speech;
    so.fps = o.fps;
    const FapSequence seq =
        so.animate(track, track.duration, fs::path(o.in).filename().string(), &warnings);
    for (const Warning& w : warnings)
      std::cerr << w.text() << "\n";
    writeFapFile(o.out, seq);
    std::cout << "wrote " << o.out << " (" << seq.size() << " frames at " << seq.fps
              << " fps, from " << track.phones.size() << " "
              << (track.set == speech::PhonemeSet::Rhubarb ? "mouth cues" : "phonemes") << ")\n";
    return 0;
  }
  if (inExt == ".fap")
  {
    if (outExt != ".csv")
      throw std::runtime_error(o.out +
                               ": a .fap file converts to Live Link Face CSV (--out X.csv)");
    FrameOptions frames = o.decoding;
    frames.fapFile = o.in;
    const FapSequence seq = frames.resolve(&warnings);
    for (const Warning& w : warnings)
      std::cerr << w.text() << "\n";
    HighLevelLibrary library;
    loadVisemes(dataFile("visemes.json"), library);
    loadExpressions(dataFile("expressions.json"), library);
    const long long rows = writeLiveLinkCsv(o.out, seq, library);
    std::cout << "wrote " << o.out << " (" << rows
              << " rows of Live Link Face CSV at 60 fps: ARKit's 52 shapes fitted to each of "
              << seq.size() << " frames)\n";
    return 0;
  }
  throw std::runtime_error(o.in + ": expected a .csv (OpenFace, Live Link Face), phoneme timings "
                                  "(.pho, Rhubarb .json or .tsv, a .txt phoneme list) or a .fap "
                                  "file");
}

CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<ConvertOptions>();
      CLI::App* cmd = app.add_subcommand(
          "convert", "convert a face tracker's CSV (OpenFace 2, Live Link Face) or phoneme "
                     "timings (MBROLA .pho, Rhubarb Lip Sync .json/.tsv, a phoneme list) to a "
                     ".fap file, or a .fap file to Live Link Face CSV");
      cmd->add_option("in", opts->in, "the file to convert (.csv, .pho, .json, .tsv, .txt or .fap)")
          ->required();
      cmd->add_option("--out,-o", opts->out, "the file to write (.fap or .csv)")->required();
      cmd->add_option("--fps", opts->fps, "the .fap file's rate (default 25)")
          ->check(CLI::Range(1.0, 1000.0));
      cmd->add_option("--input-fps", opts->inputFps,
                      "Live Link Face's rate, when its timecodes do not show it (default 60)")
          ->check(CLI::Range(1.0, 1000.0));
      opts->decoding.addDecodingOptions(cmd); // reading a .fap file
      opts->speech.addTo(cmd);                // from phoneme timings
      cmd->callback([opts]() { exitStatus() = run(*opts); });
    });
} // namespace
} // namespace sfae::app
