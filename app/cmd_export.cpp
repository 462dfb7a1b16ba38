// sfae export: the face as a mesh file with its arrays: the neutral model, one posed frame
// (--set, --viseme, --expression, or --fap FILE --frame K), or every frame of a FAP file into a
// directory (--fap FILE --frames all|A:B --out DIR).
#include "sfaeCommand.h"
#include "sfaeFacePipeline.h"
#include "sfaeFrameOptions.h"
#include "sfaeGltfExport.h"
#include "sfaeInterrupt.h"
#include "sfaeMeshIO.h"
#include "sfaeModelOption.h"
#include "sfaeProgress.h"

#include <vtkPolyData.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace sfae::app
{
namespace
{
struct ExportOptions
{
  FrameOptions frame;
  ModelOption model;
  std::string out;
  int frameIndex = -1;
  std::string format = "vtp";
  std::string gltf;
  std::string morphs = "fap";
};

// A directory for the frames of a run: created when its parent exists.
void prepareDirectory(const std::string& out)
{
  const fs::path dir(out);
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  if (fs::exists(dir, ec))
    throw std::runtime_error(
        out +
        ": exists and is not a directory (--frames writes one file per frame into a directory)");
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw std::runtime_error(out + ": cannot create the output directory: '" + parent.string() +
                             "' does not exist");
  if (!fs::create_directory(dir, ec) && !fs::is_directory(dir))
    throw std::runtime_error(out + ": cannot create the output directory: " + ec.message());
}

int run(ExportOptions o)
{
  if (!o.gltf.empty())
  {
    if (!o.out.empty())
      throw std::runtime_error("give either --out (a mesh) or --gltf (the rigged face), not both");
    exportGltf(o.gltf, o.model, o.frame, o.morphs);
    return 0;
  }
  if (o.morphs != "fap")
    throw std::runtime_error("--morphs " + o.morphs +
                             " needs --gltf: mesh files carry no morph "
                             "targets");
  if (o.out.empty()) throw std::runtime_error("--out is required");
  if (o.frameIndex >= 0)
  {
    if (o.frame.streamFile().empty())
      throw std::runtime_error("--frame needs --fap FILE or --anim FILE");
    o.frame.frames = std::to_string(o.frameIndex);
  }
  const bool many = !o.frame.streamFile().empty() && o.frameIndex < 0;
  const std::string ext = "." + o.format;
  if (many)
  {
    if (!isWritableMeshExtension(ext))
      throw std::runtime_error("--format " + o.format + ": expected vtp, vtk or ply");
  }
  else if (!isWritableMeshExtension(meshExtension(o.out)))
    throw std::runtime_error(o.out + ": unknown mesh format '" + meshExtension(o.out) +
                             "' (expected .vtp, .vtk or .ply)");

  std::vector<Warning> warnings;
  std::unique_ptr<FacePipeline> pipeline = o.model.makePipeline();
  if (!o.frame.posed())
  {
    // The neutral model as the engine owns it: no deformation stage has touched it.
    vtkPolyData* model = pipeline->neutral();
    writeMesh(model, o.out);
    std::cout << "wrote " << o.out << " (" << model->GetNumberOfPoints() << " vertices, "
              << model->GetNumberOfPolys() << " triangles)\n";
    return 0;
  }
  const FapSequence seq = o.frame.resolve(&warnings);
  for (const auto& w : warnings)
    std::cerr << w.text() << "\n";
  if (!many)
  {
    pipeline->setFrame(seq.frames.front());
    vtkPolyData* mesh = pipeline->update();
    writeMesh(mesh, o.out);
    std::cout << "wrote " << o.out << " (" << mesh->GetNumberOfPoints() << " vertices, "
              << mesh->GetNumberOfPolys() << " triangles)\n";
    return 0;
  }
  prepareDirectory(o.out);
  installInterruptHandlers();
  ProgressBar bar("export", long(seq.size()));
  std::size_t done = 0;
  for (const FapFrame& f : seq.frames)
  {
    if (interrupted()) break;
    pipeline->setFrame(f);
    char name[64];
    std::snprintf(name, sizeof name, "frame_%05d%s", f.frameNumber, ext.c_str());
    writeMesh(pipeline->update(), (fs::path(o.out) / name).string());
    bar.update(long(++done));
  }
  bar.finish();
  if (interrupted())
  {
    std::cerr << "sfae: interrupted (signal " << interruptSignal() << ") after " << done << " of "
              << seq.size() << " frames; every written file is complete\n";
    return 130;
  }
  std::cout << "wrote " << done << " meshes to " << o.out << "\n";
  return 0;
}

CommandRegistrar reg(
    [](CLI::App& app)
    {
      auto opts = std::make_shared<ExportOptions>();
      CLI::App* cmd = app.add_subcommand(
          "export",
          "write the face as .vtp/.vtk/.ply (neutral, posed, every frame of a FAP file) or glTF");
      opts->frame.addTo(cmd, true);
      opts->model.addTo(cmd);
      cmd->add_option(
          "--out,-o", opts->out,
          "output file (.vtp, .vtk legacy 4.2, .ply), or a directory with --fap --frames");
      cmd->add_option("--gltf", opts->gltf,
                      "write the rigged face as glTF 2.0 (.glb/.gltf) instead: a morph target per "
                      "FAP, head/jaw skeleton, eyeball nodes; with --fap or --set an animation");
      cmd->add_option("--morphs", opts->morphs,
                      "with --gltf, the morph targets: fap (default, one per FAP), arkit (the 52 "
                      "ARKit blendshapes), facs (action units) or visemes (Oculus's 15)")
          ->check(CLI::IsMember(
              std::vector<std::string>(std::begin(kMorphSets), std::end(kMorphSets))));
      cmd->add_option("--frame", opts->frameIndex, "one frame (0-based index) of the --fap file")
          ->check(CLI::NonNegativeNumber);
      cmd->add_option("--format", opts->format,
                      "file type of --frames runs: vtp (default), vtk, ply");
      cmd->callback([opts]() { exitStatus() = run(*opts); });
    });
} // namespace
} // namespace sfae::app
