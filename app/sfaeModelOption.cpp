#include "sfaeModelOption.h"

#include "sfaeDiagnostics.h"
#include "sfaeMeshIO.h"
#include "vtkSFAEFaceSource.h"

#include <vtkAlgorithmOutput.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <filesystem>
#include <iostream>

namespace sfae::app
{

void ModelOption::addTo(CLI::App* cmd)
{
  cmd->add_option("--model", path,
                  "face model file (.vtp/.vtk with the SFAE arrays); default: built-in face");
  cmd->add_option("--params", parameters,
                  "parameter file of the built-in face (default data/face.json)");
}

std::unique_ptr<FacePipeline> ModelOption::makePipeline() const
{
  std::unique_ptr<FacePipeline> p;
  if (path.empty())
  {
    p = std::make_unique<FacePipeline>();
    if (!parameters.empty())
    {
      checkReadableFile(parameters, "a face parameter file (JSON)");
      p->faceSource()->SetParameterFile(parameters.c_str());
    }
  }
  else
  {
    std::vector<Warning> warnings;
    vtkSmartPointer<vtkPolyData> mesh = readModelMesh(path, &warnings);
    for (const Warning& w : warnings)
      std::cerr << w.text() << "\n";
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(mesh);
    p = std::make_unique<FacePipeline>(producer->GetOutputPort());
  }
  // One neutral update now, so a calibration file or a model the filters cannot use stops the
  // command with its message before a window opens or a file is written.
  try
  {
    p->update();
  }
  catch (const std::runtime_error& e)
  {
    if (path.empty()) throw; // the message names the data file already
    throw InputError(path, 0, std::string("cannot be used as a face model: ") + e.what());
  }
  return p;
}

std::string ModelOption::displayName() const
{
  return path.empty() ? std::string("built-in face")
                      : std::filesystem::path(path).filename().string();
}

} // namespace sfae::app
