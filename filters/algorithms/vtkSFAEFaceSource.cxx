#include "vtkSFAEFaceSource.h"

#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeFaceBuilder.h"
#include "sfaeFilterOutput.h"
#include "sfaeModelArrays.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <exception>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkSFAEFaceSource);

vtkSFAEFaceSource::vtkSFAEFaceSource()
{
  this->SetNumberOfInputPorts(0);
}

std::string vtkSFAEFaceSource::ResolvedParameterFile() const
{
  return this->ParameterFile.empty() ? sfae::dataFile("face.json") : this->ParameterFile;
}

int vtkSFAEFaceSource::RequestData(vtkInformation*, vtkInformationVector**,
                                   vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const std::string file = this->ResolvedParameterFile();
  sfae::face::FaceMesh m;
  try
  {
    const sfae::face::Params params = sfae::face::loadParams(file);
    try
    {
      m = sfae::face::buildFace(params);
    }
    catch (const std::exception& e)
    {
      // The builder refuses parameters with its own "face builder: " reasons, which name no
      // file: the parameters are the user's to change. Anything else is a fault of SFAE's and
      // must not read as the user's mistake.
      std::string why = e.what();
      if (why.rfind("face builder: ", 0) != 0)
        throw std::runtime_error("internal error while building the face of " + file +
                                 " (a bug in SFAE; please report it with this file): " + why);
      throw sfae::InputError(file, 0, "the face cannot be built from it: " + why.erase(0, 14));
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return sfae::failRequest(output);
  }

  const vtkIdType n = static_cast<vtkIdType>(m.points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, m.points[i].x, m.points[i].y, m.points[i].z);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(m.triangles.size()),
                       3 * static_cast<vtkIdType>(m.triangles.size()));
  for (const auto& t : m.triangles)
  {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);

  vtkPointData* pd = mesh->GetPointData();
  pd->AddArray(sfae::intArray("FeaturePoint", m.featurePoint));
  pd->AddArray(sfae::intArray("SpecificArea", m.area));
  pd->AddArray(sfae::intArray("Part", m.part));
  pd->AddArray(sfae::intArray("ForeheadRow", m.foreheadRow));
  vtkNew<vtkFloatArray> fu;
  fu->SetName("ForeheadU");
  fu->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
    fu->SetValue(i, m.foreheadU[i]);
  pd->AddArray(fu);
  vtkNew<vtkUnsignedCharArray> colour;
  colour->SetName("BaseColor");
  colour->SetNumberOfComponents(3);
  colour->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c)
      colour->SetTypedComponent(i, c, m.colour[i][c]);
  pd->AddArray(colour);
  pd->SetActiveScalars("BaseColor");
  vtkNew<vtkFloatArray> tc;
  tc->SetName("TCoords");
  tc->SetNumberOfComponents(2);
  tc->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    tc->SetTypedComponent(i, 0, m.tcoords[i].x);
    tc->SetTypedComponent(i, 1, m.tcoords[i].y);
  }
  pd->SetTCoords(tc);

  vtkFieldData* fd = mesh->GetFieldData();
  vtkNew<vtkStringArray> areaNames;
  areaNames->SetName("SpecificAreaNames");
  for (int a = 0; a < sfae::face::NumAreas; ++a)
    areaNames->InsertNextValue(std::string(sfae::face::areaName(a)));
  fd->AddArray(areaNames);
  vtkNew<vtkStringArray> partNames;
  partNames->SetName("PartNames");
  for (int p = 0; p < sfae::face::NumParts; ++p)
    partNames->InsertNextValue(std::string(sfae::face::partName(p)));
  fd->AddArray(partNames);
  fd->AddArray(sfae::intArray("FeaturePointCodes", m.fpCodes));
  // Every triangle is wound with its front to the side it is seen from (the skin outwards, the
  // mouth's inside towards the opening), so a renderer may cull back faces. The few that show
  // at the eye corners in a three-quarter view are the lids' inner sides: culled, they give way
  // to the eyeball behind them.
  fd->AddArray(sfae::intArray("FrontFacesOutward", {1}));
  vtkNew<vtkFloatArray> fpPos;
  fpPos->SetName("FeaturePointPositions");
  fpPos->SetNumberOfComponents(3);
  fpPos->SetNumberOfTuples(static_cast<vtkIdType>(m.fpPositions.size()));
  for (size_t i = 0; i < m.fpPositions.size(); ++i)
    for (int c = 0; c < 3; ++c)
      fpPos->SetTypedComponent(static_cast<vtkIdType>(i), c,
                               static_cast<float>(m.fpPositions[i][c]));
  fd->AddArray(fpPos);
  vtkNew<vtkDoubleArray> fapu;
  fapu->SetName("FAPU");
  for (double v : {m.fapu.IRISD0, m.fapu.ES0, m.fapu.ENS0, m.fapu.MNS0, m.fapu.MW0})
    fapu->InsertNextValue(v);
  fd->AddArray(fapu);
  vtkNew<vtkFloatArray> centres;
  centres->SetName("EyeballCenters");
  centres->SetNumberOfComponents(3);
  centres->SetNumberOfTuples(2);
  for (int e = 0; e < 2; ++e)
    for (int c = 0; c < 3; ++c)
      centres->SetTypedComponent(e, c, static_cast<float>(m.eyeCentre[e][c]));
  fd->AddArray(centres);
  vtkNew<vtkFloatArray> radius;
  radius->SetName("EyeballRadius");
  radius->InsertNextValue(static_cast<float>(m.eyeRadius));
  fd->AddArray(radius);
  for (int side = 0; side < 2; ++side)
  {
    vtkNew<vtkIdTypeArray> line;
    line->SetName(side == 0 ? "NasolabialLineL" : "NasolabialLineR");
    for (int v : m.nasolabial[side])
      line->InsertNextValue(v);
    fd->AddArray(line);
  }

  sfae::setOutputWithNormals(mesh, output);
  return 1;
}

void vtkSFAEFaceSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "ParameterFile: " << (this->ParameterFile.empty() ? "(default)" : this->ParameterFile)
     << "\n";
}
