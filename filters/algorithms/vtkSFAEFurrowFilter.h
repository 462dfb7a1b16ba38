// Furrows and bulges (paper eq. 2): the skin on the cheek side of a furrow line (zone B) rises
// along its neutral normal by
//
//     h = |dx| * K1 * 0.5 * (1 + cos(pi * d)) * (1 - exp(-d' / K2))      for d < 1, 0 beyond
//
// where dx is the vertex's own local displacement (the Displacement array written upstream by
// vtkSFAEFapDeformFilter and vtkSFAEAuxiliaryDeformFilter), d its neutral distance to the
// furrow's feature point divided by the furrow's radius (so "cos d" of the paper is read as a
// raised cosine over the radius: 1 at the FP, 0 at and beyond one radius), and d' its neutral
// distance to the furrow line. The inner side (zone A) moves but does not rise, so the line shows
// as a crease. h is further multiplied by the weight of the vertex's area in the furrow's zone B
// and by a drive gate min(1, drive / full), drive being a weighted sum of the positive parts of
// the FAPs that deepen the furrow (for the nasolabial furrow: raising and stretching the lip
// corner), so a lip corner pulled down (sadness) does not build a smile fold.
//
// The normal is the input's Normals array: the face source's neutral normals, which pass
// unchanged down to vtkSFAEPointNormals after this filter (area-weighted neutral normals are
// computed when there is none). The furrow line is the polyline of the vertex ids in the field
// array named by the calibration (NasolabialLineL/R) when the model has it, else the boundary
// between the furrow's inner and outer areas: in every triangle with vertices of both, the
// segment joining the midpoints of its inner-outer edges. Distances are computed once per model
// from the neutral positions (points - Displacement).
//
// Output: the points moved, the Displacement array with the bulge added (a new array; the input
// is never modified) and a point array FurrowBulge (float, h in cm; 0 outside zone B).
// Calibration: data/furrows.json (see its comments and sfaeFxCalibration.h), read and re-read as
// vtkSFAEEffectFilter says. An input without a Displacement array has nothing to bulge and passes
// through; the input needs the SpecificArea point array and the FAPU field array.
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkSFAEEffectFilter.h"

#include <memory>
#include <string>

class SFAEFILTERS_EXPORT vtkSFAEFurrowFilter : public vtkSFAEEffectFilter
{
public:
  static vtkSFAEFurrowFilter* New();
  vtkTypeMacro(vtkSFAEFurrowFilter, vtkSFAEEffectFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Multiplies every bulge (0 switches the furrows off, 1 is the calibration). Default 1.
  vtkSetClampMacro(BulgeScale, double, 0.0, 100.0);
  vtkGetMacro(BulgeScale, double);

  /// Laplacian smoothing steps applied to a furrow line found from the area boundary (a
  /// staircase on the mesh; see sfaeFxFurrowLine.h). Default 8; 0 keeps the raw boundary.
  vtkSetClampMacro(LineSmoothingIterations, int, 0, 1000);
  vtkGetMacro(LineSmoothingIterations, int);

protected:
  vtkSFAEFurrowFilter();
  ~vtkSFAEFurrowFilter() override;
  void ReadCalibration(const std::string& file) override;
  int Precompute(vtkPolyData* input) override;
  int Execute(vtkPolyData* input, const double* faps, vtkPolyData* output) override;
  bool PrecomputeSettingsChanged() override;

  double BulgeScale = 1.0;
  int LineSmoothingIterations = 8;

private:
  struct Cache;
  std::unique_ptr<Cache> State;

  vtkSFAEFurrowFilter(const vtkSFAEFurrowFilter&) = delete;
  void operator=(const vtkSFAEFurrowFilter&) = delete;
};
