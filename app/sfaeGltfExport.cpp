// sfae export --gltf: the rigged face as glTF 2.0 (morph targets per FAP, skeleton, animation).
#include "sfaeGltfExport.h"

#include "sfaeFacePipeline.h"
#include "sfaeGltfRig.h"
#include "sfaeGltfWriter.h"

#include <filesystem>
#include <iostream>
#include <memory>

namespace sfae::app
{

void exportGltf(const std::string& out, const ModelOption& model, const FrameOptions& frames)
{
  gltf::checkGltfPath(out);
  std::vector<Warning> warnings;
  FapSequence sequence;
  if (frames.posed()) sequence = frames.resolve(&warnings);
  for (const Warning& w : warnings)
    std::cerr << w.text() << "\n";

  std::unique_ptr<FacePipeline> pipeline = model.makePipeline();
  const gltf::Rig rig = gltf::buildRig(*pipeline);
  gltf::Animation animation;
  const bool animated = !sequence.empty();
  if (animated)
  {
    const std::string name = !frames.fapFile.empty()
                                 ? std::filesystem::path(frames.fapFile).stem().string()
                                 : std::string("pose");
    animation = gltf::sampleAnimation(*pipeline, rig, sequence, name);
  }
  gltf::writeGltf(out, rig, animated ? &animation : nullptr);

  size_t targets = 0;
  for (const gltf::Mesh& m : rig.meshes)
    targets += m.targets.size();
  std::cout << "wrote " << out << " (" << rig.meshes.size() << " meshes, " << targets
            << " morph targets, joints neck/head/jaw/jaw_neck";
  if (animated)
    std::cout << ", animation of " << animation.frames.size() << " frames at " << sequence.fps
              << " fps";
  std::cout << ")\n";
}

} // namespace sfae::app
