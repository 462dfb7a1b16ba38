// Inspection overlays of the viewer: influence ellipsoids, the weight heatmap, specific areas
// and feature points, each with its legend; and picking on the face.
#pragma once

#include "SFAEWidgetsModule.h"

#include <memory>
#include <string>

namespace sfae
{
class FacePipeline;
class FaceScene;

class SFAEWIDGETS_EXPORT Overlays
{
public:
  Overlays(FacePipeline& pipeline, FaceScene& scene);
  ~Overlays();

  /// Shows what `state` asks for (indexed by sfae::Overlay), for the selected FAP or its group.
  void update(const bool* state, int selectedFap, bool wholeGroup);

  struct PickResult
  {
    long vertex = -1;
    int featurePointFap = 0; ///< a FAP moving the picked FP, when the pick hit one
    std::string description;
  };
  /// Picks the face at display coordinates.
  PickResult pick(int x, int y);

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace sfae
