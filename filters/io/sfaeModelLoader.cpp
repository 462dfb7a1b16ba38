#include "sfaeModelLoader.h"

#include "sfaeDataPath.h"
#include "sfaeDerivedRig.h"
#include "sfaeFeaturePointFile.h"
#include "sfaeMeshIO.h"
#include "sfaeModelCheck.h"
#include "sfaeObjReader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTriangleFilter.h>

#include <filesystem>

#include <unistd.h>

namespace sfae
{
namespace
{
namespace fs = std::filesystem;

// Polygons to triangles; vtkTriangleFilter keeps the point ids.
vtkSmartPointer<vtkPolyData> triangulated(vtkPolyData* mesh)
{
  vtkNew<vtkTriangleFilter> t;
  t->SetInputData(mesh);
  t->PassVertsOff();
  t->PassLinesOff();
  t->Update();
  vtkSmartPointer<vtkPolyData> out = t->GetOutput();
  return out;
}

// Groups of a VTK-format mesh: its Part array with PartNames, if it has them.
MeshGroups groupsOf(vtkPolyData* mesh)
{
  MeshGroups g;
  vtkDataArray* part = mesh->GetPointData()->GetArray("Part");
  auto* names = vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("PartNames"));
  if (part && names)
  {
    for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
      g.names.push_back(names->GetValue(i));
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
      g.pointGroup.push_back(static_cast<int>(part->GetComponent(i, 0)));
  }
  return g;
}

} // namespace

bool isLoadableMeshExtension(const std::string& ext)
{
  return ext == ".obj" || ext == ".ply" || ext == ".vtp" || ext == ".vtk";
}

LoadedModel loadModel(const ModelLoadOptions& o)
{
  checkReadableFile(o.meshPath, "a model file (.obj, .ply, .vtp or .vtk)");
  const std::string ext = meshExtension(o.meshPath);
  if (!isLoadableMeshExtension(ext))
    throw InputError(o.meshPath, 0,
                     "unknown model format '" + ext + "' (expected .obj, .ply, .vtp or .vtk)");
  LoadedModel out;
  if (o.featurePointPath.empty())
  {
    if (ext == ".obj" || ext == ".ply")
      throw InputError(o.meshPath, 0,
                       "a " + ext +
                           " mesh needs a feature-point file (--fp FILE); see "
                           "data/feature-points.schema.json");
    out.model = readModelMesh(o.meshPath, &out.warnings);
    return out;
  }
  checkReadableFile(o.featurePointPath, "a feature-point file (JSON)");
  const FeaturePointFile fp = readFeaturePointFile(o.featurePointPath);

  vtkSmartPointer<vtkPolyData> mesh;
  MeshGroups groups;
  std::vector<Warning> meshWarnings;
  if (ext == ".obj")
  {
    ObjMesh obj = readObj(o.meshPath);
    mesh = obj.mesh;
    groups.names = obj.groups;
    groups.pointGroup = obj.pointGroup;
    groups.triangleGroup = obj.triangleGroup;
  }
  else
  {
    vtkSmartPointer<vtkPolyData> raw = readMeshFile(o.meshPath);
    // VTK's readers take ids and arrays as the file gives them: a polygon naming a vertex the
    // file does not have, or a Part value outside PartNames, must not reach the rig.
    checkMeshGeometry(raw, o.meshPath, &meshWarnings);
    groups = groupsOf(raw);
    mesh = triangulated(raw);
  }
  if (mesh->GetNumberOfPoints() == 0) throw InputError(o.meshPath, 0, "the mesh has no points");

  DerivedRig rig = deriveRig(mesh, groups, fp);
  out.model = rig.model;
  out.warnings = meshWarnings;
  out.warnings.insert(out.warnings.end(), rig.warnings.begin(), rig.warnings.end());
  out.notes = rig.notes;
  if (!rig.influenceOverrides.empty() || rig.areaSmoothingIterations >= 0)
  {
    std::string path = o.influenceOutput;
    if (path.empty() && !o.writeCalibration.empty())
      path = (fs::path(o.writeCalibration).parent_path() /
              (fs::path(o.writeCalibration).stem().string() + ".influence.json"))
                 .string();
    if (path.empty())
      path =
          (fs::temp_directory_path() / ("sfae-" + std::to_string(::getpid()) + "-" +
                                        fs::path(o.meshPath).stem().string() + ".influence.json"))
              .string();
    writeTextAtomically(path, mergeInfluence(dataFile("influence.json"), rig.influenceOverrides,
                                             rig.areaSmoothingIterations));
    out.influenceFile = path;
    out.notes.push_back("influence overrides merged into " + path);
  }
  if (!o.writeCalibration.empty())
  {
    rig.calibration.mesh = fs::path(o.meshPath).filename().string();
    writeFeaturePointFile(rig.calibration, o.writeCalibration);
    out.notes.push_back("derived rig written to " + o.writeCalibration);
  }
  return out;
}

} // namespace sfae
