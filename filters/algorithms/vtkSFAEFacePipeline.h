// The whole SFAE pipeline as one VTK algorithm, for Python and for any VTK pipeline:
//
//   model (input port 0, optional; the built-in face when nothing is connected)
//     -> vtkSFAEFapDeformFilter -> vtkSFAEAuxiliaryDeformFilter -> vtkSFAEFurrowFilter
//     -> vtkSFAEPointNormals -> vtkSFAEWrinkleFilter -> vtkSFAEHeadPoseFilter -> output
//
// It owns an sfae::FacePipeline (sfaeFacePipeline.h, the one place the stages are wired) and
// hands its stages out, so they are configured where they live: FAPs on GetDeformFilter() (or
// SetFap / SetViseme / SetExpression here; vtkSFAEFapSequence::ApplyFrame poses
// GetDeformFilter()), calibration files on each stage, face parameters on GetFaceSource(). Its
// MTime is the newest of its own and its stages', so a change to any stage re-executes it.
//
// Input: a model carrying the SFAE arrays (vtkSFAEFaceSource's, a loaded head's, the lattice's);
// it is read again when the connected data change. Output: the deformed face, as the last
// stage makes it (every array of the pipeline). A failed stage (a bad calibration file, a model
// the calibration cannot use) is reported with its message and leaves the output empty.
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>

class vtkSFAEAuxiliaryDeformFilter;
class vtkSFAEFaceSource;
class vtkSFAEFapDeformFilter;
class vtkSFAEFurrowFilter;
class vtkSFAEHeadPoseFilter;
class vtkSFAEPointNormals;
class vtkSFAEWrinkleFilter;

class SFAEFILTERS_EXPORT vtkSFAEFacePipeline : public vtkPolyDataAlgorithm
{
public:
  static vtkSFAEFacePipeline* New();
  vtkTypeMacro(vtkSFAEFacePipeline, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Low-level FAP n (3..68) in its FAPU, FAP 1 and FAP 2, and back to neutral: the deformation
  /// filter's own setters (vtkSFAEFapDeformFilter.h).
  void SetFap(int n, double value);
  double GetFap(int n);
  void SetViseme(int viseme1, int viseme2, int blend);
  void SetExpression(int expression1, int intensity1, int expression2, int intensity2);
  void ResetFaps();

  /// Stages that can be bypassed (on by default): the auxiliary deformations, the furrows'
  /// bulges, the wrinkles.
  void SetAuxiliaryEnabled(bool on);
  bool GetAuxiliaryEnabled() const { return this->AuxiliaryEnabled; }
  void SetFurrowsEnabled(bool on);
  bool GetFurrowsEnabled() const { return this->FurrowsEnabled; }
  void SetWrinklesEnabled(bool on);
  bool GetWrinklesEnabled() const { return this->WrinklesEnabled; }

  /// The built-in face's source, used when no model is connected.
  vtkSFAEFaceSource* GetFaceSource();
  vtkSFAEFapDeformFilter* GetDeformFilter();
  vtkSFAEAuxiliaryDeformFilter* GetAuxiliaryFilter();
  vtkSFAEFurrowFilter* GetFurrowFilter();
  vtkSFAEPointNormals* GetNormalsFilter();
  vtkSFAEWrinkleFilter* GetWrinkleFilter();
  vtkSFAEHeadPoseFilter* GetHeadPoseFilter();

  vtkMTimeType GetMTime() override;

protected:
  vtkSFAEFacePipeline();
  ~vtkSFAEFacePipeline() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool AuxiliaryEnabled = true;
  bool FurrowsEnabled = true;
  bool WrinklesEnabled = true;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;

  vtkSFAEFacePipeline(const vtkSFAEFacePipeline&) = delete;
  void operator=(const vtkSFAEFacePipeline&) = delete;
};
