// The fields of the FAP 1 (viseme) and FAP 2 (expression) records in file order, with their
// ranges (fact sheet §5), shared by the .fap reader and writer so both check the same limits.
#pragma once

#include "sfaeFapFrame.h"

#include <array>
#include <string_view>

namespace sfae::detail
{

struct RecordField
{
  std::string_view name;
  int maxValue; ///< every field ranges 0..maxValue
};

constexpr std::array<RecordField, 4> kVisemeFields = {{{"viseme_select1", kNumVisemes - 1},
                                                       {"viseme_select2", kNumVisemes - 1},
                                                       {"viseme_blend", 63},
                                                       {"viseme_def", 1}}};

constexpr std::array<RecordField, 6> kExpressionFields = {
    {{"expression_select1", kNumExpressions - 1},
     {"expression_intensity1", 63},
     {"expression_select2", kNumExpressions - 1},
     {"expression_intensity2", 63},
     {"init_face", 1},
     {"expression_def", 1}}};

inline std::array<int, 4> fieldsOf(const VisemeRecord& r)
{
  return {r.select1, r.select2, r.blend, r.def};
}
inline std::array<int, 6> fieldsOf(const ExpressionRecord& r)
{
  return {r.select1, r.intensity1, r.select2, r.intensity2, r.initFace, r.def};
}
inline VisemeRecord visemeFrom(const std::array<int, 4>& f)
{
  return {f[0], f[1], f[2], f[3]};
}
inline ExpressionRecord expressionFrom(const std::array<int, 6>& f)
{
  return {f[0], f[1], f[2], f[3], f[4], f[5]};
}

/// Largest |value| of a low-level FAP the reader accepts and the writer writes. Far beyond any
/// FAP's range (the widest, eyeball yaw, is 153600 AU), it only keeps absurd numbers out of
/// the float arithmetic downstream.
constexpr double kMaxAbsFapValue = 1e9;

} // namespace sfae::detail
