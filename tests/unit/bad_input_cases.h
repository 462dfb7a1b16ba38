// The cases of the "Bad input" table of examples/docs/reliability.md (tests/unit/test_bad_input.cpp
// runs them): for each malformed input class, how to make it in a scratch directory, the sfae
// command that meets it, the words the user must see on stderr and the exit status.
#pragma once

#include "cli_runner.h"
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

namespace sfae::test
{

namespace fs = std::filesystem;

struct BadInputCommand
{
  std::string args;             ///< after "sfae", shell-quoted where needed
  std::vector<std::string> env; ///< extra NAME=VALUE
  bool unprivileged = false;    ///< run as "nobody" when the tests run as root
  bool display = false;         ///< run under its own Xvfb (else DISPLAY is unset)
  int fileSizeLimitKb = 0;      ///< ulimit -f: writes beyond it fail like a full disk
  bool reportOnStdout = false;  ///< the words are part of the command's report (info)
  std::function<void(const fs::path& dir, const CliRun& r)> check; ///< extra assertions
};

struct BadInputCase
{
  std::string id;    ///< the README row
  std::string input; ///< the README's description of the input class
  std::function<BadInputCommand(const fs::path& dir)> setup;
  std::string message; ///< must appear on stderr (and in the README row)
  int status;
};

/// How gtest names a case in its messages.
inline void PrintTo(const BadInputCase& c, std::ostream* os)
{
  *os << c.id;
}

inline bool runningAsRoot()
{
  return ::geteuid() == 0;
}

inline bool canDropPrivileges()
{
  return !runningAsRoot() || std::system("command -v setpriv >/dev/null 2>&1") == 0;
}

/// The command prefix that runs a program as "nobody" (uid/gid 65534, no groups).
inline std::string asNobody()
{
  return "setpriv --reuid=65534 --regid=65534 --clear-groups";
}

/// Why "nobody" cannot run `exe` and read `data` here ("" when it can). A tree built by root
/// under a folder others cannot enter (/root/...) keeps nobody from the executable, its
/// libraries or the data folder; a row run as nobody would then fail on that ("Permission
/// denied" on the executable), not on the missing permission it is about. Only meaningful as root.
inline std::string whyNobodyCannotRun(const std::string& exe, const std::string& data)
{
  const std::string probe = asNobody() + " sh -c " +
                            shellQuote("test -x " + shellQuote(exe) + " && test -r " +
                                       shellQuote(data) + " && " + shellQuote(exe) + " --help") +
                            " >/dev/null 2>&1 </dev/null";
  if (std::system(probe.c_str()) == 0) return "";
  return "user nobody cannot run " + exe + " or read " + data +
         " (a folder on the way is closed to other users, e.g. a build under /root): cannot "
         "test a missing permission as nobody";
}

/// whyNobodyCannotRun() for sfae and its data, asked once per test process.
inline const std::string& whyNobodyCannotRunSfae()
{
  static const std::string why = whyNobodyCannotRun(SFAE_EXE, sfae::dataDirectory() + "/face.json");
  return why;
}

/// Runs the command in `dir` (its working directory), stdout/stderr captured.
inline CliRun runBadInput(const BadInputCommand& c, const fs::path& dir)
{
  const fs::path out = dir / ".stdout", err = dir / ".stderr";
  std::string cmd = "cd " + shellQuote(dir.string()) + " && ";
  if (c.fileSizeLimitKb > 0)
    // SIGXFSZ ignored (dispositions survive exec): the write fails with EFBIG instead.
    cmd += "trap '' XFSZ; ulimit -f " + std::to_string(c.fileSizeLimitKb * 2) + "; ";
  cmd += "exec env";
  if (!c.display) cmd += " -u DISPLAY";
  for (const auto& e : c.env)
    cmd += " " + shellQuote(e);
  if (c.unprivileged && runningAsRoot()) cmd += " " + asNobody();
  if (c.display) cmd += " " + shellQuote(std::string(SFAE_TEST_DATA) + "/../with-display.sh");
  cmd += " " + shellQuote(SFAE_EXE) + " " + c.args + " >" + shellQuote(out.string()) + " 2>" +
         shellQuote(err.string()) + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurpFile(out);
  r.err = slurpFile(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

inline std::string fixture(const std::string& name)
{
  return shellQuote((fs::path(SFAE_TEST_DATA) / name).string());
}

inline void writeText(const fs::path& p, const std::string& text)
{
  std::ofstream(p, std::ios::binary) << text;
}

/// `text` with the first `from` replaced by `to`; fails the test when `from` is not there.
inline std::string edited(std::string text, const std::string& from, const std::string& to)
{
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// A copy of data/ in dir/data with `name` replaced by `text` (or removed when `text` is null).
inline std::string dataDirWith(const fs::path& dir, const std::string& name,
                               const std::string* text)
{
  const fs::path data = dir / "data";
  fs::create_directories(data);
  fs::copy(sfae::dataDirectory(), data,
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::remove(data / name);
  if (text) writeText(data / name, *text);
  return "SFAE_DATA_DIR=" + data.string();
}

inline std::string dataText(const std::string& name)
{
  return slurpFile(sfae::dataFile(name));
}

/// "NAME:LINE" of the first line of data/NAME holding `needle` (the line an edit of it is on).
inline std::string dataLine(const std::string& name, const std::string& needle)
{
  const std::string text = dataText(name);
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "'" << needle << "' not in " << name;
  return name + ":" +
         std::to_string(1 +
                        std::count(text.begin(), text.begin() + std::min(at, text.size()), '\n'));
}

/// The small face model of tests/data/models (62 vertices, every model array), as text.
inline std::string tinyModel()
{
  return slurpFile(fs::path(SFAE_TEST_DATA) / "models" / "tiny.vtk");
}

/// A render of one posed frame that meets the data files and the model, before any display.
inline BadInputCommand renderWith(const std::string& env, const std::string& model = "")
{
  BadInputCommand c;
  c.args = "render --set 3=100 --out face.png" + (model.empty() ? "" : " --model " + model);
  if (!env.empty()) c.env.push_back(env);
  return c;
}

inline BadInputCommand renderModel(const fs::path& dir, const std::string& text,
                                   const std::string& name = "model.vtk")
{
  writeText(dir / name, text);
  return renderWith("", name);
}

/// `sfae export` of a user's head mesh `name` (with this text) and a minimal feature-point file.
inline BadInputCommand exportHead(const fs::path& dir, const std::string& text,
                                  const std::string& name)
{
  writeText(dir / name, text);
  writeText(dir / "head.fp.json",
            R"({"format": "sfae-feature-points", "version": 1, "feature_points": {"2.1": 0}})");
  BadInputCommand c;
  c.args = "export --model " + name + " --fp head.fp.json --out head.vtp";
  c.check = [](const fs::path& d, const CliRun&)
  { EXPECT_FALSE(fs::exists(d / "head.vtp")) << "no output from a bad head"; };
  return c;
}

/// `sfae export` of the OBJ head `obj` (as head.obj) with the feature-point file `fp` (as
/// head.fp.json): the rows of a user's OBJ mesh and of the feature-point file itself.
inline BadInputCommand exportObjHead(const fs::path& dir, const std::string& obj,
                                     const std::string& fp)
{
  writeText(dir / "head.obj", obj);
  writeText(dir / "head.fp.json", fp);
  BadInputCommand c;
  c.args = "export --model head.obj --fp head.fp.json --out head.vtp";
  c.check = [](const fs::path& d, const CliRun&)
  { EXPECT_FALSE(fs::exists(d / "head.vtp")) << "no output from a bad head"; };
  return c;
}

/// One triangle, a valid OBJ mesh.
inline const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

/// A feature-point file whose "feature_points" object holds `points` (lines of its own).
inline std::string fpFileWith(const std::string& points)
{
  return "{\"format\": \"sfae-feature-points\", \"version\": 1,\n \"feature_points\": {\n" +
         points + "\n }\n}\n";
}

/// A PLY header of `vertices` vertices (x y z floats) and one triangle list, `format` ascii or
/// binary_little_endian, followed by `body`.
inline std::string plyText(const std::string& format, const std::string& vertices,
                           const std::string& body)
{
  return "ply\nformat " + format + " 1.0\nelement vertex " + vertices +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
         "property list uchar int vertex_indices\nend_header\n" +
         body;
}

inline BadInputCommand simple(const std::string& args)
{
  BadInputCommand c;
  c.args = args;
  return c;
}

/// `sfae export` of the built-in face built from a copy of data/ whose face.json is `text`: the
/// export must fail before it writes anything.
inline BadInputCommand exportFaceWith(const fs::path& dir, const std::string& text)
{
  auto c = simple("export --out face.vtp");
  c.env.push_back(dataDirWith(dir, "face.json", &text));
  c.check = [](const fs::path& d, const CliRun&) { EXPECT_FALSE(fs::exists(d / "face.vtp")); };
  return c;
}

/// The bytes of a RIFF/WAVE file: a 'fmt ' chunk of format `tag` (16-bit mono at 22,050 Hz) and a
/// 'data' chunk holding `dataBytes` bytes of silence while its header claims `claimedBytes`.
inline std::string wavFile(unsigned tag, std::uint32_t dataBytes, std::uint32_t claimedBytes,
                           bool withData = true)
{
  std::string b;
  const auto u16 = [&b](unsigned v)
  {
    b += char(v & 0xFF);
    b += char((v >> 8) & 0xFF);
  };
  const auto u32 = [&b](std::uint32_t v)
  {
    for (int i = 0; i < 4; ++i)
      b += char((v >> (8 * i)) & 0xFF);
  };
  b += "RIFF";
  u32(4 + 24 + (withData ? 8 + dataBytes : 0));
  b += "WAVEfmt ";
  u32(16);
  u16(tag);
  u16(1);
  u32(22050);
  u32(44100);
  u16(2);
  u16(16);
  if (withData)
  {
    b += "data";
    u32(claimedBytes);
    b.append(dataBytes, '\0');
  }
  return b;
}

/// `sfae render` of a FAP file to talk.mp4 with the sound `wav` (written as talk.wav unless
/// null): it must fail before anything is written.
inline BadInputCommand renderVideoWith(const fs::path& dir, const std::string* wav,
                                       const std::string& audioName = "talk.wav")
{
  if (wav) writeText(dir / audioName, *wav);
  BadInputCommand c =
      simple("render --fap " + fixture("gaps.fap") + " --audio " + audioName + " --out talk.mp4");
  c.check = [](const fs::path& d, const CliRun&)
  {
    for (const auto& e : fs::directory_iterator(d))
      EXPECT_TRUE(e.path().extension() != ".mp4" &&
                  e.path().filename().string().find(".tmp") == std::string::npos)
          << "written: " << e.path();
  };
  return c;
}

inline const std::vector<BadInputCase>& badInputCases()
{
  static const std::vector<BadInputCase> cases = []
  {
    std::vector<BadInputCase> v;
    auto add = [&](std::string id, std::string input,
                   std::function<BadInputCommand(const fs::path&)> setup, std::string message,
                   int status) {
      v.push_back({std::move(id), std::move(input), std::move(setup), std::move(message), status});
    };

    // ---- FAP files (sfae info --fap; render and view read them the same way) ----
    add(
        "fap-missing", "FAP file: missing",
        [](const fs::path&) { return simple("info --fap none.fap"); },
        "sfae: error: none.fap: no such file (expected a .fap file)", 1);
    add(
        "fap-directory", "FAP file: a directory instead of a file",
        [](const fs::path& d)
        {
          fs::create_directory(d / "clip.fap");
          return simple("info --fap clip.fap");
        },
        "sfae: error: clip.fap: is a directory, expected a .fap file", 1);
    add(
        "fap-unreadable", "FAP file: no read permission",
        [](const fs::path& d)
        {
          fs::copy_file(fs::path(SFAE_TEST_DATA) / "gaps.fap", d / "locked.fap");
          fs::permissions(d / "locked.fap", fs::perms::none);
          auto c = simple("info --fap locked.fap");
          c.unprivileged = true;
          return c;
        },
        "sfae: error: locked.fap: cannot be opened for reading: Permission denied", 1);
    add(
        "fap-empty", "FAP file: empty",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_empty.fap")); },
        "bad_empty.fap: empty file: expected a header line '<version> <name> <fps> <nframes>'", 1);
    add(
        "fap-truncated", "FAP file: truncated in the middle of a frame",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_cut_after_mask.fap")); },
        "bad_cut_after_mask.fap:4: mask line without its value line: the file ends in the middle "
        "of a frame",
        1);
    add(
        "fap-binary", "FAP file: binary data (e.g. a Flipper Zero .fap)",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_binary.fap")); },
        "bad_binary.fap:1: binary data (byte '\\x00') where text was expected: not an ASCII "
        "MPEG-4 FAP file",
        1);
    add(
        "fap-wrong-type", "FAP file: a value that is not a number",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_value_text.fap")); },
        "bad_value_text.fap:3: FAP 3 (open_jaw): expected a number, found '12a'", 1);
    add(
        "fap-out-of-range", "FAP file: viseme/expression field out of range",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_viseme_range.fap")); },
        "bad_viseme_range.fap:3: FAP 1 viseme_select1: expected an integer 0..14, found '15'", 1);
    add(
        "fap-nan", "FAP file: NaN value",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_value_nan.fap")); },
        "bad_value_nan.fap:5: FAP 3 (open_jaw): expected a finite number, found 'nan'", 1);
    add(
        "fap-inf", "FAP file: infinite value",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_value_inf.fap")); },
        "bad_value_inf.fap:3: FAP 48 (head_pitch): expected a finite number, found '-inf'", 1);
    add(
        "fap-huge-value", "FAP file: value beyond 1e9",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_value_huge.fap")); },
        "bad_value_huge.fap:3: FAP 3 (open_jaw): value '1e12' is out of range (expected |value| "
        "<= 1e9)",
        1);
    add(
        "fap-huge-count", "FAP file: frame count that overflows",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_nframes_overflow.fap")); },
        "bad_nframes_overflow.fap:1: frame count '99999999999999999999999' is too large", 1);
    add(
        "fap-count-mismatch", "FAP file: header frame count disagrees with the body (not an error)",
        [](const fs::path&)
        {
          auto c = simple("info --fap " + fixture("huge_declared_count.fap"));
          c.reportOnStdout = true;
          return c;
        },
        "huge_declared_count.fap:1: warning: header declares 2000000000 frame(s), the file holds "
        "2; using the frames read",
        0);
    add(
        "fap-frame-order", "FAP file: frame numbers going backwards",
        [](const fs::path&) { return simple("info --fap " + fixture("bad_frame_backwards.fap")); },
        "bad_frame_backwards.fap:7: frame number 3 goes backwards (previous frame is 5)", 1);
    add(
        "fap-no-frames", "FAP file: header only, nothing to render",
        [](const fs::path&)
        { return simple("render --fap " + fixture("header_only.fap") + " --out frames"); },
        "header_only.fap: the file holds no frames", 1);

    // ---- data files (data/*.json, or SFAE_DATA_DIR) ----
    add(
        "data-missing", "data file: missing",
        [](const fs::path& d) { return renderWith(dataDirWith(d, "influence.json", nullptr)); },
        "influence.json: no such file (expected a JSON calibration file)", 1);
    add(
        "data-directory", "data file: a directory instead of a file",
        [](const fs::path& d)
        {
          auto c = renderWith(dataDirWith(d, "rigid.json", nullptr));
          fs::create_directory(d / "data" / "rigid.json");
          return c;
        },
        "rigid.json: is a directory, expected a JSON calibration file", 1);
    add(
        "data-unreadable", "data file: no read permission",
        [](const fs::path& d)
        {
          auto c = renderWith(dataDirWith(d, "visemes.json", nullptr));
          fs::copy_file(sfae::dataFile("visemes.json"), d / "data" / "visemes.json");
          fs::permissions(d / "data" / "visemes.json", fs::perms::none);
          c.unprivileged = true;
          return c;
        },
        "visemes.json: cannot be opened for reading: Permission denied", 1);
    add(
        "data-empty", "data file: empty",
        [](const fs::path& d)
        {
          const std::string empty;
          return renderWith(dataDirWith(d, "expressions.json", &empty));
        },
        "expressions.json: empty file: expected a JSON object", 1);
    add(
        "data-truncated", "data file: truncated JSON",
        [](const fs::path& d)
        {
          const std::string cut =
              "{\n  \"expressions\": {\n    \"joy\": {\"raise_l_cornerlip\": 100";
          return renderWith(dataDirWith(d, "expressions.json", &cut));
        },
        "expressions.json:3: invalid JSON: [json.exception.parse_error.101] parse error at line 3, "
        "column 37: syntax error while parsing object - unexpected end of input; expected '}'",
        1);
    add(
        "data-wrong-type", "data file: a string where a number is expected",
        [](const fs::path& d)
        {
          const std::string text = edited(dataText("face.json"), "\"eyeball_segments\": 24",
                                          "\"eyeball_segments\": \"24\"");
          return exportFaceWith(d, text);
        },
        dataLine("face.json", "\"eyeball_segments\"") +
            ": key 'eyes.eyeball_segments': expected an integer",
        1);
    add(
        "data-out-of-range", "data file: value out of its range",
        [](const fs::path& d)
        {
          const std::string text = edited(dataText("face.json"), "\"eyeball_segments\": 24",
                                          "\"eyeball_segments\": 500");
          return exportFaceWith(d, text);
        },
        dataLine("face.json", "\"eyeball_segments\"") +
            ": key 'eyes.eyeball_segments': expected an integer in 12..96",
        1);
    add(
        "data-inf", "data file: number too large for a double (Inf)",
        [](const fs::path& d)
        {
          const std::string text = edited(dataText("wrinkles.json"), "{", "{\"_huge\": 1e999,");
          return renderWith(dataDirWith(d, "wrinkles.json", &text));
        },
        "wrinkles.json:1: invalid JSON: a number too large for a double (1e999)", 1);
    add(
        "data-huge-count", "data file: mesh spacing asking for billions of vertices",
        [](const fs::path& d)
        {
          const std::string text =
              edited(dataText("face.json"), "\"column_spacing\": {\"face\": 0.3",
                     "\"column_spacing\": {\"face\": 0.00001");
          return exportFaceWith(d, text);
        },
        dataLine("face.json", "\"column_spacing\"") +
            ": key 'mesh.column_spacing.face': expected a grid spacing in 0.1..10 cm",
        1);
    add(
        "data-huge-extent", "data file: a head 10 km tall (a million grid rows)",
        [](const fs::path& d)
        {
          const std::string text =
              edited(dataText("face.json"), "\"crown_y\": 14.5", "\"crown_y\": 1e6");
          return exportFaceWith(d, text);
        },
        "face.json: the face cannot be built from it: the dome rows (hairline_y .. crown_y) ask "
        "for "
        "999993 grid lines (at most 20000): check the head's extent against the mesh spacing",
        1);
    add(
        "data-overlapping-blocks", "data file: two feature blocks of the face grid overlap",
        [](const fs::path& d)
        {
          const std::string text =
              edited(dataText("face.json"), "\"block\": [0.9, 5.4,", "\"block\": [0.9, 15.4,");
          return exportFaceWith(d, text);
        },
        "face.json: the face cannot be built from it: the left eye block (eyes.block) and the "
        "left ear block (ears.block) overlap: shrink or move one of them",
        1);
    add(
        "data-hairline-above-crown", "data file: a hairline above the crown of the head",
        [](const fs::path& d)
        {
          const std::string text =
              edited(dataText("face.json"), "\"hairline_y\": 10.5", "\"hairline_y\": 20.5");
          return renderWith(dataDirWith(d, "face.json", &text));
        },
        dataLine("face.json", "\"hairline_y\"") + ": key 'head.hairline_y': must lie below crown_y",
        1);
    add(
        "data-feature-point-off-head", "data file: a feature point's target below the neck",
        [](const fs::path& d)
        {
          const std::string text =
              edited(dataText("face.json"), "\"9.15\": [0, -1.05]", "\"9.15\": [0, -40]");
          return renderWith(dataDirWith(d, "face.json", &text));
        },
        dataLine("face.json", "\"9.15\"") +
            ": key 'feature_points.targets.9.15': y must lie between head.neck_bottom_y and "
            "head.crown_y",
        1);
    add(
        "data-negative-size-curve", "data file: a head width curve that goes below zero",
        [](const fs::path& d)
        {
          const std::string text = edited(dataText("face.json"), "[[-8.4, 4.0], [-7.0, 4.35]",
                                          "[[-8.4, -4.0], [-7.0, 4.35]");
          return renderWith(dataDirWith(d, "face.json", &text));
        },
        dataLine("face.json", "\"half_width\": [[-8.4") +
            ": key 'head.sections.half_width': expected every y value above zero",
        1);
    add(
        "data-mouth-above-nose", "data file: a mouth so high and narrow its corners pass the nose",
        [](const fs::path& d)
        {
          const std::string text =
              edited(edited(dataText("face.json"), "\"centre_y\": -3.05,", "\"centre_y\": -1.05,"),
                     "\"half_width\": 1.95,", "\"half_width\": 0.95,");
          return exportFaceWith(d, text);
        },
        "face.json: the face cannot be built from it: FAPU not positive (feature points out of "
        "place): IRISD0=0.7188 ES0=6.294 ENS0=4.56 MNS0=-0.02 MW0=3.319: the eyes must lie apart "
        "and above the nose tip, the mouth below it (eyes.centre, nose, mouth.centre_y)",
        1);
    add(
        "data-duplicate-key", "data file: a key given twice in one object (a copied block)",
        [](const fs::path& d)
        {
          const std::string text =
              edited(dataText("influence.json"), "\"raise_b_midlip\": {",
                     "\"raise_b_midlip\": {\"radii\": [1, 1, 1]},\n    \"raise_b_midlip\": {");
          return renderWith(dataDirWith(d, "influence.json", &text));
        },
        "influence.json:50: key 'faps.raise_b_midlip' is given twice in one object (also on line "
        "49): only one of them could be used; remove or rename one",
        1);
    add(
        "data-spill-unknown-area", "data file: a FAP spills into an area the model does not have",
        [](const fs::path& d)
        {
          const std::string text = edited(dataText("influence.json"),
                                          "\"spill\": {\"areas\": [\"cheek_l\"], \"width\": 0.45",
                                          "\"spill\": {\"areas\": [\"chek_l\"], \"width\": 0.45");
          return renderWith(dataDirWith(d, "influence.json", &text));
        },
        dataLine("influence.json", "\"spill\": {\"areas\": [\"cheek_l\"], \"width\": 0.45") +
            ": key 'faps.raise_l_i_eyebrow.spill.areas': the model has no specific area 'chek_l'",
        1);
    add(
        "data-coupled-limit-backwards",
        "data file: a coupled limit whose points do not go up in the other FAP's value",
        [](const fs::path& d)
        {
          const std::string text = edited(dataText("influence.json"), "[[10, -250], [75, -100]]",
                                          "[[75, -250], [10, -100]]");
          return renderWith(dataDirWith(d, "influence.json", &text));
        },
        dataLine("influence.json", "[[10, -250], [75, -100]]") +
            ": key 'coupled_limits.raise_l_i_eyebrow.low.points[1]': the values of 'by' must "
            "increase",
        1);
    add(
        "data-misspelt-name", "data file: a misspelt FAP name (rigid.json)",
        [](const fs::path& d)
        {
          const std::string text =
              edited(dataText("rigid.json"), "\"open\": \"open_jaw\"", "\"open\": \"open_jw\"");
          return renderWith(dataDirWith(d, "rigid.json", &text));
        },
        dataLine("rigid.json", "\"open\": \"open_jaw\"") +
            ": key 'jaw.open': 'open_jw' is not a FAP name (see sfaeMpeg4Tables)",
        1);
    add(
        "data-misspelt-key",
        "data file: a misspelt key (rigid.json), which would otherwise be unused",
        [](const fs::path& d)
        {
          const std::string text =
              edited(dataText("rigid.json"), "\"smoothing_iterations\"", "\"smoothing_iteratons\"");
          return renderWith(dataDirWith(d, "rigid.json", &text));
        },
        dataLine("rigid.json", "\"smoothing_iterations\"") +
            ": key 'jaw.smoothing_iteratons': expected one of the known keys here (open, thrust, "
            "shift, reference_fp, hinge, smoothing_iterations, neutral_relative_faps, areas); "
            "'smoothing_iteratons' is unknown",
        1);
    add(
        "data-deep-nesting", "data file: JSON nested 100,000 deep",
        [](const fs::path& d)
        {
          const std::string text =
              "{\"x\":\n" + std::string(100000, '[') + std::string(100000, ']') + "}";
          return renderWith(dataDirWith(d, "auxiliary.json", &text));
        },
        "auxiliary.json:2: invalid JSON: nested deeper than 64 levels (the data files need a few)",
        1);
    add(
        "data-nul-byte", "data file: a NUL byte after the JSON (a binary file, a broken copy)",
        [](const fs::path& d)
        {
          const std::string text = dataText("auxiliary.json") + std::string(1, '\0') + "{\"x\"";
          return renderWith(dataDirWith(d, "auxiliary.json", &text));
        },
        []
        {
          const std::string text = dataText("auxiliary.json");
          return "auxiliary.json:" +
                 std::to_string(std::count(text.begin(), text.end(), '\n') + 1) +
                 ": invalid JSON: a NUL byte at byte " + std::to_string(text.size() + 1) +
                 " (a data file is UTF-8 text: is this a binary file?)";
        }(),
        1);

    // ---- face models (--model FILE.vtp / FILE.vtk) ----
    add(
        "model-missing", "model: missing",
        [](const fs::path&) { return renderWith("", "none.vtp"); },
        "sfae: error: none.vtp: no such file (expected a model file (.obj, .ply, .vtp or .vtk))",
        1);
    add(
        "model-directory", "model: a directory instead of a file",
        [](const fs::path& d)
        {
          fs::create_directory(d / "head.vtp");
          return renderWith("", "head.vtp");
        },
        "sfae: error: head.vtp: is a directory, expected a model file (.obj, .ply, .vtp or .vtk)",
        1);
    add(
        "model-unreadable", "model: no read permission",
        [](const fs::path& d)
        {
          auto c = renderModel(d, tinyModel());
          fs::permissions(d / "model.vtk", fs::perms::none);
          c.unprivileged = true;
          return c;
        },
        "sfae: error: model.vtk: cannot be opened for reading: Permission denied", 1);
    add(
        "model-unknown-format", "model: a format SFAE does not read",
        [](const fs::path& d) { return renderModel(d, "solid x\nendsolid x\n", "head.stl"); },
        "sfae: error: head.stl: unknown model format '.stl' (expected .obj, .ply, .vtp or .vtk)",
        1);
    add(
        "model-empty", "model: empty .vtk", [](const fs::path& d) { return renderModel(d, ""); },
        "sfae: error: model.vtk: not a legacy VTK polydata file", 1);
    add(
        "model-empty-vtp", "model: empty .vtp",
        [](const fs::path& d) { return renderModel(d, "", "model.vtp"); },
        "sfae: error: model.vtp: not a VTK XML PolyData file", 1);
    add(
        "model-truncated", "model: truncated .vtp",
        [](const fs::path& d)
        {
          const std::string text = slurpFile(fs::path(SFAE_TEST_DATA) / "models" / "tiny.vtp");
          return renderModel(d, text.substr(0, text.size() / 2), "model.vtp");
        },
        "sfae: error: model.vtp: could not be parsed as VTK XML PolyData (VTK: Error parsing XML",
        1);
    add(
        "model-no-arrays", "model: a mesh without the SFAE arrays",
        [](const fs::path& d)
        {
          return renderModel(d, "# vtk DataFile Version 4.2\nplain\nASCII\nDATASET POLYDATA\n"
                                "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n");
        },
        "sfae: error: model.vtk: the model has no field array SpecificAreaNames (a list of names)",
        1);
    add(
        "model-wrong-type", "model: area ids that are not integers",
        [](const fs::path& d)
        {
          // SpecificArea (area ids) written as floats, the first one a fraction.
          std::string t = tinyModel();
          const std::string tag = "SpecificArea 1 62 int\n";
          const auto at = t.find(tag);
          EXPECT_NE(at, std::string::npos);
          if (at != std::string::npos)
          {
            const auto first = at + tag.size();
            t.replace(first, t.find(' ', first) - first, "0.5");
            t.replace(at, tag.size(), "SpecificArea 1 62 float\n");
          }
          return renderModel(d, t);
        },
        "sfae: error: model.vtk: point array SpecificArea entry 0 is 0.5, expected an integer in "
        "-1..35",
        1);
    add(
        "model-out-of-range", "model: a triangle naming a vertex that does not exist",
        [](const fs::path& d)
        {
          return renderModel(
              d, edited(tinyModel(), "POLYGONS 120 480\n3 2 8 0", "POLYGONS 120 480\n3 2 8 999"));
        },
        "sfae: error: model.vtk: polygon 0 names vertex 999, but the mesh has 62 vertices (0..61)",
        1);
    add(
        "model-nan", "model: NaN coordinate",
        [](const fs::path& d)
        {
          // Binary legacy file: the first coordinate's 4 big-endian bytes become a NaN.
          std::string t = slurpFile(fs::path(SFAE_TEST_DATA) / "models" / "tiny_binary.vtk");
          const std::string tag = "POINTS 62 float\n";
          const auto at = t.find(tag);
          EXPECT_NE(at, std::string::npos);
          if (at != std::string::npos)
            t.replace(at + tag.size(), 4, std::string("\x7f\xc0\0\0", 4));
          return renderModel(d, t);
        },
        "sfae: error: model.vtk: vertex 0 has the coordinate nan, expected a finite number within "
        "+-1e6 cm",
        1);
    add(
        "model-huge-count", "model: point count larger than the file",
        [](const fs::path& d) {
          return renderModel(d,
                             edited(tinyModel(), "POINTS 62 float", "POINTS 4000000000000 float"));
        },
        "sfae: error: model.vtk: could not be parsed as legacy VTK polydata (VTK: Unable to "
        "allocate 12000000000003 elements of size 4 bytes.)",
        1);
    add(
        "model-duplicated-feature-point", "model: a feature point given twice",
        [](const fs::path& d)
        {
          return renderModel(d, edited(tinyModel(), "FeaturePointCodes 1 84 int\n201 202",
                                       "FeaturePointCodes 1 84 int\n201 201"));
        },
        "sfae: error: model.vtk: feature point 2.1 is given twice (FeaturePointCodes entries 0 and "
        "1)",
        1);
    add(
        "model-missing-feature-point", "model: a feature point the calibration needs is missing",
        [](const fs::path& d)
        {
          // 2.1 (the first code) and its position (the first three numbers) taken out.
          std::string t = edited(tinyModel(), "FeaturePointCodes 1 84 int\n201 ",
                                 "FeaturePointCodes 1 83 int\n");
          const std::string tag = "FeaturePointPositions 3 84 float\n";
          const auto at = t.find(tag);
          EXPECT_NE(at, std::string::npos);
          if (at != std::string::npos)
          {
            size_t end = at + tag.size();
            for (int k = 0; k < 3; ++k)
              end = t.find(' ', end) + 1;
            t.replace(at, end - at, "FeaturePointPositions 3 83 float\n");
          }
          return renderModel(d, t);
        },
        "sfae: error: model.vtk: cannot be used as a face model: the model has no feature point "
        "2.1",
        1);
    add(
        "model-no-triangles", "model: no triangles",
        [](const fs::path& d)
        {
          std::string t = tinyModel();
          const auto a = t.find("POLYGONS 120 480"), b = t.find("POINT_DATA");
          return renderModel(d, t.erase(a, b - a));
        },
        "sfae: error: model.vtk: the mesh has no triangles", 1);
    add(
        "model-non-manifold", "model: non-manifold edges (a warning; the run goes on)",
        [](const fs::path& d)
        {
          // A third triangle on the edge 2-8 (vertices 2, 8 and 20).
          auto c = renderModel(d, edited(tinyModel(), "POLYGONS 120 480\n3 2 8 0",
                                         "POLYGONS 121 484\n3 2 8 20\n3 2 8 0"));
          c.display = true;
          c.check = [](const fs::path& dir, const CliRun&)
          { EXPECT_TRUE(fs::exists(dir / "face.png")) << "the picture is still made"; };
          return c;
        },
        "model.vtk: warning: 1 non-manifold edge (edges of more than two triangles, e.g. between "
        "vertices 2 and 8): the shading may crease there",
        0);

    // ---- a user's head mesh (--model with --fp): VTK's readers believe what the file says ----
    add(
        "head-ply-huge-count", "head mesh: PLY header declaring more vertices than the file holds",
        [](const fs::path& d)
        { return exportHead(d, plyText("ascii", "1000000000", "0 0 0\n"), "head.ply"); },
        "sfae: error: head.ply:3: the header declares 1000000000 vertex elements, but the file "
        "holds 6 bytes after its header, too few for them (truncated, or a wrong count)",
        1);
    add(
        "head-ply-truncated", "head mesh: binary PLY cut short",
        [](const fs::path& d) {
          return exportHead(d, plyText("binary_little_endian", "3", std::string(14, '\0')),
                            "head.ply");
        },
        "sfae: error: head.ply:3: the header declares 3 vertex elements, but the file holds 14 "
        "bytes after its header",
        1);
    add(
        "head-reader-crash",
        "head mesh: a PLY that crashes VTK's reader (a face naming vertex 10^8)",
        [](const fs::path& d)
        {
          return exportHead(d, plyText("ascii", "3", "0 0 0\n1 0 0\n0 1 0\n3 0 1 99999999\n"),
                            "head.ply");
        },
        "sfae: error: head.ply: could not be read: VTK's reader failed on it", 1);
    add(
        "head-out-of-range", "head mesh: a polygon naming a vertex that does not exist",
        [](const fs::path& d)
        {
          return exportHead(d,
                            "# vtk DataFile Version 4.2\nhead\nASCII\nDATASET POLYDATA\n"
                            "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 99999\n",
                            "head.vtk");
        },
        "sfae: error: head.vtk: polygon 0 names vertex 99999, but the mesh has 3 vertices (0..2)",
        1);
    add(
        "head-bad-group", "head mesh: a Part group id outside PartNames",
        [](const fs::path& d)
        {
          return exportHead(d,
                            "# vtk DataFile Version 4.2\nhead\nASCII\nDATASET POLYDATA\n"
                            "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n"
                            "FIELD FieldData 1\nPartNames 1 2 string\nskin\neyes\n"
                            "POINT_DATA 3\nSCALARS Part int 1\nLOOKUP_TABLE default\n0 7 1\n",
                            "head.vtk");
        },
        "sfae: error: head.vtk: point array Part entry 1 is 7, expected an integer in -1..1", 1);

    // ---- a user's OBJ head and its feature-point file (--model FILE.obj --fp FILE.fp.json) ----
    add(
        "head-obj-out-of-range", "head mesh: an OBJ face naming a vertex not read yet",
        [](const fs::path& d) {
          return exportObjHead(d, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                               fpFileWith("  \"2.1\": 0"));
        },
        "sfae: error: head.obj:4: face corner 4 refers to no vertex read so far (3 vertices)", 1);
    add(
        "head-obj-wrong-type", "head mesh: an OBJ coordinate that is not a number",
        [](const fs::path& d) {
          return exportObjHead(d, "v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n",
                               fpFileWith("  \"2.1\": 0"));
        },
        "sfae: error: head.obj:2: expected a number, found 'x'", 1);
    add(
        "head-obj-nan", "head mesh: an OBJ coordinate NaN",
        [](const fs::path& d) {
          return exportObjHead(d, "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n",
                               fpFileWith("  \"2.1\": 0"));
        },
        "sfae: error: head.obj:2: expected a finite number, found 'nan'", 1);
    add(
        "head-obj-no-faces", "head mesh: an OBJ file of vertices only",
        [](const fs::path& d)
        { return exportObjHead(d, "v 0 0 0\nv 1 0 0\nv 0 1 0\n", fpFileWith("  \"2.1\": 0")); },
        "sfae: error: head.obj: the OBJ file has no faces", 1);
    add(
        "fp-missing", "feature-point file: missing",
        [](const fs::path& d)
        {
          auto c = exportObjHead(d, kTriangleObj, "");
          c.args = "export --model head.obj --fp none.fp.json --out head.vtp";
          return c;
        },
        "sfae: error: none.fp.json: no such file (expected a feature-point file (JSON))", 1);
    add(
        "fp-truncated", "feature-point file: truncated JSON",
        [](const fs::path& d)
        {
          return exportObjHead(d, kTriangleObj,
                               "{\"format\": \"sfae-feature-points\", \"version\": 1,\n"
                               " \"feature_points\": {\n  \"2.1\": 0,");
        },
        "sfae: error: head.fp.json:3: invalid JSON: [json.exception.parse_error.101] parse error "
        "at "
        "line 3, column 12: syntax error while parsing object key - unexpected end of input; "
        "expected string literal",
        1);
    add(
        "fp-unknown-code", "feature-point file: a code that is not an MPEG-4 feature point",
        [](const fs::path& d)
        { return exportObjHead(d, kTriangleObj, fpFileWith("  \"12.1\": 0")); },
        "sfae: error: head.fp.json:3: key 'feature_points.12.1': '12.1' is not an MPEG-4 feature "
        "point (like \"2.1\")",
        1);
    add(
        "fp-out-of-range", "feature-point file: a vertex id beyond the mesh",
        [](const fs::path& d)
        { return exportObjHead(d, kTriangleObj, fpFileWith("  \"2.1\": 99999999")); },
        "sfae: error: head.fp.json:3: key 'feature_points.2.1': vertex 99999999 is beyond the "
        "mesh's 3 vertices",
        1);
    add(
        "fp-duplicated-key", "feature-point file: a feature point given twice (the same key)",
        [](const fs::path& d)
        { return exportObjHead(d, kTriangleObj, fpFileWith("  \"2.1\": 0,\n  \"2.1\": 1")); },
        "sfae: error: head.fp.json:4: key 'feature_points.2.1' is given twice in one object (also "
        "on line 3): only one of them could be used; remove or rename one",
        1);
    add(
        "fp-duplicated-code", "feature-point file: a feature point given twice (two spellings)",
        [](const fs::path& d)
        { return exportObjHead(d, kTriangleObj, fpFileWith("  \"2.1\": 0,\n  \"2.01\": 1")); },
        "sfae: error: head.fp.json:3: key 'feature_points.2.1': feature point 2.1 is given twice "
        "(as '2.01' and '2.1')",
        1);
    add(
        "fp-missing-required",
        "feature-point file: the points the FAPU are measured between missing",
        [](const fs::path& d)
        { return exportObjHead(d, kTriangleObj, fpFileWith("  \"2.1\": 0")); },
        "sfae: error: head.fp.json: cannot measure the FAPU: missing feature point(s) 3.1, 3.3, "
        "3.5, "
        "3.6, 9.15, 2.2, 8.3, 8.4",
        1);

    // ---- command-line arguments (status 2: the command line itself is wrong) ----
    // Face trackers' CSV (sfae convert, --anim): the line and column of what is wrong, and no
    // .fap file left behind.
    const auto convertCsv = [](const fs::path& d, const std::string& text)
    {
      writeText(d / "capture.csv", text);
      BadInputCommand c = simple("convert " + (d / "capture.csv").string() + " --out " +
                                 (d / "capture.fap").string());
      c.check = [](const fs::path& dir, const CliRun&)
      { EXPECT_FALSE(fs::exists(dir / "capture.fap")) << "no output from a bad capture"; };
      return c;
    };
    add(
        "capture-wrong-type", "face-capture CSV: a weight that is not a number (Live Link Face)",
        [convertCsv](const fs::path& d)
        {
          return convertCsv(d, "Timecode,BlendShapeCount,EyeBlinkLeft,JawOpen\n"
                               "00:00:00:00.000,61,0,0.5\n00:00:00:01.000,61,0,half\n");
        },
        "capture.csv:3: column 4 (JawOpen): expected a finite number, found 'half'", 1);
    add(
        "capture-bad-timecode", "face-capture CSV: a timecode that is not HH:MM:SS:FF",
        [convertCsv](const fs::path& d)
        { return convertCsv(d, "Timecode,BlendShapeCount,JawOpen\n00:00:00,61,0.5\n"); },
        "capture.csv:2: column 1 (Timecode): expected HH:MM:SS:FF or HH:MM:SS:FF.fff, found "
        "'00:00:00'",
        1);
    add(
        "capture-unknown-column", "face-capture CSV: a column that is no ARKit shape",
        [convertCsv](const fs::path& d)
        { return convertCsv(d, "Timecode,BlendShapeCount,JawOpened\n00:00:00:00,61,0.5\n"); },
        "capture.csv:1: column 3 (JawOpened): not an ARKit blendshape or Live Link angle", 1);
    add(
        "capture-time-backwards", "face-capture CSV: time going backwards (OpenFace)",
        [convertCsv](const fs::path& d)
        {
          return convertCsv(d, "frame, timestamp, success, AU12_r\n1, 0.5, 1, 1\n"
                               "2, 0.4, 1, 2\n");
        },
        "capture.csv:3: column 2 (timestamp): the time does not increase", 1);
    // Text to speech (sfae speak): neither the .fap nor the .wav file is written.
    const auto speak = [](const std::string& args, const std::string& env = "")
    {
      BadInputCommand c = simple("speak " + args + " --out talk.fap --wav talk.wav");
      if (!env.empty()) c.env.push_back(env);
      c.check = [](const fs::path& dir, const CliRun&)
      {
        EXPECT_FALSE(fs::exists(dir / "talk.fap")) << "no .fap from bad speech input";
        EXPECT_FALSE(fs::exists(dir / "talk.wav")) << "no .wav from bad speech input";
      };
      return c;
    };
    add(
        "speak-unknown-voice", "text to speech: a voice eSpeak NG does not have",
        [speak](const fs::path&) { return speak("hello --voice xx-nowhere"); },
        "sfae: error: unknown voice 'xx-nowhere': `sfae speak --list-voices` lists the voices "
        "eSpeak NG has",
        1);
    add(
        "speak-empty-text", "text to speech: an empty text",
        [speak](const fs::path& d)
        {
          writeText(d / "empty.txt", "  \n\n");
          return speak("--text-file empty.txt");
        },
        "sfae: error: the text is empty: give the words to speak", 1);
    add(
        "speech-model-typo", "speech model (data/speech.json): a misspelt key",
        [speak](const fs::path& d)
        {
          const std::string text =
              edited(dataText("speech.json"), "\"maxDuration\"", "\"maxDurtion\"");
          return speak("hello", dataDirWith(d, "speech.json", &text));
        },
        dataLine("speech.json", "\"maxDuration\"") +
            ": key 'reduction.maxDurtion': expected one of the known keys here (maxDuration, "
            "target, alpha); 'maxDurtion' is unknown",
        1);
    add(
        "phoneme-table-viseme", "phoneme table (data/phonemes.json): a viseme that does not exist",
        [speak](const fs::path& d)
        {
          const std::string text =
              edited(dataText("phonemes.json"), "\"p\": \"PP\"", "\"p\": \"BB\"");
          return speak("hello", dataDirWith(d, "phonemes.json", &text));
        },
        dataLine("phonemes.json", "\"p\": \"PP\"") +
            ": key 'sets.ipa.consonants.p': expected an MPEG-4 viseme name (PP, FF, TH, DD, kk, "
            "CH, SS, nn, RR, aa, E, ih, oh, ou)",
        1);

    // ---- phoneme timings of other tools (MBROLA .pho, Rhubarb Lip Sync JSON and TSV, phoneme
    // lists): the line and column of what is wrong ----
    const auto readTiming = [](const std::string& file)
    {
      BadInputCommand c = simple("convert " + file + " --out timing.fap");
      c.check = [](const fs::path& dir, const CliRun& r)
      {
        if (r.status != 0)
        {
          EXPECT_FALSE(fs::exists(dir / "timing.fap")) << "no output from a bad timing file";
        }
      };
      return c;
    };
    const auto timingFile =
        [readTiming](const fs::path& d, const std::string& name, const std::string& text)
    {
      writeText(d / name, text);
      return readTiming((d / name).string());
    };
    add(
        "timing-missing", "timing file: missing",
        [readTiming](const fs::path& d) { return readTiming((d / "none.pho").string()); },
        "none.pho: no such file (expected a MBROLA .pho file)", 1);
    add(
        "timing-unknown-format", "timing file: an extension no timing format has",
        [readTiming](const fs::path&) { return readTiming("speech.lab"); },
        "speech.lab: expected a .csv (OpenFace, Live Link Face), phoneme timings (.pho, Rhubarb "
        ".json or .tsv, a .txt phoneme list) or a .fap file",
        1);
    add(
        "pho-wrong-type", "MBROLA .pho: a duration that is not a number",
        [timingFile](const fs::path& d)
        { return timingFile(d, "hello.pho", "; hello\n_ 50\nh 6O 0 110\n"); },
        "hello.pho:3: column 2: expected a duration in milliseconds (a positive number), found "
        "'6O'",
        1);
    add(
        "pho-missing-duration", "MBROLA .pho: a phone without its duration",
        [timingFile](const fs::path& d) { return timingFile(d, "hello.pho", "_ 50\nh\n"); },
        "hello.pho:2: column 2: expected a duration in milliseconds (a positive number), found "
        "nothing after the phoneme 'h'",
        1);
    add(
        "pho-zero-duration", "MBROLA .pho: a duration of zero",
        [timingFile](const fs::path& d) { return timingFile(d, "hello.pho", "_ 50\nh 0\n"); },
        "hello.pho:2: column 2: expected a duration in milliseconds (a positive number), found '0'",
        1);
    add(
        "pho-odd-pitch", "MBROLA .pho: a pitch position without its pitch",
        [timingFile](const fs::path& d) { return timingFile(d, "hello.pho", "h 60 0 110 50\n"); },
        "hello.pho:1: column 5: a pitch position without its pitch: after the duration come pairs "
        "POSITION PITCH (percent of the phone's duration, Hz), found 3 number(s)",
        1);
    add(
        "pho-out-of-range", "MBROLA .pho: a pitch position beyond 100 %",
        [timingFile](const fs::path& d) { return timingFile(d, "hello.pho", "h 60 150 110\n"); },
        "hello.pho:1: column 3: expected a position in percent of the phone's duration (0..100), "
        "found '150'",
        1);
    add(
        "pho-no-phones", "MBROLA .pho: comments only",
        [timingFile](const fs::path& d)
        { return timingFile(d, "hello.pho", "; the phones are missing\n#\n"); },
        "hello.pho: no phones: expected lines 'SYMBOL DURATION [POSITION PITCH]...' (durations "
        "in milliseconds)",
        1);
    add(
        "pho-binary", "MBROLA .pho: binary data",
        [timingFile](const fs::path& d)
        {
          // The start of an executable: 0x7f 'E' 'L' 'F', a NUL.
          return timingFile(d, "hello.pho",
                            std::string("_ 50\n\x7f"
                                        "ELF\0",
                                        10));
        },
        "hello.pho:2: binary data (byte '\\x7f') where text was expected (a MBROLA .pho file)", 1);
    add(
        "rhubarb-json-unknown-shape", "Rhubarb JSON: a mouth shape that does not exist",
        [timingFile](const fs::path& d)
        {
          return timingFile(d, "hello.json",
                            "{\"mouthCues\": [\n  {\"start\": 0.00, \"end\": 0.05, \"value\": "
                            "\"x\"}\n]}\n");
        },
        "hello.json:2: key 'mouthCues[0].value': expected one of \"A\", \"B\", \"C\", \"D\", "
        "\"E\", \"F\", \"G\", \"H\", \"X\", got \"x\"",
        1);
    add(
        "rhubarb-json-overlap", "Rhubarb JSON: cues that overlap",
        [timingFile](const fs::path& d)
        {
          return timingFile(d, "hello.json",
                            "{\"mouthCues\": [\n  {\"start\": 0.00, \"end\": 0.11, \"value\": "
                            "\"X\"},\n  {\"start\": 0.05, \"end\": 0.18, \"value\": \"B\"}\n]}\n");
        },
        "hello.json:3: key 'mouthCues[1].start': the cue starts at 0.05 s, before the cue of line "
        "2 ends (0.11 s): cues must be in time order and must not overlap",
        1);
    add(
        "rhubarb-json-missing-key", "Rhubarb JSON: a cue without its end",
        [timingFile](const fs::path& d)
        {
          return timingFile(d, "hello.json",
                            "{\"mouthCues\": [\n  {\"start\": 0.00, \"value\": \"X\"}\n]}\n");
        },
        "hello.json:2: key 'mouthCues[0].end': missing", 1);
    add(
        "rhubarb-json-unknown-key", "Rhubarb JSON: a key Rhubarb does not write (a warning)",
        [timingFile](const fs::path& d)
        {
          return timingFile(d, "hello.json",
                            "{\"mouthCues\": [\n  {\"start\": 0.00, \"end\": 0.05, \"value\": "
                            "\"X\",\n   \"weight\": 1}\n]}\n");
        },
        "hello.json:3: warning: key 'mouthCues[0].weight': not a key Rhubarb Lip Sync writes; "
        "ignored",
        0);
    add(
        "rhubarb-tsv-backwards", "Rhubarb TSV: a cue starting before the one above it",
        [timingFile](const fs::path& d)
        { return timingFile(d, "hello.tsv", "0.00\tX\n0.11\tB\n0.05\tC\n0.18\tX\n"); },
        "hello.tsv:3: column 1: the cue starts at 0.05 s, before the cue of line 2 (at 0.11 s): "
        "the times must not decrease",
        1);
    add(
        "rhubarb-tsv-empty-cue", "Rhubarb TSV: two cues at one time (a warning)",
        [timingFile](const fs::path& d)
        { return timingFile(d, "hello.tsv", "0.00\tX\n0.05\tB\n0.05\tC\n0.18\tX\n"); },
        "hello.tsv:2: warning: 1 cue(s) of no length (start = end), the first 'B' at 0.05 s: "
        "kept, lasting no time",
        0);
    add(
        "phonemes-overlap", "phoneme list: phones that overlap",
        [timingFile](const fs::path& d)
        { return timingFile(d, "hello.phonemes", "0.05 0.11 h\n0.10 0.18 \xC9\x99\n"); },
        "hello.phonemes:2: column 1: the phone starts at 0.1 s, before the phone of line 1 ends "
        "(0.11 s): phones must be in time order and must not overlap",
        1);
    add(
        "phonemes-bad-stress", "phoneme list: a stress that is not 0, 1 or 2",
        [timingFile](const fs::path& d)
        { return timingFile(d, "hello.phonemes", "0.26 0.44 o\xCA\x8A primary\n"); },
        "hello.phonemes:1: column 4: expected a stress: 0 (unstressed), 1 (primary) or 2 "
        "(secondary), found 'primary'",
        1);
    add(
        "phonemes-not-utf8", "phoneme list: a symbol in another encoding than UTF-8 (Latin-1)",
        [timingFile](const fs::path& d) { return timingFile(d, "hello.txt", "0.05 0.11 \xE6\n"); },
        "hello.txt:1: column 3: the phoneme '\\xe6' is not UTF-8 text (a file in another "
        "encoding?)",
        1);
    // WAV audio (sfae render --audio into an .mp4, sfae view --audio): found before the display
    // is opened, and no video written.
    add(
        "wav-missing", "WAV file: missing",
        [](const fs::path& d) { return renderVideoWith(d, nullptr, "none.wav"); },
        "sfae: error: none.wav: no such file (expected a WAV file)", 1);
    add(
        "wav-not-wav", "WAV file: another kind of file (text, MP3)",
        [](const fs::path& d)
        {
          const std::string text = "ID3 this is an MP3 file, not a WAV file\n";
          return renderVideoWith(d, &text);
        },
        "sfae: error: talk.wav: not a WAV file: expected 'RIFF' and 'WAVE' at its start", 1);
    add(
        "wav-truncated", "WAV file: cut short (the data chunk claims more than the file holds)",
        [](const fs::path& d)
        {
          const std::string wav = wavFile(1, 1000, 88200);
          return renderVideoWith(d, &wav);
        },
        "sfae: error: talk.wav: the 'data' chunk at byte 36 claims 88200 bytes, but the file holds "
        "1000 after its header (truncated?)",
        1);
    add(
        "wav-compressed", "WAV file: a compressed encoding (IMA ADPCM)",
        [](const fs::path& d)
        {
          const std::string wav = wavFile(0x11, 100, 100);
          return renderVideoWith(d, &wav);
        },
        "sfae: error: talk.wav: unsupported encoding: format tag 0x0011 (IMA ADPCM), expected PCM "
        "(1), IEEE float (3) or WAVE_FORMAT_EXTENSIBLE with either",
        1);
    add(
        "wav-no-data", "WAV file: a header without samples (no data chunk)",
        [](const fs::path& d)
        {
          const std::string wav = wavFile(1, 0, 0, false);
          return renderVideoWith(d, &wav);
        },
        "sfae: error: talk.wav: no 'data' chunk: the file holds no samples", 1);

    // The live server (sfae serve): refused before it listens.
    add(
        "serve-remote-without-token", "live server: a bind others can reach, without a token",
        [](const fs::path&) { return simple("serve --bind 0.0.0.0 --port 0 --duration 1"); },
        "sfae: error: --bind 0.0.0.0: a server others can reach needs --token-file (clients send "
        "the token with ?token= or Authorization: Bearer)",
        1);
    add(
        "serve-short-token", "live server: a token file with a short secret",
        [](const fs::path& d)
        {
          writeText(d / "token", "abc\n");
          return simple("serve --bind 0.0.0.0 --port 0 --token-file token --duration 1");
        },
        "token:1: expected a token of at least 16 characters, without spaces or any of & ? # % +",
        1);
    add(
        "serve-bad-address", "live server: an address that is not one",
        [](const fs::path&) { return simple("serve --bind 127.0.0.300 --port 0 --duration 1"); },
        "sfae: error: --bind 127.0.0.300: not an IP address", 1);
    add(
        "serve-bad-picture-size", "live server: a picture size that is not one",
        [](const fs::path&) { return simple("serve --port 0 --render 641x480 --duration 1"); },
        "sfae: error: --render 641x480: expected WIDTHxHEIGHT, each even and within 16..4096 "
        "(e.g. 640x480)",
        1);
    add(
        "serve-render-without-display", "live server: pictures asked for where there is no X",
        [](const fs::path&) { return simple("serve --port 0 --render 640x480 --duration 1"); },
        "sfae: error: --render: no X display (DISPLAY is not set)", 1);
    add(
        "cli-unknown-option", "command line: unknown option",
        [](const fs::path&) { return simple("info --bogus"); },
        "The following argument was not expected: --bogus", 2);
    add(
        "cli-missing-option", "command line: a required option missing",
        [](const fs::path&) { return simple("render --set 3=100"); }, "--out is required", 2);
    add(
        "cli-no-command", "command line: no subcommand", [](const fs::path&) { return simple(""); },
        "A subcommand is required", 2);
    add(
        "cli-out-of-range-option", "command line: option value out of range",
        [](const fs::path&) { return simple("render --select-fap 99 --out x.png"); },
        "--select-fap: Value 99 not in range 3 to 68", 2);
    add(
        "cli-wrong-type", "command line: --set value that is not a number",
        [](const fs::path&) { return simple("render --set 3=wide --out x.png"); },
        "sfae: error: --set 3=wide: value: 'wide' is not a finite number", 1);
    add(
        "cli-nan", "command line: --set NaN",
        [](const fs::path&) { return simple("render --set 3=nan --out x.png"); },
        "sfae: error: --set 3=nan: value: 'nan' is not a finite number", 1);
    add(
        "cli-unknown-fap", "command line: --set of a FAP that does not exist",
        [](const fs::path&) { return simple("render --set 99=1 --out x.png"); },
        "sfae: error: --set 99=1: FAP number: '99' is not an integer in 3..68", 1);
    add(
        "cli-huge-value", "command line: --set value beyond 1e9",
        [](const fs::path&) { return simple("render --set 3=1e300 --out x.png"); },
        "sfae: error: --set 3=1e300: value is out of range (expected |value| <= 1e9)", 1);
    add(
        "cli-bad-size", "command line: image size out of range",
        [](const fs::path&) { return simple("render --size 10x10 --out x.png"); },
        "sfae: error: --size 10x10: expected WIDTHxHEIGHT between 16 and 8192, e.g. 1280x720", 1);
    add(
        "cli-frame-range", "command line: --frames outside the file",
        [](const fs::path&)
        { return simple("render --fap " + fixture("gaps.fap") + " --frames 5:2 --out frames"); },
        "sfae: error: --frames 5:2: expected a range within 0:", 1);

    add(
        "cli-audio-without-video", "command line: --audio with pictures, not a video",
        [](const fs::path& d)
        {
          const std::string wav = wavFile(1, 100, 100);
          writeText(d / "talk.wav", wav);
          return simple("render --fap " + fixture("gaps.fap") + " --audio talk.wav --out frames");
        },
        "sfae: error: --audio talk.wav: sound goes into a video only: give an --out ending in .mp4",
        2);
    add(
        "cli-odd-video-size", "command line: an odd --size for an .mp4 (H.264 4:2:0)",
        [](const fs::path& d)
        {
          auto c = renderVideoWith(d, nullptr);
          c.args = "render --fap " + fixture("gaps.fap") + " --size 321x240 --out talk.mp4";
          return c;
        },
        "sfae: error: --size 321x240: an .mp4 needs an even width and height (H.264 in yuv420p), "
        "e.g. 322x240",
        1);

    // ---- output (export writes a model, render writes pictures) ----
    add(
        "out-dir-missing", "output: directory does not exist (export)",
        [](const fs::path&) { return simple("export --out nowhere/face.vtp"); },
        "sfae: error: nowhere/face.vtp: output directory 'nowhere' does not exist", 1);
    add(
        "out-dir-missing-render", "output: parent directory does not exist (render)",
        [](const fs::path&)
        { return simple("render --fap " + fixture("gaps.fap") + " --out nowhere/frames"); },
        "sfae: error: nowhere/frames: cannot create the output directory: 'nowhere' does not exist",
        1);
    add(
        "out-no-ffmpeg", "output: an .mp4 where ffmpeg is not installed",
        [](const fs::path& d)
        {
          auto c = renderVideoWith(d, nullptr);
          c.args = "render --fap " + fixture("gaps.fap") + " --out talk.mp4";
          c.env.push_back("PATH=" + (d / "no-programs-here").string());
          return c;
        },
        "sfae: error: talk.mp4: cannot encode the video: no ffmpeg on the PATH (Debian: apt-get "
        "install ffmpeg)",
        1);
    add(
        "out-dir-not-writable", "output: directory not writable",
        [](const fs::path& d)
        {
          fs::create_directory(d / "locked");
          fs::permissions(d / "locked", fs::perms::owner_read | fs::perms::owner_exec |
                                            fs::perms::group_read | fs::perms::group_exec |
                                            fs::perms::others_read | fs::perms::others_exec);
          auto c = simple("export --out locked/face.vtp");
          c.unprivileged = true;
          return c;
        },
        "sfae: error: locked/face.vtp: output directory 'locked' is not writable: Permission "
        "denied",
        1);
    add(
        "out-is-directory", "output: the output name is a directory",
        [](const fs::path& d)
        {
          fs::create_directory(d / "face.vtp");
          return simple("export --out face.vtp");
        },
        "sfae: error: face.vtp: is a directory, expected the name of a file to write", 1);
    add(
        "out-unknown-format", "output: a format SFAE does not write",
        [](const fs::path&) { return simple("export --out face.obj"); },
        "sfae: error: face.obj: unknown mesh format '.obj' (expected .vtp, .vtk or .ply)", 1);
    for (const char* ext : {"vtp", "vtk", "ply"})
      add(
          std::string("out-disk-full-") + ext,
          std::string("output: disk full writing .") + ext +
              " (the existing file is kept, no temporary left)",
          [ext](const fs::path& d)
          {
            const std::string name = std::string("face.") + ext;
            writeText(d / name, "the previous export\n");
            auto c = simple("export --out " + name);
            c.fileSizeLimitKb = 64; // the face takes 300 kB and more
            c.check = [name](const fs::path& dir, const CliRun&)
            {
              EXPECT_EQ(slurpFile(dir / name), "the previous export\n")
                  << "the existing file must be left as it was";
              for (const auto& e : fs::directory_iterator(dir))
                EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
                    << "temporary left behind: " << e.path();
            };
            return c;
          },
          std::string("sfae: error: face.") + ext + ": write failed: " +
              (std::string(ext) == "vtk" ? "Ran out of disk space"
                                         : "the file could not be written completely (disk full?)"),
          1);
    add(
        "out-disk-full-frames",
        "output: disk full during a batch render (no truncated frame, no temporary left)",
        [](const fs::path& d)
        {
          // The first frame already exceeds the limit; the writer must not report it as written.
          auto c = simple("render --fap " + fixture("gaps.fap") + " --out frames --size 640x480");
          c.display = true;
          c.fileSizeLimitKb = 32;
          c.check = [](const fs::path& dir, const CliRun&)
          {
            ASSERT_TRUE(fs::is_directory(dir / "frames"));
            for (const auto& e : fs::directory_iterator(dir / "frames"))
              ADD_FAILURE() << "left behind: " << e.path();
          };
          (void)d;
          return c;
        },
        "sfae: error: frames/frame_00000.png: write failed: disk full (File too large)", 1);
    return v;
  }();
  return cases;
}

} // namespace sfae::test
