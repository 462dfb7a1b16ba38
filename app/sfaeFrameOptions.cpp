#include "sfaeFrameOptions.h"

#include "sfaeCaptureCsv.h"
#include "sfaeFapRecords.h"
#include "sfaeShapeSet.h"

#include <map>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace sfae::app
{
namespace
{
std::vector<std::string> splitComma(const std::string& s)
{
  std::vector<std::string> out;
  std::string cur;
  for (char c : s)
  {
    if (c == ',')
    {
      out.push_back(cur);
      cur.clear();
    }
    else
      cur += c;
  }
  out.push_back(cur);
  return out;
}

double parseNumber(const std::string& text, const std::string& what)
{
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw std::runtime_error(what + ": '" + text + "' is not a finite number");
  return v;
}

int parseInt(const std::string& text, const std::string& what, int lo, int hi)
{
  const double v = parseNumber(text, what);
  if (v != std::floor(v) || v < lo || v > hi)
    throw std::runtime_error(what + ": '" + text + "' is not an integer in " + std::to_string(lo) +
                             ".." + std::to_string(hi));
  return int(v);
}

template <size_t N>
int codeOrName(const std::string& text, const std::array<NamedCode, N>& table,
               const std::string& what)
{
  for (const auto& e : table)
    if (e.name == text) return e.code;
  return parseInt(text, what, 0, int(N) - 1);
}

// The FAP values of the --shape options: per standard, the sum of its shapes at their weights.
std::map<int, double> shapeFaps(const std::vector<std::string>& shapes)
{
  std::map<ShapeStandard, std::vector<double>> weights;
  std::map<ShapeStandard, ShapeSet> sets;
  for (const std::string& s : shapes)
  {
    const auto colon = s.find(':'), eq = s.find('=');
    if (colon == std::string::npos || eq == std::string::npos || eq < colon)
      throw std::runtime_error("--shape " + s +
                               ": expected STANDARD:NAME=WEIGHT, e.g. arkit:mouthSmileLeft=1");
    const auto standard = shapeStandardByName(s.substr(0, colon));
    if (!standard)
      throw std::runtime_error("--shape " + s + ": '" + s.substr(0, colon) +
                               "' is not arkit, facs or visemes");
    if (!sets.count(*standard)) sets.emplace(*standard, loadShapeSet(*standard));
    const ShapeSet& set = sets.at(*standard);
    const std::string name = s.substr(colon + 1, eq - colon - 1);
    const auto index = set.find(name);
    if (!index)
      throw std::runtime_error("--shape " + s + ": " + set.file + " has no shape '" + name + "'");
    const double w = parseNumber(s.substr(eq + 1), "--shape " + s + ": weight");
    if (w < 0 || w > 1)
      throw std::runtime_error("--shape " + s + ": expected a weight in 0..1 (1 is the apex)");
    auto& ws = weights[*standard];
    ws.resize(set.shapes.size(), 0.0);
    ws[*index] = w;
  }
  std::map<int, double> out;
  for (const auto& [standard, ws] : weights)
  {
    const FapVector v = sets.at(standard).faps(ws);
    for (int n = 1; n <= kNumFaps; ++n)
      if (v[n - 1] != 0) out[n] += v[n - 1];
  }
  return out;
}

// Applies --shape / --set / --viseme / --expression on top of a frame (a --set of a FAP a shape
// also moves wins, as it does over the file's value).
void applyOverrides(const FrameOptions& o, FapFrame& f)
{
  for (const auto& [n, v] : shapeFaps(o.shapes))
    f.set(n, v);
  for (const auto& s : o.sets)
  {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::runtime_error("--set " + s +
                               ": expected N=VALUE, e.g. --set 3=400 or --set open_jaw=400");
    const std::string key = s.substr(0, eq);
    int n = 0;
    if (auto byName = fapByName(key))
      n = *byName;
    else
      n = parseInt(key, "--set " + s + ": FAP number", 3, kNumFaps);
    if (n < 3)
      throw std::runtime_error("--set " + s +
                               ": FAPs 1 and 2 are set with --viseme and --expression");
    const double v = parseNumber(s.substr(eq + 1), "--set " + s + ": value");
    // The .fap reader's limit: no FAP comes near it, and beyond it products overflow floats.
    if (std::fabs(v) > detail::kMaxAbsFapValue)
      throw std::runtime_error("--set " + s + ": value is out of range (expected |value| <= 1e9)");
    f.set(n, v);
  }
  if (!o.viseme.empty())
  {
    const auto parts = splitComma(o.viseme);
    if (parts.size() != 1 && parts.size() != 3)
      throw std::runtime_error("--viseme " + o.viseme +
                               ": expected V1 or V1,V2,BLEND (e.g. aa or aa,ou,40)");
    f.viseme.select1 = codeOrName(parts[0], visemeTable(), "--viseme");
    f.viseme.select2 = parts.size() == 3 ? codeOrName(parts[1], visemeTable(), "--viseme") : 0;
    f.viseme.blend = parts.size() == 3 ? parseInt(parts[2], "--viseme blend", 0, 63) : 63;
    f.markSent(1);
  }
  if (!o.expression.empty())
  {
    const auto parts = splitComma(o.expression);
    if (parts.size() != 1 && parts.size() != 2 && parts.size() != 4)
      throw std::runtime_error(
          "--expression " + o.expression +
          ": expected E1[,I1[,E2,I2]] (e.g. joy or joy,63 or joy,40,surprise,20)");
    f.expression.select1 = codeOrName(parts[0], expressionTable(), "--expression");
    f.expression.intensity1 =
        parts.size() >= 2 ? parseInt(parts[1], "--expression intensity", 0, 63) : 63;
    if (parts.size() == 4)
    {
      f.expression.select2 = codeOrName(parts[2], expressionTable(), "--expression");
      f.expression.intensity2 = parseInt(parts[3], "--expression intensity", 0, 63);
    }
    f.markSent(2);
  }
}
} // namespace

void FrameOptions::addTo(CLI::App* cmd, bool withFrames)
{
  cmd->add_option("--fap", fapFile, "ASCII .fap file to play");
  cmd->add_option("--anim", anim,
                  "a face tracker's CSV to play instead: OpenFace 2 (AUs, head pose, gaze) or "
                  "Live Link Face (ARKit blendshapes, head and eyes)");
  cmd->add_option("--anim-fps", animFps, "the rate --anim is resampled to (default 25)")
      ->check(CLI::Range(1.0, 1000.0));
  if (withFrames)
    cmd->add_option("--frames", frames, "frames of the file: all, K or A:B (0-based, inclusive)");
  cmd->add_option("--set", sets, "set a FAP: N=VALUE or NAME=VALUE (repeatable), e.g. 3=400");
  cmd->add_option("--shape", shapes,
                  "set the FAPs of a face-control standard's shape: STANDARD:NAME=WEIGHT "
                  "(arkit, facs, visemes; weight 0..1; repeatable), e.g. arkit:jawOpen=0.5");
  cmd->add_option("--viseme", viseme, "FAP 1: V1 or V1,V2,BLEND (codes 0-14 or names like aa)");
  cmd->add_option("--expression", expression,
                  "FAP 2: E1[,I1[,E2,I2]] (codes 0-6 or names like joy; intensity 0-63)");
  addDecodingOptions(cmd);
}

void FrameOptions::addDecodingOptions(CLI::App* cmd)
{
  cmd->add_option("--unmasked", unmasked, "FAPs a frame does not send: zero (default) or hold")
      ->check(CLI::IsMember({"zero", "hold"}));
  cmd->add_flag("--interpolate-lr", interpolateLeftRight,
                "copy a side's FAPs to the other side when 0");
  cmd->add_flag("--interpolate-lips", interpolateLip, "copy inner/outer lip FAPs when one is 0");
}

std::vector<std::size_t> FrameOptions::selectFrames(const std::string& spec, std::size_t count)
{
  std::vector<std::size_t> out;
  if (spec == "all" || spec.empty())
  {
    for (std::size_t i = 0; i < count; ++i)
      out.push_back(i);
    return out;
  }
  const auto colon = spec.find(':');
  const int last = count == 0 ? 0 : int(count) - 1;
  const auto bound = [&](const std::string& t, int dflt)
  { return t.empty() ? dflt : parseInt(t, "--frames " + spec, 0, 1 << 30); };
  int a = 0, b = 0;
  if (colon == std::string::npos)
    a = b = bound(spec, 0);
  else
  {
    a = bound(spec.substr(0, colon), 0);
    b = bound(spec.substr(colon + 1), last);
  }
  if (a > b || b > last)
    throw std::runtime_error("--frames " + spec +
                             ": expected a range within 0:" + std::to_string(last) +
                             " (the file has " + std::to_string(count) + " frames)");
  for (int i = a; i <= b; ++i)
    out.push_back(std::size_t(i));
  return out;
}

FapSequence FrameOptions::resolve(std::vector<Warning>* warnings, StreamSpan* span) const
{
  const auto noteSpan = [span](const FapSequence& all, const FapSequence& selected)
  {
    if (!span || all.empty() || selected.empty()) return;
    span->start = (selected.frames.front().frameNumber - all.frames.front().frameNumber) / all.fps;
    span->fileDuration = all.duration();
  };
  FapSequence seq;
  if (!fapFile.empty() && !anim.empty())
    throw std::runtime_error("give either --fap or --anim, not both");
  if (!anim.empty())
  {
    CaptureReadOptions co;
    co.fps = animFps;
    const FapSequence all = readCaptureCsv(anim, co, warnings);
    seq = all;
    seq.frames.clear();
    for (std::size_t i : selectFrames(frames, all.size()))
      seq.frames.push_back(all.frames[i]);
    noteSpan(all, seq);
  }
  else if (!fapFile.empty())
  {
    FapReadOptions ro;
    ro.unmasked = unmasked == "hold" ? UnmaskedPolicy::Hold : UnmaskedPolicy::Zero;
    ro.interpolateLeftRight = interpolateLeftRight;
    ro.interpolateInnerOuterLip = interpolateLip;
    FapReadResult r = readFapFile(fapFile, ro);
    if (warnings) warnings->insert(warnings->end(), r.warnings.begin(), r.warnings.end());
    if (r.sequence.empty()) throw InputError(fapFile, 0, "the file holds no frames");
    seq = r.sequence;
    seq.frames.clear();
    for (std::size_t i : selectFrames(frames, r.sequence.size()))
      seq.frames.push_back(r.sequence.frames[i]);
    noteSpan(r.sequence, seq);
  }
  else
  {
    seq.name = "command line";
    seq.frames.emplace_back();
  }
  for (auto& f : seq.frames)
    applyOverrides(*this, f);
  return seq;
}

} // namespace sfae::app
