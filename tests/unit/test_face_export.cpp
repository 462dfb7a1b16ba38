// `sfae export`: the written model reads back with the same points and arrays as the source's
// output; legacy VTK and PLY are written too; a bad extension is a clear error.
#include "vtkSFAEFaceSource.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace
{
namespace fs = std::filesystem;

// Runs a shell command, returns (exit status, stdout + stderr).
std::pair<int, std::string> run(const std::string& cmd)
{
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((cmd + " 2>&1").c_str(), "r"), pclose);
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), pipe.get()))
    out += buf.data();
  const int status = pclose(pipe.release());
  return {WEXITSTATUS(status), out};
}

fs::path scratch()
{
  const fs::path d = fs::path(SFAE_BINARY_DIR) / "face_export_test";
  fs::create_directories(d);
  return d;
}

void expectSameArrays(vtkPolyData* a, vtkPolyData* b, bool allArrays)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfPolys(), b->GetNumberOfPolys());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int c = 0; c < 3; ++c)
      ASSERT_FLOAT_EQ(static_cast<float>(p[c]), static_cast<float>(q[c])) << "point " << i;
  }
  if (!allArrays) return;
  for (int k = 0; k < a->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(k);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << x->GetName();
    ASSERT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents());
    for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
        ASSERT_EQ(x->GetComponent(i, c), y->GetComponent(i, c)) << x->GetName() << " " << i;
  }
  for (const char* name : {"FeaturePointCodes", "FeaturePointPositions", "FAPU", "EyeballCenters",
                           "EyeballRadius", "NasolabialLineL", "NasolabialLineR"})
  {
    vtkDataArray* x = a->GetFieldData()->GetArray(name);
    vtkDataArray* y = b->GetFieldData()->GetArray(name);
    ASSERT_NE(x, nullptr) << name;
    ASSERT_NE(y, nullptr) << name;
    ASSERT_EQ(x->GetNumberOfTuples(), y->GetNumberOfTuples()) << name;
    for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
        ASSERT_EQ(x->GetComponent(i, c), y->GetComponent(i, c)) << name;
  }
  ASSERT_NE(b->GetFieldData()->GetAbstractArray("SpecificAreaNames"), nullptr);
  ASSERT_NE(b->GetFieldData()->GetAbstractArray("PartNames"), nullptr);
}

TEST(FaceExport, VtpRoundTrip)
{
  const std::string out = (scratch() / "x.vtp").string();
  fs::remove(out);
  const auto [rc, text] = run(std::string("'") + SFAE_EXE + "' export --out '" + out + "'");
  ASSERT_EQ(rc, 0) << text;
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(out.c_str());
  r->Update();
  vtkNew<vtkSFAEFaceSource> src;
  src->Update();
  expectSameArrays(src->GetOutput(), r->GetOutput(), true);
}

TEST(FaceExport, LegacyVtkIsVersion42AndComplete)
{
  const std::string out = (scratch() / "x.vtk").string();
  const auto [rc, text] = run(std::string("'") + SFAE_EXE + "' export --out '" + out + "'");
  ASSERT_EQ(rc, 0) << text;
  std::ifstream in(out);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# vtk DataFile Version 4.2");
  vtkNew<vtkPolyDataReader> r;
  r->SetFileName(out.c_str());
  r->Update();
  vtkNew<vtkSFAEFaceSource> src;
  src->Update();
  expectSameArrays(src->GetOutput(), r->GetOutput(), true);
}

TEST(FaceExport, PlyKeepsPointsTrianglesAndColours)
{
  const std::string out = (scratch() / "x.ply").string();
  const auto [rc, text] = run(std::string("'") + SFAE_EXE + "' export --out '" + out + "'");
  ASSERT_EQ(rc, 0) << text;
  vtkNew<vtkPLYReader> r;
  r->SetFileName(out.c_str());
  r->Update();
  vtkNew<vtkSFAEFaceSource> src;
  src->Update();
  expectSameArrays(src->GetOutput(), r->GetOutput(), false);
  vtkDataArray* rgb = r->GetOutput()->GetPointData()->GetArray("RGB");
  ASSERT_NE(rgb, nullptr);
  vtkDataArray* base = src->GetOutput()->GetPointData()->GetArray("BaseColor");
  for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); i += 97)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(rgb->GetComponent(i, c), base->GetComponent(i, c));
}

TEST(FaceExport, UnknownExtensionAndBadParametersFailCleanly)
{
  const std::string out = (scratch() / "x.obj").string();
  fs::remove(out);
  const auto [rc, text] = run(std::string("'") + SFAE_EXE + "' export --out '" + out + "'");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("unknown mesh format"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out));

  const std::string bad = (scratch() / "bad.json").string();
  std::ofstream(bad) << "{ \"mesh\": {} }";
  const std::string out2 = (scratch() / "never.vtp").string();
  fs::remove(out2);
  const auto [rc2, text2] =
      run(std::string("'") + SFAE_EXE + "' export --params '" + bad + "' --out '" + out2 + "'");
  EXPECT_EQ(rc2, 1);
  EXPECT_NE(text2.find("bad.json"), std::string::npos) << text2;
  EXPECT_NE(text2.find("mesh.column_spacing"), std::string::npos) << text2;
  EXPECT_FALSE(fs::exists(out2));
}
} // namespace
