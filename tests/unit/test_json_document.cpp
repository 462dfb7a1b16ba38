// The one reader of the JSON data files (filters/core/sfaeJsonDocument.h): every value keeps its
// line, every problem is "FILE:LINE: key 'a.b[0].c': ...", duplicate keys are refused, and the
// length units have one definition (sfaeFapu.h) that every reader and the rig use.
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeFaceParams.h"
#include "sfaeFacePipeline.h"
#include "sfaeFapu.h"
#include "sfaeFeaturePointFile.h"
#include "sfaeFxCalibration.h"
#include "sfaeHighLevelFaps.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeJsonDocument.h"
#include "sfaeRigConfig.h"
#include "vtkSFAEFapDeformFilter.h"

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <string>

namespace
{

using sfae::JsonDocument;
using sfae::JsonValue;
using sfae::Length;
using sfae::LengthUnit;

/// The InputError `f` throws (an empty one and a test failure when it throws none).
sfae::InputError errorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const sfae::InputError& e)
  {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return sfae::InputError("", -1, "");
}

int lineIn(const std::string& text, const std::string& needle)
{
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + std::min(at, text.size()), '\n'));
}

TEST(JsonDocument, EveryValueKnowsItsLineAndPath)
{
  const auto doc =
      JsonDocument::parse("{\n  \"a\": {\n    \"b\": [1,\n      {\"c\": \"x\"}]\n  },\n"
                          "  \"2.10\": 5\n}\n",
                          "t.json");
  const JsonValue root = doc->root();
  EXPECT_EQ(root.line(), 1);
  EXPECT_EQ(root["a"].line(), 2);
  EXPECT_EQ(root["a"]["b"].line(), 3);
  EXPECT_EQ(root["a"]["b"][std::size_t(1)]["c"].path(), "a.b[1].c");
  EXPECT_EQ(root["a"]["b"][std::size_t(1)]["c"].line(), 4);
  EXPECT_EQ(root["a"]["b"][std::size_t(1)]["c"].source(), "t.json:4");
  EXPECT_EQ(root["2.10"].path(), "2.10");
  EXPECT_EQ(root["2.10"].line(), 6);
  EXPECT_EQ(root["2.10"].keyFeaturePoint(), 210);
}

TEST(JsonDocument, ErrorsNameFileLineAndKey)
{
  const auto doc = JsonDocument::parse("{\n \"n\": \"x\",\n \"r\": 5,\n \"o\": {\"k\": 1,\n  "
                                       "\"_doc\": \"a comment\",\n  \"z\": 2}\n}",
                                       "t.json");
  const JsonValue root = doc->root();
  auto e = errorOf([&] { root["n"].number(); });
  EXPECT_EQ(std::string(e.what()), "t.json:2: key 'n': expected a number, got \"x\"");
  e = errorOf([&] { root["r"].number(0, 1); });
  EXPECT_EQ(std::string(e.what()), "t.json:3: key 'r': expected a number in [0, 1], got 5");
  e = errorOf([&] { root["r"].integer(6, 9); });
  EXPECT_EQ(std::string(e.what()), "t.json:3: key 'r': expected an integer in [6, 9], got 5");
  // A missing key is reported at its object's line.
  e = errorOf([&] { root["o"]["missing"]; });
  EXPECT_EQ(std::string(e.what()), "t.json:4: key 'o.missing': missing");
  // Comments pass allowOnly and are no members; an unknown key is named where it is.
  e = errorOf([&] { root["o"].allowOnly({"k"}); });
  EXPECT_EQ(std::string(e.what()),
            "t.json:6: key 'o.z': expected one of the known keys here (k); 'z' is unknown");
  EXPECT_EQ(root["o"].members().size(), 2u);
  e = errorOf([&] { root["n"].oneOf({"a", "b"}); });
  EXPECT_EQ(std::string(e.what()), "t.json:2: key 'n': expected one of \"a\", \"b\", got \"x\"");
  e = errorOf([&] { root["n"].featurePoint(); });
  EXPECT_EQ(std::string(e.what()),
            "t.json:2: key 'n': 'x' is not an MPEG-4 feature point (like \"2.1\")");
  e = errorOf([&] { root["n"].fapNumber(); });
  EXPECT_EQ(std::string(e.what()),
            "t.json:2: key 'n': 'x' is not a FAP name (see sfaeMpeg4Tables)");
  e = errorOf([&] { root["r"].vec3(); });
  EXPECT_EQ(std::string(e.what()),
            "t.json:3: key 'r': expected an array of 3 numbers [x, y, z], got 5");
  e = errorOf([&] { doc->lines().fail("o.k", "later"); });
  EXPECT_EQ(std::string(e.what()), "t.json:4: key 'o.k': later");
  e = errorOf([&] { root.allowOnly({"n"}); });
  EXPECT_EQ(e.line(), 4); // "o", the first unknown key by name
}

TEST(JsonDocument, FapsAndFeaturePointsByNameOrNumber)
{
  const auto doc = JsonDocument::parse(
      R"({"a": "open_jaw", "b": 3, "c": 69, "d": "8.3", "e": "2.01", "open_jaw": 1, "x": 1})",
      "t.json");
  const JsonValue root = doc->root();
  EXPECT_EQ(root["a"].fapNumber(), 3);
  EXPECT_EQ(root["b"].fapNumber(), 3);
  EXPECT_EQ(std::string(errorOf([&] { root["c"].fapNumber(); }).what()),
            "t.json:1: key 'c': FAP number 69 not in 1..68");
  EXPECT_EQ(root["d"].featurePoint(), 803);
  EXPECT_EQ(root["e"].featurePoint(), 201);
  EXPECT_EQ(root["open_jaw"].keyFapNumber(), 3);
  EXPECT_EQ(std::string(errorOf([&] { root["x"].keyFapNumber(); }).what()),
            "t.json:1: key 'x': 'x' is not a FAP name (see sfaeMpeg4Tables)");
}

TEST(JsonDocument, DuplicateKeysAreRefusedWithBothLines)
{
  const auto e = errorOf(
      [] { JsonDocument::parse("{\"jaw\": {\"open\": \"open_jaw\",\n\"open\": 3}}", "t.json"); });
  EXPECT_EQ(std::string(e.what()),
            "t.json:2: key 'jaw.open' is given twice in one object (also on line 1): only one of "
            "them could be used; remove or rename one");
  // The data files go through the same check.
  const auto dir = sfae::test::scratchDir("json_document");
  const std::string path = (dir / "rigid.json").string();
  std::ofstream(path) << "{\"jaw\": {},\n \"jaw\": {}}";
  EXPECT_EQ(errorOf([&] { sfae::loadRigConfig(path); }).line(), 2);
}

TEST(LengthUnits, OneDefinitionConvertsEveryUnit)
{
  const sfae::Fapu f{1.5, 6.0, 4.5, 2.5, 5.0};
  EXPECT_EQ((Length{2, LengthUnit::Cm}).cm(f), 2);
  EXPECT_EQ((Length{2, LengthUnit::IRISD0}).cm(f), 3);
  EXPECT_EQ((Length{2, LengthUnit::ES0}).cm(f), 12);
  EXPECT_EQ((Length{2, LengthUnit::ENS0}).cm(f), 9);
  EXPECT_EQ((Length{2, LengthUnit::MNS0}).cm(f), 5);
  EXPECT_EQ((Length{2, LengthUnit::MW0}).cm(f), 10);
  for (LengthUnit u : sfae::kLengthUnits)
    EXPECT_EQ(sfae::lengthUnitByName(sfae::lengthUnitName(u)), u);
  EXPECT_FALSE(sfae::lengthUnitByName("mm"));
  EXPECT_FALSE(sfae::lengthUnitByName("MW")); // a FAPU, not a distance
  // The five distances, in the Fapu's order, are what a feature-point file's "fapu" holds.
  sfae::Fapu g;
  for (LengthUnit u : sfae::kNeutralDistances)
    g.setDistance(u, f.unitLength(u));
  EXPECT_EQ(sfae::describeFapu(g), sfae::describeFapu(f));
  EXPECT_EQ(f.unitLength(LengthUnit::Cm), 1);
}

TEST(LengthUnits, LengthsAreReadInBothForms)
{
  const auto doc = JsonDocument::parse(
      R"({"a": 0.5, "b": {"value": 0.25, "unit": "MW0"}, "c": {"value": 1, "unit": "mm"},
          "d": {"value": -2, "unit": "ENS0"}, "e": -1})",
      "t.json");
  const JsonValue root = doc->root();
  EXPECT_EQ(root["a"].length().unit, LengthUnit::Cm);
  EXPECT_EQ(root["a"].length().value, 0.5);
  EXPECT_EQ(root["b"].length().unit, LengthUnit::MW0);
  EXPECT_EQ(root["b"].length().cm(sfae::Fapu{1, 1, 1, 1, 4}), 1.0);
  EXPECT_EQ(std::string(errorOf([&] { root["c"].length(); }).what()),
            "t.json:1: key 'c.unit': expected one of \"cm\", \"IRISD0\", \"ES0\", \"ENS0\", "
            "\"MNS0\", \"MW0\", got \"mm\"");
  EXPECT_EQ(root["d"].length(-10, 10).value, -2);
  EXPECT_NE(std::string(errorOf([&] { root["e"].length(); }).what()).find("a positive number"),
            std::string::npos);
}

// The rig, the influence areas and the effect calibration name their units alike: the shipped
// rigid.json's lips are in MNS0, its hinge offset too, the influence radii in MW0/ES0.
TEST(LengthUnits, TheRigReadersUseTheOneDefinition)
{
  const sfae::RigConfig rig = sfae::loadRigConfig(sfae::dataFile("rigid.json"));
  EXPECT_EQ(rig.lips.unit, LengthUnit::MNS0);
  EXPECT_EQ(rig.jaw.hingeOffsetUnit, LengthUnit::MNS0);
  EXPECT_EQ(rig.eyeLengthUnit, LengthUnit::IRISD0);
  const sfae::InfluenceConfig inf =
      sfae::loadInfluenceConfig(sfae::dataFile("influence.json"), rig.rigidFaps);
  EXPECT_EQ(inf.faps.at(*sfae::fapByName("lower_t_midlip")).radiiUnit, LengthUnit::MW0);
  const auto dir = sfae::test::scratchDir("json_document");
  const std::string path = (dir / "rigid_unit.json").string();
  std::string text = sfae::test::slurpFile(sfae::dataFile("rigid.json"));
  text.replace(text.find("\"unit\": \"IRISD0\""), 16, "\"unit\": \"IRISD\"");
  std::ofstream(path) << text;
  const auto e = errorOf([&] { sfae::loadRigConfig(path); });
  EXPECT_EQ(e.line(), lineIn(text, "\"unit\": \"IRISD\""));
  EXPECT_EQ(e.message(), "key 'eyes.unit': expected one of \"cm\", \"IRISD0\", \"ES0\", \"ENS0\", "
                         "\"MNS0\", \"MW0\", got \"IRISD\"");
}

/// One data file kind: its shipped file, how it is loaded, and an edit that makes it wrong.
struct Kind
{
  const char* name;
  std::string file; ///< the shipped file the edit starts from
  std::function<void(const std::string&)> load;
  const char* from;
  const char* to;
  const char* key; ///< the key the message must name
};

std::vector<Kind> kinds()
{
  const auto rigid = [] { return sfae::loadRigConfig(sfae::dataFile("rigid.json")).rigidFaps; };
  return {
      {"face", sfae::dataFile("face.json"), [](const std::string& p) { sfae::face::loadParams(p); },
       "\"lid_crease\": 0.12", "\"lid_crease\": \"deep\"", "eyes.lid_crease"},
      {"influence", sfae::dataFile("influence.json"),
       [rigid](const std::string& p) { sfae::loadInfluenceConfig(p, rigid()); }, "\"chin\": 0.2}}",
       "\"chin\": 2.5}}", "faps.raise_b_midlip.areas.chin"},
      {"rigid", sfae::dataFile("rigid.json"), [](const std::string& p) { sfae::loadRigConfig(p); },
       "\"axis_fp\": \"6.2\"", "\"axis_fp\": \"6.9\"", "tongue.axis_fp"},
      {"visemes", sfae::dataFile("visemes.json"),
       [](const std::string& p)
       {
         sfae::HighLevelLibrary l;
         sfae::loadVisemes(p, l);
       },
       "\"lower_t_midlip_o\": 90", "\"lower_t_midlip_oo\": 90", "visemes.PP.lower_t_midlip_oo"},
      {"expressions", sfae::dataFile("expressions.json"),
       [](const std::string& p)
       {
         sfae::HighLevelLibrary l;
         sfae::loadExpressions(p, l);
       },
       "\"stretch_l_cornerlip\": 220", "\"stretch_l_cornerlip\": 1e6",
       "expressions.joy.stretch_l_cornerlip"},
      {"furrows", sfae::dataFile("furrows.json"),
       [](const std::string& p) { sfae::fx::loadFurrowCalibration(p); }, "\"K1\": 0.9",
       "\"K1\": -0.9", "furrows[0].K1"},
      {"wrinkles", sfae::dataFile("wrinkles.json"),
       [](const std::string& p) { sfae::fx::loadWrinkleCalibration(p); },
       "{ \"value\": 0.15, \"unit\": \"ENS0\" }", "{ \"value\": 0.15, \"unit\": \"ENS\" }",
       "patches[0].period.unit"},
      {"auxiliary", sfae::dataFile("auxiliary.json"),
       [](const std::string& p) { sfae::fx::loadAuxiliaryCalibration(p); }, "\"side\": \"left\"",
       "\"side\": \"lfet\"", "deformations[0].region.side"},
      {"lattice", sfae::dataFile("lattice.json"),
       [](const std::string& p)
       {
         try
         {
           sfae::FacePipeline::onLattice(p);
         }
         catch (const std::runtime_error& e)
         {
           // The lattice source reports through VTK; its message is the reader's.
           const std::string what = e.what();
           const auto at = what.find(p + ":");
           ASSERT_NE(at, std::string::npos) << what;
           const std::string rest = what.substr(at + p.size() + 1);
           throw sfae::InputError(p, std::stoi(rest), rest.substr(rest.find(": ") + 2));
         }
       },
       "{ \"fp\": \"2.3\", \"at\": [0.0, 0.0] }", "{ \"fp\": \"2.3\", \"at\": [0.0, 9.0] }",
       "feature_points[2].at[1]"},
      {"lattice influence", sfae::dataFile("lattice/influence.json"),
       [rigid](const std::string& p) { sfae::loadInfluenceConfig(p, rigid()); }, "\"max_steps\": 6",
       "\"max_steps\": 6.5", "flow.max_steps"},
      {"lattice rigid", sfae::dataFile("lattice/rigid.json"),
       [](const std::string& p) { sfae::loadRigConfig(p); }, "\"max_triangles\": 0",
       "\"max_triangle\": 0", "relaxation.max_triangle"},
      {"feature points", "", [](const std::string& p) { sfae::readFeaturePointFile(p); },
       "\"8.3\": 6213", "\"8.3\": -1", "feature_points.8.3"},
  };
}

// Every kind of data file: a bad value is reported at its line with its key path.
TEST(JsonDocument, EveryDataFileKindReportsTheLineOfABadValue)
{
  const auto dir = sfae::test::scratchDir("json_document_kinds");
  for (Kind k : kinds())
  {
    if (k.file.empty())
      k.file = std::string(SFAE_TEST_DATA) + "/../../examples/models/ict-head.fp.json";
    std::string text = sfae::test::slurpFile(k.file);
    const auto at = text.find(k.from);
    ASSERT_NE(at, std::string::npos) << k.name << ": " << k.from;
    text.replace(at, std::string(k.from).size(), k.to);
    std::string name = k.name;
    std::replace(name.begin(), name.end(), ' ', '_');
    const std::string path = (dir / (name + ".json")).string();
    std::ofstream(path, std::ios::binary) << text;
    const sfae::InputError e = errorOf([&] { k.load(path); });
    EXPECT_EQ(e.file(), path) << k.name;
    EXPECT_EQ(e.line(), lineIn(text, k.to)) << k.name << ": " << e.what();
    EXPECT_EQ(e.message().rfind("key '" + std::string(k.key) + "': ", 0), 0u)
        << k.name << ": " << e.what();
  }
}

// A problem found only when the configuration meets a model still has the key's line.
TEST(JsonDocument, ModelTimeErrorsKeepTheLine)
{
  const auto dir = sfae::test::scratchDir("json_document");
  const std::string path = (dir / "influence.json").string();
  std::string text = sfae::test::slurpFile(sfae::dataFile("influence.json"));
  const std::string from = "\"chin\": 0.2}}";
  text.replace(text.find(from), from.size(), "\"chn\": 0.2}}");
  std::ofstream(path) << text;
  sfae::FacePipeline pipeline;
  pipeline.deformFilter()->SetCalibrationFile(path.c_str());
  pipeline.setFap(3, 10);
  try
  {
    pipeline.update();
    FAIL() << "an area the model lacks was accepted";
  }
  catch (const std::runtime_error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":" + std::to_string(lineIn(text, "\"chn\"")) +
                        ": key 'faps.raise_b_midlip.areas.chn': the model has no specific area "
                        "'chn'"),
              std::string::npos)
        << what;
  }
}

} // namespace
