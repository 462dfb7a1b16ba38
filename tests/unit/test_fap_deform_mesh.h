// Test models for the deformation filters. makeSyntheticFace() builds a small face-like sheet
// with every array of the model contract (areas laid out like a face, a lip seam, eye holes
// with eyeballs behind them, teeth, a tongue, all 84 feature points), so the filters can be
// tested on known geometry; makeFace() is the real vtkSFAEFaceSource when it is built,
// otherwise the synthetic one.
#pragma once

#include "sfaeFapu.h"
#include "sfaeMath.h"
#include "sfaeMpeg4Tables.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#if __has_include("vtkSFAEFaceSource.h")
#include "vtkSFAEFaceSource.h"
#define SFAE_TEST_HAS_FACE_SOURCE 1
#endif

#include "contract_names.h"
#include <cmath>
#include <map>

#include <string>
#include <vector>

namespace sfaetest
{

using sfae::test::contractAreaNames;

inline int areaId(const std::string& name)
{
  const auto& n = contractAreaNames();
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<int>(i);
  return -1;
}

namespace detail
{
constexpr double kStep = 0.2, kSeamY = -4.0, kMouthHalf = 2.4;
constexpr double kEyeX = 3.2, kEyeA = 1.4, kEyeB = 0.45, kEyeR = 1.2;

inline double skinZ(double x, double y)
{
  return 8.0 - 0.05 * x * x - 0.01 * y * y;
}

// Specific area of a skin point; x >= 0 is the face's left.
inline std::string skinArea(double x, double y, bool lowerLip)
{
  const double ax = std::abs(x);
  const std::string s = x >= 0 ? "_l" : "_r";
  if (ax >= 7.0) return "ear" + s;
  if (y < -9.0) return "neck";
  if (y >= 8.0) return "scalp";
  if (ax > kMouthHalf - 1e-9 && ax <= 3.0 && y >= -4.6 && y <= -3.4) return "lip_corner" + s;
  if (ax < kMouthHalf && y <= -2.9 && y >= -5.2) return lowerLip ? "lower_lip" : "upper_lip";
  if (y < -5.2) return ax < 2.0 ? "chin" : "jaw" + s;
  if (ax < 1.2 && y > -2.9 && y < 1.4) return "nose";
  if (y >= -5.2 && y <= -2.6 && ax < 4.2)
  {
    const double line = 1.2 + (-2.6 - y) * (2.0 / 2.6); // alar -> past the corner
    if (ax < line) return "nasolabial_inner" + s;
    if (ax < line + 1.0) return "nasolabial_outer" + s;
  }
  if (ax >= 1.0 && ax <= 5.4 && y >= 1.4 && y < 2.6) return "brow" + s;
  if (ax >= 1.2 && ax <= 5.4 && y >= 0 && y < 1.4) return "upper_lid" + s;
  if (ax >= 1.2 && ax <= 5.4 && y < 0 && y > -1.4) return "lower_lid" + s;
  if (y >= 2.6) return "forehead";
  if (ax < 1.2) return "nose"; // the glabella between the brows
  return "cheek" + s;
}

inline bool insideEye(double x, double y)
{
  const double u = (std::abs(x) - kEyeX) / kEyeA, v = y / kEyeB;
  return u * u + v * v < 1.0;
}

struct Builder
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  std::vector<int> area, part, fp;
  std::vector<unsigned char> rgb;

  int add(double x, double y, double z, const std::string& a, int p)
  {
    points->InsertNextPoint(x, y, z);
    area.push_back(areaId(a));
    part.push_back(p);
    fp.push_back(-1);
    const bool lip = a == "upper_lip" || a == "lower_lip";
    rgb.insert(rgb.end(), {static_cast<unsigned char>(lip ? 190 : 225),
                           static_cast<unsigned char>(lip ? 110 : 180),
                           static_cast<unsigned char>(lip ? 110 : 160)});
    return static_cast<int>(points->GetNumberOfPoints() - 1);
  }
  void tri(int a, int b, int c)
  {
    const vtkIdType ids[3] = {a, b, c};
    polys->InsertNextCell(3, ids);
  }
};
} // namespace detail

/// A face-like test sheet (cm, MPEG-4 frame) with every contract array.
inline vtkSmartPointer<vtkPolyData> makeSyntheticFace()
{
  using namespace detail;
  Builder b;
  const int nx = 81, ny = 111;                     // x in [-8, 8], y in [-12, 10]
  auto X = [](int i) { return kStep * (i - 40); }; // exact mirror images of each other
  auto Y = [](int j) { return kStep * (j - 60); };
  std::vector<int> id(nx * ny), lowerId(nx * ny, -1);
  const int seamRow = static_cast<int>(std::lround((kSeamY + 12.0) / kStep));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
      const double x = X(i), y = Y(j);
      const bool seam = j == seamRow && std::abs(x) < kMouthHalf - 1e-9;
      id[j * nx + i] = b.add(x, y, skinZ(x, y), skinArea(x, y, y < kSeamY - 1e-9), 0);
      if (seam) lowerId[j * nx + i] = b.add(x, y - 0.02, skinZ(x, y - 0.02), "lower_lip", 0);
    }
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i)
    {
      // The cell below the seam row takes the lower lip's copies of the seam vertices.
      auto v = [&](int ii, int jj)
      {
        const int k = jj * nx + ii;
        return (jj == seamRow && j == seamRow - 1 && lowerId[k] >= 0) ? lowerId[k] : id[k];
      };
      const int a = v(i, j), c = v(i + 1, j), d = v(i + 1, j + 1), e = v(i, j + 1);
      bool hole = false;
      for (auto [ii, jj] : {std::pair{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}})
        hole = hole || insideEye(X(ii), Y(jj));
      if (hole) continue;
      if (X(i) + 0.5 * kStep >= 0) // diagonals mirror across x = 0, so the mesh is symmetric
      {
        b.tri(a, c, d);
        b.tri(a, d, e);
      }
      else
      {
        b.tri(a, c, e);
        b.tri(c, d, e);
      }
    }

  // Eyeballs: UV spheres, pole facing +z, pupil and iris caps.
  std::vector<std::array<double, 3>> centres;
  std::map<int, int> pupilPole;
  for (int side = 0; side < 2; ++side)
  {
    const double cx = side == 0 ? kEyeX : -kEyeX;
    const double cz = skinZ(cx, 0) - kEyeR - 0.1;
    centres.push_back({cx, 0.0, cz});
    const std::string s = side == 0 ? "_l" : "_r";
    const int nTheta = 24, nPhi = 16;
    std::vector<int> ring;
    const int pole = b.add(cx, 0, cz + kEyeR, "pupil" + s, 1 + side);
    pupilPole[side] = pole;
    for (int k = 1; k < nPhi; ++k)
    {
      const double phi = sfae::kPi * k / nPhi;
      for (int t = 0; t < nTheta; ++t)
      {
        const double th = 2 * sfae::kPi * t / nTheta;
        const double px = cx + kEyeR * std::sin(phi) * std::cos(th);
        const double py = kEyeR * std::sin(phi) * std::sin(th);
        const double pz = cz + kEyeR * std::cos(phi);
        const std::string a = phi < 0.25 ? "pupil" + s : phi < 0.5 ? "iris" + s : "eyeball" + s;
        ring.push_back(b.add(px, py, pz, a, 1 + side));
      }
    }
    const int back = b.add(cx, 0, cz - kEyeR, "eyeball" + s, 1 + side);
    auto at = [&](int k, int t) { return ring[(k - 1) * nTheta + (t % nTheta)]; };
    for (int t = 0; t < nTheta; ++t)
    {
      b.tri(pole, at(1, t), at(1, t + 1));
      for (int k = 1; k + 1 < nPhi; ++k)
      {
        b.tri(at(k, t), at(k + 1, t), at(k + 1, t + 1));
        b.tri(at(k, t), at(k + 1, t + 1), at(k, t + 1));
      }
      b.tri(back, at(nPhi - 1, t + 1), at(nPhi - 1, t));
    }
  }

  // Teeth (front faces behind the lips) and a flat tongue.
  auto sheet = [&](double x0, double x1, double y0, double y1, double dz, const char* a, int p)
  {
    std::vector<int> ids;
    int cols = 0, rows = 0;
    for (double y = y0; y <= y1 + 1e-9; y += kStep, ++rows)
    {
      cols = 0;
      for (double x = x0; x <= x1 + 1e-9; x += kStep, ++cols)
        ids.push_back(b.add(x, y, skinZ(x, y) - dz, a, p));
    }
    for (int r = 0; r + 1 < rows; ++r)
      for (int c = 0; c + 1 < cols; ++c)
      {
        const int q = r * cols + c;
        if (2 * c + 1 >= cols - 1)
        {
          b.tri(ids[q], ids[q + 1], ids[q + cols + 1]);
          b.tri(ids[q], ids[q + cols + 1], ids[q + cols]);
        }
        else
        {
          b.tri(ids[q], ids[q + 1], ids[q + cols]);
          b.tri(ids[q + 1], ids[q + cols + 1], ids[q + cols]);
        }
      }
  };
  sheet(-2.0, 2.0, -3.8, -3.2, 0.35, "teeth_upper", 3);
  sheet(-2.0, 2.0, -4.8, -4.2, 0.35, "teeth_lower", 4);
  {
    std::vector<int> ids;
    const double zf = skinZ(0, -4.5) - 0.8;
    int cols = 0, rows = 0;
    for (double z = zf - 3.6; z <= zf + 1e-9; z += kStep, ++rows)
    {
      cols = 0;
      for (double x = -1.6; x <= 1.6 + 1e-9; x += kStep, ++cols)
        ids.push_back(b.add(x, -4.5, z, "tongue", 5));
    }
    for (int r = 0; r + 1 < rows; ++r)
      for (int c = 0; c + 1 < cols; ++c)
      {
        const int q = r * cols + c;
        if (2 * c + 1 >= cols - 1)
        {
          b.tri(ids[q], ids[q + cols + 1], ids[q + 1]);
          b.tri(ids[q], ids[q + cols], ids[q + cols + 1]);
        }
        else
        {
          b.tri(ids[q], ids[q + cols], ids[q + 1]);
          b.tri(ids[q + 1], ids[q + cols], ids[q + cols + 1]);
        }
      }
  }

  // Feature points: a target per code (left side; the right one mirrors it). Skin ones snap to
  // the grid vertex there; the others are positions only.
  const double zTongue = skinZ(0, -4.5) - 0.8;
  std::map<int, std::array<double, 3>> positionOnly = {
      {701, {0, -9.0, 2.0}},
      {601, {0, -4.5, zTongue}},
      {602, {0, -4.5, zTongue - 1.8}},
      {603, {1.6, -4.5, zTongue - 1.8}},
      {604, {-1.6, -4.5, zTongue - 1.8}},
      {908, {0, -3.2, skinZ(0, -3.2) - 0.35}},
      {909, {0, -4.8, skinZ(0, -4.8) - 0.35}},
      {910, {0, -3.8, skinZ(0, -3.8) - 0.35}},
      {911, {0, -4.2, skinZ(0, -4.2) - 0.35}},
      {1104, {0, 11.0, 0}},
      {1105, {0, 11.5, 0}},
      {1106, {0, 0, -9}},
      // Where the ear meets the face: far behind the face sheet, as on a head, so the jaw
      // hinge (rigid.json) sits near the ear.
      {1007, {7.2, -1.6, 0.5}},
      {1008, {-7.2, -1.6, 0.5}},
      {1009, {7.2, 1.2, 0.5}},
      {1010, {-7.2, 1.2, 0.5}}};
  const std::map<int, std::pair<double, double>> onSkin = {
      {201, {0, -8.0}},     {210, {0, -7.0}},    {211, {1.4, -7.2}},
      {213, {5.2, -5.6}},   {202, {0, kSeamY}},  {204, {kMouthHalf, kSeamY}},
      {206, {1.2, kSeamY}}, {301, {kEyeX, 0.6}}, {303, {kEyeX, -0.6}},
      {307, {4.8, 0}},      {311, {1.6, 0}},     {309, {4.0, -0.6}},
      {313, {4.0, 0.6}},    {401, {1.4, 1.8}},   {403, {3.2, 2.2}},
      {405, {4.8, 1.8}},    {501, {3.8, -3.0}},  {503, {4.0, -1.8}},
      {801, {0, -3.4}},     {802, {0, -4.6}},    {803, {2.6, kSeamY}},
      {805, {1.2, -3.4}},   {807, {1.2, -4.6}},  {810, {0.4, -3.4}},
      {901, {0.8, -2.6}},   {903, {0, -1.8}},    {905, {0.6, -2.8}},
      {907, {0.6, 0.4}},    {912, {0, -0.4}},    {913, {0.6, -0.8}},
      {915, {0, -2.8}},     {1001, {7.6, 1.6}},  {1003, {7.8, 0}},
      {1005, {7.6, -2.0}},  {1101, {0, 7.6}},    {1103, {3.0, 7.4}}};
  auto gridVertex = [&](double x, double y)
  {
    const int i = static_cast<int>(std::lround((x + 8.0) / kStep));
    const int j = static_cast<int>(std::lround((y + 12.0) / kStep));
    return id[j * nx + i];
  };
  std::map<int, std::array<double, 3>> positions;
  auto place = [&](int code, int vertex)
  {
    b.fp[vertex] = code;
    double p[3];
    b.points->GetPoint(vertex, p);
    positions[code] = {p[0], p[1], p[2]};
  };
  for (const auto& [code, xy] : onSkin)
  {
    place(code, gridVertex(xy.first, xy.second));
    const int twin = sfae::mirrorFeaturePoint(code);
    if (twin != code) place(twin, gridVertex(-xy.first, xy.second));
  }
  // 2.3 and the lower inner midpoints are the lower copies of the seam.
  for (auto [code, x] : {std::pair{203, 0.0}, {208, 1.2}, {209, -1.2}})
  {
    const int i = static_cast<int>(std::lround((x + 8.0) / kStep));
    place(code, lowerId[seamRow * nx + i]);
  }
  place(305, pupilPole[0]);
  place(306, pupilPole[1]);
  for (const auto& [code, p] : positionOnly)
    positions[code] = p;

  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkFloatArray> fpts;
  fpts->DeepCopy(b.points->GetData());
  vtkNew<vtkPoints> pts;
  pts->SetData(fpts);
  pd->SetPoints(pts);
  pd->SetPolys(b.polys);
  auto intArray = [&](const char* name, const std::vector<int>& v)
  {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    for (size_t i = 0; i < v.size(); ++i)
      a->SetValue(static_cast<vtkIdType>(i), v[i]);
    pd->GetPointData()->AddArray(a);
  };
  intArray("SpecificArea", b.area);
  intArray("Part", b.part);
  intArray("FeaturePoint", b.fp);
  vtkNew<vtkUnsignedCharArray> color;
  color->SetName("BaseColor");
  color->SetNumberOfComponents(3);
  color->SetNumberOfTuples(static_cast<vtkIdType>(b.part.size()));
  std::copy(b.rgb.begin(), b.rgb.end(), color->GetPointer(0));
  pd->GetPointData()->AddArray(color);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(b.part.size()));
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
    normals->SetTuple3(i, 0, 0, 1);
  pd->GetPointData()->SetNormals(normals);

  vtkNew<vtkStringArray> areaNames;
  areaNames->SetName("SpecificAreaNames");
  for (const auto& n : contractAreaNames())
    areaNames->InsertNextValue(n);
  pd->GetFieldData()->AddArray(areaNames);
  vtkNew<vtkStringArray> partNames;
  partNames->SetName("PartNames");
  for (const char* n :
       {"skin", "eyeball_l", "eyeball_r", "teeth_upper", "teeth_lower", "tongue", "cavity"})
    partNames->InsertNextValue(n);
  pd->GetFieldData()->AddArray(partNames);
  vtkNew<vtkIntArray> codes;
  codes->SetName("FeaturePointCodes");
  vtkNew<vtkFloatArray> fpPos;
  fpPos->SetName("FeaturePointPositions");
  fpPos->SetNumberOfComponents(3);
  for (const auto& f : sfae::featurePointTable())
  {
    auto it = positions.find(f.code);
    std::array<double, 3> p{0, 0, 0};
    if (it != positions.end())
      p = it->second;
    else // not needed by the filters: somewhere on the back of the head
      p = {0, 0, -8};
    codes->InsertNextValue(f.code);
    fpPos->InsertNextTuple(p.data());
    positions[f.code] = p;
  }
  pd->GetFieldData()->AddArray(codes);
  pd->GetFieldData()->AddArray(fpPos);
  const sfae::Fapu fapu = sfae::measureFapu(
      [&](int code) -> std::optional<sfae::Vec3>
      {
        auto it = positions.find(code);
        if (it == positions.end()) return std::nullopt;
        return sfae::Vec3{it->second[0], it->second[1], it->second[2]};
      });
  vtkNew<vtkDoubleArray> fapuArray;
  fapuArray->SetName("FAPU");
  for (double v : {fapu.IRISD0, fapu.ES0, fapu.ENS0, fapu.MNS0, fapu.MW0})
    fapuArray->InsertNextValue(v);
  pd->GetFieldData()->AddArray(fapuArray);
  vtkNew<vtkFloatArray> centresArray;
  centresArray->SetName("EyeballCenters");
  centresArray->SetNumberOfComponents(3);
  for (const auto& c : centres)
    centresArray->InsertNextTuple(c.data());
  pd->GetFieldData()->AddArray(centresArray);
  vtkNew<vtkFloatArray> radius;
  radius->SetName("EyeballRadius");
  radius->InsertNextValue(static_cast<float>(kEyeR));
  pd->GetFieldData()->AddArray(radius);
  return pd;
}

/// The real face when its source is built, else the synthetic one.
inline vtkSmartPointer<vtkPolyData> makeFace()
{
#ifdef SFAE_TEST_HAS_FACE_SOURCE
  vtkNew<vtkSFAEFaceSource> source;
  source->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(source->GetOutput());
  return pd;
#else
  return makeSyntheticFace();
#endif
}

} // namespace sfaetest
