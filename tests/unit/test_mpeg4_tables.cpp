// Pins the MPEG-4 tables to the fact sheet (../shared/docs/mpeg4-fba.md §3, §4, §7, §8) and the
// decisions written beside them in filters/core/sfaeMpeg4Tables.cpp.
#include "sfaeFapu.h"
#include "sfaeMath.h"
#include "sfaeMpeg4Tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

using namespace sfae;

namespace
{
bool same(Vec3 a, Vec3 b)
{
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
} // namespace

TEST(Mpeg4Tables, FapCountsPerGroup)
{
  const int expected[kNumFapGroups] = {2, 16, 12, 8, 4, 5, 3, 10, 4, 4};
  int counts[kNumFapGroups] = {};
  for (const auto& f : fapTable())
    ++counts[f.group - 1];
  for (int g = 0; g < kNumFapGroups; ++g)
  {
    EXPECT_EQ(counts[g], expected[g]) << "group " << g + 1;
    EXPECT_EQ(fapGroupTable()[g].count, expected[g]);
  }
  for (int i = 0; i < kNumFaps; ++i)
    EXPECT_EQ(fapTable()[i].number, i + 1);
}

TEST(Mpeg4Tables, GroupsAreContiguous)
{
  for (const auto& g : fapGroupTable())
    for (int n = g.firstFap; n < g.firstFap + g.count; ++n)
      EXPECT_EQ(fap(n).group, g.group) << "FAP " << n;
}

// Every FAP's unit, direction and FP exactly as in the fact sheet's §4 table.
TEST(Mpeg4Tables, EveryFapUnitDirectionAndFeaturePoint)
{
  struct Row
  {
    const char* name;
    FapUnit unit;
    const char* motion;
    const char* fp;
  };
  using U = FapUnit;
  const std::map<int, Row> sheet = {
      {3, {"open_jaw", U::MNS, "down", "2.1"}},
      {4, {"lower_t_midlip", U::MNS, "down", "2.2"}},
      {5, {"raise_b_midlip", U::MNS, "up", "2.3"}},
      {6, {"stretch_l_cornerlip", U::MW, "left", "2.4"}},
      {7, {"stretch_r_cornerlip", U::MW, "right", "2.5"}},
      {8, {"lower_t_lip_lm", U::MNS, "down", "2.6"}},
      {9, {"lower_t_lip_rm", U::MNS, "down", "2.7"}},
      {10, {"raise_b_lip_lm", U::MNS, "up", "2.8"}},
      {11, {"raise_b_lip_rm", U::MNS, "up", "2.9"}},
      {12, {"raise_l_cornerlip", U::MNS, "up", "2.4"}},
      {13, {"raise_r_cornerlip", U::MNS, "up", "2.5"}},
      {14, {"thrust_jaw", U::MNS, "forward", "2.1"}},
      {15, {"shift_jaw", U::MW, "right", "2.1"}},
      {16, {"push_b_lip", U::MNS, "forward", "2.3"}},
      {17, {"push_t_lip", U::MNS, "forward", "2.2"}},
      {18, {"depress_chin", U::MNS, "up", "2.10"}},
      {19, {"close_t_l_eyelid", U::IRISD, "down", "3.1"}},
      {20, {"close_t_r_eyelid", U::IRISD, "down", "3.2"}},
      {21, {"close_b_l_eyelid", U::IRISD, "up", "3.3"}},
      {22, {"close_b_r_eyelid", U::IRISD, "up", "3.4"}},
      {23, {"yaw_l_eyeball", U::AU, "left", "3.5"}},
      {24, {"yaw_r_eyeball", U::AU, "left", "3.6"}},
      {25, {"pitch_l_eyeball", U::AU, "down", "3.5"}},
      {26, {"pitch_r_eyeball", U::AU, "down", "3.6"}},
      {27, {"thrust_l_eyeball", U::ES, "forward", "3.5"}},
      {28, {"thrust_r_eyeball", U::ES, "forward", "3.6"}},
      {29, {"dilate_l_pupil", U::IRISD, "growing", "3.5"}},
      {30, {"dilate_r_pupil", U::IRISD, "growing", "3.6"}},
      {31, {"raise_l_i_eyebrow", U::ENS, "up", "4.1"}},
      {32, {"raise_r_i_eyebrow", U::ENS, "up", "4.2"}},
      {33, {"raise_l_m_eyebrow", U::ENS, "up", "4.3"}},
      {34, {"raise_r_m_eyebrow", U::ENS, "up", "4.4"}},
      {35, {"raise_l_o_eyebrow", U::ENS, "up", "4.5"}},
      {36, {"raise_r_o_eyebrow", U::ENS, "up", "4.6"}},
      {37, {"squeeze_l_eyebrow", U::ES, "right", "4.1"}},
      {38, {"squeeze_r_eyebrow", U::ES, "left", "4.2"}},
      {39, {"puff_l_cheek", U::ES, "left", "5.1"}},
      {40, {"puff_r_cheek", U::ES, "right", "5.2"}},
      {41, {"lift_l_cheek", U::ENS, "up", "5.3"}},
      {42, {"lift_r_cheek", U::ENS, "up", "5.4"}},
      {43, {"shift_tongue_tip", U::MW, "right", "6.1"}},
      {44, {"raise_tongue_tip", U::MNS, "up", "6.1"}},
      {45, {"thrust_tongue_tip", U::MW, "forward", "6.1"}},
      {46, {"raise_tongue", U::MNS, "up", "6.2"}},
      {47, {"tongue_roll", U::AU, "concave upward", "6.3"}},
      {48, {"head_pitch", U::AU, "down", "7.1"}},
      {49, {"head_yaw", U::AU, "left", "7.1"}},
      {50, {"head_roll", U::AU, "right", "7.1"}},
      {51, {"lower_t_midlip_o", U::MNS, "down", "8.1"}},
      {52, {"raise_b_midlip_o", U::MNS, "up", "8.2"}},
      {53, {"stretch_l_cornerlip_o", U::MW, "left", "8.3"}},
      {54, {"stretch_r_cornerlip_o", U::MW, "right", "8.4"}},
      {55, {"lower_t_lip_lm_o", U::MNS, "down", "8.5"}},
      {56, {"lower_t_lip_rm_o", U::MNS, "down", "8.6"}},
      {57, {"raise_b_lip_lm_o", U::MNS, "up", "8.7"}},
      {58, {"raise_b_lip_rm_o", U::MNS, "up", "8.8"}},
      {59, {"raise_l_cornerlip_o", U::MNS, "up", "8.3"}},
      {60, {"raise_r_cornerlip_o", U::MNS, "up", "8.4"}},
      {61, {"stretch_l_nose", U::ENS, "left", "9.1"}},
      {62, {"stretch_r_nose", U::ENS, "right", "9.2"}},
      {63, {"raise_nose", U::ENS, "up", "9.3"}},
      {64, {"bend_nose", U::ENS, "right", "9.3"}},
      {65, {"raise_l_ear", U::ENS, "up", "10.1"}},
      {66, {"raise_r_ear", U::ENS, "up", "10.2"}},
      {67, {"pull_l_ear", U::ENS, "left", "10.3"}},
      {68, {"pull_r_ear", U::ENS, "right", "10.4"}},
  };
  ASSERT_EQ(sheet.size(), 66u);
  const std::map<std::string, Vec3> translation = {{"down", {0, -1, 0}},
                                                   {"up", {0, 1, 0}},
                                                   {"left", {1, 0, 0}},
                                                   {"right", {-1, 0, 0}},
                                                   {"forward", {0, 0, 1}}};
  // Rotation axes (fact sheet §8, derived): a positive value is a right-hand rotation about them.
  const std::map<std::string, Vec3> rotation = {
      {"down", {1, 0, 0}}, {"left", {0, 1, 0}}, {"right", {0, 0, 1}}};
  for (const auto& [n, row] : sheet)
  {
    const FapInfo& f = fap(n);
    SCOPED_TRACE("FAP " + std::to_string(n));
    EXPECT_EQ(f.name, row.name);
    EXPECT_EQ(f.unit, row.unit);
    EXPECT_EQ(f.motion, row.motion);
    EXPECT_EQ(featurePointName(f.featurePoint), row.fp);
    if (f.kind == FapKind::Translation)
    {
      EXPECT_TRUE(same(f.direction, translation.at(row.motion)));
    }
    else if (f.kind == FapKind::Rotation)
    {
      EXPECT_TRUE(same(f.direction, rotation.at(row.motion)));
    }
    EXPECT_EQ(f.kind == FapKind::Rotation || f.kind == FapKind::TongueRoll, f.unit == U::AU);
  }
  EXPECT_EQ(fap(47).featurePoint2, 604);
  EXPECT_EQ(fap(1).kind, FapKind::HighLevel);
  EXPECT_EQ(fap(2).kind, FapKind::HighLevel);
}

TEST(Mpeg4Tables, UnidirectionalFapsAndRanges)
{
  const std::set<int> uni = {3, 14, 41, 42, 47};
  for (const auto& f : fapTable())
  {
    if (f.kind == FapKind::HighLevel) continue;
    EXPECT_EQ(!f.bidirectional, uni.count(f.number) == 1) << f.number;
    EXPECT_GT(f.maxValue, 0) << f.number;
    EXPECT_EQ(f.minValue, f.bidirectional ? -f.maxValue : 0.0) << f.number;
  }
  EXPECT_EQ(fap(3).maxValue, 1080);        // open_jaw: the intra range
  EXPECT_EQ(fap(23).maxValue, 153600);     // eyeball yaw: 1200 x QP 128
  EXPECT_EQ(fap(48).maxValue, 1860 * 170); // head pitch: about 3.16 rad
  EXPECT_EQ(fap(41).maxValue, 600);        // D5: visage's range for lift_cheek
  // D8: tongue_roll is in AU, its range pi/2 (the quantiser's 1080 x 512 AU would be 5.5 rad).
  EXPECT_EQ(fap(47).unit, FapUnit::AU);
  EXPECT_EQ(fap(47).minValue, 0.0);
  EXPECT_NEAR(fap(47).maxValue * kAngleUnit, sfae::kPi / 2, 1e-5);
  EXPECT_EQ(fap(47).quantStep * fap(47).intraRange, 552960) << "the facts stay as they are";
}

TEST(Mpeg4Tables, LeftRightPairsMirrorEachOther)
{
  int pairs = 0;
  for (const auto& f : fapTable())
  {
    const int m = mirrorFap(f.number);
    EXPECT_EQ(mirrorFap(m), f.number);
    if (m == f.number) continue;
    ++pairs;
    const FapInfo& g = fap(m);
    SCOPED_TRACE("FAP " + std::to_string(f.number) + " <-> " + std::to_string(m));
    EXPECT_EQ(f.unit, g.unit);
    EXPECT_EQ(f.group, g.group);
    EXPECT_EQ(f.bidirectional, g.bidirectional);
    EXPECT_EQ(f.maxValue, g.maxValue);
    EXPECT_EQ(mirrorFeaturePoint(f.featurePoint), g.featurePoint);
    EXPECT_NE(featurePoint(f.featurePoint)->side, featurePoint(g.featurePoint)->side);
    if (f.kind == FapKind::Translation)
    {
      // Reflecting x -> -x maps one side's motion onto the other's.
      EXPECT_TRUE(same({-f.direction.x, f.direction.y, f.direction.z}, g.direction));
    }
    else
    {
      // Rotations and dilations keep their axis: both eyes turn left for positive yaw (§4).
      EXPECT_TRUE(same(f.direction, g.direction));
    }
  }
  EXPECT_EQ(pairs, 46);
}

TEST(Mpeg4Tables, FeaturePoints)
{
  const int sizes[] = {14, 14, 6, 4, 4, 1, 10, 15, 10, 6};
  std::map<int, int> perGroup;
  std::set<int> codes;
  for (const auto& p : featurePointTable())
  {
    ++perGroup[fpGroup(p.code)];
    codes.insert(p.code);
    EXPECT_EQ(parseFeaturePoint(featurePointName(p.code)), p.code);
    EXPECT_EQ(mirrorFeaturePoint(mirrorFeaturePoint(p.code)), p.code) << p.code;
    const char ms = featurePoint(mirrorFeaturePoint(p.code))->side;
    EXPECT_EQ(ms, p.side == 'M' ? 'M' : (p.side == 'L' ? 'R' : 'L')) << p.code;
  }
  EXPECT_EQ(codes.size(), 84u);
  for (int g = 2; g <= 11; ++g)
    EXPECT_EQ(perGroup[g], sizes[g - 2]) << "group " << g;
  EXPECT_EQ(parseFeaturePoint("2.10"), 210);
  EXPECT_EQ(parseFeaturePoint("2.1"), 201);
  EXPECT_FALSE(parseFeaturePoint("2.15"));
  EXPECT_FALSE(parseFeaturePoint("12.1"));
  EXPECT_FALSE(parseFeaturePoint("x"));
  EXPECT_EQ(mirrorFeaturePoint(307), 312);  // outer eye corners
  EXPECT_EQ(mirrorFeaturePoint(810), 809);  // Cupid's bow
  EXPECT_EQ(featurePoint(1007)->side, 'L'); // D6
}

TEST(Mpeg4Tables, FeaturePointsMovedByFaps)
{
  int moved = 0;
  for (const auto& p : featurePointTable())
    moved += isMovedByFap(p.code);
  EXPECT_EQ(moved, 46); // fact sheet §7 notes
  EXPECT_TRUE(isMovedByFap(210));
  EXPECT_FALSE(isMovedByFap(211));
  EXPECT_TRUE(isMovedByFap(604));
}

TEST(Mpeg4Tables, VisemesAndExpressions)
{
  EXPECT_EQ(visemeTable().size(), 15u);
  EXPECT_EQ(expressionTable().size(), 7u);
  EXPECT_EQ(visemeTable()[10].name, "aa");
  EXPECT_EQ(expressionTable()[1].name, "joy");
  EXPECT_EQ(expressionTable()[6].name, "surprise");
  for (int i = 0; i < kNumVisemes; ++i)
    EXPECT_EQ(visemeTable()[i].code, i);
}

TEST(Fapu, MeasuredFromFeaturePoints)
{
  const std::map<int, Vec3> fps = {
      {301, {3.2, 3.6, 9}}, {303, {3.2, 2.4, 9}}, {305, {3.1, 3.0, 9}},  {306, {-3.1, 3.0, 9}},
      {915, {0, -1.6, 11}}, {202, {0, -3.4, 10}}, {803, {2.5, -3.4, 9}}, {804, {-2.5, -3.4, 9}}};
  const Fapu f = measureFapu(
      [&](int c) -> std::optional<Vec3>
      {
        auto it = fps.find(c);
        return it == fps.end() ? std::nullopt : std::optional<Vec3>(it->second);
      });
  EXPECT_NEAR(f.IRISD0, 1.2, 1e-12);
  EXPECT_NEAR(f.ES0, 6.2, 1e-12);
  EXPECT_NEAR(f.ENS0, 4.6, 1e-12);
  EXPECT_NEAR(f.MNS0, 1.8, 1e-12);
  EXPECT_NEAR(f.MW0, 5.0, 1e-12);
  EXPECT_NEAR(f.unitSize(FapUnit::MNS), 1.8 / 1024, 1e-15);
  EXPECT_EQ(f.unitSize(FapUnit::AU), 1e-5);
}

TEST(Fapu, MissingFeaturePointsAreNamed)
{
  try
  {
    measureFapu([](int) { return std::nullopt; });
    FAIL() << "expected an error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("9.15"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("3.1"), std::string::npos);
  }
}
