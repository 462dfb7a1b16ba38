#include "sfaeMeshIO.h"

#include "sfaeDiagnostics.h"
#include "sfaeModelCheck.h"
#include "sfaeVtkMessages.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace sfae
{

std::string meshExtension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}

bool isWritableMeshExtension(const std::string& ext)
{
  return ext == ".vtp" || ext == ".vtk" || ext == ".ply";
}

void writeMesh(vtkPolyData* mesh, const std::string& path)
{
  const std::string ext = meshExtension(path);
  if (!isWritableMeshExtension(ext))
    throw std::runtime_error(path + ": unknown mesh format '" + ext +
                             "' (expected .vtp, .vtk or .ply)");
  writeFileAtomically(
      path,
      [&](const std::string& tmp)
      {
        VtkErrorCapture capture; // VTK tells why a write failed only by printing it
        int ok = 0;
        if (ext == ".vtp")
        {
          vtkNew<vtkXMLPolyDataWriter> w;
          w->SetFileName(tmp.c_str());
          w->SetInputData(mesh);
          w->SetDataModeToAppended();
          w->SetCompressorTypeToZLib();
          w->EncodeAppendedDataOff();
          ok = w->Write();
        }
        else if (ext == ".vtk")
        {
          vtkNew<vtkPolyDataWriter> w;
          w->SetFileName(tmp.c_str());
          w->SetInputData(mesh);
          w->SetFileVersion(42); // 4.2: what pre-9.0 readers and most tools understand
          w->SetFileTypeToBinary();
          ok = w->Write();
        }
        else
        {
          vtkNew<vtkPLYWriter> w;
          w->SetFileName(tmp.c_str());
          w->SetInputData(mesh);
          w->SetFileTypeToBinary();
          if (mesh->GetPointData()->GetArray("BaseColor"))
          {
            w->SetArrayName("BaseColor");
            w->SetColorModeToDefault();
          }
          ok = w->Write();
        }
        // VTK writers report failure (a full disk among them) through their return value.
        const std::string why = capture.firstError();
        if (!ok || !why.empty())
          throw std::runtime_error(path + ": write failed" +
                                   (why.empty() ? std::string(" (disk full or not writable?)")
                                                : ": " + why));
      });
}

namespace
{
template <class Reader>
vtkSmartPointer<vtkPolyData> runReader(Reader* r, const std::string& path, const char* what)
{
  VtkErrorCapture capture;
  r->SetFileName(path.c_str());
  r->Update();
  vtkPolyData* out = r->GetOutput();
  const std::string reason = capture.firstError();
  if (r->GetErrorCode() != 0 || !out || !reason.empty())
    throw InputError(path, 0,
                     std::string("could not be parsed as ") + what +
                         (reason.empty() ? std::string() : " (VTK: " + reason + ")"));
  return out;
}
} // namespace

vtkSmartPointer<vtkPolyData> readModelMesh(const std::string& path, std::vector<Warning>* warnings)
{
  checkReadableFile(path, "a model file (.vtp or .vtk)");
  const std::string ext = meshExtension(path);
  vtkSmartPointer<vtkPolyData> mesh;
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> r;
    {
      VtkErrorCapture capture;
      if (!r->CanReadFile(path.c_str())) throw InputError(path, 0, "not a VTK XML PolyData file");
    }
    mesh = runReader(r.Get(), path, "VTK XML PolyData");
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkPolyDataReader> r;
    {
      VtkErrorCapture capture;
      r->SetFileName(path.c_str());
      if (!r->IsFilePolyData()) throw InputError(path, 0, "not a legacy VTK polydata file");
    }
    mesh = runReader(r.Get(), path, "legacy VTK polydata");
  }
  else
    throw InputError(path, 0, "unknown model format '" + ext + "' (expected .vtp or .vtk)");
  checkFaceModel(mesh, path, warnings);
  return mesh;
}

} // namespace sfae
