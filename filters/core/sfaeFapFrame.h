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

struct FapFrame
{
  int frameNumber = 0;                  ///< as written in the file
  std::array<double, kNumFaps> value{}; ///< index n-1 for FAP n; [0], [1] unused (records below)
  std::array<bool, kNumFaps> mask{};    ///< what the frame sent
  VisemeRecord viseme;                  ///< valid when mask[0]
  ExpressionRecord expression;          ///< valid when mask[1]

  double& operator[](int fapNumber) { return value[fapNumber - 1]; }
  double operator[](int fapNumber) const { return value[fapNumber - 1]; }
  /// Sets FAP n (3..68) and marks it sent.
  void set(int fapNumber, double v)
  {
    value[fapNumber - 1] = v;
    mask[fapNumber - 1] = true;
  }
};

} // namespace sfae
