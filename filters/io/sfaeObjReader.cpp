#include "sfaeObjReader.h"

#include "sfaeDiagnostics.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string_view>

namespace sfae
{
namespace
{
std::string_view nextToken(std::string_view& s)
{
  size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos)
  {
    s = {};
    return {};
  }
  size_t e = s.find_first_of(" \t\r", b);
  if (e == std::string_view::npos) e = s.size();
  std::string_view tok = s.substr(b, e - b);
  s.remove_prefix(e);
  return tok;
}

double toDouble(std::string_view tok, const std::string& path, int line)
{
  // strtod (not from_chars) because libstdc++ 12 lacks floating-point from_chars on some targets.
  std::string s(tok);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size())
    throw InputError(path, line, "expected a number, found '" + s + "'");
  // strtod reads "nan", "inf" and turns 1e999 into inf: none is a coordinate (found by fuzzing).
  if (!std::isfinite(v))
    throw InputError(path, line, "expected a finite number, found '" + s + "'");
  return v;
}

struct Face
{
  std::vector<long long> corners; // 0-based vertex ids
  int mtl = -1, grp = -1;
};
} // namespace

ObjMesh readObj(const std::string& path)
{
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot be opened");
  std::vector<float> xyz;
  std::vector<Face> faces;
  std::vector<std::string> mtlNames, grpNames;
  std::map<std::string, int> mtlIndex, grpIndex;
  int curMtl = -1, curGrp = -1;
  auto intern = [](std::vector<std::string>& names, std::map<std::string, int>& index,
                   const std::string& name)
  {
    auto [it, fresh] = index.emplace(name, static_cast<int>(names.size()));
    if (fresh) names.push_back(name);
    return it->second;
  };

  std::string raw;
  int line = 0;
  while (std::getline(in, raw))
  {
    ++line;
    std::string_view s(raw);
    const std::string_view key = nextToken(s);
    if (key.empty() || key[0] == '#') continue;
    if (key == "v")
    {
      for (int c = 0; c < 3; ++c)
      {
        const std::string_view tok = nextToken(s);
        if (tok.empty()) throw InputError(path, line, "a vertex needs three coordinates");
        // The points are floats, and squared distances of them must stay finite too.
        const double v = toDouble(tok, path, line);
        if (std::fabs(v) > 1e15)
          throw InputError(path, line,
                           "coordinate " + std::string(tok) + " is out of range (|x| <= 1e15)");
        xyz.push_back(static_cast<float>(v));
      }
    }
    else if (key == "f")
    {
      Face f;
      f.mtl = curMtl;
      f.grp = curGrp;
      const long long numV = static_cast<long long>(xyz.size() / 3);
      for (std::string_view tok = nextToken(s); !tok.empty(); tok = nextToken(s))
      {
        const std::string_view idx = tok.substr(0, tok.find('/'));
        long long v = 0;
        auto [p, ec] = std::from_chars(idx.data(), idx.data() + idx.size(), v);
        if (ec != std::errc() || p != idx.data() + idx.size() || v == 0)
          throw InputError(path, line, "bad face corner '" + std::string(tok) + "'");
        // Negative indices count back from the last vertex read so far.
        const long long id = v > 0 ? v - 1 : numV + v;
        if (id < 0 || id >= numV)
          throw InputError(path, line,
                           "face corner " + std::to_string(v) +
                               " refers to no vertex read so far (" + std::to_string(numV) +
                               " vertices)");
        f.corners.push_back(id);
      }
      if (f.corners.size() < 3) throw InputError(path, line, "a face needs at least three corners");
      faces.push_back(std::move(f));
    }
    else if (key == "usemtl" || key == "g" || key == "o")
    {
      std::string name(nextToken(s));
      for (std::string_view more = nextToken(s); !more.empty(); more = nextToken(s))
        name += " " + std::string(more);
      if (name.empty()) name = "default";
      if (key == "usemtl")
        curMtl = intern(mtlNames, mtlIndex, name);
      else
        curGrp = intern(grpNames, grpIndex, name);
    }
    // vt, vn, s, mtllib, l, p: not needed for animation.
  }
  if (faces.empty()) throw InputError(path, 0, "the OBJ file has no faces");

  const bool byMaterial = !mtlNames.empty();
  ObjMesh out;
  out.groups = byMaterial ? mtlNames : grpNames;
  int unnamed = -1;
  auto groupOf = [&](const Face& f)
  {
    const int g = byMaterial ? f.mtl : f.grp;
    if (g >= 0) return g;
    if (unnamed < 0)
    {
      unnamed = static_cast<int>(out.groups.size());
      out.groups.push_back("default");
    }
    return unnamed;
  };

  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  vtkNew<vtkCellArray> polys;
  out.pointGroup.assign(n, -1);
  for (const Face& f : faces)
  {
    const int g = groupOf(f);
    for (size_t k = 1; k + 1 < f.corners.size(); ++k)
    {
      const vtkIdType ids[3] = {f.corners[0], f.corners[k], f.corners[k + 1]};
      polys->InsertNextCell(3, ids);
      out.triangleGroup.push_back(g);
    }
    for (long long c : f.corners)
      if (out.pointGroup[c] < 0) out.pointGroup[c] = g;
  }
  out.mesh = vtkSmartPointer<vtkPolyData>::New();
  out.mesh->SetPoints(points);
  out.mesh->SetPolys(polys);
  return out;
}

} // namespace sfae
