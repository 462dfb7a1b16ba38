// sfae export --gltf: the rigged face as glTF 2.0 (morph targets per FAP or per shape of a
// face-control standard, skeleton, animation).
#include "sfaeGltfExport.h"

#include "sfaeFacePipeline.h"
#include "sfaeGltfRig.h"
#include "sfaeGltfWriter.h"
#include "sfaeShapeSet.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace sfae::app
{

void exportGltf(const std::string& out, const ModelOption& model, const FrameOptions& frames,
                const std::string& morphs)
{
  const std::optional<ShapeStandard> standard =
      morphs == "fap" ? std::nullopt : shapeStandardByName(morphs);
  if (morphs != "fap" && !standard)
    throw std::runtime_error("--morphs " + morphs + ": expected fap, arkit, facs or visemes");
  gltf::checkGltfPath(out);
  std::vector<Warning> warnings;
  FapSequence sequence;
  if (frames.posed()) sequence = frames.resolve(&warnings);
  for (const Warning& w : warnings)
    std::cerr << w.text() << "\n";

  std::unique_ptr<FacePipeline> pipeline = model.makePipeline();
  const gltf::Rig rig = standard ? gltf::buildShapeRig(*pipeline, loadShapeSet(*standard))
                                 : gltf::buildRig(*pipeline);
  gltf::Animation animation;
  const bool animated = !sequence.empty();
  if (animated)
  {
    const std::string name = !frames.streamFile().empty()
                                 ? std::filesystem::path(frames.streamFile()).stem().string()
                                 : std::string("pose");
    animation = gltf::sampleAnimation(*pipeline, rig, sequence, name);
  }
  gltf::writeGltf(out, rig, animated ? &animation : nullptr);

  size_t targets = 0;
  for (const gltf::Mesh& m : rig.meshes)
    targets += m.targets.size();
  std::cout << "wrote " << out << " (" << rig.meshes.size() << " meshes, ";
  if (rig.shapes)
    std::cout << rig.shapes->shapes.size() << " " << morphs << " shapes in " << targets
              << " morph targets, joints neck/head";
  else
    std::cout << targets << " morph targets, joints neck/head/jaw/jaw_neck";
  if (animated)
    std::cout << ", animation of " << animation.frames.size() << " frames at " << sequence.fps
              << " fps";
  std::cout << ")\n";
}

} // namespace sfae::app
