// The decoding options (--unmasked hold, --interpolate-lr, --interpolate-lips) change the face,
// not only what `sfae info` reports: `sfae export` of a frame decoded with an option gives the
// mesh of the same values set with --set, and differs from the mesh without the option where the
// option holds or fills in a value. (render: tests/gui/test_render_cli.cpp; glTF:
// test_gltf_export.cpp; the viewer: tests/gui/test_viewer.cpp; Python: tests/python.)
#include "cli_runner.h"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using sfae::test::runSfae;
using sfae::test::shellQuote;

namespace
{
std::string fixture(const std::string& name)
{
  return shellQuote(std::string(SFAE_TEST_DATA) + "/" + name);
}

/// `sfae export <args> --out X.vtp`, read back.
vtkSmartPointer<vtkPolyData> exportMesh(const std::string& args)
{
  static int counter = 0;
  const fs::path out =
      sfae::test::scratchDir("decode_options") / ("mesh" + std::to_string(++counter) + ".vtp");
  const auto r = runSfae("export " + args + " --out " + shellQuote(out.string()));
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  return mesh;
}

/// Largest distance between corresponding points (cm).
double maxDistance(vtkPolyData* a, vtkPolyData* b)
{
  EXPECT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  double worst = 0;
  for (vtkIdType i = 0; i < std::min(a->GetNumberOfPoints(), b->GetNumberOfPoints()); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    worst = std::max(worst, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
  }
  return worst;
}

/// Position of feature point `code` (group * 100 + index) in a mesh.
std::array<double, 3> featurePoint(vtkPolyData* mesh, int code)
{
  vtkDataArray* fp = mesh->GetPointData()->GetArray("FeaturePoint");
  std::array<double, 3> p{NAN, NAN, NAN};
  for (vtkIdType i = 0; fp && i < fp->GetNumberOfTuples(); ++i)
    if (int(fp->GetComponent(i, 0)) == code) mesh->GetPoint(i, p.data());
  return p;
}
} // namespace

// unmasked_hold.fap: frame 0 sends open_jaw 100 and lower_t_midlip 50, frame 1 only
// lower_t_midlip 60. Held, the jaw of frame 1 is open as in frame 0; zeroed, it is closed.
TEST(DecodeOptionsCli, HoldKeepsTheJawOpenWhereTheFrameDoesNotSendIt)
{
  const std::string file = "--fap " + fixture("unmasked_hold.fap") + " --frame 1";
  const auto held = exportMesh(file + " --unmasked hold");
  const auto zero = exportMesh(file);
  EXPECT_EQ(maxDistance(held, exportMesh("--set 3=100 --set 4=60")), 0.0)
      << "hold: frame 1 is open_jaw 100 (held) with lower_t_midlip 60 (sent)";
  EXPECT_EQ(maxDistance(zero, exportMesh("--set 4=60")), 0.0) << "zero: the jaw is closed";
  const double jawHeld = featurePoint(held, 201)[1], jawZero = featurePoint(zero, 201)[1];
  EXPECT_LT(jawHeld, jawZero - 0.1) << "the chin (2.1) is lower with the jaw held open";
  EXPECT_NEAR(
      jawHeld,
      featurePoint(exportMesh("--fap " + fixture("unmasked_hold.fap") + " --frame 0"), 201)[1],
      1e-3)
      << "as far down as in frame 0, which sent it";
}

// Frame 2 sends viseme 7 with open_jaw 300; frame 3 sends nothing. Held, frame 3 keeps the
// viseme (the FAP 1 record) and both values on; zeroed, it is the neutral face.
TEST(DecodeOptionsCli, HoldKeepsAHeldVisemeOn)
{
  const std::string file = "--fap " + fixture("unmasked_hold.fap") + " --frame 3";
  const auto held = exportMesh(file + " --unmasked hold");
  EXPECT_EQ(maxDistance(held, exportMesh("--viseme 7 --set 3=300 --set 4=60")), 0.0);
  const auto zero = exportMesh(file);
  EXPECT_EQ(maxDistance(zero, exportMesh("--set 3=0")), 0.0) << "zero: neutral";
  EXPECT_GT(maxDistance(held, zero), 0.3);
  // The viseme itself shows, not only the low-level values held with it.
  EXPECT_GT(maxDistance(held, exportMesh("--set 3=300 --set 4=60")), 0.01);
}

// interpolation.fap frame 0 sends raise_l_cornerlip 80 (and 4, 31, 55), no right-side FAP.
TEST(DecodeOptionsCli, InterpolateLeftRightMovesBothCorners)
{
  const std::string file = "--fap " + fixture("interpolation.fap") + " --frame 0";
  const auto lr = exportMesh(file + " --interpolate-lr");
  const auto plain = exportMesh(file);
  EXPECT_EQ(maxDistance(lr, exportMesh("--set 4=-30 --set 12=80 --set 13=80 --set 31=120 "
                                       "--set 32=120 --set 55=40 --set 56=40")),
            0.0)
      << "the right side takes the left side's values";
  const auto neutral = exportMesh("--set 3=0");
  const double up = featurePoint(lr, 205)[1] - featurePoint(neutral, 205)[1];
  EXPECT_GT(up, 0.05) << "the right inner corner (2.5) rises";
  EXPECT_NEAR(featurePoint(plain, 205)[1], featurePoint(neutral, 205)[1], 0.02)
      << "without the option it stays (up to the neighbours' fall-off)";
  EXPECT_NEAR(up, featurePoint(lr, 204)[1] - featurePoint(neutral, 204)[1], 0.01)
      << "as far as the left corner (2.4)";
}

// The same frame with the lip rule: 4 -> 51, 12 -> 59, 55 -> 8.
TEST(DecodeOptionsCli, InterpolateLipsMovesTheOuterLipToo)
{
  const std::string file = "--fap " + fixture("interpolation.fap") + " --frame 0";
  const auto lips = exportMesh(file + " --interpolate-lips");
  const auto plain = exportMesh(file);
  EXPECT_EQ(maxDistance(lips, exportMesh("--set 4=-30 --set 51=-30 --set 12=80 --set 59=80 "
                                         "--set 31=120 --set 55=40 --set 8=40")),
            0.0);
  // Filled in, raise_l_cornerlip_o is a sent value: 8.3 rises by exactly 80 x MNS (without it,
  // only by the spill-over of the inner corner's area of influence).
  const auto neutral = exportMesh("--set 3=0");
  const double mns = neutral->GetFieldData()->GetArray("FAPU")->GetComponent(3, 0) / 1024.0;
  const double filled = featurePoint(lips, 803)[1] - featurePoint(neutral, 803)[1];
  EXPECT_NEAR(filled, 80 * mns, 0.01 * 80 * mns)
      << "the outer left corner (8.3) rises with raise_l_cornerlip_o";
  EXPECT_GT(std::abs(filled - (featurePoint(plain, 803)[1] - featurePoint(neutral, 803)[1])), 1e-3)
      << "the option changes the outer corner";
}
