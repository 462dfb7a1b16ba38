// FAP 1 and FAP 2: the blend formulas, the override rule, and the data files (every viseme and
// expression present, with the look the standard describes).
#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeHighLevelFaps.h"
#include "test_fap_deform_util.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace sfaetest;

namespace
{
sfae::HighLevelLibrary library()
{
  sfae::HighLevelLibrary lib;
  sfae::loadVisemes(sfae::dataFile("visemes.json"), lib);
  sfae::loadExpressions(sfae::dataFile("expressions.json"), lib);
  return lib;
}
int F(const char* name)
{
  return *sfae::fapByName(name);
}
double value(const sfae::FapVector& v, const char* name)
{
  return v[F(name) - 1];
}
} // namespace

TEST(Visemes, BlendFormula)
{
  const auto lib = library();
  for (int blend : {0, 1, 20, 32, 63})
  {
    sfae::VisemeRecord r{10, 14, blend, 0};
    const auto v = sfae::visemeBlend(r, lib);
    for (int n = 3; n <= 68; ++n)
      EXPECT_NEAR(v[n - 1],
                  lib.visemes[10][n - 1] * blend / 63.0 +
                      lib.visemes[14][n - 1] * (1 - blend / 63.0),
                  1e-12);
  }
  // blend 63 is viseme 1 alone, blend 0 viseme 2 alone.
  EXPECT_EQ(sfae::visemeBlend({10, 14, 63, 0}, lib), lib.visemes[10]);
  EXPECT_EQ(sfae::visemeBlend({10, 14, 0, 0}, lib), lib.visemes[14]);
  // A hand-made library pins the arithmetic independently of the data.
  sfae::HighLevelLibrary mine;
  mine.visemes[1][2] = 630; // open_jaw
  mine.visemes[2][2] = 63;
  EXPECT_NEAR(sfae::visemeBlend({1, 2, 21, 0}, mine)[2], 630 * 21 / 63.0 + 63 * 42 / 63.0, 1e-12);
}

TEST(Expressions, BlendFormulaAddsBothAtTheirIntensities)
{
  sfae::HighLevelLibrary mine;
  mine.expressions[1][11] = 300; // raise_l_cornerlip
  mine.expressions[6][11] = -63;
  mine.expressions[6][2] = 630;
  const auto e = sfae::expressionBlend({1, 42, 6, 21, 0, 0}, mine);
  EXPECT_NEAR(e[11], 300 * 42 / 63.0 - 63 * 21 / 63.0, 1e-12);
  EXPECT_NEAR(e[2], 630 * 21 / 63.0, 1e-12);
  // Out-of-range codes and intensities are clamped, not read out of bounds.
  const auto c = sfae::expressionBlend({9, 100, -3, 5, 0, 0}, mine);
  EXPECT_NEAR(c[11], -63.0, 1e-12) << "code 9 -> 6 at intensity 63, code -3 -> neutral";
}

TEST(HighLevel, SentLowLevelFapsOverrideTheHighLevelPart)
{
  const auto lib = library();
  sfae::FapFrame frame;
  frame.markSent(1);
  frame.viseme = {10, 0, 63, 0}; // aa
  frame.markSent(2);
  frame.expression = {1, 63, 0, 0, 0, 0}; // joy
  auto eff = sfae::effectiveFaps(frame, lib);
  const int jaw = F("open_jaw");
  EXPECT_NEAR(eff[jaw - 1], lib.visemes[10][jaw - 1] + lib.expressions[1][jaw - 1], 1e-9)
      << "viseme and expression parts add";
  frame.set(jaw, 123);
  eff = sfae::effectiveFaps(frame, lib);
  EXPECT_EQ(eff[jaw - 1], 123) << "a sent low-level FAP overrides";
  const int corner = F("raise_l_cornerlip");
  EXPECT_NEAR(eff[corner - 1], lib.visemes[10][corner - 1] + lib.expressions[1][corner - 1], 1e-9);
  EXPECT_EQ(eff[0], 0);
  EXPECT_EQ(eff[1], 0);
  // Without FAP 1/2 only what was sent counts.
  sfae::FapFrame plain;
  plain.set(5, 40);
  plain.value[6] = 99; // not defined: ignored
  eff = sfae::effectiveFaps(plain, lib);
  EXPECT_EQ(eff[4], 40);
  EXPECT_EQ(eff[6], 0);
}

// What the decoder holds counts, not only what the frame sent: a value held by --unmasked hold
// or filled in by an interpolation option is "defined" and overrides like a sent one, and a held
// FAP 1/2 record keeps its viseme / expression on.
TEST(HighLevel, DefinedValuesAndRecordsCountLikeSentOnes)
{
  const auto lib = library();
  const int jaw = F("open_jaw");
  sfae::FapFrame held;
  held.viseme = {10, 0, 63, 0}; // aa, held: defined, not sent
  held.defined[0] = true;
  held.value[jaw - 1] = 123; // held
  held.defined[jaw - 1] = true;
  auto eff = sfae::effectiveFaps(held, lib);
  EXPECT_EQ(eff[jaw - 1], 123) << "a held low-level value overrides the viseme's";
  const int corner = F("stretch_l_cornerlip");
  ASSERT_NE(lib.visemes[10][corner - 1], 0.0);
  EXPECT_NEAR(eff[corner - 1], lib.visemes[10][corner - 1], 1e-9) << "the held viseme is on";
  // The same frame with nothing defined is neutral, whatever the records and values hold.
  sfae::FapFrame undefined = held;
  undefined.defined = {};
  eff = sfae::effectiveFaps(undefined, lib);
  for (double v : eff)
    EXPECT_EQ(v, 0.0);
}

TEST(HighLevel, FilterWritesTheBlendedValues)
{
  const auto lib = library();
  vtkNew<vtkSFAEFapDeformFilter> filter;
  filter->SetInputData(makeFace());
  filter->ApplyLimitsOff(); // the blend itself (the limits are tested in test_folds)
  filter->SetViseme(10, 14, 40);
  filter->SetExpression(1, 30, 6, 50);
  filter->SetFap(F("raise_l_i_eyebrow"), 77);
  filter->Update();
  vtkDataArray* values = filter->GetOutput()->GetFieldData()->GetArray("FAPValues");
  ASSERT_NE(values, nullptr);
  for (int n = 3; n <= 68; ++n)
  {
    double expected = lib.visemes[10][n - 1] * 40 / 63.0 + lib.visemes[14][n - 1] * 23 / 63.0 +
                      lib.expressions[1][n - 1] * 30 / 63.0 + lib.expressions[6][n - 1] * 50 / 63.0;
    if (n == F("raise_l_i_eyebrow")) expected = 77;
    EXPECT_NEAR(values->GetComponent(n - 1, 0), expected, 1e-9) << sfae::fap(n).name;
    EXPECT_NEAR(filter->GetEffectiveFap(n), expected, 1e-9);
  }
  // The jaw really opens by the blended amount.
  const double mns =
      filter->GetOutput()->GetFieldData()->GetArray("FAPU")->GetComponent(3, 0) / 1024;
  const double jaw = values->GetComponent(2, 0);
  EXPECT_NEAR(featurePointPosition(filter->GetOutput(), 201)[1] -
                  featurePointPosition(vtkPolyData::SafeDownCast(filter->GetInput()), 201)[1],
              -jaw * mns, 0.01 * jaw * mns + 1e-6);
}

TEST(HighLevel, DataFilesDescribeRecognisableFaces)
{
  const auto lib = library();
  for (int v = 1; v < sfae::kNumVisemes; ++v)
    EXPECT_TRUE(
        std::any_of(lib.visemes[v].begin(), lib.visemes[v].end(), [](double x) { return x != 0; }))
        << "viseme " << sfae::visemeTable()[v].name << " is empty";
  auto E = [&](const char* e) -> const sfae::FapVector&
  {
    for (const auto& c : sfae::expressionTable())
      if (c.name == e) return lib.expressions[c.code];
    throw std::runtime_error(e);
  };
  auto V = [&](const char* e) -> const sfae::FapVector&
  {
    for (const auto& c : sfae::visemeTable())
      if (c.name == e) return lib.visemes[c.code];
    throw std::runtime_error(e);
  };
  // joy: corners up, cheeks raised
  EXPECT_GT(value(E("joy"), "raise_l_cornerlip_o"), 0);
  EXPECT_GT(value(E("joy"), "lift_l_cheek"), 0);
  // sadness: inner brows up, corners down
  EXPECT_GT(value(E("sadness"), "raise_l_i_eyebrow"), 0);
  EXPECT_LT(value(E("sadness"), "raise_r_cornerlip_o"), 0);
  // anger: brows down and squeezed, lower lids tightened, lips opened to bare the teeth (the
  // standard's second form; pressed lips read neutral)
  EXPECT_LT(value(E("anger"), "raise_l_i_eyebrow"), 0);
  EXPECT_GT(value(E("anger"), "squeeze_r_eyebrow"), 0);
  EXPECT_GT(value(E("anger"), "close_b_l_eyelid"), 0);
  EXPECT_LT(value(E("anger"), "lower_t_midlip_o"), 0);
  EXPECT_LT(value(E("anger"), "raise_b_midlip_o"), 0);
  // fear: brows raised and squeezed, eyes wide, mouth a bit open
  EXPECT_GT(value(E("fear"), "raise_l_i_eyebrow"), 0);
  EXPECT_GT(value(E("fear"), "squeeze_l_eyebrow"), 0);
  EXPECT_LT(value(E("fear"), "close_t_l_eyelid"), 0);
  EXPECT_GT(value(E("fear"), "open_jaw"), 0);
  // disgust: upper lip raised, nose wrinkled, lower lip pushed up, the eyes narrowed from below
  EXPECT_LT(value(E("disgust"), "lower_t_midlip_o"), 0);
  EXPECT_GT(value(E("disgust"), "raise_nose"), 0);
  EXPECT_GT(value(E("disgust"), "raise_b_midlip_o"), 0);
  EXPECT_GT(value(E("disgust"), "close_b_l_eyelid"), 0);
  EXPECT_GT(value(E("disgust"), "lift_r_cheek"), 0);
  // surprise: brows up, eyes wide, jaw open
  EXPECT_GT(value(E("surprise"), "raise_l_m_eyebrow"), 0);
  EXPECT_LT(value(E("surprise"), "close_t_r_eyelid"), 0);
  EXPECT_GT(value(E("surprise"), "open_jaw"), value(E("fear"), "open_jaw"));
  // visemes: aa opens widest, PP keeps the jaw closed, ou protrudes and narrows the lips
  for (int v = 1; v < sfae::kNumVisemes; ++v)
    EXPECT_LE(lib.visemes[v][2], value(V("aa"), "open_jaw"));
  EXPECT_EQ(value(V("PP"), "open_jaw"), 0);
  EXPECT_GT(value(V("ou"), "push_t_lip"), 0);
  EXPECT_LT(value(V("ou"), "stretch_l_cornerlip"), 0);
  EXPECT_GT(value(V("FF"), "raise_b_midlip"), 0);
}

TEST(HighLevel, BadFilesNameFileAndKey)
{
  const std::string dir = std::string(SFAE_BINARY_DIR) + "/test_visemes";
  std::system(("mkdir -p " + dir).c_str());
  const std::string f1 = dir + "/v1.json";
  std::ofstream(f1) << R"({"visemes": {"PP": {"open_jaww": 3}}})";
  sfae::HighLevelLibrary lib;
  try
  {
    sfae::loadVisemes(f1, lib);
    FAIL() << "expected an error";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("v1.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("visemes.PP.open_jaww"), std::string::npos) << e.what();
  }
  const std::string f2 = dir + "/v2.json";
  std::ofstream(f2) << R"({"visemes": {"PP": {"open_jaw": 3}}})";
  try
  {
    sfae::loadVisemes(f2, lib);
    FAIL() << "expected an error";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("visemes.FF"), std::string::npos) << e.what();
  }
  const std::string f3 = dir + "/e3.json";
  std::ofstream(f3) << "{\n\"expressions\": {\n \"joy\": {\"open_jaw\": 1e9}}}";
  try
  {
    sfae::loadExpressions(f3, lib);
    FAIL() << "expected an error";
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("expressions.joy.open_jaw"), std::string::npos)
        << e.what();
  }
}
