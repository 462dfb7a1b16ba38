#include "model_build.h"

#include "sfaeDiagnostics.h"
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

} // namespace sfae::app
