#include "vtkSFAELatticeSource.h"

#include "sfaeDataPath.h"
#include "sfaeFilterOutput.h"
#include "sfaeJsonDocument.h"
#include "sfaeModelArrays.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <filesystem>
#include <vector>

vtkStandardNewMacro(vtkSFAELatticeSource);

namespace
{
const char* const kCalibrationKinds[] = {"influence", "rigid", "auxiliary", "furrows", "wrinkles"};

struct FeaturePointSpec
{
  int code = 0;
  double x = 0, y = 0;
};

struct LatticeSpec
{
  double size = 10;
  int cells = 40;
  double fapu = 1;
  double furrowLineY = 0;
  std::vector<FeaturePointSpec> featurePoints;
  std::array<double, 3> colour{200, 200, 200};
  std::map<std::string, std::string> calibration;
};

LatticeSpec readSpec(const std::string& path)
{
  const auto file = sfae::JsonDocument::load(path);
  const sfae::JsonValue root = file->root();
  root.allowOnly({"format", "version", "size", "cells", "fapu", "furrow_line_y", "feature_points",
                  "colour", "calibration"});
  if (root["format"].string() != "sfae-lattice") root["format"].fail("\"sfae-lattice\"");
  root["version"].integer(1, 1);
  LatticeSpec s;
  s.size = root["size"].number(0.1, 1000.0);
  // Two cells at least so the centre is a vertex; beyond 2000 the mesh is millions of triangles.
  s.cells = root["cells"].integer(2, 2000);
  s.fapu = root["fapu"].number(1e-6, 1000.0);
  s.furrowLineY = root["furrow_line_y"].number(-0.5 * s.size, 0.5 * s.size);
  const sfae::JsonValue fps = root["feature_points"];
  for (size_t i = 0; i < fps.size(); ++i)
  {
    const sfae::JsonValue f = fps[i];
    f.allowOnly({"fp", "at"});
    FeaturePointSpec fp;
    fp.code = f["fp"].featurePoint();
    const sfae::JsonValue at = f["at"];
    if (!at.isArray() || at.size() != 2) at.fail("[x, y] in cm");
    fp.x = at[size_t(0)].number(-0.5 * s.size, 0.5 * s.size);
    fp.y = at[size_t(1)].number(-0.5 * s.size, 0.5 * s.size);
    for (const auto& other : s.featurePoints)
      if (other.code == fp.code) f["fp"].fail("a feature point not listed before");
    s.featurePoints.push_back(fp);
  }
  const sfae::JsonValue colour = root["colour"];
  if (!colour.isArray() || colour.size() != 3) colour.fail("[r, g, b], each 0..255");
  for (size_t c = 0; c < 3; ++c)
    s.colour[c] = colour[c].number(0.0, 255.0);
  const sfae::JsonValue cal = root["calibration"];
  cal.allowOnly({std::begin(kCalibrationKinds), std::end(kCalibrationKinds)});
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (const char* kind : kCalibrationKinds)
  {
    const std::filesystem::path name = cal[kind].string();
    s.calibration[kind] = (name.is_absolute() ? name : folder / name).string();
  }
  return s;
}
} // namespace

vtkSFAELatticeSource::vtkSFAELatticeSource()
{
  this->SetNumberOfInputPorts(0);
}

std::string vtkSFAELatticeSource::ResolvedParameterFile() const
{
  return this->ParameterFile.empty() ? sfae::dataFile("lattice.json") : this->ParameterFile;
}

std::string vtkSFAELatticeSource::GetCalibrationFile(const std::string& kind) const
{
  const auto it = this->Calibration.find(kind);
  return it == this->Calibration.end() ? std::string() : it->second;
}

int vtkSFAELatticeSource::RequestData(vtkInformation*, vtkInformationVector**,
                                      vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Calibration.clear();
  LatticeSpec spec;
  try
  {
    spec = readSpec(this->ResolvedParameterFile());
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return sfae::failRequest(output);
  }

  const int cells = spec.cells, side = cells + 1;
  const double step = spec.size / cells, origin = -0.5 * spec.size;
  const vtkIdType n = static_cast<vtkIdType>(side) * side;
  auto id = [side](int i, int j) { return static_cast<vtkIdType>(j) * side + i; };
  auto nearest = [&](double v)
  { return std::clamp(int(std::lround((v - origin) / step)), 0, cells); };

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
      points->SetPoint(id(i, j), origin + i * step, origin + j * step, 0.0);
  // Diagonals alternate cell by cell, so the lattice has the symmetry of its feature point's
  // neighbourhood and a fold or a bulge does not lean one way.
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(2 * cells * cells, 6 * cells * cells);
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i)
    {
      const vtkIdType a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0)
      {
        const vtkIdType t0[3] = {a, b, c}, t1[3] = {a, c, d};
        polys->InsertNextCell(3, t0);
        polys->InsertNextCell(3, t1);
      }
      else
      {
        const vtkIdType t0[3] = {a, b, d}, t1[3] = {b, c, d};
        polys->InsertNextCell(3, t0);
        polys->InsertNextCell(3, t1);
      }
    }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);

  // zone_a (0) is the furrow row and below, zone_b (1) above; zone_b's rows are the wrinkle grid.
  const int lineRow = nearest(spec.furrowLineY);
  std::vector<int> area(n), part(n, 0), row(n, -1), fp(n, -1);
  vtkNew<vtkFloatArray> u;
  u->SetName("ForeheadU");
  u->SetNumberOfValues(n);
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i)
    {
      area[id(i, j)] = j <= lineRow ? 0 : 1;
      row[id(i, j)] = j > lineRow ? j - lineRow : -1;
      u->SetValue(id(i, j), static_cast<float>((origin + i * step) / (-origin)));
    }
  vtkNew<vtkIntArray> codes;
  codes->SetName("FeaturePointCodes");
  vtkNew<vtkFloatArray> fpPositions;
  fpPositions->SetName("FeaturePointPositions");
  fpPositions->SetNumberOfComponents(3);
  for (const auto& f : spec.featurePoints)
  {
    const int i = nearest(f.x), j = nearest(f.y);
    if (fp[id(i, j)] < 0) fp[id(i, j)] = f.code;
    codes->InsertNextValue(f.code);
    fpPositions->InsertNextTuple3(origin + i * step, origin + j * step, 0.0);
  }

  vtkPointData* pd = mesh->GetPointData();
  pd->AddArray(sfae::intArray("FeaturePoint", fp));
  pd->AddArray(sfae::intArray("SpecificArea", area));
  pd->AddArray(sfae::intArray("Part", part));
  pd->AddArray(sfae::intArray("ForeheadRow", row));
  pd->AddArray(u);
  vtkNew<vtkUnsignedCharArray> colour;
  colour->SetName("BaseColor");
  colour->SetNumberOfComponents(3);
  colour->SetNumberOfTuples(n);
  for (vtkIdType k = 0; k < n; ++k)
    for (int c = 0; c < 3; ++c)
      colour->SetTypedComponent(k, c, static_cast<unsigned char>(std::lround(spec.colour[c])));
  pd->AddArray(colour);
  pd->SetActiveScalars("BaseColor");

  vtkFieldData* fd = mesh->GetFieldData();
  vtkNew<vtkStringArray> areaNames;
  areaNames->SetName("SpecificAreaNames");
  areaNames->InsertNextValue("zone_a");
  areaNames->InsertNextValue("zone_b");
  fd->AddArray(areaNames);
  vtkNew<vtkStringArray> partNames;
  partNames->SetName("PartNames");
  partNames->InsertNextValue("skin");
  fd->AddArray(partNames);
  fd->AddArray(codes);
  fd->AddArray(fpPositions);
  vtkNew<vtkDoubleArray> fapu;
  fapu->SetName("FAPU");
  for (int k = 0; k < 5; ++k)
    fapu->InsertNextValue(spec.fapu);
  fd->AddArray(fapu);
  vtkNew<vtkIdTypeArray> line;
  line->SetName("FurrowLine");
  for (int i = 0; i < side; ++i)
    line->InsertNextValue(id(i, lineRow));
  fd->AddArray(line);

  sfae::setOutputWithNormals(mesh, output);
  this->Calibration = spec.calibration;
  return 1;
}

void vtkSFAELatticeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "ParameterFile: " << (this->ParameterFile.empty() ? "(default)" : this->ParameterFile)
     << "\n";
  for (const auto& [kind, file] : this->Calibration)
    os << indent << "Calibration " << kind << ": " << file << "\n";
}
