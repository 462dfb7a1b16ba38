// Face trackers' CSV in and out (sfaeCaptureCsv.h): OpenFace 2 and Live Link Face files, built
// here from the tools' published column layouts, read as FAP streams at the rate asked for;
// Live Link Face CSV written from a FAP stream and read back; malformed files refused with
// their line and column.
#include "sfaeCaptureCsv.h"
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeFapFile.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeShapeSet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using sfae::FapSequence;

// Live Link Face's columns after Timecode and BlendShapeCount, from Epic's layout.
const std::vector<std::string> kLiveLinkColumns = {"EyeBlinkLeft",
                                                   "EyeLookDownLeft",
                                                   "EyeLookInLeft",
                                                   "EyeLookOutLeft",
                                                   "EyeLookUpLeft",
                                                   "EyeSquintLeft",
                                                   "EyeWideLeft",
                                                   "EyeBlinkRight",
                                                   "EyeLookDownRight",
                                                   "EyeLookInRight",
                                                   "EyeLookOutRight",
                                                   "EyeLookUpRight",
                                                   "EyeSquintRight",
                                                   "EyeWideRight",
                                                   "JawForward",
                                                   "JawLeft",
                                                   "JawRight",
                                                   "JawOpen",
                                                   "MouthClose",
                                                   "MouthFunnel",
                                                   "MouthPucker",
                                                   "MouthLeft",
                                                   "MouthRight",
                                                   "MouthSmileLeft",
                                                   "MouthSmileRight",
                                                   "MouthFrownLeft",
                                                   "MouthFrownRight",
                                                   "MouthDimpleLeft",
                                                   "MouthDimpleRight",
                                                   "MouthStretchLeft",
                                                   "MouthStretchRight",
                                                   "MouthRollLower",
                                                   "MouthRollUpper",
                                                   "MouthShrugLower",
                                                   "MouthShrugUpper",
                                                   "MouthPressLeft",
                                                   "MouthPressRight",
                                                   "MouthLowerDownLeft",
                                                   "MouthLowerDownRight",
                                                   "MouthUpperUpLeft",
                                                   "MouthUpperUpRight",
                                                   "BrowDownLeft",
                                                   "BrowDownRight",
                                                   "BrowInnerUp",
                                                   "BrowOuterUpLeft",
                                                   "BrowOuterUpRight",
                                                   "CheekPuff",
                                                   "CheekSquintLeft",
                                                   "CheekSquintRight",
                                                   "NoseSneerLeft",
                                                   "NoseSneerRight",
                                                   "TongueOut",
                                                   "HeadYaw",
                                                   "HeadPitch",
                                                   "HeadRoll",
                                                   "LeftEyeYaw",
                                                   "LeftEyePitch",
                                                   "LeftEyeRoll",
                                                   "RightEyeYaw",
                                                   "RightEyePitch",
                                                   "RightEyeRoll"};

std::string scratch(const std::string& name, const std::string& text)
{
  const fs::path p = fs::temp_directory_path() / ("sfae-capture-" + name);
  std::ofstream(p) << text;
  return p.string();
}

// A Live Link Face file at 60 fps from 10:00:00:00: row k holds `columns` (name -> value).
std::string liveLink(const std::vector<std::map<std::string, double>>& rows)
{
  std::ostringstream out;
  out << "Timecode,BlendShapeCount";
  for (const std::string& c : kLiveLinkColumns)
    out << "," << c;
  out << "\n";
  for (size_t k = 0; k < rows.size(); ++k)
  {
    char tc[32];
    std::snprintf(tc, sizeof tc, "10:00:%02d:%02d.000", int(k / 60), int(k % 60));
    out << tc << ",61";
    for (const std::string& c : kLiveLinkColumns)
      out << "," << (rows[k].count(c) ? rows[k].at(c) : 0.0);
    out << "\n";
  }
  return out.str();
}

// An OpenFace 2 file: its leading columns, pose, gaze and the AU intensity and presence columns.
std::string openFace(const std::vector<std::map<std::string, double>>& rows)
{
  const std::vector<std::string> head = {
      "frame",   "face_id", "timestamp", "confidence", "success", "gaze_angle_x", "gaze_angle_y",
      "pose_Tx", "pose_Ty", "pose_Tz",   "pose_Rx",    "pose_Ry", "pose_Rz",      "AU01_r",
      "AU02_r",  "AU04_r",  "AU06_r",    "AU12_r",     "AU45_r",  "AU01_c",       "AU12_c"};
  std::ostringstream out;
  for (size_t i = 0; i < head.size(); ++i)
    out << (i ? ", " : "") << head[i];
  out << "\n";
  for (size_t k = 0; k < rows.size(); ++k)
  {
    for (size_t i = 0; i < head.size(); ++i)
    {
      double v = rows[k].count(head[i]) ? rows[k].at(head[i]) : 0.0;
      if (head[i] == "frame") v = double(k + 1);
      if (head[i] == "timestamp" && !rows[k].count("timestamp")) v = k / 30.0;
      if (head[i] == "success" && !rows[k].count("success")) v = 1;
      out << (i ? ", " : "") << v;
    }
    out << "\n";
  }
  return out.str();
}

double fapOf(const FapSequence& s, size_t frame, const char* name)
{
  return s.frames.at(frame)[*sfae::fapByName(name)];
}

std::string errorOf(const std::string& text)
{
  try
  {
    sfae::readCaptureCsv(scratch("bad.csv", text));
  }
  catch (const sfae::InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(CaptureCsv, LiveLinkColumnsAreEpicsLayout)
{
  EXPECT_EQ(sfae::liveLinkColumns(), kLiveLinkColumns);
}

TEST(CaptureCsv, LiveLinkWeightsBecomeTheArkitShapesFapValuesAtTheOutputRate)
{
  const sfae::ShapeSet arkit = sfae::loadShapeSet(sfae::ShapeStandard::Arkit);
  std::vector<std::map<std::string, double>> rows(61); // one second at 60 fps
  for (size_t k = 0; k < rows.size(); ++k)
  {
    rows[k]["MouthSmileLeft"] = k / 60.0; // 0 -> 1 over the second
    rows[k]["HeadYaw"] = 0.2;             // radians, to the face's own left
    rows[k]["LeftEyePitch"] = 0.1;
  }
  sfae::CaptureFormat format{};
  const FapSequence s =
      sfae::readCaptureCsv(scratch("ll.csv", liveLink(rows)), {25, 0}, nullptr, &format);
  EXPECT_EQ(format, sfae::CaptureFormat::LiveLinkFace);
  ASSERT_EQ(s.size(), 26u); // 0 .. 1 s at 25 fps
  EXPECT_EQ(s.fps, 25);
  const sfae::Shape& smile = arkit.shapes[*arkit.find("mouthSmileLeft")];
  for (size_t k : {0u, 10u, 25u})
  {
    const double w = k / 25.0;
    EXPECT_NEAR(fapOf(s, k, "raise_l_cornerlip"), w * smile.faps[11], 1e-9) << k;
    EXPECT_NEAR(fapOf(s, k, "head_yaw"), 0.2 / sfae::kAngleUnit, 1e-6);
    EXPECT_NEAR(fapOf(s, k, "pitch_l_eyeball"), 0.1 / sfae::kAngleUnit, 1e-6);
    EXPECT_EQ(fapOf(s, k, "pitch_r_eyeball"), 0);
  }
}

TEST(CaptureCsv, OpenFaceIntensitiesPoseAndGazeBecomeFaps)
{
  const sfae::ShapeSet facs = sfae::loadShapeSet(sfae::ShapeStandard::Facs);
  std::vector<std::map<std::string, double>> rows(31);
  for (auto& r : rows)
  {
    r["AU12_r"] = 5; // FACS intensity E: the apex
    r["AU01_r"] = 2.5;
    r["pose_Rx"] = 0.1;
    r["pose_Ry"] = 0.1;
    r["pose_Rz"] = 0.05;
    r["gaze_angle_x"] = 0.2;
    r["gaze_angle_y"] = -0.1;
  }
  rows[5]["success"] = 0;
  rows[5]["AU12_r"] = 0; // a lost frame: left out, its neighbours carry on
  std::vector<sfae::Warning> warnings;
  const FapSequence s = sfae::readCaptureCsv(scratch("of.csv", openFace(rows)), {}, &warnings);
  ASSERT_EQ(s.size(), 26u);
  const sfae::FapVector au12 = facs.shapes[*facs.find("AU12")].faps;
  const sfae::FapVector au1 = facs.shapes[*facs.find("AU1")].faps;
  for (size_t k = 0; k < s.size(); ++k)
  {
    EXPECT_NEAR(fapOf(s, k, "raise_l_cornerlip"), au12[11], 1e-9) << k;
    EXPECT_NEAR(fapOf(s, k, "raise_l_i_eyebrow"), 0.5 * au1[30], 1e-9);
    EXPECT_NEAR(fapOf(s, k, "head_pitch"), 0.1 / sfae::kAngleUnit, 1e-6); // + is down in both
    EXPECT_NEAR(fapOf(s, k, "head_yaw"), -0.1 / sfae::kAngleUnit, 1e-6);
    EXPECT_NEAR(fapOf(s, k, "head_roll"), -0.05 / sfae::kAngleUnit, 1e-6);
    EXPECT_NEAR(fapOf(s, k, "yaw_l_eyeball"), 0.2 / sfae::kAngleUnit, 1e-6);
    EXPECT_NEAR(fapOf(s, k, "yaw_r_eyeball"), 0.2 / sfae::kAngleUnit, 1e-6);
    EXPECT_NEAR(fapOf(s, k, "pitch_r_eyeball"), -0.1 / sfae::kAngleUnit, 1e-6);
  }
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings.back().message.find("1 row(s) with success 0"), std::string::npos);
}

// ARKit weights -> FAP stream -> Live Link Face CSV -> the same weights, on shapes that map one
// to one (test_shape_sets.cpp), within 0.01.
TEST(CaptureCsv, ArkitWeightsSurviveFapAndBack)
{
  const std::map<std::string, double> weights = {{"MouthSmileLeft", 0.8},  {"EyeBlinkRight", 0.6},
                                                 {"BrowOuterUpLeft", 0.4}, {"JawForward", 0.5},
                                                 {"CheekPuff", 0.3},       {"HeadPitch", 0.15}};
  std::vector<std::map<std::string, double>> rows(31, weights);
  const FapSequence s = sfae::readCaptureCsv(scratch("rt.csv", liveLink(rows)));
  sfae::HighLevelLibrary lib;
  sfae::loadVisemes(sfae::dataFile("visemes.json"), lib);
  sfae::loadExpressions(sfae::dataFile("expressions.json"), lib);
  const std::string out = (fs::temp_directory_path() / "sfae-capture-rt-out.csv").string();
  sfae::writeLiveLinkCsv(out, s, lib);
  std::ifstream in(out);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::vector<std::string> names, values;
  for (std::stringstream h(header); std::getline(h, names.emplace_back(), ',');)
    ;
  for (std::stringstream r(row); std::getline(r, values.emplace_back(), ',');)
    ;
  ASSERT_GE(values.size(), 63u);
  EXPECT_EQ(values[0], "00:00:00:00.000");
  EXPECT_EQ(values[1], "61");
  for (size_t c = 2; c < 63; ++c)
  {
    const double want = weights.count(names[c]) ? weights.at(names[c]) : 0.0;
    EXPECT_NEAR(std::stod(values[c]), want, 0.01) << names[c];
  }
}

TEST(CaptureCsv, LiveLinkRateIsReadFromTheTimecodes)
{
  // 30 fps: frames 0..29 then the next second.
  std::ostringstream text;
  text << "Timecode,BlendShapeCount,EyeBlinkLeft\n";
  for (int k = 0; k < 45; ++k)
    text << "00:00:" << (k < 30 ? "01:" : "02:") << (k % 30) << ".000,61," << (k == 44 ? 1 : 0)
         << "\n";
  const FapSequence s = sfae::readCaptureCsv(scratch("rate.csv", text.str()), {30, 0});
  EXPECT_EQ(s.size(), 45u); // 44 frames of 1/30 s after the first
  EXPECT_GT(fapOf(s, 44, "close_t_l_eyelid"), 1000);
}

TEST(CaptureCsv, MalformedFilesNameTheirLineAndColumn)
{
  std::vector<std::map<std::string, double>> rows(3);
  std::string ll = liveLink(rows);
  const size_t second = ll.find('\n', ll.find('\n') + 1) + 1; // start of row 2 (line 3)
  std::string bad = ll;
  bad.replace(bad.find(",0", second + 17), 2, ",x"); // EyeBlinkLeft of line 3
  EXPECT_NE(errorOf(bad).find(":3: column 3 (EyeBlinkLeft): expected a finite number, found 'x'"),
            std::string::npos)
      << errorOf(bad);
  EXPECT_NE(errorOf("Timecode,BlendShapeCount,EyeBlink\n00:00:00:00,61,0\n")
                .find(":1: column 3 (EyeBlink): not an ARKit blendshape"),
            std::string::npos);
  EXPECT_NE(errorOf("Timecode,BlendShapeCount,EyeBlinkLeft\n00:00:00:00,61\n")
                .find(":2: expected 3 comma-separated columns"),
            std::string::npos);
  EXPECT_NE(errorOf("Timecode,BlendShapeCount,EyeBlinkLeft\n00:00:00,61,0\n")
                .find(":2: column 1 (Timecode): expected HH:MM:SS:FF"),
            std::string::npos);
  EXPECT_NE(errorOf("Timecode,BlendShapeCount,EyeBlinkLeft\n00:00:01:00,61,0\n00:00:00:00,61,0\n")
                .find(":3: column 1 (Timecode): the time does not increase"),
            std::string::npos);
  EXPECT_NE(errorOf("timestamp, AU01_r\n0, 1\n1e300, 1\n").find("more than 360000 frames"),
            std::string::npos);
  EXPECT_NE(errorOf("Timecode,BlendShapeCount,EyeBlinkLeft\n").find("a header but no rows"),
            std::string::npos);
  EXPECT_NE(errorOf("").find("empty file"), std::string::npos);
  EXPECT_NE(errorOf("a,b\n1,2\n").find("not a face-capture CSV"), std::string::npos);
  EXPECT_NE(errorOf("timestamp, success, AU12_r\n0, 0, 1\n").find("no row has success 1"),
            std::string::npos);
}

TEST(CaptureCsv, TheShippedFixturesRead)
{
  const fs::path dir = fs::path(SFAE_TEST_DATA) / "capture";
  const FapSequence of = sfae::readCaptureCsv((dir / "openface_smile.csv").string());
  const FapSequence ll = sfae::readCaptureCsv((dir / "livelink_blink.csv").string());
  EXPECT_EQ(of.size(), 26u);
  EXPECT_EQ(ll.size(), 13u);
  EXPECT_TRUE(sfae::isCaptureCsv((dir / "openface_smile.csv").string()));
  EXPECT_TRUE(sfae::isCaptureCsv((dir / "livelink_blink.csv").string()));
  EXPECT_FALSE(sfae::isCaptureCsv((fs::path(SFAE_TEST_DATA) / "header_only.fap").string()));
}

// A FAP stream written as Live Link Face CSV (60 fps rows, each the frame in effect) reads back
// at the stream's rate as the same number of frames, each angle between the previous frame's
// value and its own (the reader interpolates between 60 fps rows, so a step arrives up to one
// row, 1/60 s, late).
TEST(CaptureCsv, AWrittenStreamReadsBackFrameForFrame)
{
  for (const char* name : {"smile.fap", "look_around.fap", "talk.fap"})
  {
    const fs::path fap =
        fs::path(SFAE_TEST_DATA).parent_path().parent_path() / "examples/fap" / name;
    FapSequence seq = sfae::readFapFile(fap.string()).sequence;
    sfae::HighLevelLibrary lib;
    sfae::loadVisemes(sfae::dataFile("visemes.json"), lib);
    sfae::loadExpressions(sfae::dataFile("expressions.json"), lib);
    const std::string out = (fs::temp_directory_path() / "sfae-capture-written.csv").string();
    sfae::writeLiveLinkCsv(out, seq, lib);
    const FapSequence back = sfae::readCaptureCsv(out, {seq.fps, 0});
    ASSERT_EQ(back.size(), seq.size()) << name;
    for (size_t i = 0; i < seq.size(); ++i)
    {
      const sfae::FapVector v = sfae::effectiveFaps(seq.frames[i], lib);
      const sfae::FapVector previous = sfae::effectiveFaps(seq.frames[i > 0 ? i - 1 : 0], lib);
      for (const char* angle :
           {"head_yaw", "head_pitch", "head_roll", "yaw_l_eyeball", "pitch_r_eyeball"})
      {
        const int n = *sfae::fapByName(angle);
        const double lo = std::min(v[n - 1], previous[n - 1]),
                     hi = std::max(v[n - 1], previous[n - 1]);
        EXPECT_GE(fapOf(back, i, angle), lo - 1e-3) << name << " frame " << i << " " << angle;
        EXPECT_LE(fapOf(back, i, angle), hi + 1e-3) << name << " frame " << i << " " << angle;
      }
    }
  }
}
