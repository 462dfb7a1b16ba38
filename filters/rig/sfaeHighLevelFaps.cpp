#include "sfaeHighLevelFaps.h"

#include "sfaeJsonDocument.h"

#include <algorithm>
#include <cmath>

namespace sfae
{
namespace
{

template <size_t N>
void loadTable(const std::string& path, const char* rootKey, const std::array<NamedCode, N>& codes,
               std::array<FapVector, N>& out)
{
  const auto document = JsonDocument::load(path);
  const JsonValue root = document->root();
  root.allowOnly({rootKey});
  const JsonValue table = root[rootKey];
  if (!table.isObject()) table.fail("an object keyed by name");
  for (const JsonValue& entry : table.members())
  {
    const auto code = std::find_if(codes.begin(), codes.end(),
                                   [&](const NamedCode& c) { return c.name == entry.key(); });
    if (code == codes.end()) entry.error("unknown name (see sfaeMpeg4Tables)");
    const FapVector v = readFapVector(entry);
    if (code->code == 0 && std::any_of(v.begin(), v.end(), [](double x) { return x != 0; }))
      entry.error("code 0 is the neutral face and must be empty");
    out[code->code] = v;
  }
  for (const NamedCode& c : codes)
    if (c.code != 0 && !table.has(std::string(c.name)))
      document->lines().fail(jsonMemberPath(table.path(), std::string(c.name)), "missing");
}

int clampInt(int v, int lo, int hi)
{
  return std::min(std::max(v, lo), hi);
}
} // namespace

FapVector readFapVector(const JsonValue& entry)
{
  if (!entry.isObject()) entry.fail("{FAP name: value}");
  FapVector v{};
  for (const JsonValue& f : entry.members())
  {
    const int n = f.keyFapNumber();
    const FapInfo& info = fap(n);
    if (info.kind == FapKind::HighLevel) f.error("must be a low-level FAP");
    // Beyond the typical range is allowed (designers exaggerate), beyond twice it is a typo.
    const double span = 2 * std::max(std::abs(info.minValue), std::abs(info.maxValue));
    v[n - 1] = f.number(-span, span);
  }
  return v;
}

void loadVisemes(const std::string& path, HighLevelLibrary& lib)
{
  loadTable(path, "visemes", visemeTable(), lib.visemes);
}

void loadExpressions(const std::string& path, HighLevelLibrary& lib)
{
  loadTable(path, "expressions", expressionTable(), lib.expressions);
}

FapVector visemeBlend(const VisemeRecord& r, const HighLevelLibrary& lib)
{
  const FapVector& a = lib.visemes[clampInt(r.select1, 0, kNumVisemes - 1)];
  const FapVector& b = lib.visemes[clampInt(r.select2, 0, kNumVisemes - 1)];
  const double w = clampInt(r.blend, 0, 63) / 63.0;
  FapVector out{};
  for (int i = 0; i < kNumFaps; ++i)
    out[i] = a[i] * w + b[i] * (1.0 - w);
  return out;
}

FapVector expressionBlend(const ExpressionRecord& r, const HighLevelLibrary& lib)
{
  const FapVector& a = lib.expressions[clampInt(r.select1, 0, kNumExpressions - 1)];
  const FapVector& b = lib.expressions[clampInt(r.select2, 0, kNumExpressions - 1)];
  const double w1 = clampInt(r.intensity1, 0, 63) / 63.0;
  const double w2 = clampInt(r.intensity2, 0, 63) / 63.0;
  FapVector out{};
  for (int i = 0; i < kNumFaps; ++i)
    out[i] = a[i] * w1 + b[i] * w2;
  return out;
}

FapVector effectiveFaps(const FapFrame& frame, const HighLevelLibrary& lib)
{
  FapVector high{};
  if (frame.defined[0])
  {
    const FapVector v = visemeBlend(frame.viseme, lib);
    for (int i = 0; i < kNumFaps; ++i)
      high[i] += v[i];
  }
  if (frame.defined[1])
  {
    const FapVector e = expressionBlend(frame.expression, lib);
    for (int i = 0; i < kNumFaps; ++i)
      high[i] += e[i];
  }
  FapVector out{};
  for (int i = 2; i < kNumFaps; ++i)
    out[i] = frame.defined[i] ? frame.value[i] : high[i];
  return out;
}

} // namespace sfae
