// The PLY header reader that stands in front of VTK's PLY reader (filters/io/sfaePlyHeader.cpp):
// what it refuses, with which line, and the body-length check that keeps VTK from believing a
// header's counts.
#include "cli_runner.h"
#include "sfaeDiagnostics.h"
#include "sfaeMeshIO.h"
#include "sfaePlyHeader.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{

fs::path writePly(const std::string& name, const std::string& text)
{
  const fs::path p = sfae::test::scratchDir("ply_header") / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

const std::string kHeader = "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 3\n"
                            "property float x\nproperty float y\nproperty float z\n"
                            "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

/// The InputError's "line: message" for reading or checking the file, "" when none.
std::string refusal(const fs::path& p)
{
  try
  {
    sfae::checkPlyBodyLength(p.string());
  }
  catch (const sfae::InputError& e)
  {
    return std::to_string(e.line()) + ": " + e.message();
  }
  return "";
}

} // namespace

TEST(PlyHeader, ReadsElementsPropertiesAndTheHeaderLength)
{
  const fs::path p = writePly("ok.ply", kHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const sfae::PlyHeader h = sfae::readPlyHeader(p.string());
  EXPECT_FALSE(h.binary);
  EXPECT_EQ(h.headerBytes, kHeader.size());
  ASSERT_EQ(h.elements.size(), 2u);
  EXPECT_EQ(h.elements[0].name, "vertex");
  EXPECT_EQ(h.elements[0].count, 3);
  EXPECT_EQ(h.elements[0].line, 4);
  ASSERT_EQ(h.elements[0].properties.size(), 3u);
  EXPECT_EQ(h.elements[0].properties[0].size, 4);
  ASSERT_EQ(h.elements[1].properties.size(), 1u);
  EXPECT_TRUE(h.elements[1].properties[0].list);
  EXPECT_EQ(h.elements[1].properties[0].countSize, 1);
  EXPECT_EQ(h.elements[1].properties[0].itemSize, 4);
  EXPECT_EQ(refusal(p), "");
}

TEST(PlyHeader, RefusesWhatIsNotAHeaderWithTheLine)
{
  auto with = [](const std::string& from, const std::string& to)
  {
    std::string t = kHeader;
    t.replace(t.find(from), from.size(), to);
    return t + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  };
  EXPECT_EQ(refusal(writePly("magic.ply", with("ply\n", "plx\n"))),
            "1: not a PLY file (expected 'ply' on line 1)");
  EXPECT_EQ(refusal(writePly("format.ply", with("ascii", "utf8"))),
            "2: unknown PLY format 'utf8' (expected ascii, binary_little_endian or "
            "binary_big_endian)");
  EXPECT_EQ(refusal(writePly("count.ply", with("vertex 3", "vertex -3"))),
            "4: element 'vertex' has the count '-3', expected a whole number of 0 or more");
  EXPECT_EQ(refusal(writePly("count2.ply", with("vertex 3", "vertex 3x"))),
            "4: element 'vertex' has the count '3x', expected a whole number of 0 or more");
  EXPECT_EQ(refusal(writePly("type.ply", with("float x", "quad x"))),
            "5: property of the type 'quad', expected a PLY scalar type (uchar, int, float, ...) "
            "or list");
  EXPECT_EQ(refusal(writePly("end.ply", with("end_header\n", ""))),
            "13: the PLY header has no end_header line"); // it ran to the last line
}

TEST(PlyHeader, RefusesABodyTooShortForTheDeclaredCounts)
{
  // A billion vertices declared, three present: VTK's reader would loop over the billion.
  std::string t = kHeader;
  t.replace(t.find("vertex 3"), 8, "vertex 1000000000");
  EXPECT_EQ(refusal(writePly("huge.ply", t + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
            "4: the header declares 1000000000 vertex elements, but the file holds 26 bytes "
            "after its header, too few for them (truncated, or a wrong count)");
  // A count near 2^63 must not wrap the arithmetic around to a small need.
  t = kHeader;
  t.replace(t.find("vertex 3"), 8, "vertex 9223372036854775807");
  EXPECT_NE(refusal(writePly("wrap.ply", t + "0 0 0\n")), "");
  // Binary: the exact sizes count (3 vertices of 12 bytes and a face of at least 1 byte).
  std::string b = kHeader;
  b.replace(b.find("ascii"), 5, "binary_little_endian");
  EXPECT_EQ(refusal(writePly("short.ply", b + std::string(36, '\0'))),
            "8: the header declares 1 face elements, but the file holds 36 bytes after its "
            "header, too few for them (truncated, or a wrong count)");
  EXPECT_EQ(refusal(writePly("exact.ply", b + std::string(37, '\0'))), "");
}

TEST(PlyHeader, AWrittenPlyIsCompleteAndACutOneIsNot)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  const fs::path p = sfae::test::scratchDir("ply_header") / "sphere.ply";
  sfae::writeMesh(sphere->GetOutput(), p.string());
  EXPECT_TRUE(sfae::plyFileIsComplete(p.string(), sphere->GetOutput()));
  EXPECT_EQ(refusal(p), "");
  fs::resize_file(p, fs::file_size(p) - 5);
  EXPECT_FALSE(sfae::plyFileIsComplete(p.string(), sphere->GetOutput()));
  fs::resize_file(p, 20); // inside the header
  EXPECT_FALSE(sfae::plyFileIsComplete(p.string(), sphere->GetOutput()));
}
