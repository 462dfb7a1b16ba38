// vtkSFAEHeadPoseFilter: signs of §8, composition order, the neck blend, normals rotated with
// the points, driven through the FAPValues field of vtkSFAEFapDeformFilter.
#include "test_fap_deform_util.h"
#include "vtkSFAEHeadPoseFilter.h"

#include <gtest/gtest.h>

#include <vtkDoubleArray.h>
#include <vtkMath.h>
#include <vtkNew.h>

using namespace sfaetest;

namespace
{
vtkPolyData* face()
{
  static vtkSmartPointer<vtkPolyData> model = makeFace();
  return model;
}

// The face with a FAPValues field holding head pitch/yaw/roll (AU).
vtkSmartPointer<vtkPolyData> posed(double pitch, double yaw, double roll, double fade = 5.0)
{
  auto in = vtkSmartPointer<vtkPolyData>::New();
  in->ShallowCopy(face());
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(face()->GetFieldData());
  vtkNew<vtkDoubleArray> values;
  values->SetName("FAPValues");
  values->SetNumberOfTuples(68);
  values->Fill(0);
  values->SetValue(47, pitch);
  values->SetValue(48, yaw);
  values->SetValue(49, roll);
  fd->AddArray(values);
  in->SetFieldData(fd);
  vtkNew<vtkSFAEHeadPoseFilter> head;
  head->SetNeckFadeLength(fade);
  head->SetInputData(in);
  head->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(head->GetOutput());
  return out;
}
} // namespace

TEST(HeadPose, SignsFollowTheStandard)
{
  const P3 nose = featurePointPosition(face(), 903), top = featurePointPosition(face(), 1101);
  auto pitch = posed(10000, 0, 0);
  EXPECT_LT(featurePointPosition(pitch, 903)[1], nose[1] - 0.05) << "positive pitch nods down";
  auto yaw = posed(0, 10000, 0);
  EXPECT_GT(featurePointPosition(yaw, 903)[0], nose[0] + 0.05) << "positive yaw turns to +x";
  auto roll = posed(0, 0, 10000);
  EXPECT_LT(featurePointPosition(roll, 1101)[0], top[0] - 0.05)
      << "positive roll: top to the right";
  // 7.1 itself never moves.
  EXPECT_LT(distance(featurePointPosition(pitch, 701), featurePointPosition(face(), 701)), 1e-6);
}

TEST(HeadPose, RotatesByTheComposedMatrixAboveTheSpine)
{
  const double pitch = 0.15, yaw = -0.3, roll = 0.2;
  auto out = posed(pitch / 1e-5, yaw / 1e-5, roll / 1e-5);
  double m[3][3];
  vtkSFAEHeadPoseFilter::RotationMatrix(pitch, yaw, roll, m);
  // R = Ry Rx Rz: check it is really that product (roll first).
  const double cz = std::cos(roll), sz = std::sin(roll), cx = std::cos(pitch), sx = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double rz[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
  const double rx[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
  const double ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
  double t[3][3], expected[3][3];
  vtkMath::Multiply3x3(rx, rz, t);
  vtkMath::Multiply3x3(ry, t, expected);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(m[i][j], expected[i][j], 1e-12);
  const P3 c = featurePointPosition(face(), 701);
  vtkDataArray* n0 = face()->GetPointData()->GetNormals();
  vtkDataArray* n1 = out->GetPointData()->GetNormals();
  ASSERT_NE(n1, nullptr);
  int checked = 0;
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); i += 7)
  {
    P3 p, q;
    face()->GetPoint(i, p.data());
    out->GetPoint(i, q.data());
    if (p[1] < c[1]) continue; // the neck blends
    const double r[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    for (int a = 0; a < 3; ++a)
      ASSERT_NEAR(q[a], c[a] + m[a][0] * r[0] + m[a][1] * r[1] + m[a][2] * r[2], 1e-4);
    const double* nn = n0->GetTuple3(i);
    const double na[3] = {nn[0], nn[1], nn[2]};
    const double* nb = n1->GetTuple3(i);
    for (int a = 0; a < 3; ++a)
      ASSERT_NEAR(nb[a], m[a][0] * na[0] + m[a][1] * na[1] + m[a][2] * na[2], 1e-5);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(HeadPose, NeckFadesToStill)
{
  const P3 c = featurePointPosition(face(), 701), chin = featurePointPosition(face(), 201);
  auto out = posed(0, 20000, 0, 3.0);
  double lowMotion = 0, midMotion = -1;
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); ++i)
  {
    P3 p, q;
    face()->GetPoint(i, p.data());
    out->GetPoint(i, q.data());
    // the neck: below the chin (the head's lower edge is nowhere lower) and the fade
    if (p[1] < std::min(c[1] - 3.0, chin[1] - 1e-3))
      lowMotion = std::max(lowMotion, distance(p, q));
    if (p[1] < c[1] - 1.0 && p[1] > c[1] - 2.0) midMotion = std::max(midMotion, distance(p, q));
  }
  EXPECT_EQ(lowMotion, 0.0) << "below the fade the neck is still";
  EXPECT_GT(midMotion, 0.0) << "inside the fade it turns partly";
}

// The head ends at the jaw line, not at the height of 7.1: the chin and the mouth, centimetres
// below the top of the spine, turn with the head (a nod used to leave them behind, torn off the
// face), and the throat below the chin bends.
TEST(HeadPose, TheWholeFaceTurnsWithTheHead)
{
  const double pitch = 0.5;
  auto out = posed(pitch / 1e-5, 0, 0, 14.0);
  double m[3][3];
  vtkSFAEHeadPoseFilter::RotationMatrix(pitch, 0, 0, m);
  const P3 c = featurePointPosition(face(), 701);
  for (int code : {201, 202, 203, 204, 802, 803, 810, 903})
  {
    const P3 p = featurePointPosition(face(), code), q = featurePointPosition(out, code);
    const double r[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    P3 expected;
    for (int a = 0; a < 3; ++a)
      expected[a] = c[a] + m[a][0] * r[0] + m[a][1] * r[1] + m[a][2] * r[2];
    EXPECT_LT(distance(q, expected), 1e-3) << "feature point " << code;
  }
  // Below the chin the throat turns partly, and the neck's cut stays still.
  const P3 chin = featurePointPosition(face(), 201);
  double cutMotion = 0, throatMotion = 0;
  double lowest = 1e9;
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); ++i)
    lowest = std::min(lowest, face()->GetPoint(i)[1]);
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); ++i)
  {
    P3 p, q;
    face()->GetPoint(i, p.data());
    out->GetPoint(i, q.data());
    if (p[1] < lowest + 0.3) cutMotion = std::max(cutMotion, distance(p, q));
    if (p[1] < chin[1] - 1 && p[1] > chin[1] - 2 && p[2] > chin[2] - 4)
      throatMotion = std::max(throatMotion, distance(p, q));
  }
  EXPECT_LT(cutMotion, 1e-6) << "the bottom of the neck stays where it is";
  EXPECT_GT(throatMotion, 0.5) << "the throat under the chin bends with the nod";
}

TEST(HeadPose, DrivenByTheDeformFilter)
{
  vtkNew<vtkSFAEFapDeformFilter> deformFilter;
  deformFilter->SetInputData(face());
  deformFilter->SetFap(48, 12000);
  vtkNew<vtkSFAEHeadPoseFilter> head;
  head->SetInputConnection(deformFilter->GetOutputPort());
  head->Update();
  EXPECT_LT(featurePointPosition(head->GetOutput(), 903)[1],
            featurePointPosition(face(), 903)[1] - 0.05);
  // Without head FAPs the pose filter passes the points through unchanged.
  deformFilter->SetFap(48, 0);
  head->Update();
  P3 a, b;
  for (vtkIdType i = 0; i < face()->GetNumberOfPoints(); i += 101)
  {
    face()->GetPoint(i, a.data());
    head->GetOutput()->GetPoint(i, b.data());
    EXPECT_LT(distance(a, b), 1e-6);
  }
}

TEST(HeadPose, MissingSpineIsAnError)
{
  auto broken = vtkSmartPointer<vtkPolyData>::New();
  broken->DeepCopy(face());
  vtkNew<vtkFieldData> fd;
  vtkNew<vtkDoubleArray> values;
  values->SetName("FAPValues");
  values->SetNumberOfTuples(68);
  values->Fill(0);
  values->SetValue(48, 1000);
  fd->AddArray(values);
  broken->SetFieldData(fd);
  vtkNew<vtkSFAEHeadPoseFilter> head;
  vtkNew<ErrorCatcher> errors;
  head->AddObserver(vtkCommand::ErrorEvent, errors);
  head->SetInputData(broken);
  head->Update();
  EXPECT_NE(errors->Messages.find("7.1"), std::string::npos) << errors->Messages;
  // Nothing half made: not the input passed through, not its field data.
  EXPECT_EQ(head->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(head->GetOutput()->GetFieldData()->GetNumberOfArrays(), 0);
}
