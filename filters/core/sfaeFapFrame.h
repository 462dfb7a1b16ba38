// One frame of Facial Animation Parameters: what a decoder holds after reading a frame.
#pragma once

#include "sfaeMpeg4Tables.h"

#include <array>

namespace sfae
{

/// FAP 1: a blend of two visemes (fact sheet §5). blend/63 weighs viseme 1.
struct VisemeRecord
{
  int select1 = 0; ///< 0..14
  int select2 = 0; ///< 0..14
  int blend = 0;   ///< 0..63
  int def = 0;     ///< 0/1: has no influence on animation
};

/// FAP 2: two expressions, each with its own intensity/63 (fact sheet §5).
struct ExpressionRecord
{
  int select1 = 0;    ///< 0..6
  int intensity1 = 0; ///< 0..63
  int select2 = 0;    ///< 0..6
  int intensity2 = 0; ///< 0..63
  int initFace = 0;   ///< 0/1
  int def = 0;        ///< 0/1
};

/// Two facts per FAP, kept apart because the decoding options separate them:
///  - `mask`, what the frame SENT: the file's mask line. `sfae info`'s frames_sent and the .fap
///    writer read it.
///  - `defined`, what the decoder HOLDS for the frame: the sent FAPs, plus the values the
///    unmasked policy held from an earlier frame (UnmaskedPolicy::Hold) and the fill-ins of the
///    left/right and inner/outer-lip rules. The deformation (effectiveFaps) and every player read
///    it: a defined value overrides the viseme/expression contribution, an undefined one does not.
/// A sent FAP is always defined; the setters below keep that.
struct FapFrame
{
  int frameNumber = 0;                  ///< as written in the file
  std::array<double, kNumFaps> value{}; ///< index n-1 for FAP n; [0], [1] unused (records below)
  std::array<bool, kNumFaps> mask{};    ///< what the frame sent
  std::array<bool, kNumFaps> defined{}; ///< what the decoder holds (sent, held or filled in)
  VisemeRecord viseme;                  ///< valid when defined[0]
  ExpressionRecord expression;          ///< valid when defined[1]

  double& operator[](int fapNumber) { return value[fapNumber - 1]; }
  double operator[](int fapNumber) const { return value[fapNumber - 1]; }
  /// Marks FAP n (1..68) sent in this frame, and so defined (FAP 1/2: after filling the record).
  void markSent(int fapNumber) { mask[fapNumber - 1] = defined[fapNumber - 1] = true; }
  /// Sets FAP n (3..68) and marks it sent.
  void set(int fapNumber, double v)
  {
    value[fapNumber - 1] = v;
    markSent(fapNumber);
  }
  /// The frame as a file would carry what the decoder holds: every defined value marked sent.
  /// For saving a decoded pose (the viewer's 's' key), since the writer writes what was sent.
  FapFrame definedAsSent() const
  {
    FapFrame f = *this;
    f.mask = f.defined;
    return f;
  }
};

} // namespace sfae
