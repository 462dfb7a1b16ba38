// `sfae export` posed and per frame, as a user runs it: the written meshes read back with VTK's
// readers and equal what the pipeline computes in memory, arrays included.
#include "cli_runner.h"
#include "sfaeFacePipeline.h"
#include "sfaeFapFile.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

namespace fs = std::filesystem;
using sfae::test::runSfae;
using sfae::test::shellQuote;

namespace
{
vtkSmartPointer<vtkPolyData> readVtp(const fs::path& p)
{
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(p.c_str());
  r->Update();
  vtkSmartPointer<vtkPolyData> out = r->GetOutput();
  return out;
}

void expectSameMesh(vtkPolyData* a, vtkPolyData* b)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfPolys(), b->GetNumberOfPolys());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    ASSERT_FLOAT_EQ(p[0], q[0]) << i;
    ASSERT_FLOAT_EQ(p[1], q[1]) << i;
    ASSERT_FLOAT_EQ(p[2], q[2]) << i;
  }
  for (const char* name : {"FeaturePoint", "SpecificArea", "Part", "Displacement", "Normals"})
  {
    SCOPED_TRACE(name);
    vtkDataArray* x = a->GetPointData()->GetArray(name);
    vtkDataArray* y = b->GetPointData()->GetArray(name);
    ASSERT_NE(x, nullptr);
    ASSERT_NE(y, nullptr);
    for (vtkIdType i = 0; i < x->GetNumberOfTuples(); i += 5)
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
        ASSERT_EQ(x->GetComponent(i, c), y->GetComponent(i, c));
  }
  EXPECT_NE(b->GetFieldData()->GetArray("FAPValues"), nullptr);
}
} // namespace

TEST(ExportCli, SetValuesWriteTheDeformedMesh)
{
  const fs::path dir = sfae::test::scratchDir("export_set");
  const fs::path out = dir / "pose.vtp";
  const auto r = runSfae("export --set 3=400 --set stretch_l_cornerlip_o=120 --out " +
                         shellQuote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
  sfae::FacePipeline p;
  p.setFap(3, 400);
  p.setFap(53, 120);
  vtkSmartPointer<vtkPolyData> back = readVtp(out);
  expectSameMesh(p.update(), back);
  // The FP array travels: 8.3 is still exactly one vertex.
  auto* fp = back->GetPointData()->GetArray("FeaturePoint");
  int count = 0;
  for (vtkIdType i = 0; i < fp->GetNumberOfTuples(); ++i)
    count += fp->GetComponent(i, 0) == 803;
  EXPECT_EQ(count, 1);
}

TEST(ExportCli, OneFrameOfAFapFile)
{
  const fs::path dir = sfae::test::scratchDir("export_frame");
  const std::string fap = std::string(SFAE_TEST_DATA) + "/../../examples/fap/smile.fap";
  const fs::path out = dir / "f25.vtp";
  const auto r =
      runSfae("export --fap " + shellQuote(fap) + " --frame 25 --out " + shellQuote(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto seq = sfae::readFapFile(fap).sequence;
  sfae::FacePipeline p;
  p.setFrame(seq.frames.at(25));
  expectSameMesh(p.update(), readVtp(out));
}

TEST(ExportCli, EveryFrameIntoADirectory)
{
  const fs::path dir = sfae::test::scratchDir("export_all") / "frames";
  const std::string fap = std::string(SFAE_TEST_DATA) + "/../../examples/fap/smile.fap";
  const auto r = runSfae("export --fap " + shellQuote(fap) + " --frames all --out " +
                         shellQuote(dir.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto seq = sfae::readFapFile(fap).sequence;
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir))
    files += e.path().extension() == ".vtp";
  EXPECT_EQ(files, int(seq.size()));
  sfae::FacePipeline p;
  p.setFrame(seq.frames.at(30));
  expectSameMesh(p.update(), readVtp(dir / "frame_00030.vtp"));
  // A range writes just that range.
  const fs::path part = sfae::test::scratchDir("export_range") / "part";
  ASSERT_EQ(runSfae("export --fap " + shellQuote(fap) + " --frames 10:14 --format vtk --out " +
                    shellQuote(part.string()))
                .status,
            0);
  files = 0;
  for (const auto& e : fs::directory_iterator(part))
    files += e.path().extension() == ".vtk";
  EXPECT_EQ(files, 5);
}

TEST(ExportCli, BadArgumentsAreExplained)
{
  const fs::path dir = sfae::test::scratchDir("export_bad");
  auto r = runSfae("export --set 3 --out " + shellQuote((dir / "x.vtp").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("expected N=VALUE"), std::string::npos) << r.err;
  r = runSfae("export --set 99=1 --out " + shellQuote((dir / "x.vtp").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("3..68"), std::string::npos) << r.err;
  r = runSfae("export --set 3=nan --out " + shellQuote((dir / "x.vtp").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("not a finite number"), std::string::npos) << r.err;
  r = runSfae("export --frame 3 --out " + shellQuote((dir / "x.vtp").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frame needs --fap"), std::string::npos) << r.err;
  r = runSfae("export --set 3=100 --out " + shellQuote((dir / "x.stl").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("expected .vtp, .vtk or .ply"), std::string::npos) << r.err;
  const std::string fap = std::string(SFAE_TEST_DATA) + "/../../examples/fap/smile.fap";
  r = runSfae("export --fap " + shellQuote(fap) + " --frames 40:99 --out " +
              shellQuote((dir / "d").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("the file has 50 frames"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.vtp"));
}
