// The anatomical limits of data/influence.json as the tests see them: conformance (a FAP moves
// its feature point by exactly value x FAPU) holds where a value is used as sent, i.e. up to
// limit_knee times the limit; the tests pick their values inside that range.
#pragma once

#include "sfaeDataPath.h"
#include "sfaeMpeg4Tables.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

namespace sfae::test
{
/// `fraction` of the FAP's typical range on the side of `sign`, kept within 95 % of the linear
/// part of its anatomical limit.
inline double conformanceValue(const sfae::FapInfo& f, double fraction, int sign = +1)
{
  static const nlohmann::json root = []
  {
    std::ifstream in(sfae::dataFile("influence.json"));
    return nlohmann::json::parse(in);
  }();
  const double range = sign > 0 ? f.maxValue : f.minValue;
  double v = fraction * range;
  const double knee = root.value("limit_knee", 0.8);
  if (root.contains("limits") && root["limits"].contains(std::string(f.name)))
  {
    const double limit = root["limits"][std::string(f.name)][sign > 0 ? 1 : 0].get<double>();
    if (std::abs(v) > 0.95 * knee * std::abs(limit)) v = 0.95 * knee * limit;
  }
  return v;
}
} // namespace sfae::test
