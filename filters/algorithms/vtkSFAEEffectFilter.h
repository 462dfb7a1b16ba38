// The skeleton shared by the effect filters (vtkSFAEAuxiliaryDeformFilter, vtkSFAEFurrowFilter,
// vtkSFAEWrinkleFilter): each runs after vtkSFAEFapDeformFilter, reads the frame's FAP values from
// its FAPValues field array, takes its parameters from one calibration file, and computes once
// per model what does not change between frames. This class is the part of RequestData they have
// in common, so that a subclass writes only what it computes. In order:
//
//   1. The output starts as the input passed through (points, cells, every array shared).
//   2. An input without FAPValues (no deformation filter upstream), without points, or without a
//      point array the subclass declared with PassThroughWithout() stays as it is: success.
//   3. An array the subclass declared with RequirePointArray() / RequireFieldArray() is missing:
//      an error naming it.
//   4. The calibration is read when the rule below says so; a bad file is an error naming its
//      file and line (sfae::InputError).
//   5. When the model changed (point count, SpecificArea array, cells), the calibration was read
//      again, or PrecomputeSettingsChanged(): Precompute(), counted by PrecomputeCount.
//   6. Execute(): the frame.
//
// A failure at any step (a subclass reports its own with vtkErrorMacro and returns 0) leaves the
// output empty, never half filled, and RequestData returns 0; the next update tries again.
//
// The calibration is read again when CalibrationFile names another file, when the file's
// modification time on disk changes, or after ReloadCalibration() (the rule of
// sfaeCalibrationSlot.h, the same for vtkSFAEFapDeformFilter). Editing the file does not
// Modified() the filter: call Modified() (or change a FAP) so that the pipeline runs again.
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <string>

class SFAEFILTERS_EXPORT vtkSFAEEffectFilter : public vtkPolyDataAlgorithm
{
public:
  vtkAbstractTypeMacro(vtkSFAEEffectFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The calibration file. Each subclass sets its default (a file of sfae::dataFile()), which an
  /// empty name or nullptr also means.
  vtkSetStringMacro(CalibrationFile);
  vtkGetStringMacro(CalibrationFile);
  /// Reads the calibration again on the next update, even if the file looks unchanged.
  void ReloadCalibration();

  /// How many times the per-model precomputation ran (tests check it runs once per model).
  vtkGetMacro(PrecomputeCount, int);

protected:
  /// `defaultCalibration`: the name in the data folder of the calibration file read by default.
  explicit vtkSFAEEffectFilter(const char* defaultCalibration);
  ~vtkSFAEEffectFilter() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Declared in a subclass's constructor: a point array (with `components` components, 0 for
  /// any number, and a value for every point) or field array the filter cannot work without;
  /// `hint`, when given, ends the error message (what to do about it). A field array FAPU counts
  /// only with five valid distances.
  void RequirePointArray(const char* name, int components = 0, const char* hint = nullptr);
  void RequireFieldArray(const char* name);
  /// Declared in a subclass's constructor: without this point array the input holds nothing for
  /// the filter (the furrows bulge a Displacement) and passes through unchanged.
  void PassThroughWithout(const char* name, int components = 0);

  /// Reads `file` into the subclass's calibration; throws sfae::InputError (file, line, key) on a
  /// bad file. Called only when the calibration must be read.
  virtual void ReadCalibration(const std::string& file) = 0;
  /// The work done once per model and calibration. Returns 0 after a vtkErrorMacro when the
  /// model cannot be used.
  virtual int Precompute(vtkPolyData* input) = 0;
  /// One frame: `output` is `input` passed through, `faps[n - 1]` the value of FAP n (finite).
  /// Returns 0 after a vtkErrorMacro on failure.
  virtual int Execute(vtkPolyData* input, const double* faps, vtkPolyData* output) = 0;
  /// Whether a setting of the subclass that Precompute() reads changed since it last ran.
  virtual bool PrecomputeSettingsChanged() { return false; }

  char* CalibrationFile = nullptr;
  int PrecomputeCount = 0;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;

  vtkSFAEEffectFilter(const vtkSFAEEffectFilter&) = delete;
  void operator=(const vtkSFAEEffectFilter&) = delete;
};
