// The sections of loadParams (sfaeFaceParamSteps.h) one by one, on data/face.json and on
// variations of it: each section reads its keys and refuses the values it promises to refuse.
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeFaceParamSteps.h"
#include "sfaeMpeg4Tables.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <string>

namespace pr = sfae::face::params;
using nlohmann::json;
using sfae::face::Params;

namespace
{
const json& faceJson()
{
  static const json j = json::parse(std::ifstream(sfae::dataFile("face.json")));
  return j;
}

// Params with the sections of `root` read in loadParams' order, up to and including `last`.
Params readUpTo(const json& root, void (*last)(const pr::Reader&, Params&))
{
  const auto document = sfae::JsonDocument::parse(root.dump(2), "face.json");
  const pr::Reader r(document->root());
  Params p;
  for (const pr::Section step : pr::kSections)
  {
    step(r, p);
    if (step == last) break;
  }
  return p;
}

// face.json with one value changed, read up to `last`: the error's message ("" when none).
std::string errorWith(const std::function<void(json&)>& change,
                      void (*last)(const pr::Reader&, Params&))
{
  json j = faceJson();
  change(j);
  try
  {
    readUpTo(j, last);
  }
  catch (const sfae::InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(FaceParamSteps, ReaderFollowsDottedPathsAndNamesTheKey)
{
  const auto document = sfae::JsonDocument::parse(
      "{\"a\": {\"2.10\": [1, 2], \"b\": {\"c\": 3}},\n \"n\": \"x\", \"typo\": 1}", "f.json");
  const pr::Reader r(document->root());
  EXPECT_EQ(r.num("a.2.10.1"), 2); // a key with a dot in it
  EXPECT_EQ(r.num("a.b.c"), 3);
  EXPECT_EQ(r.numOr("a", "missing", 7.0), 7.0);
  try
  {
    r.num("n");
    FAIL() << "no error";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("f.json:2: key 'n': expected a number"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(r.positive("a.missing"), sfae::InputError);
  EXPECT_THROW(r.fixed<3>("a.2.10"), sfae::InputError);
  // "typo" was never asked for: a misspelt key is refused, not silently unused.
  try
  {
    r.rejectUnknownKeys();
    FAIL() << "no error";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("typo"), std::string::npos) << e.what();
  }
}

TEST(FaceParamSteps, MeshSpacingStaysInItsRange)
{
  const Params p = readUpTo(faceJson(), pr::readMesh);
  EXPECT_GE(p.colFace, 0.1);
  EXPECT_LE(p.colBack, 10);
  EXPECT_NE(errorWith([](json& j) { j["mesh"]["column_spacing"]["face"] = 0.001; }, pr::readMesh)
                .find("mesh.column_spacing.face"),
            std::string::npos);
}

TEST(FaceParamSteps, HeadKeepsItsHeightsInOrder)
{
  const Params p = readUpTo(faceJson(), pr::readHead);
  EXPECT_LT(p.neckBottomY, p.skullStartY);
  EXPECT_LT(p.hairlineY, p.crownY);
  EXPECT_NE(errorWith([](json& j) { j["head"]["hairline_y"] = 1000; }, pr::readHead)
                .find("head.hairline_y"),
            std::string::npos);
  EXPECT_NE(errorWith([](json& j) { j["head"]["dome_exponent"] = 100; }, pr::readHead)
                .find("head.dome_exponent"),
            std::string::npos);
}

TEST(FaceParamSteps, EyesRefuseLidsThatCrossAndPupilsWiderThanTheIris)
{
  const Params p = readUpTo(faceJson(), pr::readEyes);
  EXPECT_LT(p.irisRadius, p.eyeballRadius);
  EXPECT_EQ(p.upperLidCover, faceJson()["eyes"]["upper_lid_cover"].get<double>());
  EXPECT_NE(errorWith([](json& j) { j["eyes"]["upper_lid_cover"] = 0.6; }, pr::readEyes)
                .find("eyes.upper_lid_cover"),
            std::string::npos);
  EXPECT_NE(errorWith([](json& j) { j["eyes"]["pupil_to_iris"] = 1.0; }, pr::readEyes)
                .find("eyes.pupil_to_iris"),
            std::string::npos);
  // Files written before the lid cover read as lids tangent to the iris.
  json j = faceJson();
  j["eyes"].erase("lower_lid_cover");
  EXPECT_EQ(readUpTo(j, pr::readEyes).lowerLidCover, 0.0);
}

TEST(FaceParamSteps, MouthsVermilionRingIsOneOfItsRings)
{
  const Params p = readUpTo(faceJson(), pr::readMouth);
  EXPECT_GE(p.vermilionRing, 1);
  EXPECT_LT(p.vermilionRing, static_cast<int>(p.mouthRings.size()));
  EXPECT_NE(errorWith([](json& j) { j["mouth"]["vermilion_ring"] = 99; }, pr::readMouth)
                .find("mouth.vermilion_ring"),
            std::string::npos);
  EXPECT_NE(errorWith(
                [](json& j) {
                  j["mouth"]["ring_heights"] = {1, 0.5, 2, 3};
                },
                pr::readMouth)
                .find("ascending"),
            std::string::npos);
}

TEST(FaceParamSteps, NasolabialRingLiesBeyondTheVermilion)
{
  const Params p = readUpTo(faceJson(), pr::readNasolabial);
  EXPECT_GT(p.nasolabialRing, p.vermilionRing);
  EXPECT_NE(errorWith([](json& j) { j["nasolabial"]["ring"] = j["mouth"]["vermilion_ring"]; },
                      pr::readNasolabial)
                .find("nasolabial.ring"),
            std::string::npos);
}

TEST(FaceParamSteps, NoseCurvesArePositive)
{
  const Params p = readUpTo(faceJson(), pr::readNose);
  EXPECT_GE(p.noseHalfWidth.x.size(), 2u);
  EXPECT_NE(errorWith([](json& j) { j["nose"]["half_width_by_y"][0][1] = 0; }, pr::readNose)
                .find("nose.half_width_by_y"),
            std::string::npos);
}

TEST(FaceParamSteps, EarsAreReadWithTheirRelief)
{
  const Params p = readUpTo(faceJson(), pr::readEars);
  EXPECT_GT(p.earS, 0);
  EXPECT_GT(p.earProtrusion, 0);
  EXPECT_GE(p.earRings.size(), 3u);
  EXPECT_NE(errorWith([](json& j) { j["ears"].erase("tragus"); }, pr::readEars).find("ears.tragus"),
            std::string::npos);
}

TEST(FaceParamSteps, BumpsOffTheMidlineAreMirrored)
{
  const Params p = readUpTo(faceJson(), pr::readBumps);
  const json& list = faceJson()["bumps"]["list"];
  ASSERT_EQ(p.bumps.size(), list.size());
  for (size_t i = 0; i < list.size(); ++i)
  {
    EXPECT_EQ(p.bumps[i].name, list[i]["name"].get<std::string>());
    EXPECT_EQ(p.bumps[i].mirror, list[i]["centre"][0].get<double>() != 0);
    EXPECT_EQ(p.bumps[i].angle, list[i].contains("angle") ? list[i]["angle"].get<double>() : 0.0);
  }
  EXPECT_NE(errorWith([](json& j) { j["bumps"]["list"][0]["name"] = 3; }, pr::readBumps)
                .find("bumps.list[0].name"),
            std::string::npos);
}

TEST(FaceParamSteps, InnerPartsHavePositiveSizes)
{
  const Params p = readUpTo(faceJson(), pr::readInnerParts);
  EXPECT_GT(p.teethHeight, 0);
  EXPECT_GT(p.tongueLength, 0);
  EXPECT_GT(p.cavityDepth, 0);
  EXPECT_NE(errorWith([](json& j) { j["cavity"]["depth"] = -1; }, pr::readInnerParts)
                .find("cavity.depth"),
            std::string::npos);
}

TEST(FaceParamSteps, AreasPlaceTheBrowBetweenItsEnds)
{
  const Params p = readUpTo(faceJson(), pr::readAreas);
  EXPECT_LT(p.browInnerS, p.browOuterS);
  EXPECT_GT(p.foreheadHalfWidth, 0);
}

TEST(FaceParamSteps, FeaturePointTargetsStayOnTheHead)
{
  const Params p = readUpTo(faceJson(), pr::readFeaturePoints);
  EXPECT_EQ(p.targets.size(), faceJson()["feature_points"]["targets"].size());
  bool azimuth = false;
  for (const auto& t : p.targets)
  {
    EXPECT_GE(t.y, p.neckBottomY);
    EXPECT_LE(t.y, p.crownY);
    azimuth |= t.azimuth;
  }
  EXPECT_TRUE(azimuth);
  EXPECT_GT(p.hairOverCrown, 0);
  EXPECT_NE(errorWith(
                [](json& j) {
                  j["feature_points"]["targets"]["2.1"] = {0, 1e6};
                },
                pr::readFeaturePoints)
                .find("feature_points.targets.2.1"),
            std::string::npos);
  EXPECT_NE(errorWith(
                [](json& j) {
                  j["feature_points"]["targets"]["99.1"] = {0, 0};
                },
                pr::readFeaturePoints)
                .find("not an MPEG-4 feature point"),
            std::string::npos);
}

TEST(FaceParamSteps, PaletteColoursAreBytes)
{
  const Params p = readUpTo(faceJson(), pr::readPalette);
  for (const auto& c : {p.skin, p.lips, p.sclera, p.scalp})
    for (double v : {c.r, c.g, c.b})
    {
      EXPECT_GE(v, 0);
      EXPECT_LE(v, 255);
    }
  EXPECT_LT(p.browPeakAt, 1);
  EXPECT_NE(errorWith(
                [](json& j) {
                  j["palette"]["skin"] = {300, 0, 0};
                },
                pr::readPalette)
                .find("palette.skin"),
            std::string::npos);
  EXPECT_NE(
      errorWith([](json& j) { j["palette"]["brow_stroke"]["peak_at"] = 1.5; }, pr::readPalette)
          .find("palette.brow_stroke.peak_at"),
      std::string::npos);
}

TEST(FaceParamSteps, HairVolumeAndTheWholeFile)
{
  const Params p = readUpTo(faceJson(), pr::readHairVolume);
  EXPECT_GT(p.hairEarClearance, 0);
  EXPECT_GT(p.partWidth, 0);
  // The sections in order are loadParams.
  const Params q = sfae::face::loadParams(sfae::dataFile("face.json"));
  EXPECT_EQ(q.partWidth, p.partWidth);
  EXPECT_EQ(q.targets.size(), p.targets.size());
  EXPECT_EQ(q.mouthRings, p.mouthRings);
  EXPECT_EQ(q.bumps.size(), p.bumps.size());
}
