// `sfae info --fap FILE [--json]`: what a .fap file holds, as a player would decode it. The text
// and JSON forms are printed from one report, so they always say the same; the JSON shape is
// documented in the README (section "sfae info --fap").
#include "info_model.h"
#include "sfaeCommand.h"
#include "sfaeDiagnostics.h"
#include "sfaeFapFile.h"
#include "sfaeMpeg4Tables.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace
{

using Json = nlohmann::ordered_json;

struct InfoOptions
{
  std::string fapPath;
  bool json = false;
  std::string unmasked = "zero";
  bool interpolateLeftRight = false;
  bool interpolateLips = false;
  bool model = false;
  sfae::app::ModelOption face; ///< --params: the parameter file of the face --model describes
};

/// How many frames select each viseme / expression code (select1 or select2).
Json codesUsed(const std::map<int, int>& counts, bool visemes)
{
  Json list = Json::array();
  for (const auto& [code, frames] : counts)
  {
    const auto name = visemes ? sfae::visemeTable()[code].name : sfae::expressionTable()[code].name;
    list.push_back({{"code", code}, {"name", std::string(name)}, {"frames", frames}});
  }
  return list;
}

/// The report. min/max are over the decoded value of every frame (unsent FAPs filled by the
/// --unmasked policy and the fill-ins), i.e. what a player shows; frames_sent counts the frames
/// that sent it (what the file carried), frames_defined those whose decoded frame holds it (sent,
/// held or filled in: what the face shows). A FAP is listed when some frame defines it.
Json fapReport(const std::string& path, const sfae::FapReadResult& r, const InfoOptions& opt)
{
  const sfae::FapSequence& seq = r.sequence;
  Json j;
  j["file"] = path;
  j["version"] = seq.version;
  j["name"] = seq.name;
  j["fps"] = seq.fps;
  j["declared_frames"] = seq.declaredFrames;
  j["frames"] = seq.frames.size();
  j["first_frame"] = seq.empty() ? Json() : Json(seq.frames.front().frameNumber);
  j["last_frame"] = seq.empty() ? Json() : Json(seq.frames.back().frameNumber);
  j["duration_s"] = seq.duration();
  j["unmasked"] = opt.unmasked;

  Json faps = Json::array();
  for (const sfae::FapInfo& info : sfae::fapTable())
  {
    const int i = info.number - 1;
    int sent = 0, defined = 0;
    double lo = 0, hi = 0;
    bool first = true;
    for (const sfae::FapFrame& f : seq.frames)
    {
      sent += f.mask[i] ? 1 : 0;
      defined += f.defined[i] ? 1 : 0;
      const double v = f.value[i];
      lo = first ? v : std::min(lo, v);
      hi = first ? v : std::max(hi, v);
      first = false;
    }
    if (defined == 0) continue;
    const bool record = info.kind == sfae::FapKind::HighLevel;
    faps.push_back({{"number", info.number},
                    {"name", std::string(info.name)},
                    {"unit", std::string(sfae::unitName(info.unit))},
                    {"min", record ? Json() : Json(lo)},
                    {"max", record ? Json() : Json(hi)},
                    {"frames_sent", sent},
                    {"frames_defined", defined}});
  }
  j["faps"] = faps;

  // Counted where the face shows them (a held record counts in every frame that holds it).
  std::map<int, int> visemes, expressions;
  for (const sfae::FapFrame& f : seq.frames)
  {
    if (f.defined[0])
    {
      ++visemes[f.viseme.select1];
      if (f.viseme.select2 != f.viseme.select1) ++visemes[f.viseme.select2];
    }
    if (f.defined[1])
    {
      ++expressions[f.expression.select1];
      if (f.expression.select2 != f.expression.select1) ++expressions[f.expression.select2];
    }
  }
  j["visemes_used"] = codesUsed(visemes, true);
  j["expressions_used"] = codesUsed(expressions, false);

  Json warnings = Json::array();
  for (const sfae::Warning& w : r.warnings)
    warnings.push_back({{"file", w.file}, {"line", w.line}, {"message", w.message}});
  j["warnings"] = warnings;
  return j;
}

std::string num(const Json& v)
{
  if (v.is_null()) return "-";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v.get<double>());
  return std::string(buf, res.ptr);
}

std::string codeList(const Json& list)
{
  if (list.empty()) return "none";
  std::string s;
  for (const Json& c : list)
  {
    if (!s.empty()) s += ", ";
    const int frames = c["frames"].get<int>();
    s += num(c["code"]) + " " + c["name"].get<std::string>() + " (in " + std::to_string(frames) +
         (frames == 1 ? " frame)" : " frames)");
  }
  return s;
}

void printText(std::ostream& os, const Json& j)
{
  auto row = [&](const char* key, const std::string& value)
  { os << std::left << std::setw(18) << key << value << "\n"; };
  row("file", j["file"].get<std::string>());
  row("version", j["version"].get<std::string>());
  row("name", j["name"].get<std::string>());
  row("fps", num(j["fps"]));
  row("declared frames", num(j["declared_frames"]));
  std::string frames = num(j["frames"]);
  if (!j["first_frame"].is_null())
    frames += " (frame numbers " + num(j["first_frame"]) + ".." + num(j["last_frame"]) + ")";
  row("frames read", frames);
  std::ostringstream dur;
  dur << std::fixed << std::setprecision(3) << j["duration_s"].get<double>() << " s";
  row("duration", dur.str());
  row("unmasked FAPs", j["unmasked"].get<std::string>());
  row("FAPs used", std::to_string(j["faps"].size()));
  for (const Json& f : j["faps"])
    os << "  " << std::right << std::setw(2) << f["number"].get<int>() << " " << std::left
       << std::setw(22) << f["name"].get<std::string>() << std::setw(6)
       << f["unit"].get<std::string>() << "min " << std::right << std::setw(9) << num(f["min"])
       << "  max " << std::setw(9) << num(f["max"]) << "  sent in " << num(f["frames_sent"])
       << " frames, defined in " << num(f["frames_defined"]) << "\n";
  row("visemes used", codeList(j["visemes_used"]));
  row("expressions used", codeList(j["expressions_used"]));
  row("warnings", std::to_string(j["warnings"].size()));
  for (const Json& w : j["warnings"])
  {
    const sfae::Warning warning{w["file"].get<std::string>(), w["line"].get<int>(),
                                w["message"].get<std::string>()};
    os << "  " << warning.text() << "\n";
  }
}

void runInfo(const InfoOptions& opt)
{
  if (opt.model)
  {
    if (!opt.fapPath.empty())
      throw std::runtime_error("info: give either --model or --fap FILE, not both");
    if (!opt.face.parameters.empty())
      sfae::checkReadableFile(opt.face.parameters, "a face parameter file (JSON)");
    sfae::app::exitStatus() = printModelInfo(std::cout, opt.json, opt.face);
    return;
  }
  if (!opt.face.parameters.empty())
    throw std::runtime_error("info: --params describes a built-in face: give it with --model");
  if (opt.fapPath.empty())
    throw std::runtime_error("info: nothing to report on; give --fap FILE or --model");
  sfae::FapReadOptions read;
  read.unmasked = opt.unmasked == "hold" ? sfae::UnmaskedPolicy::Hold : sfae::UnmaskedPolicy::Zero;
  read.interpolateLeftRight = opt.interpolateLeftRight;
  read.interpolateInnerOuterLip = opt.interpolateLips;
  const sfae::FapReadResult result = sfae::readFapFile(opt.fapPath, read);
  const Json report = fapReport(opt.fapPath, result, opt);
  if (opt.json)
    std::cout << report.dump(2) << "\n";
  else
    printText(std::cout, report);
}

sfae::app::CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opt = std::make_shared<InfoOptions>();
      CLI::App* cmd =
          app.add_subcommand("info", "Describe a .fap FAP stream or the built-in face model");
      cmd->add_option("--fap", opt->fapPath, "MPEG-4 FAP text file (.fap) to describe");
      cmd->add_flag("--model", opt->model,
                    "Describe the built-in face: vertices, triangles, parts, areas, FPs, FAPU");
      cmd->add_option(
          "--params", opt->face.parameters,
          "with --model: the face parameter file to build from (default data/face.json)");
      cmd->add_flag("--json", opt->json, "Print the report as JSON (shape: see README)");
      cmd->add_option("--unmasked", opt->unmasked,
                      "Value of FAPs a frame does not send: zero (text players) or hold "
                      "(bitstream decoders); affects min/max and frames_defined")
          ->check(CLI::IsMember({"zero", "hold"}))
          ->capture_default_str();
      cmd->add_flag("--interpolate-lr", opt->interpolateLeftRight,
                    "Fill a zero FAP of one side from its mirror (visage rule)");
      cmd->add_flag("--interpolate-lips", opt->interpolateLips,
                    "Fill a zero inner/outer lip FAP from its twin (Xface rule)");
      cmd->callback([opt]() { runInfo(*opt); });
    });

} // namespace
