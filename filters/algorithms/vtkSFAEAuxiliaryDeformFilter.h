// Auxiliary deformations: displacements that no single FAP owns, whose size is a weighted sum of
// several FAPs (data/auxiliary.json). Each entry has a region (an ellipsoid around the neutral
// mean of some feature points plus an offset, or around a position; a raised-cosine falloff
// 0.5 (1 + cos(pi r)) of the ellipsoidal radius r; optionally one side of the face only, faded in
// from the midline so that motions toward it do not cross it), per-area weights (areas by name),
// a direction (a fixed unit vector or the vertex's neutral normal) and an intensity
//
//     I = clamp( sum_i w_i * part_i(FAP_i) )   in FAP units, then * FAPU(unit) * scale  (cm)
//
// The built-in entries bunch the skin between the brows when frowning (squeeze 37/38 with
// lowered 31/32) and swell the cheeks when smiling (lip corner raise 12/13/59/60 and stretch
// 53/54). The displacement is added to the points and to the Displacement array (a new array; the
// input is never modified), so vtkSFAEFurrowFilter downstream bulges it too; a Displacement array
// is created when the input has none. Weights are computed once per model from the neutral
// positions (points - Displacement); per frame only the entries whose intensity is non-zero run.
// Calibration: data/auxiliary.json, read and re-read as vtkSFAEEffectFilter says. The input needs
// the SpecificArea point array and the FAPU field array.
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkSFAEEffectFilter.h"

#include <memory>

class SFAEFILTERS_EXPORT vtkSFAEAuxiliaryDeformFilter : public vtkSFAEEffectFilter
{
public:
  static vtkSFAEAuxiliaryDeformFilter* New();
  vtkTypeMacro(vtkSFAEAuxiliaryDeformFilter, vtkSFAEEffectFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Multiplies every auxiliary displacement (0 switches them off). Default 1.
  vtkSetClampMacro(Scale, double, 0.0, 100.0);
  vtkGetMacro(Scale, double);

protected:
  vtkSFAEAuxiliaryDeformFilter();
  ~vtkSFAEAuxiliaryDeformFilter() override;
  void ReadCalibration(const std::string& file) override;
  int Precompute(vtkPolyData* input) override;
  int Execute(vtkPolyData* input, const double* faps, vtkPolyData* output) override;

  double Scale = 1.0;

private:
  struct Cache;
  std::unique_ptr<Cache> State;

  vtkSFAEAuxiliaryDeformFilter(const vtkSFAEAuxiliaryDeformFilter&) = delete;
  void operator=(const vtkSFAEAuxiliaryDeformFilter&) = delete;
};
