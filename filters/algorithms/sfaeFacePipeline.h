// The full SFAE pipeline, wired once for every consumer (viewer, batch renderer, exporter,
// benchmarks, Python):
//
//   vtkSFAEFaceSource (or a loaded model)
//     -> vtkSFAEFapDeformFilter       eq. 3 areas of influence, jaw, eyes, tongue, FAP 1/2
//     -> vtkSFAEAuxiliaryDeformFilter frown zone, cheek swell
//     -> vtkSFAEFurrowFilter          eq. 2 furrows and bulges
//     -> vtkSFAEPointNormals          fresh normals every frame
//     -> vtkSFAEWrinkleFilter         forehead wrinkles (normals only)
//     -> vtkSFAEHeadPoseFilter        rigid head rotation about 7.1 (points and normals)
//
// The FAP values are set on the deformation filter; it publishes the frame's effective values as
// the FAPValues field array, which every later stage reads.
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeFapFrame.h"

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkAlgorithmOutput;
class vtkObject;
class vtkPolyData;
class vtkSFAEAuxiliaryDeformFilter;
class vtkSFAEFaceSource;
class vtkSFAEFapDeformFilter;
class vtkSFAEFurrowFilter;
class vtkSFAEHeadPoseFilter;
class vtkSFAEPointNormals;
class vtkSFAEWrinkleFilter;

namespace sfae
{
class VtkErrorCapture;

class SFAEFILTERS_EXPORT FacePipeline
{
public:
  /// Built on the generated face.
  FacePipeline();
  /// Built on another model (a reader's output port carrying the model contract arrays).
  explicit FacePipeline(vtkAlgorithmOutput* model);
  /// Built on the paper's flat test lattice (vtkSFAELatticeSource; parameter file, default
  /// data/lattice.json), with the calibration files it names set on every filter. Throws
  /// std::runtime_error with the source's message when the file cannot be used.
  static std::unique_ptr<FacePipeline> onLattice(const std::string& parameterFile = "");
  ~FacePipeline();
  FacePipeline(const FacePipeline&) = delete;
  FacePipeline& operator=(const FacePipeline&) = delete;

  void setFrame(const FapFrame& frame);
  void setFap(int fapNumber, double value);
  /// Back to the neutral face (all FAPs 0, no viseme or expression).
  void reset();

  /// Stages that can be switched off (for comparisons and for models without their regions).
  void setFurrowsEnabled(bool on);
  void setWrinklesEnabled(bool on);
  void setAuxiliaryEnabled(bool on);

  vtkAlgorithmOutput* outputPort();
  /// Updates and returns the deformed face. Throws std::runtime_error with the first stage's
  /// error message (a bad calibration file, say) instead of handing back an empty mesh.
  vtkPolyData* update();
  /// The neutral model (the pipeline's input), updated; throws like update().
  vtkPolyData* neutral();

  vtkSFAEFaceSource* faceSource() const; ///< null for a loaded model
  vtkSFAEFapDeformFilter* deformFilter() const;
  vtkSFAEAuxiliaryDeformFilter* auxiliaryFilter() const;
  vtkSFAEFurrowFilter* furrowFilter() const;
  vtkSFAEPointNormals* normalsFilter() const;
  vtkSFAEWrinkleFilter* wrinkleFilter() const;
  vtkSFAEHeadPoseFilter* headPoseFilter() const;

private:
  void connect(vtkAlgorithmOutput* model);
  void rewire();
  void throwIfFailed();

  // The first error any stage reported since the last update that threw it (the stages' errors
  // are recorded instead of printed, also when a renderer drives the update).
  std::unique_ptr<VtkErrorCapture> Errors;

  vtkSmartPointer<vtkSFAEFaceSource> Source;
  vtkSmartPointer<vtkAlgorithm> ModelProducer;
  vtkSmartPointer<vtkSFAEFapDeformFilter> Deform;
  vtkSmartPointer<vtkSFAEAuxiliaryDeformFilter> Auxiliary;
  vtkSmartPointer<vtkSFAEFurrowFilter> Furrow;
  vtkSmartPointer<vtkSFAEPointNormals> Normals;
  vtkSmartPointer<vtkSFAEWrinkleFilter> Wrinkle;
  vtkSmartPointer<vtkSFAEHeadPoseFilter> HeadPose;
  bool FurrowsOn = true, WrinklesOn = true, AuxiliaryOn = true;
};

} // namespace sfae
