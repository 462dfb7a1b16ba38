// The pipeline's stages reuse output arrays of earlier frames (sfaeArrayRecycler.h): they must
// never write an array a consumer still holds, and they must reuse the ones nobody holds, which
// is the point of recycling (no fresh pages every frame).
#include "sfaeFacePipeline.h"
#include "sfaeMpeg4Tables.h"

#include <gtest/gtest.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkWeakPointer.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace
{
sfae::FapFrame pose(double k)
{
  // Every stage at work: the jaw, a lip corner (furrow), the brow (wrinkles), the head.
  sfae::FapFrame f;
  for (const auto& [name, value] : {std::pair<const char*, double>{"open_jaw", 200},
                                    {"stretch_l_cornerlip", 150},
                                    {"raise_l_i_eyebrow", 120},
                                    {"head_pitch", 30000}})
    f.set(*sfae::fapByName(name), value * k);
  return f;
}

TEST(ArrayRecycler, AnOutputACallerKeepsIsNeverOverwritten)
{
  sfae::FacePipeline pipeline;
  pipeline.setFrame(pose(1));
  vtkNew<vtkPolyData> kept;
  kept->ShallowCopy(pipeline.update()); // shares the arrays, as a consumer holding a frame does
  vtkNew<vtkPolyData> expected;
  expected->DeepCopy(kept);
  for (int k = 2; k <= 6; ++k)
  {
    pipeline.setFrame(pose(k % 2 ? 0.3 : 0.8));
    pipeline.update();
  }
  const vtkIdType n = expected->GetNumberOfPoints();
  ASSERT_EQ(kept->GetNumberOfPoints(), n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double a[3], b[3];
    kept->GetPoint(i, a);
    expected->GetPoint(i, b);
    ASSERT_EQ(a[0], b[0]);
    ASSERT_EQ(a[1], b[1]);
    ASSERT_EQ(a[2], b[2]);
  }
  for (const char* name : {"Normals", "Displacement"})
  {
    auto* a = kept->GetPointData()->GetArray(name);
    auto* b = expected->GetPointData()->GetArray(name);
    ASSERT_TRUE(a && b) << name;
    for (vtkIdType v = 0; v < b->GetNumberOfValues(); ++v)
      ASSERT_EQ(a->GetVariantValue(v).ToDouble(), b->GetVariantValue(v).ToDouble()) << name;
  }
}

TEST(ArrayRecycler, ArraysNobodyHoldsAreReused)
{
  // Weak pointers: a freed array's address may come back from malloc, its object may not stay
  // alive. Recycled, every frame's points array is still alive and they are few.
  sfae::FacePipeline pipeline;
  std::vector<vtkWeakPointer<vtkDataArray>> seen;
  for (int k = 0; k < 8; ++k)
  {
    pipeline.setFrame(pose(k % 2 ? 0.4 : 0.9));
    seen.emplace_back(pipeline.update()->GetPoints()->GetData());
  }
  std::vector<vtkDataArray*> alive;
  for (const auto& w : seen)
  {
    ASSERT_NE(w.GetPointer(), nullptr) << "a frame's points array was freed, not recycled";
    alive.push_back(w.GetPointer());
  }
  std::sort(alive.begin(), alive.end());
  EXPECT_LE(std::unique(alive.begin(), alive.end()) - alive.begin(), 3)
      << "output points were allocated afresh in most frames";
}

TEST(ArrayRecycler, ReusedArraysStillChangeThePictureEveryFrame)
{
  // A reused array must carry a new modification time, or mappers would not upload it.
  sfae::FacePipeline pipeline;
  pipeline.setFrame(pose(0.2));
  vtkMTimeType last = pipeline.update()->GetPoints()->GetData()->GetMTime();
  for (int k = 0; k < 6; ++k)
  {
    pipeline.setFrame(pose(k % 2 ? 0.2 : 0.7));
    const vtkMTimeType now = pipeline.update()->GetPoints()->GetData()->GetMTime();
    EXPECT_GT(now, last);
    last = now;
  }
}
} // namespace
