#include "sfaeModelOption.h"

#include "sfaeDataPath.h"
#include "sfaeDiagnostics.h"
#include "sfaeMeshIO.h"
#include "sfaeModelLoader.h"
#include "vtkSFAEFaceSource.h"
#include "vtkSFAEFapDeformFilter.h"

#include <vtkAlgorithmOutput.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

namespace sfae::app
{
namespace
{
// Merged influence files written to the temporary directory live as long as the process.
struct TemporaryFiles
{
  std::vector<std::string> paths;
  ~TemporaryFiles()
  {
    std::error_code ec;
    for (const auto& p : paths)
      std::filesystem::remove(p, ec);
  }
};
TemporaryFiles& temporaryFiles()
{
  static TemporaryFiles files;
  return files;
}
} // namespace

void ModelOption::addTo(CLI::App* cmd)
{
  cmd->add_option("--model", path,
                  "face model file: .vtp/.vtk with the SFAE arrays, or .obj/.ply/.vtp/.vtk "
                  "with --fp; default: built-in face");
  cmd->add_option("--fp", featurePoints,
                  "feature-point file of the --model mesh (data/feature-points.schema.json): "
                  "the rig is derived from it");
  cmd->add_option("--write-rig", writeRig,
                  "write the derived rig of --model/--fp as an editable feature-point file");
  cmd->add_option("--params", parameters,
                  "parameter file of the built-in face (default data/face.json)");
  cmd->add_option("--lattice", lattice,
                  "the paper's flat test lattice instead of a face (its parameter file, "
                  "default data/lattice.json, names its calibration)")
      ->expected(0, 1)
      ->default_str(dataFile("lattice.json"));
}

std::unique_ptr<FacePipeline> ModelOption::assemble() const
{
  std::unique_ptr<FacePipeline> p;
  if (!lattice.empty())
  {
    if (!path.empty() || !parameters.empty())
      throw InputError(lattice, 0,
                       "--lattice is a model of its own: give it without --model/--params");
    checkReadableFile(lattice, "a lattice parameter file (JSON)");
    p = FacePipeline::onLattice(lattice);
  }
  else if (path.empty())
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
    if (!writeRig.empty() && featurePoints.empty())
      throw InputError(writeRig, 0, "--write-rig needs --fp (a rig is derived from it)");
    ModelLoadOptions o;
    o.meshPath = path;
    o.featurePointPath = featurePoints;
    o.writeCalibration = writeRig;
    LoadedModel loaded = loadModel(o);
    for (const auto& w : loaded.warnings)
      std::cerr << w.text() << "\n";
    for (const auto& note : loaded.notes)
      std::cerr << "sfae: note: " << note << "\n";
    if (!loaded.influenceFile.empty() && writeRig.empty())
      temporaryFiles().paths.push_back(loaded.influenceFile);
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(loaded.model);
    p = std::make_unique<FacePipeline>(producer->GetOutputPort());
    if (!loaded.influenceFile.empty())
      p->deformFilter()->SetCalibrationFile(loaded.influenceFile.c_str());
  }
  return p;
}

std::unique_ptr<FacePipeline> ModelOption::makePipeline() const
{
  std::unique_ptr<FacePipeline> p = assemble();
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

vtkSmartPointer<vtkPolyData> ModelOption::neutralModel() const
{
  std::unique_ptr<FacePipeline> p = assemble();
  vtkPolyData* model = p->neutral();
  if (!model || model->GetNumberOfPoints() == 0)
    throw std::runtime_error(path.empty() ? "the face source produced no mesh"
                                          : path + ": the model has no points");
  // A copy that outlives the pipeline (its producer's output goes with it).
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(model);
  return out;
}

std::string ModelOption::displayName() const
{
  if (!lattice.empty()) return "lattice";
  return path.empty() ? std::string("built-in face")
                      : std::filesystem::path(path).filename().string();
}

} // namespace sfae::app
