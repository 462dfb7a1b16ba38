// The heads the face tests pose: the built-in face and, when ../shared/reference is there, the
// ICT-FaceKit head loaded as a user loads it (its derived rig), each with its pipeline and its
// neutral mesh. Built once per test program: the pipelines keep their per-model precomputation.
#pragma once

#include "reference_head.h"
#include "sfaeFacePipeline.h"
#include "sfaeModelLoader.h"
#include "vtkSFAEFapDeformFilter.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTrivialProducer.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sfae::test
{
struct Head
{
  std::string name;
  std::unique_ptr<sfae::FacePipeline> pipeline;
  vtkSmartPointer<vtkPolyData> neutral;
};

inline Head builtInHead()
{
  Head h{"built-in face", std::make_unique<sfae::FacePipeline>(), nullptr};
  h.neutral = vtkSmartPointer<vtkPolyData>::New();
  h.neutral->DeepCopy(h.pipeline->neutral());
  return h;
}

inline Head loadedHead(const ReferenceHead& ref)
{
  namespace fs = std::filesystem;
  sfae::ModelLoadOptions o;
  o.meshPath = ref.mesh;
  o.featurePointPath = ref.featurePoints;
  o.influenceOutput = (fs::temp_directory_path() / "sfae-test-heads-ict.infl.json").string();
  sfae::LoadedModel loaded = sfae::loadModel(o);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(loaded.model);
  Head h{"ICT head", std::make_unique<sfae::FacePipeline>(producer->GetOutputPort()), nullptr};
  if (!loaded.influenceFile.empty())
    h.pipeline->deformFilter()->SetCalibrationFile(loaded.influenceFile.c_str());
  h.neutral = vtkSmartPointer<vtkPolyData>::New();
  h.neutral->DeepCopy(h.pipeline->neutral());
  return h;
}

/// The built-in face, then the ICT head when it is there.
inline std::vector<Head>& heads()
{
  static std::vector<Head> all = []
  {
    std::vector<Head> v;
    v.push_back(builtInHead());
    if (const auto ref = referenceHead()) v.push_back(loadedHead(*ref));
    return v;
  }();
  return all;
}
} // namespace sfae::test
