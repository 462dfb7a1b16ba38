// The face holds together under real streams: the fold detector (sfaeFoldCheck.h) over every
// FAP's range and over the corpus of streams in tests/data/streams (magnitudes of published
// .fap files), on the built-in face and on the ICT-FaceKit head when ../shared/reference is
// there; neutral in, neutral out on every head; conformance with every filter on.
#include "fap_limits.h"
#include "sfaeFacePipeline.h"
#include "sfaeFapFile.h"
#include "sfaeFapu.h"
#include "sfaeFoldCheck.h"
#include "sfaeModelLoader.h"
#include "sfaeMpeg4Tables.h"
#include "test_fap_deform_util.h"
#include "test_heads.h"
#include "vtkSFAEFapDeformFilter.h"

#include <gtest/gtest.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>

namespace
{
namespace fs = std::filesystem;

using sfae::test::Head;
using sfae::test::heads;

sfae::FoldReport foldsOf(Head& h, const sfae::FapFrame& frame)
{
  h.pipeline->setFrame(frame);
  return sfae::checkFolds(h.neutral, h.pipeline->update());
}

sfae::FapFrame frameOf(const std::map<int, double>& faps)
{
  sfae::FapFrame f;
  for (const auto& [n, v] : faps)
    f.set(n, v);
  return f;
}

double fapuUnit(vtkPolyData* model, sfae::FapUnit unit)
{
  vtkDataArray* a = model->GetFieldData()->GetArray("FAPU");
  sfae::Fapu f;
  f.IRISD0 = a->GetComponent(0, 0);
  f.ES0 = a->GetComponent(1, 0);
  f.ENS0 = a->GetComponent(2, 0);
  f.MNS0 = a->GetComponent(3, 0);
  f.MW0 = a->GetComponent(4, 0);
  return f.unitSize(unit);
}

// The vertex of a feature point (its mesh vertex, where the effect filters move it too).
vtkIdType fpVertex(vtkPolyData* model, int code)
{
  vtkDataArray* fp = model->GetPointData()->GetArray("FeaturePoint");
  for (vtkIdType i = 0; fp && i < model->GetNumberOfPoints(); ++i)
    if (static_cast<int>(fp->GetComponent(i, 0)) == code) return i;
  return -1;
}
} // namespace

TEST(Folds, NeutralInNeutralOutOnEveryHead)
{
  for (Head& h : heads())
  {
    h.pipeline->reset();
    vtkPolyData* out = h.pipeline->update();
    ASSERT_EQ(out->GetNumberOfPoints(), h.neutral->GetNumberOfPoints());
    double worst = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3];
      out->GetPoint(i, a);
      h.neutral->GetPoint(i, b);
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(a[c] - b[c]));
    }
    EXPECT_EQ(worst, 0.0) << h.name << ": every FAP at zero moved a vertex";
    EXPECT_EQ(sfae::checkFolds(h.neutral, out).total(), 0) << h.name;
  }
}

// What folds today, measured (README "Folds"): the tests hold the counts to these figures so
// a change that folds more skin fails, and print what they find. Zero is the goal; where
// a count is not zero examples/docs/folds.md says where the folds are.
struct FoldBudget
{
  int sweepSamples; ///< (FAP, value) samples of the range sweep that fold
  int corpusFrames; ///< frames of the stream corpus that fold
};
FoldBudget budgetOf(const std::string& head)
{
  // Measured on this commit: sweep 2 of 254 samples (built-in face), 15 (ICT head); corpus
  // 0 of 317 frames on both. About 10 % above for the sweep (at least one sample), one frame for
  // the corpus, for the sanitizer build's different rounding.
  return head == "built-in face" ? FoldBudget{3, 1} : FoldBudget{17, 1};
}

// Each FAP alone over its whole typical range (the table's, sfaeMpeg4Tables; values past the
// anatomical limits of influence.json saturate), at its ends and halfway, on every head.
TEST(Folds, EveryFapOverItsRange)
{
  for (Head& h : heads())
  {
    int checked = 0, folded = 0;
    for (const sfae::FapInfo& f : sfae::fapTable())
    {
      if (f.kind == sfae::FapKind::HighLevel) continue;
      for (double v : {f.minValue, 0.5 * f.minValue, 0.5 * f.maxValue, f.maxValue})
      {
        if (v == 0) continue;
        const sfae::FoldReport r = foldsOf(h, frameOf({{f.number, v}}));
        if (r.total() > 0)
        {
          ++folded;
          std::cout << h.name << ": " << f.name << " = " << v << ": " << r.summary() << "\n";
        }
        ++checked;
      }
    }
    std::cout << h.name << ": " << folded << " of " << checked << " samples fold\n";
    EXPECT_GT(checked, 200) << h.name;
    EXPECT_LE(folded, budgetOf(h.name).sweepSamples) << h.name;
  }
}

// Every frame of every stream of the corpus.
TEST(Folds, TheStreamCorpus)
{
  const fs::path dir = fs::path(SFAE_TEST_DATA) / "streams";
  for (Head& h : heads())
  {
    int streams = 0, folded = 0, frames = 0;
    for (const auto& entry : fs::directory_iterator(dir))
    {
      if (entry.path().extension() != ".fap") continue;
      const sfae::FapReadResult read = sfae::readFapFile(entry.path().string());
      int bad = 0;
      for (const sfae::FapFrame& frame : read.sequence.frames)
      {
        const sfae::FoldReport r = foldsOf(h, frame);
        ++frames;
        if (r.total() == 0) continue;
        if (bad++ == 0)
          std::cout << h.name << ", " << entry.path().filename().string()
                    << ": first fold at frame " << frame.frameNumber << ": " << r.summary() << "\n";
      }
      std::cout << h.name << ", " << entry.path().filename().string() << ": " << bad << " of "
                << read.sequence.frames.size() << " frames fold\n";
      folded += bad;
      ++streams;
    }
    std::cout << h.name << ": " << folded << " of " << frames << " corpus frames fold\n";
    EXPECT_GE(streams, 6);
    EXPECT_LE(folded, budgetOf(h.name).corpusFrames) << h.name;
  }
}

// The frown that tore the glabella open (all three brow points lowered to their limit, both
// brows squeezed as far as the table goes): with the brow FAPs spilling into the skin between
// brow and lid it folds nothing on the built-in face, and a brow raise to the limit neither.
TEST(Folds, BrowsLoweredAndSqueezedFoldNothingOnTheBuiltInFace)
{
  Head& h = heads().front();
  std::map<int, double> frown;
  for (const char* name : {"raise_l_i_eyebrow", "raise_r_i_eyebrow", "raise_l_m_eyebrow",
                           "raise_r_m_eyebrow", "raise_l_o_eyebrow", "raise_r_o_eyebrow"})
    frown[*sfae::fapByName(name)] = -300;
  std::map<int, double> raise = frown;
  for (auto& [n, v] : raise)
    v = 450;
  frown[*sfae::fapByName("squeeze_l_eyebrow")] = 150;
  frown[*sfae::fapByName("squeeze_r_eyebrow")] = 150;
  EXPECT_EQ(foldsOf(h, frameOf(frown)).total(), 0) << foldsOf(h, frameOf(frown)).summary();
  EXPECT_EQ(foldsOf(h, frameOf(raise)).total(), 0) << foldsOf(h, frameOf(raise)).summary();
}

// Past its anatomical limit a value saturates: the feature point never goes beyond the limit,
// and more is never less.
TEST(Folds, LargeValuesSaturateAtTheAnatomicalLimit)
{
  Head& h = heads().front();
  const sfae::FapInfo& f = sfae::fap(6); // stretch_l_cornerlip, limit 250 MW
  const vtkIdType v = fpVertex(h.neutral, f.featurePoint);
  ASSERT_GE(v, 0);
  const double unit = fapuUnit(h.neutral, f.unit);
  double last = 0;
  for (double value : {100.0, 250.0, 400.0, 600.0, 6000.0})
  {
    h.pipeline->setFrame(frameOf({{f.number, value}}));
    double a[3], b[3];
    h.pipeline->update()->GetPoint(v, a);
    h.neutral->GetPoint(v, b);
    const double moved = a[0] - b[0];
    EXPECT_LE(moved, 250 * unit * 1.001) << value;
    EXPECT_GE(moved, last) << value;
    if (value == 100.0)
    {
      EXPECT_NEAR(moved, 100 * unit, 0.01 * 100 * unit) << "exact below the knee";
    }
    last = moved;
  }
  EXPECT_GT(last, 0.95 * 250 * unit) << "far past the limit it reaches the limit";
}

// A brow lowered alone goes as deep as anger takes it (250 ENS, data/influence.json); squeezed
// towards the midline as well it stops at 100 ENS (coupled_limits), the deeper the squeeze the
// higher, and every step of the way folds nothing, on every head.
TEST(Folds, ABrowSqueezedAsWellStopsHigher)
{
  const int brow = *sfae::fapByName("raise_l_i_eyebrow");
  const int squeeze = *sfae::fapByName("squeeze_l_eyebrow");
  for (Head& h : heads())
  {
    double last = std::numeric_limits<double>::infinity();
    for (double q : {0.0, 10.0, 30.0, 50.0, 80.0, 150.0})
    {
      const auto frame = frameOf({{brow, -1000}, {squeeze, q}});
      h.pipeline->setFrame(frame);
      auto* applied =
          vtkDoubleArray::SafeDownCast(h.pipeline->update()->GetFieldData()->GetArray("FAPValues"));
      ASSERT_NE(applied, nullptr);
      const double depth = -applied->GetValue(brow - 1); // ENS units lowered, as applied
      if (q == 0.0) EXPECT_GT(depth, 0.95 * 250) << h.name;
      if (q >= 80.0) EXPECT_LT(depth, 1.001 * 100) << h.name << " squeeze " << q;
      EXPECT_LE(depth, last + 1e-9) << h.name << " squeeze " << q;
      last = depth;
      EXPECT_EQ(foldsOf(h, frame).total(), 0)
          << h.name << " squeeze " << q << ": " << foldsOf(h, frame).summary();
    }
  }
}

// Every expression (FAP 2) and viseme (FAP 1) at full intensity, every blend of two expressions
// and of two visemes, and every expression spoken with every viseme fold nothing on any head,
// but for the frames listed here (examples/docs/folds.md): a new fold
// fails, and so does a listed frame that no longer folds (take it off the list).
TEST(Folds, EveryExpressionVisemeAndBlendOfTwo)
{
  const std::map<std::string, std::set<std::string>> known = {
      {"built-in face", {"expressions 2+4", "expression 6 with viseme 10"}},
      {"ICT head", {}}}; // anger spoken with E folded until the furrow's K1 went 2.2 -> 0.9
  auto expression = [](int e1, int e2)
  {
    sfae::FapFrame f;
    f.expression = {e1, 63, e2, e2 ? 63 : 0};
    f.markSent(2);
    return f;
  };
  auto viseme = [](sfae::FapFrame f, int v1, int v2)
  {
    f.viseme = {v1, v2, v2 ? 32 : 63};
    f.markSent(1);
    return f;
  };
  for (Head& h : heads())
  {
    int frames = 0, folded = 0;
    auto check = [&](const sfae::FapFrame& f, const std::string& what)
    {
      ++frames;
      const sfae::FoldReport r = foldsOf(h, f);
      const bool listed = known.count(h.name) && known.at(h.name).count(what);
      if (r.total() == 0)
      {
        EXPECT_FALSE(listed) << h.name << ", " << what << " no longer folds: take it off the list";
        return;
      }
      ++folded;
      std::cout << h.name << ", " << what << ": " << r.summary() << "\n";
      EXPECT_TRUE(listed) << h.name << ", " << what << ": " << r.summary();
    };
    for (int e1 = 1; e1 < sfae::kNumExpressions; ++e1)
      for (int e2 = 0; e2 < sfae::kNumExpressions; ++e2)
        if (e2 == 0 || e2 > e1)
          check(expression(e1, e2), "expressions " + std::to_string(e1) + "+" + std::to_string(e2));
    for (int v1 = 1; v1 < sfae::kNumVisemes; ++v1)
      for (int v2 = 0; v2 < sfae::kNumVisemes; ++v2)
        if (v2 == 0 || v2 > v1)
          check(viseme(sfae::FapFrame{}, v1, v2),
                "visemes " + std::to_string(v1) + "+" + std::to_string(v2));
    for (int e = 1; e < sfae::kNumExpressions; ++e)
      for (int v = 1; v < sfae::kNumVisemes; ++v)
        check(viseme(expression(e, 0), v, 0),
              "expression " + std::to_string(e) + " with viseme " + std::to_string(v));
    std::cout << h.name << ": " << folded << " of " << frames
              << " expression and viseme frames fold\n";
  }
}

// The visemes look like their sounds, on every head (measured at the lip feature points, in
// MNS0 so the figures fit any face): the lips closed for p b m, the lower lip tucked under the
// upper teeth for f v, the lips rounded and pushed forward for o u, the mouth open for a.
TEST(Folds, VisemesShapeTheLipsAsTheirSoundsDo)
{
  auto visemeFrame = [](const char* name)
  {
    sfae::FapFrame f;
    f.viseme = {sfae::visemeByName(name).value(), 0, 63};
    f.markSent(1);
    return f;
  };
  for (Head& h : heads())
  {
    const double mns0 = fapuUnit(h.neutral, sfae::FapUnit::MNS) * 1024;
    auto at = [&](vtkPolyData* pd, int code) { return sfaetest::featurePointPosition(pd, code); };
    auto pose = [&](const char* name)
    {
      h.pipeline->setFrame(visemeFrame(name));
      vtkNew<vtkPolyData> out;
      out->DeepCopy(h.pipeline->update());
      return vtkSmartPointer<vtkPolyData>(out.Get());
    };
    const sfaetest::P3 top0 = at(h.neutral, 202), bottom0 = at(h.neutral, 203);
    const double width0 = std::abs(at(h.neutral, 804)[0] - at(h.neutral, 803)[0]);
    // p b m: the inner lips meet (within 1 mm of their gap at rest) and do not cross.
    auto pp = pose("PP");
    const double ppGap = at(pp, 202)[1] - at(pp, 203)[1];
    EXPECT_LT(std::abs(ppGap - (top0[1] - bottom0[1])), 0.1) << h.name << " PP gap " << ppGap;
    EXPECT_EQ(foldsOf(h, visemeFrame("PP")).crossedLipPairs, 0) << h.name;
    // f v: the lower lip goes up and back, under the upper lip.
    auto ff = pose("FF");
    EXPECT_GT(at(ff, 203)[1] - bottom0[1], 0.0) << h.name << " FF lower lip up";
    EXPECT_LT(at(ff, 203)[2], at(ff, 202)[2] - 0.05 * mns0) << h.name << " FF lower lip behind";
    // o u: narrower and forward.
    auto ou = pose("ou");
    const double widthOu = std::abs(at(ou, 804)[0] - at(ou, 803)[0]);
    EXPECT_LT(widthOu, 0.85 * width0) << h.name << " ou width";
    EXPECT_GT(at(ou, 801)[2] - at(h.neutral, 801)[2], 0.05 * mns0) << h.name << " ou forward";
    // a: open by more than half MNS0 between the inner lips.
    auto aa = pose("aa");
    EXPECT_GT(at(aa, 202)[1] - at(aa, 203)[1], 0.5 * mns0) << h.name << " aa opening";
    std::cout << h.name << ": PP inner gap " << ppGap << " cm (rest " << top0[1] - bottom0[1]
              << "), FF lower lip " << at(ff, 203)[1] - bottom0[1] << " cm up and "
              << at(ff, 202)[2] - at(ff, 203)[2] << " cm behind the upper, ou width "
              << widthOu / width0 << " of rest and " << at(ou, 801)[2] - at(h.neutral, 801)[2]
              << " cm forward, aa opening " << at(aa, 202)[1] - at(aa, 203)[1] << " cm\n";
  }
}

// With every filter on (auxiliary deformations, furrows, wrinkles, head pose), each
// translational FAP alone still moves its feature point's vertex by value x FAPU within 1 %.
TEST(Folds, ConformanceWithEveryFilterOn)
{
  Head& h = heads().front();
  int checked = 0;
  for (const sfae::FapInfo& f : sfae::fapTable())
  {
    if (f.kind != sfae::FapKind::Translation) continue;
    const vtkIdType v = fpVertex(h.neutral, f.featurePoint);
    if (v < 0) continue; // a feature point that is no vertex (checked by the filter's own tests)
    for (double value :
         {sfae::test::conformanceValue(f, 0.25), sfae::test::conformanceValue(f, 0.25, -1)})
    {
      if (value == 0) continue;
      // Backwards into the teeth the lips stop at the teeth (the collision rule).
      if ((f.name == "push_b_lip" || f.name == "push_t_lip") && value < 0) continue;
      h.pipeline->setFrame(frameOf({{f.number, value}}));
      vtkPolyData* out = h.pipeline->update();
      double a[3], b[3];
      out->GetPoint(v, a);
      h.neutral->GetPoint(v, b);
      const double amount = value * fapuUnit(h.neutral, f.unit);
      const double expected[3] = {amount * f.direction.x, amount * f.direction.y,
                                  amount * f.direction.z};
      const bool lid = f.featurePoint / 100 == 3;
      const bool jaw = f.number == 3;
      for (int c = 0; c < 3; ++c)
      {
        if ((lid && c == 2) || (jaw && c != 1)) continue; // lids slide over the eyeball
        EXPECT_NEAR(a[c] - b[c], jaw ? -amount * (c == 1) : expected[c], 0.01 * std::abs(amount))
            << f.name << " = " << value << ", axis " << c;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 80);
}

// Only the FAPs of one feature are solved together where their areas overlap
// (influence.json "overlap_groups"): a puff of 10 sent on the way to a wide smile used to hold
// its cheek point against the stretched corners' pull, pulling the cheek back by up to 0.45 cm
// on the ICT head and folding the lip corners. Now the puff adds to what the corners do.
TEST(Folds, ASmallPuffDoesNotHoldTheCheekAgainstAStretchedMouth)
{
  std::map<int, double> smile;
  for (const char* name : {"stretch_l_cornerlip", "stretch_r_cornerlip", "stretch_l_cornerlip_o",
                           "stretch_r_cornerlip_o"})
    smile[*sfae::fapByName(name)] = 579;
  for (const char* name :
       {"raise_l_cornerlip", "raise_r_cornerlip", "raise_l_cornerlip_o", "raise_r_cornerlip_o"})
    smile[*sfae::fapByName(name)] = 590;
  std::map<int, double> puffed = smile;
  puffed[*sfae::fapByName("puff_l_cheek")] = 10;
  puffed[*sfae::fapByName("puff_r_cheek")] = 10;
  for (Head& h : heads())
  {
    const vtkIdType cheek = fpVertex(h.neutral, 501);
    ASSERT_GE(cheek, 0) << h.name;
    h.pipeline->setFrame(frameOf(smile));
    double a[3], b[3];
    h.pipeline->update()->GetPoint(cheek, a);
    const sfae::FoldReport r = foldsOf(h, frameOf(puffed));
    h.pipeline->update()->GetPoint(cheek, b);
    EXPECT_EQ(r.total(), 0) << h.name << ": " << r.summary();
    // The puff's own 10 ES units are 0.06 cm on these heads; its point stays where the corners
    // put it, give or take that.
    const double moved = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                   (a[2] - b[2]) * (a[2] - b[2]));
    EXPECT_LT(moved, 0.12) << h.name;
  }
}
