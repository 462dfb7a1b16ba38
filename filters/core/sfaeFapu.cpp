#include "sfaeFapu.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace sfae
{

double Fapu::unitSize(FapUnit unit) const
{
  switch (unit)
  {
  case FapUnit::IRISD:
    return IRISD0 / 1024.0;
  case FapUnit::ES:
    return ES0 / 1024.0;
  case FapUnit::ENS:
    return ENS0 / 1024.0;
  case FapUnit::MNS:
    return MNS0 / 1024.0;
  case FapUnit::MW:
    return MW0 / 1024.0;
  case FapUnit::AU:
    return kAngleUnit;
  case FapUnit::None:
    break;
  }
  return 0.0;
}

std::string_view lengthUnitName(LengthUnit unit)
{
  switch (unit)
  {
  case LengthUnit::IRISD0:
    return "IRISD0";
  case LengthUnit::ES0:
    return "ES0";
  case LengthUnit::ENS0:
    return "ENS0";
  case LengthUnit::MNS0:
    return "MNS0";
  case LengthUnit::MW0:
    return "MW0";
  case LengthUnit::Cm:
    break;
  }
  return "cm";
}

std::optional<LengthUnit> lengthUnitByName(std::string_view name)
{
  for (LengthUnit u : kLengthUnits)
    if (lengthUnitName(u) == name) return u;
  return std::nullopt;
}

double Fapu::unitLength(LengthUnit unit) const
{
  switch (unit)
  {
  case LengthUnit::IRISD0:
    return IRISD0;
  case LengthUnit::ES0:
    return ES0;
  case LengthUnit::ENS0:
    return ENS0;
  case LengthUnit::MNS0:
    return MNS0;
  case LengthUnit::MW0:
    return MW0;
  case LengthUnit::Cm:
    break;
  }
  return 1.0;
}

void Fapu::setDistance(LengthUnit unit, double value)
{
  switch (unit)
  {
  case LengthUnit::IRISD0:
    IRISD0 = value;
    break;
  case LengthUnit::ES0:
    ES0 = value;
    break;
  case LengthUnit::ENS0:
    ENS0 = value;
    break;
  case LengthUnit::MNS0:
    MNS0 = value;
    break;
  case LengthUnit::MW0:
    MW0 = value;
    break;
  case LengthUnit::Cm:
    break;
  }
}

double Length::cm(const Fapu& fapu) const
{
  return value * fapu.unitLength(unit);
}

bool Fapu::valid() const
{
  for (double v : {IRISD0, ES0, ENS0, MNS0, MW0})
    if (!std::isfinite(v) || v <= 0) return false;
  return true;
}

Fapu measureFapu(const FeaturePointLookup& lookup)
{
  std::vector<std::string> missing;
  auto get = [&](int code)
  {
    auto p = lookup(code);
    if (!p)
    {
      missing.push_back(featurePointName(code));
      return Vec3{0, 0, 0};
    }
    return *p;
  };
  const Vec3 p31 = get(301), p33 = get(303), p35 = get(305), p36 = get(306), p915 = get(915),
             p22 = get(202), p83 = get(803), p84 = get(804);
  if (!missing.empty())
  {
    std::string list;
    for (const auto& m : missing)
      list += (list.empty() ? "" : ", ") + m;
    throw std::runtime_error("cannot measure the FAPU: missing feature point(s) " + list);
  }
  Fapu f;
  f.IRISD0 = p31.y - p33.y;
  f.ES0 = p35.x - p36.x;
  f.ENS0 = 0.5 * (p35.y + p36.y) - p915.y;
  f.MNS0 = p915.y - p22.y;
  f.MW0 = p83.x - p84.x;
  if (!f.valid())
    throw std::runtime_error("FAPU not positive (feature points out of place): " + describeFapu(f));
  return f;
}

std::string describeFapu(const Fapu& f)
{
  char buf[160];
  std::snprintf(buf, sizeof buf, "IRISD0=%.4g ES0=%.4g ENS0=%.4g MNS0=%.4g MW0=%.4g", f.IRISD0,
                f.ES0, f.ENS0, f.MNS0, f.MW0);
  return buf;
}

} // namespace sfae
