#include "sfaeModelOption.h"

#include "sfaeDiagnostics.h"
#include "sfaeMeshIO.h"
#include "vtkSFAEFaceSource.h"

#include <vtkAlgorithmOutput.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <filesystem>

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
  if (path.empty())
  {
    auto p = std::make_unique<FacePipeline>();
    if (!parameters.empty())
    {
      if (!std::filesystem::is_regular_file(parameters))
        throw InputError(parameters, 0, "face parameter file not found");
      p->faceSource()->SetParameterFile(parameters.c_str());
    }
    return p;
  }
  vtkSmartPointer<vtkPolyData> mesh = readModelMesh(path);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(mesh);
  return std::make_unique<FacePipeline>(producer->GetOutputPort());
}

std::string ModelOption::displayName() const
{
  return path.empty() ? std::string("built-in face")
                      : std::filesystem::path(path).filename().string();
}

} // namespace sfae::app
