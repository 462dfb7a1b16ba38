#include "sfaeShapeSet.h"

#include "sfaeDataPath.h"
#include "sfaeJsonDocument.h"
#include "sfaeMpeg4Tables.h"

#include <algorithm>
#include <cmath>

namespace sfae
{
namespace
{
// The fit: a bound weight is freed when the gradient pulls it inward by more than this; the
// ridge (relative to Q's mean diagonal) makes Q positive definite where shapes are sums of
// others; the iteration cap only guards against a cycle (each iteration frees one weight).
constexpr double kFitTolerance = 1e-12;
constexpr double kFitRidge = 1e-9;
constexpr int kFitMaxIterations = 1000;

// Solves the symmetric positive definite system M x = r (Cholesky; M is m x m, row-major).
std::vector<double> solveSymmetric(std::vector<double> M, std::vector<double> r)
{
  const size_t m = r.size();
  for (size_t j = 0; j < m; ++j)
  {
    double d = M[j * m + j];
    for (size_t k = 0; k < j; ++k)
      d -= M[j * m + k] * M[j * m + k];
    d = std::sqrt(std::max(d, 1e-300));
    M[j * m + j] = d;
    for (size_t i = j + 1; i < m; ++i)
    {
      double v = M[i * m + j];
      for (size_t k = 0; k < j; ++k)
        v -= M[i * m + k] * M[j * m + k];
      M[i * m + j] = v / d;
    }
  }
  for (size_t i = 0; i < m; ++i)
  {
    for (size_t k = 0; k < i; ++k)
      r[i] -= M[i * m + k] * r[k];
    r[i] /= M[i * m + i];
  }
  for (size_t i = m; i-- > 0;)
  {
    for (size_t k = i + 1; k < m; ++k)
      r[i] -= M[k * m + i] * r[k];
    r[i] /= M[i * m + i];
  }
  return r;
}

void checkUniqueNames(const ShapeSet& set, const JsonValue& list)
{
  for (size_t i = 0; i < set.shapes.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (set.shapes[i].name == set.shapes[j].name)
        list[i]["name"].error("'" + set.shapes[i].name + "' is given twice (also shapes[" +
                              std::to_string(j) + "])");
}
} // namespace

std::optional<int> ShapeSet::find(std::string_view name) const
{
  for (size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

FapVector ShapeSet::faps(const std::vector<double>& weights) const
{
  FapVector out{};
  for (size_t s = 0; s < shapes.size() && s < weights.size(); ++s)
    if (weights[s] != 0)
      for (int f = 0; f < kNumFaps; ++f)
        out[f] += weights[s] * shapes[s].faps[f];
  return out;
}

std::optional<ShapeStandard> shapeStandardByName(std::string_view name)
{
  for (ShapeStandard s : {ShapeStandard::Arkit, ShapeStandard::Facs, ShapeStandard::Visemes})
    if (shapeStandardName(s) == name) return s;
  return std::nullopt;
}

std::string_view shapeStandardName(ShapeStandard standard)
{
  switch (standard)
  {
  case ShapeStandard::Arkit:
    return "arkit";
  case ShapeStandard::Facs:
    return "facs";
  case ShapeStandard::Visemes:
    break;
  }
  return "visemes";
}

ShapeSet loadShapeFile(const std::string& path, ShapeStandard standard)
{
  const auto document = JsonDocument::load(path);
  const JsonValue root = document->root();
  root.allowOnly({"shapes"});
  const JsonValue list = root["shapes"];
  if (!list.isArray() || list.size() == 0) list.fail("a list of shapes");
  ShapeSet set;
  set.standard = standard;
  set.file = path;
  std::vector<std::optional<JsonValue>> bases;
  for (const JsonValue& entry : list.elements())
  {
    entry.allowOnly({"name", "faps", "on"});
    Shape shape;
    shape.name = entry["name"].string();
    if (shape.name.empty()) entry["name"].fail("a shape name");
    shape.faps = readFapVector(entry["faps"]);
    set.shapes.push_back(shape);
    bases.push_back(entry.optional("on"));
  }
  checkUniqueNames(set, list);
  for (size_t i = 0; i < set.shapes.size(); ++i)
    if (bases[i])
    {
      const auto base = set.find(bases[i]->string());
      if (!base) bases[i]->fail("the name of another shape of this file");
      if (*base == static_cast<int>(i) || set.shapes[*base].on >= 0)
        bases[i]->fail("a shape that is not itself measured on another");
      set.shapes[i].on = *base;
    }
  return set;
}

ShapeSet loadVisemeSet(const std::string& mapPath, const std::string& visemesPath)
{
  HighLevelLibrary library;
  loadVisemes(visemesPath, library);
  const auto document = JsonDocument::load(mapPath);
  const JsonValue root = document->root();
  root.allowOnly({"visemes"});
  const JsonValue list = root["visemes"];
  if (!list.isArray() || list.size() == 0) list.fail("a list of visemes");
  std::vector<std::string> mpeg4Names;
  for (const NamedCode& c : visemeTable())
    mpeg4Names.emplace_back(c.name);
  ShapeSet set;
  set.standard = ShapeStandard::Visemes;
  set.file = mapPath;
  for (const JsonValue& entry : list.elements())
  {
    entry.allowOnly({"name", "mpeg4"});
    Shape shape;
    shape.name = entry["name"].string();
    if (shape.name.empty()) entry["name"].fail("a viseme name");
    const std::string mpeg4 = entry["mpeg4"].oneOf(mpeg4Names);
    const auto code = std::find(mpeg4Names.begin(), mpeg4Names.end(), mpeg4) - mpeg4Names.begin();
    shape.faps = library.visemes[code];
    set.shapes.push_back(shape);
  }
  checkUniqueNames(set, list);
  return set;
}

ShapeSet loadShapeSet(ShapeStandard standard)
{
  switch (standard)
  {
  case ShapeStandard::Arkit:
    return loadShapeFile(dataFile("arkit.json"), standard);
  case ShapeStandard::Facs:
    return loadShapeFile(dataFile("facs.json"), standard);
  case ShapeStandard::Visemes:
    break;
  }
  return loadVisemeSet(dataFile("oculus-visemes.json"), dataFile("visemes.json"));
}

std::vector<double> fitShapeWeights(const ShapeSet& set, const FapVector& faps)
{
  // min |A w - v|^2 over 0 <= w <= 1, A's columns the shapes with each FAP (row) divided by its
  // typical range: the box-constrained quadratic 1/2 w'Qw - b'w with Q = A'A, b = A'v, solved by
  // an active-set method (each step solves the free weights exactly, so the answer is exact,
  // not an iteration's approximation). Shapes that are sums of others make Q singular; a tiny
  // ridge picks the smallest such weights.
  const size_t n = set.shapes.size();
  std::vector<double> scale(kNumFaps, 0.0);
  for (int f = 0; f < kNumFaps; ++f)
  {
    const FapInfo& info = fap(f + 1);
    const double range = std::max(std::abs(info.minValue), std::abs(info.maxValue));
    scale[f] = range > 0 ? 1.0 / range : 0.0;
  }
  std::vector<double> Q(n * n, 0.0), b(n, 0.0);
  for (size_t i = 0; i < n; ++i)
  {
    for (int f = 0; f < kNumFaps; ++f)
      b[i] += set.shapes[i].faps[f] * scale[f] * faps[f] * scale[f];
    for (size_t j = 0; j < n; ++j)
      for (int f = 0; f < kNumFaps; ++f)
        Q[i * n + j] += set.shapes[i].faps[f] * set.shapes[j].faps[f] * scale[f] * scale[f];
  }
  double trace = 0;
  for (size_t i = 0; i < n; ++i)
    trace += Q[i * n + i];
  for (size_t i = 0; i < n; ++i)
    Q[i * n + i] += kFitRidge * (trace > 0 ? trace / n : 1.0);

  enum Bound : char
  {
    Free,
    Low,
    High
  };
  std::vector<Bound> state(n, Low);
  std::vector<double> w(n, 0.0);
  auto gradient = [&](size_t i)
  {
    double g = -b[i];
    for (size_t j = 0; j < n; ++j)
      g += Q[i * n + j] * w[j];
    return g;
  };
  for (int iteration = 0; iteration < kFitMaxIterations; ++iteration)
  {
    // Free the bound weight that most wants to move inward (KKT: done when none does).
    size_t best = n;
    double bestPull = kFitTolerance;
    for (size_t i = 0; i < n; ++i)
    {
      if (state[i] == Free) continue;
      const double g = gradient(i);
      const double pull = state[i] == Low ? -g : g;
      if (pull > bestPull) bestPull = pull, best = i;
    }
    if (best == n) break;
    state[best] = Free;
    // Minimise over the free weights with the others held; step back to the first bound the
    // step crosses, hold that weight there, and solve again.
    for (;;)
    {
      std::vector<size_t> freeIds;
      for (size_t i = 0; i < n; ++i)
        if (state[i] == Free) freeIds.push_back(i);
      const size_t m = freeIds.size();
      std::vector<double> M(m * m), r(m);
      for (size_t a2 = 0; a2 < m; ++a2)
      {
        r[a2] = b[freeIds[a2]];
        for (size_t j = 0; j < n; ++j)
          if (state[j] != Free) r[a2] -= Q[freeIds[a2] * n + j] * w[j];
        for (size_t c = 0; c < m; ++c)
          M[a2 * m + c] = Q[freeIds[a2] * n + freeIds[c]];
      }
      const std::vector<double> target = solveSymmetric(M, r);
      double t = 1.0;
      size_t blocking = m;
      for (size_t k = 0; k < m; ++k)
      {
        const double from = w[freeIds[k]], to = target[k];
        if (to < 0 && from - to > 0)
        {
          const double tk = from / (from - to);
          if (tk < t) t = tk, blocking = k;
        }
        else if (to > 1 && to - from > 0)
        {
          const double tk = (1 - from) / (to - from);
          if (tk < t) t = tk, blocking = k;
        }
      }
      for (size_t k = 0; k < m; ++k)
        w[freeIds[k]] = std::clamp(w[freeIds[k]] + t * (target[k] - w[freeIds[k]]), 0.0, 1.0);
      if (blocking == m) break;
      const size_t id = freeIds[blocking];
      state[id] = target[blocking] < 0 ? Low : High;
      w[id] = state[id] == Low ? 0.0 : 1.0;
    }
  }
  return w;
}

} // namespace sfae
