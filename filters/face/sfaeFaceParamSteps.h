// The steps of loadParams (sfaeFaceParams.h): the reader of face.json's keys by dotted path,
// and one reader per section of the file, in the order loadParams takes them (a later section
// may check its values against an earlier one's). Private to the face builder: declared here
// so the unit tests can check each section on its own.
#pragma once

#include "sfaeDiagnostics.h"
#include "sfaeFaceParams.h"
#include "sfaeJsonDocument.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace sfae::face::params
{

// The head's superellipse and dome exponents: below 0.25 the sections pinch to a star, above
// 16 they are boxes, and far beyond, the powers of the section radius under- or overflow (an
// exponent of 10^6 built NaN points).
constexpr double kMinExponent = 0.25, kMaxExponent = 16;

// Looks keys up by dotted path ("eyes.centre.0": an array element by its index) with the wording
// of face.md, and remembers every key it was asked for: a member of a visited object that no
// lookup asked for is a typo (rejectUnknownKeys), so the known keys follow the reader.
class Reader
{
public:
  explicit Reader(const JsonValue& root) : Root(root) {}

  JsonValue at(const std::string& path) const
  {
    // Split at dots; a key may itself contain dots (feature point names such as "2.10"), so
    // the longest run of parts that names an existing key wins.
    std::vector<std::string> parts;
    std::stringstream ss(path);
    for (std::string part; std::getline(ss, part, '.');)
      parts.push_back(part);
    JsonValue node = Root;
    for (size_t i = 0; i < parts.size();)
    {
      if (node.isArray())
      {
        const std::string& part = parts[i];
        if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos)
          node.fail("an object, found an array");
        const size_t idx = std::stoul(part);
        if (idx >= node.size())
          node.document().lines().fail(jsonElementPath(node.path(), idx), "missing");
        node = node[idx];
        ++i;
        continue;
      }
      bool found = false;
      for (size_t j = parts.size(); j > i && !found && node.isObject(); --j)
      {
        std::string key = parts[i];
        for (size_t q = i + 1; q < j; ++q)
          key += "." + parts[q];
        if (node.has(key))
        {
          ask(node, key);
          node = node[key];
          i = j;
          found = true;
        }
      }
      if (!found)
      {
        std::string rest = parts[i];
        for (size_t q = i + 1; q < parts.size(); ++q)
          rest += "." + parts[q];
        if (node.isObject()) ask(node, parts[i]);
        node.document().lines().fail(jsonMemberPath(node.path(), rest), "missing");
      }
    }
    return node;
  }
  /// Whether `section` has `key` (an optional one; asking makes it a known key).
  bool has(const std::string& section, const std::string& key) const
  {
    const JsonValue parent = at(section);
    if (!parent.isObject()) return false;
    ask(parent, key);
    return parent.has(key);
  }
  [[noreturn]] void fail(const std::string& path, const std::string& what) const
  {
    at(path).error(what);
  }
  /// Each object a lookup went through may hold only the keys some lookup asked for (and
  /// comments, keys starting with '_').
  void rejectUnknownKeys() const
  {
    for (const auto& [path, object] : Asked)
      object.first.allowOnly(object.second);
  }
  double num(const std::string& path) const
  {
    const JsonValue v = at(path);
    if (!v.isNumber()) v.error("expected a number");
    const double d = v.json().get<double>();
    if (!std::isfinite(d)) v.error("expected a finite number");
    return d;
  }
  /// `fallback` when the key of `section` is absent (parameters added later: older files keep
  /// their face), else num().
  double numOr(const std::string& section, const std::string& key, double fallback) const
  {
    if (!has(section, key)) return fallback;
    return num(section + "." + key);
  }
  double positive(const std::string& path) const
  {
    const double d = num(path);
    if (d <= 0) fail(path, "expected a positive number");
    return d;
  }
  double within(const std::string& path, double lo, double hi) const
  {
    const double d = num(path);
    if (!(d >= lo && d <= hi)) fail(path, "expected a number within " + range(lo, hi));
    return d;
  }
  int integer(const std::string& path, int lo, int hi) const
  {
    const JsonValue v = at(path);
    if (!v.isInteger()) v.error("expected an integer");
    // Compared as a double: get<int>() of 4294967308 would wrap into the range.
    const double d = v.json().get<double>();
    if (d < lo || d > hi)
      v.error("expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(d);
  }
  std::string text(const std::string& path) const
  {
    const JsonValue v = at(path);
    if (!v.isString()) v.error("expected a string");
    return v.json().get<std::string>();
  }
  /// Grid spacing in cm. Bounded below so that a typo (0.0001) cannot ask for billions of
  /// vertices: at 0.1 cm the head is still under a million.
  double spacing(const std::string& path) const
  {
    const double d = num(path);
    if (d < 0.1 || d > 10) fail(path, "expected a grid spacing in 0.1..10 cm");
    return d;
  }
  std::vector<double> list(const std::string& path, size_t minSize, bool ascending = false) const
  {
    const JsonValue v = at(path);
    if (!v.isArray()) fail(path, "expected an array of numbers");
    std::vector<double> out;
    for (const auto& e : v.json())
    {
      if (!e.is_number()) fail(path, "expected an array of numbers");
      out.push_back(e.get<double>());
    }
    if (out.size() < minSize)
      fail(path, "expected at least " + std::to_string(minSize) + " numbers");
    if (ascending)
      for (size_t i = 1; i < out.size(); ++i)
        if (!(out[i] > out[i - 1])) fail(path, "expected strictly ascending numbers");
    return out;
  }
  template <size_t N> std::array<double, N> fixed(const std::string& path) const
  {
    const auto v = list(path, N);
    if (v.size() != N) fail(path, "expected exactly " + std::to_string(N) + " numbers");
    std::array<double, N> a{};
    std::copy(v.begin(), v.end(), a.begin());
    return a;
  }
  /// [[x, y], ...] with x strictly ascending.
  Curve curve(const std::string& path) const
  {
    const JsonValue v = at(path);
    if (!v.isArray() || v.size() < 2) fail(path, "expected an array of at least two [x, y] pairs");
    Curve c;
    for (const auto& e : v.json())
    {
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number())
        fail(path, "expected [x, y] pairs of numbers");
      c.x.push_back(e[0].get<double>());
      c.y.push_back(e[1].get<double>());
    }
    for (size_t i = 1; i < c.x.size(); ++i)
      if (!(c.x[i] > c.x[i - 1])) fail(path, "expected the x values in ascending order");
    return c;
  }
  /// A curve of sizes or exponents: every y above zero. (Between its knots the curve stays
  /// within their range, so positive knots keep it positive everywhere.)
  Curve positiveCurve(const std::string& path) const
  {
    Curve c = curve(path);
    for (double y : c.y)
      if (!(y > 0)) fail(path, "expected every y value above zero");
    return c;
  }
  /// A curve of exponents: every y within lo..hi (beyond, the powers under- or overflow).
  Curve curveWithin(const std::string& path, double lo, double hi) const
  {
    Curve c = curve(path);
    for (double y : c.y)
      if (!(y >= lo && y <= hi)) fail(path, "expected every y value within " + range(lo, hi));
    return c;
  }
  Rgb colour(const std::string& path) const
  {
    const auto v = fixed<3>(path);
    for (double c : v)
      if (c < 0 || c > 255) fail(path, "expected three values in 0..255");
    return {v[0], v[1], v[2]};
  }

private:
  static std::string range(double lo, double hi)
  {
    std::ostringstream o;
    o << lo << ".." << hi;
    return o.str();
  }
  /// Registers `key` as asked for in the object `parent`.
  void ask(const JsonValue& parent, const std::string& key) const
  {
    auto it = Asked.find(parent.path());
    if (it == Asked.end())
      it = Asked.emplace(parent.path(), std::make_pair(parent, std::vector<std::string>())).first;
    auto& keys = it->second.second;
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }

  JsonValue Root;
  /// Object path -> the object and the keys asked for in it.
  mutable std::map<std::string, std::pair<JsonValue, std::vector<std::string>>> Asked;
};

/// mesh: the grid's column and row spacing.
void readMesh(const Reader& r, Params& p);
/// head: its chart, heights, sections, neck, jaw line and dome.
void readHead(const Reader& r, Params& p);
/// eyes: eyeballs, irises, lids and the eye blocks' rings.
void readEyes(const Reader& r, Params& p);
/// mouth: its centre, seam, block, rings, Cupid's bow and lip profiles.
void readMouth(const Reader& r, Params& p);
/// nasolabial: the fold, on a ring of the mouth beyond the vermilion border (after readMouth).
void readNasolabial(const Reader& r, Params& p);
/// nose: its height, width and roundness by y.
void readNose(const Reader& r, Params& p);
/// ears: the leaves and their relief.
void readEars(const Reader& r, Params& p);
/// bumps: the list of relief bumps (mirrored unless on the midline).
void readBumps(const Reader& r, Params& p);
/// teeth, tongue, cavity: the inner parts' sizes.
void readInnerParts(const Reader& r, Params& p);
/// areas: where the specific areas of the skin lie on the chart.
void readAreas(const Reader& r, Params& p);
/// feature_points: the chart targets (kept on the head), the hair over the crown, the spine.
void readFeaturePoints(const Reader& r, Params& p);
/// palette: the albedo of every part and the skin's tints.
void readPalette(const Reader& r, Params& p);
/// head.hair_volume: the hair's thickness, its ramp, the ears' clearance, the parting.
void readHairVolume(const Reader& r, Params& p);

/// A section reader; kSections lists them in the order loadParams takes them (the file's order:
/// a section may check its values against an earlier one's).
using Section = void (*)(const Reader&, Params&);
inline constexpr Section kSections[] = {readMesh,       readHead,  readEyes,          readMouth,
                                        readNasolabial, readNose,  readEars,          readBumps,
                                        readInnerParts, readAreas, readFeaturePoints, readPalette,
                                        readHairVolume};

} // namespace sfae::face::params
