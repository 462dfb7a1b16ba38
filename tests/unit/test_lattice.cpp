// The paper's flat test lattice (vtkSFAELatticeSource, data/lattice.json) through SFAE's own
// filters: the grid it promises, eq. 3 of the paper exactly on flat skin, eq. 2 exactly on the
// zone-B side of the furrow line, wrinkles that tilt normals only and only on the bulge, and the
// command line's --lattice.
#include "cli_runner.h"
#include "sfaeMath.h"

#include "sfaeDataPath.h"
#include "sfaeFacePipeline.h"
#include "vtkSFAELatticeSource.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace
{

// data/lattice.json and data/lattice/*.json, as documented there.
constexpr int kCells = 40;
constexpr double kSize = 8.0, kStep = kSize / kCells;
constexpr double kLineY = -0.8;       // the furrow row
constexpr double kCornerY = -1.6;     // 8.3
constexpr double kPushRadius = 2.5;   // push_b_lip around 2.3 at the origin
constexpr double kCornerRadius = 3.5; // raise_l_cornerlip_o around 8.3
constexpr double kFurrowRadius = 4.0, kK1 = 3.0, kK2 = 0.8;
constexpr int kPushBLip = 16, kRaiseLCornerlipO = 59;

double raisedCosine(double d)
{
  return d < 1 ? 0.5 * (1 + std::cos(sfae::kPi * d)) : 0.0;
}

struct Vec
{
  double x, y, z;
};
Vec tuple(vtkDataArray* a, vtkIdType i)
{
  double v[3];
  a->GetTuple(i, v);
  return {v[0], v[1], v[2]};
}
vtkDataArray* pointArray(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetPointData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a;
}

TEST(LatticeSource, IsTheDocumentedFlatGridWithTheModelContract)
{
  vtkNew<vtkSFAELatticeSource> source;
  source->Update();
  vtkPolyData* pd = source->GetOutput();
  ASSERT_EQ(pd->GetNumberOfPoints(), (kCells + 1) * (kCells + 1));
  ASSERT_EQ(pd->GetNumberOfPolys(), 2 * kCells * kCells);
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  vtkDataArray* area = pointArray(pd, "SpecificArea");
  vtkDataArray* row = pointArray(pd, "ForeheadRow");
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    ASSERT_EQ(p[2], 0.0);
    ASSERT_NEAR(tuple(normals, i).z, 1.0, 1e-6);
    const bool above = p[1] > kLineY + 0.5 * kStep;
    EXPECT_EQ(area->GetComponent(i, 0), above ? 1 : 0) << p[1];
    EXPECT_EQ(row->GetComponent(i, 0), above ? std::lround((p[1] - kLineY) / kStep) : -1);
  }
  vtkFieldData* fd = pd->GetFieldData();
  ASSERT_NE(fd->GetAbstractArray("SpecificAreaNames"), nullptr);
  vtkDataArray* line = fd->GetArray("FurrowLine");
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(line->GetNumberOfTuples(), kCells + 1);
  for (vtkIdType k = 0; k < line->GetNumberOfTuples(); ++k)
  {
    double p[3];
    pd->GetPoint(static_cast<vtkIdType>(line->GetComponent(k, 0)), p);
    EXPECT_NEAR(p[1], kLineY, 1e-6);
  }
  EXPECT_EQ(source->GetCalibrationFile("furrows"), sfae::dataFile("lattice/furrows.json"));
  EXPECT_TRUE(source->GetCalibrationFile("nonsense").empty());
}

TEST(LatticeSource, ABadParameterFileIsAnErrorWithItsLine)
{
  const auto dir = sfae::test::scratchDir("lattice_bad");
  const auto file = (dir / "lattice.json").string();
  std::ifstream in(sfae::dataFile("lattice.json"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"cells\": 40");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "\"cells\": 1");
  std::ofstream(file) << text;
  try
  {
    sfae::FacePipeline::onLattice(file);
    FAIL() << "a one-cell lattice was accepted";
  }
  catch (const std::runtime_error& e)
  {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cells"), std::string::npos) << msg;
  }
}

// Figs. 16-18: push_b_lip moves every vertex by W(d) x value x FAPU along z, d its distance to
// 2.3 over the radius: the paper's eq. 3 with W'k = 1, nothing else.
TEST(Lattice, AnAreaOfInfluenceIsEquationThreeExactly)
{
  auto p = sfae::FacePipeline::onLattice();
  for (double value : {256.0, 512.0, 1024.0})
  {
    p->reset();
    p->setFap(kPushBLip, value);
    vtkPolyData* out = p->update();
    vtkDataArray* neutral = pointArray(out, "NeutralPoints");
    int moved = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const Vec n = tuple(neutral, i);
      double q[3];
      out->GetPoint(i, q);
      const double d = std::hypot(n.x, n.y) / kPushRadius;
      const double expected = raisedCosine(d) * value / 1024.0;
      ASSERT_NEAR(q[2], expected, 2e-6) << "vertex " << i << " at d = " << d;
      ASSERT_NEAR(q[0], n.x, 1e-6);
      ASSERT_NEAR(q[1], n.y, 1e-6);
      moved += q[2] > 1e-9;
    }
    // The disc of radius 2.5 cm on a 0.2 cm grid: about pi 12.5^2 vertices.
    EXPECT_GT(moved, 400);
    EXPECT_LT(moved, 520);
  }
}

// Figs. 21-23: zone A (the line and below) moves by eq. 3 and does not rise; zone B rises along
// the normal by |dx| K1 W(d) (1 - exp(-d'/K2)), d = distance to 8.3 over the furrow radius,
// d' = distance to the line.
TEST(Lattice, TheBulgeIsEquationTwoExactlyAndOnlyAboveTheLine)
{
  auto p = sfae::FacePipeline::onLattice();
  p->setWrinklesEnabled(false);
  p->setFap(kRaiseLCornerlipO, 800);
  vtkPolyData* out = p->update();
  vtkDataArray* neutral = pointArray(out, "NeutralPoints");
  vtkDataArray* bulge = pointArray(out, "FurrowBulge");
  double highest = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const Vec n = tuple(neutral, i);
    double q[3];
    out->GetPoint(i, q);
    const double dCorner = std::hypot(n.x, n.y - kCornerY);
    const double dy = raisedCosine(dCorner / kCornerRadius) * 800 / 1024.0;
    ASSERT_NEAR(q[1] - n.y, dy, 2e-6) << "eq. 3 along y at vertex " << i;
    const double dLine = n.y - kLineY;
    double h = 0;
    if (dLine > 1e-6)
      h = dy * kK1 * raisedCosine(dCorner / kFurrowRadius) * (1 - std::exp(-dLine / kK2));
    ASSERT_NEAR(bulge->GetComponent(i, 0), h, 2e-5) << "vertex " << i << " at y " << n.y;
    ASSERT_NEAR(q[2], h, 2e-5);
    highest = std::max(highest, h);
  }
  EXPECT_GT(highest, 0.3); // cm: a bulge one can see
}

// Figs. 25-27: the wrinkles tilt normals, never points, and only where the skin bulges; with
// the FAP at 0 there is neither.
TEST(Lattice, WrinklesLieOnTheBulgeAndMoveNoPoint)
{
  auto with = sfae::FacePipeline::onLattice();
  auto without = sfae::FacePipeline::onLattice();
  without->setWrinklesEnabled(false);
  for (auto* p : {with.get(), without.get()})
    p->setFap(kRaiseLCornerlipO, 800);
  vtkPolyData* a = with->update();
  vtkPolyData* b = without->update();
  vtkDataArray* bulge = pointArray(a, "FurrowBulge");
  vtkDataArray* na = a->GetPointData()->GetNormals();
  vtkDataArray* nb = b->GetPointData()->GetNormals();
  int tilted = 0;
  double largest = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double pa[3], pb[3];
    a->GetPoint(i, pa);
    b->GetPoint(i, pb);
    ASSERT_EQ(pa[0], pb[0]);
    ASSERT_EQ(pa[1], pb[1]);
    ASSERT_EQ(pa[2], pb[2]);
    const Vec u = tuple(na, i), v = tuple(nb, i);
    // atan2 of |u x v| and u.v: acos near 1 would turn float rounding into hundredths of a degree.
    const double cx = u.y * v.z - u.z * v.y, cy = u.z * v.x - u.x * v.z, cz = u.x * v.y - u.y * v.x;
    const double angle =
        std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), u.x * v.x + u.y * v.y + u.z * v.z) *
        180 / sfae::kPi;
    if (bulge->GetComponent(i, 0) <= 0)
      ASSERT_LT(angle, 1e-3) << "a wrinkle off the bulge at vertex " << i;
    tilted += angle > 1;
    largest = std::max(largest, angle);
  }
  EXPECT_GT(tilted, 40);
  EXPECT_GT(largest, 10); // degrees: bands Gouraud shading shows

  auto neutral = sfae::FacePipeline::onLattice();
  vtkPolyData* n = neutral->update();
  vtkDataArray* nn = n->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < n->GetNumberOfPoints(); ++i)
    ASSERT_NEAR(tuple(nn, i).z, 1.0, 1e-6);
}

TEST(Lattice, TheCommandLineRunsOnIt)
{
  const auto ok = sfae::test::runSfae("check --lattice --set raise_l_cornerlip_o=1000");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("0 fold"), std::string::npos) << ok.out;
  const auto dir = sfae::test::scratchDir("lattice_cli");
  const auto mesh = (dir / "lattice.vtp").string();
  const auto exported = sfae::test::runSfae("export --lattice --set push_b_lip=512 --out " + mesh);
  EXPECT_EQ(exported.status, 0) << exported.err;
  EXPECT_TRUE(std::filesystem::exists(mesh));
  const auto both = sfae::test::runSfae("check --lattice --params data/face.json --set 16=1");
  EXPECT_NE(both.status, 0);
  EXPECT_NE(both.err.find("--lattice is a model of its own"), std::string::npos) << both.err;
}
} // namespace
