// The effects filters on the built-in face behind the real FAP deform filter: the chain of the
// engine (deform -> auxiliary -> furrow -> normals -> wrinkle), checked where the synthetic patch
// cannot say anything (the face's own areas, lines and forehead grid), plus the per-frame cost.
#include "vtkSFAEAuxiliaryDeformFilter.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEFurrowFilter.h"
#include "vtkSFAEPointNormals.h"
#include "vtkSFAEWrinkleFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace
{

struct Chain
{
  vtkNew<vtkSFAEFaceSource> face;
  vtkNew<vtkSFAEFapDeformFilter> deform;
  vtkNew<vtkSFAEAuxiliaryDeformFilter> aux;
  vtkNew<vtkSFAEFurrowFilter> furrow;
  vtkNew<vtkSFAEPointNormals> normals;
  vtkNew<vtkSFAEWrinkleFilter> wrinkle;
  Chain()
  {
    deform->SetInputConnection(face->GetOutputPort());
    aux->SetInputConnection(deform->GetOutputPort());
    furrow->SetInputConnection(aux->GetOutputPort());
    normals->SetInputConnection(furrow->GetOutputPort());
    wrinkle->SetInputConnection(normals->GetOutputPort());
  }
  vtkSmartPointer<vtkPolyData> run(const std::vector<std::pair<int, double>>& faps)
  {
    deform->ResetFaps();
    for (const auto& [n, v] : faps)
      deform->SetFap(n, v);
    wrinkle->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(wrinkle->GetOutput());
    return out;
  }
};

std::vector<std::pair<int, double>> smile(double s)
{
  return {{12, 180 * s}, {13, 180 * s}, {59, 200 * s}, {60, 200 * s},
          {6, 90 * s},   {7, 90 * s},   {53, 110 * s}, {54, 110 * s}};
}

int areaId(vtkPolyData* pd, const std::string& name)
{
  auto* names =
      vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  for (vtkIdType i = 0; names && i < names->GetNumberOfValues(); ++i)
    if (names->GetValue(i) == name) return static_cast<int>(i);
  return -1;
}

// Largest FurrowBulge over the vertices of an area.
double maxBulge(vtkPolyData* pd, const std::string& area)
{
  vtkDataArray* areas = pd->GetPointData()->GetArray("SpecificArea");
  vtkDataArray* bulge = pd->GetPointData()->GetArray("FurrowBulge");
  const int id = areaId(pd, area);
  double m = 0;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    if (static_cast<int>(areas->GetComponent(i, 0)) == id)
      m = std::max(m, bulge->GetComponent(i, 0));
  return m;
}

} // namespace

TEST(FurrowOnTheFace, SmileCreasesBothNasolabialLines)
{
  Chain chain;
  auto out = chain.run(smile(1.0));
  ASSERT_NE(out->GetPointData()->GetArray("FurrowBulge"), nullptr);
  for (const char* side : {"_l", "_r"})
  {
    EXPECT_EQ(maxBulge(out, std::string("nasolabial_inner") + side), 0.0) << side;
    EXPECT_GT(maxBulge(out, std::string("nasolabial_outer") + side), 0.15) << side;
    EXPECT_GT(maxBulge(out, std::string("cheek") + side), 0.05) << side;
  }
  // Symmetric face, symmetric smile.
  EXPECT_NEAR(maxBulge(out, "nasolabial_outer_l"), maxBulge(out, "nasolabial_outer_r"),
              0.05 * maxBulge(out, "nasolabial_outer_l"));
  // The face's own line field arrays and the area boundary tell the same story.
  vtkNew<vtkSFAEFurrowFilter> fromAreas;
  auto stripped = vtkSmartPointer<vtkPolyData>::New();
  stripped->ShallowCopy(chain.aux->GetOutput());
  stripped->GetFieldData()->RemoveArray("NasolabialLineL");
  stripped->GetFieldData()->RemoveArray("NasolabialLineR");
  fromAreas->SetInputData(stripped);
  fromAreas->Update();
  const double a = maxBulge(chain.furrow->GetOutput(), "nasolabial_outer_l");
  const double b = maxBulge(fromAreas->GetOutput(), "nasolabial_outer_l");
  std::cout << "largest zone-B bulge: line field " << a << " cm, area boundary " << b << " cm\n";
  EXPECT_NEAR(a, b, 0.35 * a);
}

TEST(FurrowOnTheFace, GrowsWithTheSmileAndIsPrecomputedOnce)
{
  Chain chain;
  double previous = 0;
  for (double s : {0.25, 0.5, 1.0, 1.5})
  {
    const double b = maxBulge(chain.run(smile(s)), "nasolabial_outer_l");
    EXPECT_GT(b, previous) << "smile " << s;
    previous = b;
  }
  EXPECT_EQ(maxBulge(chain.run({}), "nasolabial_outer_l"), 0.0);
  EXPECT_EQ(chain.furrow->GetPrecomputeCount(), 1);
  EXPECT_EQ(chain.aux->GetPrecomputeCount(), 1);

  // Per-frame cost of the three effects filters on the built-in face (reported, not asserted:
  // the machine is shared).
  const int frames = 30;
  double ms[3] = {0, 0, 0};
  for (int f = 0; f < frames; ++f)
  {
    chain.deform->SetFap(12, 100 + f);
    chain.deform->SetFap(31, 100 + f);
    chain.deform->Update();
    vtkAlgorithm* filters[3] = {chain.aux, chain.furrow, chain.wrinkle};
    for (int k = 0; k < 3; ++k)
    {
      const auto t0 = std::chrono::steady_clock::now();
      filters[k]->Update();
      ms[k] +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (k == 1) chain.normals->Update();
    }
  }
  std::cout << chain.face->GetOutput()->GetNumberOfPoints() << " points, ms per frame: auxiliary "
            << ms[0] / frames << ", furrow " << ms[1] / frames << ", wrinkle " << ms[2] / frames
            << "\n";
  EXPECT_EQ(chain.wrinkle->GetPrecomputeCount(), 1);
}

TEST(WrinkleOnTheFace, RaisedBrowsTiltTheForeheadNormalsOnly)
{
  Chain chain;
  auto raised = chain.run({{31, 250}, {32, 250}, {33, 250}, {34, 250}, {35, 200}, {36, 200}});
  vtkDataArray* rows = raised->GetPointData()->GetArray("ForeheadRow");
  vtkDataArray* us = raised->GetPointData()->GetArray("ForeheadU");
  // Same frame with the wrinkles off: the points must be identical, the normals differ on the
  // forehead only, on both sides.
  chain.wrinkle->SetAmplitudeScale(0);
  chain.wrinkle->Update();
  vtkPolyData* flat = chain.wrinkle->GetOutput();
  int changedLeft = 0, changedRight = 0, changedElsewhere = 0;
  for (vtkIdType i = 0; i < raised->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3], n[3], m[3];
    raised->GetPoint(i, p);
    flat->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "vertex " << i << " moved";
    raised->GetPointData()->GetNormals()->GetTuple(i, n);
    flat->GetPointData()->GetNormals()->GetTuple(i, m);
    if (n[0] == m[0] && n[1] == m[1] && n[2] == m[2]) continue;
    if (rows->GetComponent(i, 0) < 0)
      ++changedElsewhere;
    else if (us->GetComponent(i, 0) > 0)
      ++changedLeft;
    else
      ++changedRight;
  }
  std::cout << "wrinkled normals: left " << changedLeft << ", right " << changedRight << "\n";
  EXPECT_EQ(changedElsewhere, 0);
  EXPECT_GT(changedLeft, 50);
  EXPECT_GT(changedRight, 50);
}
