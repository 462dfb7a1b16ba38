// The options every command that poses the face shares: a FAP file (with its frame range and
// decoding choices) or values set on the command line.
#pragma once

#include "sfaeFapFile.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace sfae::app
{

/// Where the frames a command plays lie in their stream file: what audio recorded with the whole
/// file needs to stay in step with a --frames selection.
struct StreamSpan
{
  double start = 0;        ///< seconds from the file's first frame to the first selected one
  double fileDuration = 0; ///< seconds, the whole file (FapSequence::duration)
};

struct FrameOptions
{
  std::string fapFile;
  std::string anim;    ///< a face-capture CSV (OpenFace, Live Link Face) played like a .fap file
  double animFps = 25; ///< the rate --anim is resampled to
  std::string frames = "all";      ///< "all", "K", "A:B" (frame indices, 0-based, B inclusive)
  std::vector<std::string> sets;   ///< "N=V" or "name=V"
  std::vector<std::string> shapes; ///< "standard:name=weight" (sfaeShapeSet.h)
  std::string viseme;              ///< "s1[,s2,blend]" codes or names
  std::string expression;          ///< "s1,i1[,s2,i2]" codes or names
  std::string unmasked = "zero";
  bool interpolateLeftRight = false;
  bool interpolateLip = false;

  /// Adds --fap, --anim, --anim-fps, --frames (when `withFrames`), --set, --shape, --viseme,
  /// --expression, --unmasked,
  /// --interpolate-lr, --interpolate-lip.
  void addTo(CLI::App* cmd, bool withFrames);
  /// Only how a .fap file is decoded: --unmasked, --interpolate-lr, --interpolate-lips.
  void addDecodingOptions(CLI::App* cmd);
  /// The stream the frames come from (--fap or --anim), empty for a single posed frame.
  const std::string& streamFile() const { return fapFile.empty() ? anim : fapFile; }
  bool posed() const
  {
    return !fapFile.empty() || !anim.empty() || !sets.empty() || !shapes.empty() ||
           !viseme.empty() || !expression.empty();
  }

  /// The frames to produce: the selected frames of the file, or one frame built from --set,
  /// --shape, --viseme and --expression (which also apply on top of each file frame). Warnings of
  /// the reader go to `warnings`; where the selection lies in the file to `span`. Throws
  /// InputError / std::runtime_error with a clear message.
  FapSequence resolve(std::vector<Warning>* warnings = nullptr, StreamSpan* span = nullptr) const;
  /// Indices into the file's frames selected by --frames (all of them for "all").
  static std::vector<std::size_t> selectFrames(const std::string& spec, std::size_t count);
};

} // namespace sfae::app
