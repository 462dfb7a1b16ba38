#include "model_build.h"

#include "sfaeDiagnostics.h"
#include "sfaeMeshIO.h"
#include "sfaeVtkMessages.h"
#include "vtkSFAEFaceSource.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPLYWriter.h"
#include "vtkPolyDataWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace sfae::app
{

vtkSmartPointer<vtkPolyData> buildModel(const ModelOptions& options)
{
  vtkNew<vtkSFAEFaceSource> source;
  if (!options.parameterFile.empty()) source->SetParameterFile(options.parameterFile.c_str());
  std::string error;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&error);
  onError->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* call)
      {
        std::string msg = call ? static_cast<const char*>(call) : "unknown error";
        // drop VTK's "vtkSFAEFaceSource (0x...): " prefix
        if (const auto p = msg.find("): "); p != std::string::npos) msg = msg.substr(p + 3);
        while (!msg.empty() && std::isspace(static_cast<unsigned char>(msg.back())))
          msg.pop_back();
        *static_cast<std::string*>(client) = msg;
      });
  source->AddObserver(vtkCommand::ErrorEvent, onError);
  // the executive's own "returned failure" report adds nothing to the source's message
  vtkNew<vtkCallbackCommand> quiet;
  quiet->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  source->Update();
  if (!error.empty() || source->GetOutput()->GetNumberOfPoints() == 0)
    throw std::runtime_error(error.empty() ? "the face source produced no mesh" : error);
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(source->GetOutput());
  return out;
}

void writeModel(vtkPolyData* model, const std::string& path)
{
  std::string ext;
  if (const auto dot = path.find_last_of('.'); dot != std::string::npos && dot + 1 < path.size() &&
                                               path.find_first_of("/\\", dot) == std::string::npos)
    ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != "vtp" && ext != "vtk" && ext != "ply")
    throw std::runtime_error("cannot write '" + path + "': unknown extension '" + ext +
                             "' (expected .vtp, .vtk or .ply)");
  writeFileAtomically(path,
                      [&](const std::string& tmp)
                      {
                        // VTK says why a write failed (out of disk space...) only by printing.
                        VtkErrorCapture capture;
                        int ok = 0;
                        if (ext == "vtp")
                        {
                          vtkNew<vtkXMLPolyDataWriter> w;
                          w->SetInputData(model);
                          w->SetFileName(tmp.c_str());
                          w->SetDataModeToAppended();
                          w->EncodeAppendedDataOff();
                          ok = w->Write();
                        }
                        else if (ext == "vtk")
                        {
                          vtkNew<vtkPolyDataWriter> w;
                          w->SetInputData(model);
                          w->SetFileName(tmp.c_str());
                          w->SetFileVersion(vtkPolyDataWriter::VTK_LEGACY_READER_VERSION_4_2);
                          w->SetFileTypeToBinary();
                          ok = w->Write();
                        }
                        else
                        {
                          vtkNew<vtkPLYWriter> w;
                          w->SetInputData(model);
                          w->SetFileName(tmp.c_str());
                          w->SetArrayName("BaseColor");
                          w->SetColorModeToDefault();
                          w->SetFileTypeToBinary();
                          // VTK 9.1's PLY writer does not check its writes: a full disk leaves a
                          // short file and a success code, so the length is checked before the
                          // rename.
                          ok = w->Write() && sfae::plyFileIsComplete(tmp, model);
                        }
                        std::string why = capture.firstError();
                        if (!ok || !why.empty())
                        {
                          if (why.empty() || why.find("returned failure") != std::string::npos)
                            why = "the file could not be written completely (disk full?)";
                          throw std::runtime_error("cannot write '" + path + "': " + why);
                        }
                      });
}

} // namespace sfae::app
