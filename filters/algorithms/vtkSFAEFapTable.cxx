#include "vtkSFAEFapTable.h"

#include "sfaeFapu.h"
#include "sfaeFxModel.h"
#include "sfaeMpeg4Tables.h"

#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSFAEFapTable);

namespace
{
const sfae::FapInfo* info(int fap)
{
  return fap >= 1 && fap <= sfae::kNumFaps ? &sfae::fap(fap) : nullptr;
}

// The tables hold string_views; the C interface needs NUL-terminated strings that live forever.
const char* stored(std::string_view text)
{
  static std::map<std::string, std::string, std::less<>> pool;
  auto it = pool.find(text);
  if (it == pool.end()) it = pool.emplace(std::string(text), std::string(text)).first;
  return it->second.c_str();
}
} // namespace

int vtkSFAEFapTable::GetNumberOfFaps()
{
  return sfae::kNumFaps;
}

const char* vtkSFAEFapTable::GetFapName(int fap)
{
  const sfae::FapInfo* f = info(fap);
  return f ? stored(f->name) : "";
}

int vtkSFAEFapTable::GetFapNumber(const char* name)
{
  return name ? sfae::fapByName(name).value_or(0) : 0;
}

int vtkSFAEFapTable::GetFapKind(int fap)
{
  const sfae::FapInfo* f = info(fap);
  return f ? static_cast<int>(f->kind) : -1;
}

const char* vtkSFAEFapTable::GetFapUnitName(int fap)
{
  const sfae::FapInfo* f = info(fap);
  return f && f->unit != sfae::FapUnit::None ? stored(sfae::unitName(f->unit)) : "";
}

void vtkSFAEFapTable::GetFapDirection(int fap, double direction[3])
{
  const sfae::FapInfo* f = info(fap);
  direction[0] = f ? f->direction.x : 0;
  direction[1] = f ? f->direction.y : 0;
  direction[2] = f ? f->direction.z : 0;
}

int vtkSFAEFapTable::GetFapFeaturePoint(int fap)
{
  const sfae::FapInfo* f = info(fap);
  return f ? f->featurePoint : 0;
}

bool vtkSFAEFapTable::IsFapBidirectional(int fap)
{
  const sfae::FapInfo* f = info(fap);
  return f && f->bidirectional;
}

double vtkSFAEFapTable::GetFapMinValue(int fap)
{
  const sfae::FapInfo* f = info(fap);
  return f ? f->minValue : 0;
}

double vtkSFAEFapTable::GetFapMaxValue(int fap)
{
  const sfae::FapInfo* f = info(fap);
  return f ? f->maxValue : 0;
}

double vtkSFAEFapTable::GetFapUnitSize(vtkPolyData* model, int fap)
{
  const sfae::FapInfo* f = info(fap);
  if (!f || f->unit == sfae::FapUnit::None) return 0;
  if (f->unit == sfae::FapUnit::AU) return sfae::Fapu{}.unitSize(f->unit);
  const std::optional<sfae::Fapu> fapu = model ? sfae::fx::readFapu(model) : std::nullopt;
  return fapu ? fapu->unitSize(f->unit) : 0;
}

const char* vtkSFAEFapTable::GetFeaturePointName(int code)
{
  return stored(sfae::featurePointName(code));
}

void vtkSFAEFapTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfFaps: " << sfae::kNumFaps << "\n";
}
