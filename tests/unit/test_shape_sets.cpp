// The face-control standards (sfaeShapeSet.h): the shipped mappings load with the names and
// order their standards give, left and right shapes mirror each other, weights survive the trip
// to FAP values and back, every shape's apex folds nothing on the built-in face and the ICT
// head, and a malformed mapping is refused with its file and line.
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeFoldCheck.h"
#include "sfaeHighLevelFaps.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeShapeSet.h"
#include "test_heads.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using sfae::ShapeSet;
using sfae::ShapeStandard;

const ShapeSet& arkit()
{
  static const ShapeSet s = sfae::loadShapeSet(ShapeStandard::Arkit);
  return s;
}

// Live Link Face's CSV columns after Timecode and BlendShapeCount (Epic's EARFaceBlendShape
// 0..51), lower-camel-cased as Apple spells them: written from the published layout.
const std::vector<std::string> kLiveLinkOrder = {
    "eyeBlinkLeft",      "eyeLookDownLeft",    "eyeLookInLeft",
    "eyeLookOutLeft",    "eyeLookUpLeft",      "eyeSquintLeft",
    "eyeWideLeft",       "eyeBlinkRight",      "eyeLookDownRight",
    "eyeLookInRight",    "eyeLookOutRight",    "eyeLookUpRight",
    "eyeSquintRight",    "eyeWideRight",       "jawForward",
    "jawLeft",           "jawRight",           "jawOpen",
    "mouthClose",        "mouthFunnel",        "mouthPucker",
    "mouthLeft",         "mouthRight",         "mouthSmileLeft",
    "mouthSmileRight",   "mouthFrownLeft",     "mouthFrownRight",
    "mouthDimpleLeft",   "mouthDimpleRight",   "mouthStretchLeft",
    "mouthStretchRight", "mouthRollLower",     "mouthRollUpper",
    "mouthShrugLower",   "mouthShrugUpper",    "mouthPressLeft",
    "mouthPressRight",   "mouthLowerDownLeft", "mouthLowerDownRight",
    "mouthUpperUpLeft",  "mouthUpperUpRight",  "browDownLeft",
    "browDownRight",     "browInnerUp",        "browOuterUpLeft",
    "browOuterUpRight",  "cheekPuff",          "cheekSquintLeft",
    "cheekSquintRight",  "noseSneerLeft",      "noseSneerRight",
    "tongueOut"};

// The mirror of a FAP vector in the face's midplane.
sfae::FapVector mirrored(const sfae::FapVector& v)
{
  sfae::FapVector out{};
  for (int f = 1; f <= sfae::kNumFaps; ++f)
    if (v[f - 1] != 0) out[sfae::mirrorFap(f) - 1] = sfae::mirrorFapValue(f, v[f - 1]);
  return out;
}

// The name of a shape's mirror twin: Left <-> Right, or the name itself.
std::string twinName(const std::string& name)
{
  for (const auto& [a, b] :
       {std::pair<std::string, std::string>{"Left", "Right"}, {"Right", "Left"}})
    if (const auto at = name.find(a); at != std::string::npos)
      return name.substr(0, at) + b + name.substr(at + a.size());
  return name;
}

// Whether shape `s` at weight 0.7 is a mix of the others of its set, each weighted 0..1 as
// weights are: then no fit can tell it from that mix. Measured by fitting the others alone.
bool isMixOfOthers(const ShapeSet& set, size_t s)
{
  ShapeSet others = set;
  others.shapes.erase(others.shapes.begin() + s);
  for (sfae::Shape& o : others.shapes)
    o.on = -1;
  sfae::FapVector v{};
  for (int f = 0; f < sfae::kNumFaps; ++f)
    v[f] = 0.7 * set.shapes[s].faps[f];
  const sfae::FapVector mix = others.faps(sfae::fitShapeWeights(others, v));
  for (int f = 0; f < sfae::kNumFaps; ++f)
  {
    const double range = std::max(std::abs(sfae::fap(f + 1).minValue), sfae::fap(f + 1).maxValue);
    if (range > 0 && std::abs(mix[f] - v[f]) / range > 1e-6) return false;
  }
  return true;
}

std::string errorOf(const std::string& text)
{
  const fs::path p = fs::temp_directory_path() / "sfae-shape-set-bad.json";
  std::ofstream(p) << text;
  try
  {
    sfae::loadShapeFile(p.string(), ShapeStandard::Arkit);
  }
  catch (const sfae::InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ShapeSets, ArkitHasApplesFiftyTwoNamesInLiveLinkOrder)
{
  ASSERT_EQ(arkit().shapes.size(), kLiveLinkOrder.size());
  for (size_t i = 0; i < kLiveLinkOrder.size(); ++i)
  {
    EXPECT_EQ(arkit().shapes[i].name, kLiveLinkOrder[i]);
    EXPECT_TRUE(std::any_of(arkit().shapes[i].faps.begin(), arkit().shapes[i].faps.end(),
                            [](double v) { return v != 0; }))
        << kLiveLinkOrder[i] << " moves nothing";
  }
  const int close = *arkit().find("mouthClose");
  EXPECT_EQ(arkit().shapes[close].on, *arkit().find("jawOpen"));
}

TEST(ShapeSets, FacsHasTheActionUnitsTheToolsWrite)
{
  const ShapeSet facs = sfae::loadShapeSet(ShapeStandard::Facs);
  for (int au : {1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 16, 17, 20, 23, 24, 25, 26, 27, 28, 43, 45})
    EXPECT_TRUE(facs.find("AU" + std::to_string(au))) << "AU" << au;
}

TEST(ShapeSets, OculusVisemesAreTheMpeg4Visemes)
{
  const ShapeSet v = sfae::loadShapeSet(ShapeStandard::Visemes);
  ASSERT_EQ(v.shapes.size(), 15u);
  sfae::HighLevelLibrary lib;
  sfae::loadVisemes(sfae::dataFile("visemes.json"), lib);
  const std::vector<std::pair<std::string, int>> expected = {
      {"viseme_sil", 0}, {"viseme_PP", 1}, {"viseme_FF", 2}, {"viseme_TH", 3}, {"viseme_DD", 4},
      {"viseme_kk", 5},  {"viseme_CH", 6}, {"viseme_SS", 7}, {"viseme_nn", 8}, {"viseme_RR", 9},
      {"viseme_aa", 10}, {"viseme_E", 11}, {"viseme_I", 12}, {"viseme_O", 13}, {"viseme_U", 14}};
  for (size_t i = 0; i < expected.size(); ++i)
  {
    EXPECT_EQ(v.shapes[i].name, expected[i].first);
    EXPECT_EQ(v.shapes[i].faps, lib.visemes[expected[i].second]) << expected[i].first;
  }
}

TEST(ShapeSets, LeftAndRightShapesMirrorEachOther)
{
  int pairs = 0;
  for (ShapeStandard standard : {ShapeStandard::Arkit, ShapeStandard::Facs, ShapeStandard::Visemes})
  {
    const ShapeSet set = sfae::loadShapeSet(standard);
    for (const sfae::Shape& s : set.shapes)
    {
      const std::string twin = twinName(s.name);
      const auto t = set.find(twin);
      ASSERT_TRUE(t) << s.name << " has no twin " << twin;
      const sfae::FapVector m = mirrored(s.faps);
      for (int f = 1; f <= sfae::kNumFaps; ++f)
        EXPECT_EQ(set.shapes[*t].faps[f - 1], m[f - 1])
            << s.name << " / " << twin << ": " << sfae::fap(f).name;
      pairs += twin != s.name;
    }
  }
  EXPECT_EQ(pairs, 2 * 20); // ARKit's 20 left/right pairs; FACS and the visemes are symmetric
}

TEST(ShapeSets, MirrorValuesFollowTheStandardsDirections)
{
  const auto n = [](const char* name) { return *sfae::fapByName(name); };
  EXPECT_EQ(sfae::mirrorFapValue(n("stretch_l_cornerlip"), 100), 100);
  EXPECT_EQ(sfae::mirrorFapValue(n("squeeze_l_eyebrow"), 40), 40);
  EXPECT_EQ(sfae::mirrorFapValue(n("yaw_l_eyeball"), 100), -100);
  EXPECT_EQ(sfae::mirrorFapValue(n("pitch_l_eyeball"), 100), 100);
  EXPECT_EQ(sfae::mirrorFapValue(n("shift_jaw"), 100), -100);
  EXPECT_EQ(sfae::mirrorFapValue(n("head_yaw"), 100), -100);
  EXPECT_EQ(sfae::mirrorFapValue(n("head_pitch"), 100), 100);
  EXPECT_EQ(sfae::mirrorFapValue(n("head_roll"), 100), -100);
  EXPECT_EQ(sfae::mirrorFapValue(n("open_jaw"), 100), 100);
}

// Weights -> FAP values -> weights. Any single shape comes back as the same face (the FAP
// vectors agree); a shape that maps one to one (no mix of the other shapes of its standard
// with weights 0..1 makes its face) comes back with its own weight, and so does a blend of shapes
// that share no FAP. A shape that is a mix of others (AU 45 is AU 43; sil is the neutral face) may
// come back as another mix of the same face.
TEST(ShapeSets, WeightsSurviveTheTripToFapValuesAndBack)
{
  for (ShapeStandard standard : {ShapeStandard::Arkit, ShapeStandard::Facs, ShapeStandard::Visemes})
  {
    const ShapeSet set = sfae::loadShapeSet(standard);
    int oneToOne = 0;
    double worst = 0;
    std::vector<std::string> mixes;
    for (size_t s = 0; s < set.shapes.size(); ++s)
    {
      std::vector<double> w(set.shapes.size(), 0.0);
      w[s] = 0.7;
      const std::vector<double> back = sfae::fitShapeWeights(set, set.faps(w));
      const sfae::FapVector a = set.faps(w), b = set.faps(back);
      for (int f = 1; f <= sfae::kNumFaps; ++f)
      {
        const double range = std::max(std::abs(sfae::fap(f).minValue), sfae::fap(f).maxValue);
        if (!(range > 0)) continue; // FAPs 1 and 2
        EXPECT_NEAR(a[f - 1] / range, b[f - 1] / range, 1e-6)
            << set.shapes[s].name << ": " << sfae::fap(f).name;
      }
      if (isMixOfOthers(set, s))
      {
        mixes.push_back(set.shapes[s].name);
        continue;
      }
      ++oneToOne;
      worst = std::max(worst, std::abs(back[s] - 0.7));
      // A few shapes lie close to a mix of others (cheekSquintLeft: 0.002 off); the stated
      // tolerance of the round trip is 0.01 of a weight.
      EXPECT_NEAR(back[s], 0.7, 0.01) << set.shapes[s].name;
    }
    std::cout << sfae::shapeStandardName(standard) << ": " << oneToOne << " of "
              << set.shapes.size() << " shapes map one to one, worst weight error " << worst
              << "; mixes of others:";
    for (const std::string& m : mixes)
      std::cout << " " << m;
    std::cout << "\n";
  }
  const ShapeSet& set = arkit();
  std::vector<double> w(set.shapes.size(), 0.0);
  w[*set.find("mouthSmileLeft")] = 0.8;
  w[*set.find("eyeBlinkRight")] = 0.5;
  w[*set.find("browOuterUpLeft")] = 0.3;
  w[*set.find("jawForward")] = 1.0;
  const std::vector<double> back = sfae::fitShapeWeights(set, set.faps(w));
  for (size_t s = 0; s < w.size(); ++s)
    EXPECT_NEAR(back[s], w[s], 1e-6) << set.shapes[s].name;
}

TEST(ShapeSets, AMalformedMappingNamesItsFileLineAndKey)
{
  EXPECT_NE(errorOf("{\"shapes\": [\n {\"name\": \"a\", \"faps\": {\"open_jw\": 1}}]}")
                .find(":2: key 'shapes[0].faps.open_jw'"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"shapes\": [\n {\"name\": \"a\", \"faps\": {}},\n {\"name\": \"a\", "
                    "\"faps\": {}}]}")
                .find(":3: key 'shapes[1].name': 'a' is given twice"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"shapes\": [\n {\"name\": \"a\", \"faps\": {}, \"on\": \"b\"}]}")
                .find(":2: key 'shapes[0].on'"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"shapes\": [\n {\"name\": \"a\", \"fap\": {}}]}").find("fap"),
            std::string::npos);
  EXPECT_NE(errorOf("{\"shapes\": []}").find("a list of shapes"), std::string::npos);
}

// Each shape at its apex, and each corrective on its base, on every head: no folded skin, lips
// not crossed or in the teeth, lids outside the eyeballs.
TEST(ShapeSets, EveryShapeFoldsNothingOnEveryHead)
{
  for (sfae::test::Head& h : sfae::test::heads())
    for (ShapeStandard standard :
         {ShapeStandard::Arkit, ShapeStandard::Facs, ShapeStandard::Visemes})
    {
      const ShapeSet set = sfae::loadShapeSet(standard);
      int folded = 0;
      for (const sfae::Shape& s : set.shapes)
      {
        sfae::FapVector v = s.faps;
        if (s.on >= 0)
          for (int f = 0; f < sfae::kNumFaps; ++f)
            v[f] += set.shapes[s.on].faps[f];
        h.pipeline->reset();
        for (int f = 1; f <= sfae::kNumFaps; ++f)
          if (v[f - 1] != 0) h.pipeline->setFap(f, v[f - 1]);
        const sfae::FoldReport r = sfae::checkFolds(h.neutral, h.pipeline->update());
        EXPECT_EQ(r.total(), 0) << h.name << ", " << s.name << ": " << r.summary();
        folded += r.total() > 0;
      }
      std::cout << h.name << ", " << sfae::shapeStandardName(standard) << ": " << folded << " of "
                << set.shapes.size() << " shapes fold\n";
    }
  for (sfae::test::Head& h : sfae::test::heads())
    h.pipeline->reset();
}

// examples/docs/face-standards.md lists every shape of every standard with the FAP values it
// sets, as the data files have them (SFAE_PRINT_SHAPE_TABLE=1 prints the rows after a change).
TEST(ShapeSets, TheDocsTableListsEveryShapeWithItsFaps)
{
  const fs::path doc =
      fs::path(SFAE_TEST_DATA).parent_path().parent_path() / "examples/docs/face-standards.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  std::map<std::string, std::string> rows;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| `", 0) == 0)
    {
      const size_t end = line.find("` |");
      if (end != std::string::npos) rows[line.substr(3, end - 3)] = line;
    }
  const bool print = std::getenv("SFAE_PRINT_SHAPE_TABLE") != nullptr;
  for (ShapeStandard standard : {ShapeStandard::Arkit, ShapeStandard::Facs, ShapeStandard::Visemes})
  {
    const ShapeSet set = sfae::loadShapeSet(standard);
    for (const sfae::Shape& s : set.shapes)
    {
      std::string faps;
      for (int f = 1; f <= sfae::kNumFaps; ++f)
        if (s.faps[f - 1] != 0)
        {
          std::ostringstream v;
          v << s.faps[f - 1];
          faps += (faps.empty() ? "" : ", ") + std::string(sfae::fap(f).name) + " " + v.str();
        }
      if (faps.empty()) faps = "(the neutral face)";
      if (s.on >= 0) faps += "; measured on " + set.shapes[s.on].name;
      const std::string want = "| `" + s.name + "` | " + faps + " |";
      if (print) std::cout << want << "\n";
      EXPECT_EQ(rows[s.name], want) << doc.string() << " should have the row\n" << want;
    }
  }
}
