// sfae export: writes the built-in neutral face with its arrays (.vtp, .vtk or .ply).
#include "model_build.h"
#include "sfaeCommand.h"

#include <iostream>

namespace
{
struct ExportOptions
{
  std::string out;
  sfae::app::ModelOptions model;
};

static sfae::app::CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<ExportOptions>();
      CLI::App* cmd = app.add_subcommand("export", "Write the built-in neutral face model");
      cmd->add_option("--out,-o", opts->out, "Output file: .vtp, .vtk (legacy 4.2) or .ply")
          ->required();
      cmd->add_option("--params", opts->model.parameterFile,
                      "Face parameter file (default: data/face.json)");
      cmd->callback(
          [opts]
          {
            // build first, then write: later options (FAPs, overrides) change the first step only
            auto model = sfae::app::buildModel(opts->model);
            sfae::app::writeModel(model, opts->out);
            std::cout << "wrote " << opts->out << " (" << model->GetNumberOfPoints()
                      << " vertices, " << model->GetNumberOfPolys() << " triangles)\n";
          });
    });
} // namespace
