// Inputs the fuzzers of tests/fuzz found to crash (or to break a promise the fuzz target checks),
// each kept as a test of the behaviour that was fixed. The crashing inputs themselves are also in
// the seed corpora (tests/fuzz/corpus/<target>/regression_*), so every fuzz run replays them.
#include "sfaeDataPath.h"
#include "sfaeFaceBuilder.h"
#include "sfaeFaceParams.h"
#include "sfaeFapFile.h"
#include "sfaeFxCalibration.h"
#include "sfaeHighLevelFaps.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeMeshIO.h"
#include "sfaeObjReader.h"
#include "sfaeRigConfig.h"

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

namespace
{

sfae::FapReadResult readText(const std::string& text)
{
  std::istringstream in(text);
  return sfae::readFap(in, "fuzz.fap");
}

/// `name` from data/ with `from` replaced by `to` (once), written to a scratch file.
std::string editedDataFile(const std::string& name, const std::string& from, const std::string& to)
{
  std::string text = sfae::test::slurpFile(sfae::dataFile(name));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << name;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const auto path = sfae::test::scratchDir("fuzzreg") / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// The error `load` throws for `file`: must be an InputError (the test fails otherwise).
std::string inputError(const std::function<void()>& load)
{
  try
  {
    load();
  }
  catch (const sfae::InputError& e)
  {
    return e.what();
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no error";
  return {};
}

int lineOf(const std::string& path, const std::string& needle)
{
  const std::string text = sfae::test::slurpFile(path);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find(needle), '\n'));
}

/// "PATH:LINE" of the first line of `path` holding `needle`: where a message about it points.
std::string at(const std::string& path, const std::string& needle)
{
  return path + ":" + std::to_string(lineOf(path, needle));
}

} // namespace

// fuzz_fap_reader: a form feed in the header's name was kept in the name, which the writer then
// refused ("the name contains a control character"): read-then-write failed on a file the reader
// had accepted. \v, \f and \r in the name now become spaces.
TEST(FuzzRegression, FapHeaderNameWithFormFeedCanBeWrittenBack)
{
  // The fuzzer's input: version "0" (a warning), name "0<FF>hn ng0 25 0g0", 20 fps, 1 frame
  // declared, none present (a warning).
  const std::string input("0  0\x0chn ng0 25 0g0 20\x09"
                          "1\x09");
  const sfae::FapReadResult fuzzed = readText(input);
  EXPECT_EQ(fuzzed.sequence.name, "0 hn ng0 25 0g0");
  std::ostringstream written;
  EXPECT_NO_THROW(sfae::writeFap(written, fuzzed.sequence));

  const sfae::FapReadResult r = readText("2.1 my\x0cname\x0bhere\r 25 0\n");
  EXPECT_EQ(r.sequence.name, "my name here");
  std::ostringstream out;
  EXPECT_NO_THROW(sfae::writeFap(out, r.sequence));
  EXPECT_EQ(readText(out.str()).sequence.name, "my name here");
}

// fuzz_face_json, fuzz_influence_json, fuzz_furrows_json, fuzz_visemes_json: a number too large
// for a double (1e400) made nlohmann throw out_of_range, which no loader caught (they caught
// parse_error only): the user saw "[json.exception.out_of_range.406] number overflow" without a
// file name. Every parser now reports it as FILE:LINE.
TEST(FuzzRegression, JsonNumberOverflowIsAnInputErrorWithItsLine)
{
  const auto face =
      editedDataFile("face.json", "\"eyeball_segments\": 24", "\"eyeball_segments\": 1e400");
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(face); }),
            face + ":" + std::to_string(lineOf(face, "1e400")) +
                ": invalid JSON: a number too large for a double (1e400)");

  const auto rigid = editedDataFile("rigid.json", "\"jaw\"", "\"x\": -1e3081, \"jaw\"");
  EXPECT_EQ(inputError([&] { sfae::loadRigConfig(rigid); }),
            rigid + ":" + std::to_string(lineOf(rigid, "-1e3081")) +
                ": invalid JSON: a number too large for a double (-1e3081)");

  const auto furrows = editedDataFile("furrows.json", "{", "{\"_x\": 1e400,");
  EXPECT_EQ(inputError([&] { sfae::fx::loadFurrowCalibration(furrows); }),
            furrows + ":1: invalid JSON: a number too large for a double (1e400)");

  const auto visemes = editedDataFile("visemes.json", "{", "{\"_x\": -151e400,");
  sfae::HighLevelLibrary lib;
  EXPECT_EQ(inputError([&] { sfae::loadVisemes(visemes, lib); }),
            visemes + ":1: invalid JSON: a number too large for a double (-151e400)");
}

// Found while writing the fuzz targets: the line mapper of the effects' JSON (and nlohmann's
// recursive copy and dump) recurse once per nesting level, so deep nesting overflowed the stack.
TEST(FuzzRegression, DeeplyNestedJsonIsRefusedBeforeParsing)
{
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const auto path = sfae::test::scratchDir("fuzzreg") / "deep.json";
  std::ofstream(path, std::ios::binary) << "{\"furrows\":\n" << deep << "}";
  EXPECT_EQ(inputError([&] { sfae::fx::loadFurrowCalibration(path.string()); }),
            path.string() +
                ":2: invalid JSON: nested deeper than 64 levels (the data files need a few)");
  EXPECT_EQ(inputError([&] { sfae::loadRigConfig(path.string()); }),
            path.string() +
                ":2: invalid JSON: nested deeper than 64 levels (the data files need a few)");
}

// fuzz_face_json, fuzz_influence_json, fuzz_auxiliary_json, fuzz_face_build: nlohmann ends its
// input at a NUL byte outside a string, so "8\0{..." parsed as the number 8 and the scan for
// duplicate keys then read the text after the NUL, met an invalid escape and let nlohmann's
// parse_error escape (std::terminate). Every data file goes through parseJsonText.
TEST(FuzzRegression, NulByteInJsonIsAnInputError)
{
  const auto dir = sfae::test::scratchDir("fuzzreg");
  const auto path = (dir / "nul.json").string();
  std::ofstream(path, std::ios::binary) << std::string("{\"a\": 1}\n\0{\"b\\$\": 2}", 20);
  EXPECT_EQ(inputError([&] { sfae::loadRigConfig(path); }),
            path + ":2: invalid JSON: a NUL byte at byte 10 (a data file is UTF-8 text: is this a "
                   "binary file?)");
  for (const char* target : {"fuzz_face_json", "fuzz_influence_json", "fuzz_auxiliary_json"})
  {
    const std::string seed =
        std::string(SFAE_TEST_DATA) + "/../fuzz/corpus/" + target + "/regression_nul_byte.json";
    const std::string why = inputError([&] { sfae::loadRigConfig(seed); });
    EXPECT_NE(why.find(": invalid JSON: a NUL byte at byte "), std::string::npos) << why;
  }
  const std::string face =
      std::string(SFAE_TEST_DATA) + "/../fuzz/corpus/fuzz_face_build/regression_nul_byte.json";
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(face); }),
            face + ":1: invalid JSON: a NUL byte at byte 2 (a data file is UTF-8 text: is this a "
                   "binary file?)");
}

// fuzz_model_vtk: VTK 9.1's legacy reader dereferences null on a file that ends right after
// "FIELD" (vtkDataReader::ReadString). VTK's readers now run in a child process; its crash is
// the file's error.
TEST(FuzzRegression, LegacyVtkFileThatCrashesVtkIsAnInputError)
{
  const std::string path =
      std::string(SFAE_TEST_DATA) + "/../fuzz/corpus/fuzz_model_vtk/regression_field_at_eof.vtk";
  const std::string error = inputError([&] { sfae::readModelMesh(path); });
  EXPECT_NE(error.find("could not be read: VTK's reader failed on it"), std::string::npos) << error;
}

// fuzz_model_vtp: a compressed block header claiming billions of blocks keeps VTK's XML reader
// filling a vector for minutes. The child process reading the model has a time limit.
TEST(FuzzRegression, VtpFileThatHangsVtkTimesOut)
{
  const std::string path = std::string(SFAE_TEST_DATA) +
                           "/../fuzz/corpus/fuzz_model_vtp/regression_compressed_block_count.vtp";
  ::setenv("SFAE_MODEL_READ_TIMEOUT", "2", 1);
  const auto start = std::chrono::steady_clock::now();
  const std::string error = inputError([&] { sfae::readModelMesh(path); });
  ::unsetenv("SFAE_MODEL_READ_TIMEOUT");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  // Either VTK gives up by itself or the time limit stops it; both name the file.
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
}

// fuzz_model_vtk: three more ways VTK 9.1's legacy reader fails on damaged files, each now the
// file's error. A binary file on which the reader loops forever (the child's time limit stops
// it); one whose mesh, handed to the parent as VTK XML, crashed VTK's XML reader there (the
// hand-over has its own format now); one that made the reader allocate and touch gigabytes
// (the child's address space is capped; under the sanitizers their allocation limit does it).
TEST(FuzzRegression, DamagedLegacyFilesEndInAnInputError)
{
  ::setenv("SFAE_MODEL_READ_TIMEOUT", "2", 1);
  for (const char* name : {"regression_binary_loops.vtk", "regression_xml_handback.vtk",
                           "regression_huge_allocation.vtk"})
  {
    const std::string path = std::string(SFAE_TEST_DATA) + "/../fuzz/corpus/fuzz_model_vtk/" + name;
    const auto start = std::chrono::steady_clock::now();
    const std::string error = inputError([&] { sfae::readModelMesh(path); });
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << name << ": " << error;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30)) << name;
  }
  ::unsetenv("SFAE_MODEL_READ_TIMEOUT");
}

// fuzz_obj_reader: strtod read "nan", "inf" and 4.58e308 (beyond float: the cast to the float
// points was undefined) as coordinates. The OBJ reader now refuses them with the line.
TEST(FuzzRegression, ObjCoordinatesMustBeFiniteFloats)
{
  const auto dir = sfae::test::scratchDir("fuzzreg");
  const char* lines[] = {"v 1 2 4.58211e308\n", "v nan 0 0\n", "v 0 inf 0\n", "v 0 0 1e999\n"};
  for (const char* bad : lines)
  {
    const auto path = (dir / "bad.obj").string();
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\n" << bad << "f 1 2 3\n";
    const std::string error = inputError([&] { sfae::readObj(path); });
    EXPECT_EQ(error.rfind(path + ":3: ", 0), 0u) << bad << error;
  }
}

/// What the face builder says when it refuses the face a fuzz_face_build seed describes (a test
/// failure, and "", when the face builds).
static std::string builderRefusal(const std::string& seed)
{
  const sfae::face::Params params = sfae::face::loadParams(
      std::string(SFAE_TEST_DATA) + "/../fuzz/corpus/fuzz_face_build/" + seed);
  try
  {
    sfae::face::buildFace(params);
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  ADD_FAILURE() << seed << " built a face";
  return "";
}

// fuzz_face_build: an eye block stretched over the ear block. The eye's ring was stitched to grid
// vertices inside the ear's rectangle, which the ear had removed: an index of -1 read out of
// bounds, and `sfae export` crashed. Overlapping blocks are now refused by name.
TEST(FuzzRegression, OverlappingFeatureBlocksAreRefused)
{
  EXPECT_EQ(builderRefusal("regression_overlapping_blocks.json"),
            "face builder: the left eye block (eyes.block) and the left ear block (ears.block) "
            "overlap: shrink or move one of them");
}

// fuzz_face_build: a pupil 5.3 times the iris (wider than the eyeball) gave the eyeball's pupil
// ring the angle asin(2.5): NaN points in a face that built. The loader now refuses a pupil that
// is not smaller than the iris.
TEST(FuzzRegression, PupilWiderThanTheIrisIsRefused)
{
  const std::string path = std::string(SFAE_TEST_DATA) +
                           "/../fuzz/corpus/fuzz_face_build/regression_pupil_wider_than_iris.json";
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(path); }),
            at(path, "\"pupil_to_iris\"") +
                ": key 'eyes.pupil_to_iris': must be below 1 (the pupil lies inside the iris)");
}

// fuzz_face_build: a mouth raised and narrowed until its feature points pass the nose's gave a
// negative MNS0, and measureFapu's plain runtime_error left the builder as if it were a fault
// of SFAE's (sfae said "internal error"). The builder now refuses such parameters itself.
TEST(FuzzRegression, FeaturePointsOutOfPlaceAreTheParametersFault)
{
  const std::string why = builderRefusal("regression_mouth_above_nose_tip.json");
  EXPECT_EQ(why.rfind("face builder: FAPU not positive (feature points out of place): ", 0), 0u)
      << why;
  EXPECT_NE(why.find("MNS0=-0.02"), std::string::npos) << why;
}

// fuzz_face_build: a hairline at or above the crown left the scalp's part of the dome without
// length, and the hairline distance cast a NaN azimuth to int (UBSan). The loader refuses it.
TEST(FuzzRegression, HairlineAboveTheCrownIsRefused)
{
  const std::string path = std::string(SFAE_TEST_DATA) +
                           "/../fuzz/corpus/fuzz_face_build/regression_hairline_above_crown.json";
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(path); }),
            at(path, "\"hairline_y\"") + ": key 'head.hairline_y': must lie below crown_y");
  const auto atCrown = editedDataFile("face.json", "\"hairline_y\": 10.5", "\"hairline_y\": 14.5");
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(atCrown); }),
            at(atCrown, "\"hairline_y\"") + ": key 'head.hairline_y': must lie below crown_y");
}

// fuzz_face_build: the target of feature point 9.15 moved to y = -1.4e122 cm. Every skin vertex
// then lay further from it than the search's starting distance (1e30), the search found none,
// and its -1 indexed the feature-point owners (UBSan). The loader now keeps targets on the head;
// and every vertex search of the labelling refuses by feature point when it finds nothing.
TEST(FuzzRegression, FeaturePointTargetOffTheHeadIsRefused)
{
  const std::string path =
      std::string(SFAE_TEST_DATA) +
      "/../fuzz/corpus/fuzz_face_build/regression_feature_point_off_the_head.json";
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(path); }),
            at(path, "\"9.15\"") +
                ": key 'feature_points.targets.9.15': y must lie between head.neck_bottom_y "
                "and head.crown_y");
  const auto farAzimuth = editedDataFile("face.json", "\"azimuth\": 58", "\"azimuth\": 181");
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(farAzimuth); }),
            at(farAzimuth, "\"2.13\"") +
                ": key 'feature_points.targets.2.13': azimuth must lie within -180..180 "
                "degrees");
  const auto farS = editedDataFile("face.json", "\"9.1\": [1.4, -0.55]", "\"9.1\": [30, -0.55]");
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(farS); }),
            at(farS, "\"9.1\"") +
                ": key 'feature_points.targets.9.1': s must lie within a half turn of the "
                "chart (pi x head.chart_scale)");
}

// Found by sweeping every number of face.json (0, negated, shifted) through fuzz_face_build: a
// head width, depth or exponent curve, a neck size or a nose width or roundness at or below zero
// built NaN points (a negative base to a fractional power, a division by zero). The loader now
// refuses such a curve by key, and the builder refuses a non-finite point it would hand on.
TEST(FuzzRegression, SizeAndExponentCurvesMustBePositive)
{
  const std::string expected = ": expected every y value above zero";
  const auto width =
      editedDataFile("face.json", "[[-8.4, 4.0], [-7.0, 4.35]", "[[-8.4, -4.0], [-7.0, 4.35]");
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(width); }),
            at(width, "\"half_width\": [[-8.4") + ": key 'head.sections.half_width'" + expected);
  const auto roundness =
      editedDataFile("face.json", "[[-1.3, 0.6], [0.3, 0.55]", "[[-1.3, 0.6], [0.3, 0]");
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(roundness); }),
            at(roundness, "\"roundness_by_y\"") + ": key 'nose.roundness_by_y'" + expected);
}

// The same sweep with far values (10^6, 10^-6): a head exponent of 10^6 under- or overflowed the
// superellipse's powers into NaN points. The exponents are kept within 0.25..16 (and the section
// radius is computed scaled by its larger term); the limit itself builds a finite head.
TEST(FuzzRegression, HeadExponentsStayWithinTheirRange)
{
  const auto dome = editedDataFile("face.json", "\"dome_exponent\": 1.0", "\"dome_exponent\": 1e6");
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(dome); }),
            at(dome, "\"dome_exponent\"") +
                ": key 'head.dome_exponent': expected a number within 0.25..16");
  const auto back = editedDataFile("face.json", "[[-9, 2.0], [7, 2.3]]", "[[-9, 2.0], [7, 1e-6]]");
  EXPECT_EQ(inputError([&] { sfae::face::loadParams(back); }),
            at(back, "\"back_exponent\"") +
                ": key 'head.sections.back_exponent': expected every y value within 0.25..16");
  const auto deep = editedDataFile("face.json", "\"back_exponent\": [[-9, 2.0], [7, 2.3]]",
                                   "\"back_exponent\": [[-9, 16], [7, 16]]");
  const auto mesh = sfae::face::buildFace(sfae::face::loadParams(deep));
  for (const auto& p : mesh.points)
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

// Found reading the labelling's searches after the 9.15 find: brows placed above the whole grid
// left the forehead rows counted from -1, so the wrinkle rows silently started at the bottom of
// the grid. The labelling now refuses, naming the keys.
TEST(FuzzRegression, BrowsAboveTheGridAreRefused)
{
  const auto high = editedDataFile("face.json", "\"brow\": {\"y\": 5.45", "\"brow\": {\"y\": 30");
  try
  {
    sfae::face::buildFace(sfae::face::loadParams(high));
    FAIL() << "brows at y = 30 built a face";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "face builder: no grid row at or above the brows for the forehead rows "
                           "(areas.brow.y - areas.brow.half_height lies above the grid)");
  }
}

// A mouth block narrower than the mouth has no border vertex beyond the lip corners: the
// builder names the corner it cannot place and what to change, not just "missing from its ring".
TEST(FuzzRegression, MouthBlockNarrowerThanTheMouthNamesTheCorner)
{
  const auto narrow = editedDataFile("face.json", "\"block\": [-4.3, 4.3, -5.8, -0.3]",
                                     "\"block\": [-0.1, 0.1, -5.8, -0.3]");
  try
  {
    sfae::face::buildFace(sfae::face::loadParams(narrow));
    FAIL() << "a mouth block 2 mm wide built a face";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(),
                 "face builder: no vertex for feature point 2.4 on ring 0 of its block: the "
                 "block's border must cross the row and the column through the part's centre, "
                 "beyond the part's corners (widen the block or move the part)");
  }
}
