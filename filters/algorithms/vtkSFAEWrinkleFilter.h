// Forehead wrinkles from raised eyebrows (and patches of wrinkles anchored on feature points, as
// on the bridge of the nose), made by tilting the vertex NORMALS only: no point moves, Gouraud
// shading turns the periodic tilt into dark and light bands.
//
// For a forehead vertex (ForeheadRow r >= 0, ForeheadU u in -1..1) the normal n is turned in the
// plane of n and the local "up" tangent t = normalize(y - (y.n) n) -- a tilt about the local
// horizontal axis, the x axis for a forehead facing +z -- by the angle
//
//     theta = A(u) * fade(r, u) * P(r),    n' = cos(theta) n + sin(theta) t
//     P(r) = sum_k w_k sin(2 pi (r / period_k + phase_k)) / sum_k |w_k|
//
// (one periodic function, or several: wrinkles of unequal depth and spacing), so the bands follow
// the grid rows (which move up with the brows; on any model, the rows of its ForeheadRow array).
// A(u) blends the two sides' amplitudes across the midline with a smoothstep of half-width
// midline_blend_u: A = s(u) A_left + (1 - s(u)) A_right, s = 1 on the face's left (+x; the filter
// finds which sign of ForeheadU that is from the geometry). A side's amplitude is min(max_tilt,
// tilt_per_unit * I), I being a weighted sum of the POSITIVE parts of that side's eyebrow raises
// (31, 33, 35 left; 32, 34, 36 right): lowered or neutral brows leave the normals untouched, bit
// for bit. fade is the product of smoothsteps over fade_rows_bottom rows above the brow line,
// fade_rows_top rows below the top row, and fade_side_u of ForeheadU at |u| -> 1; it is 0 on the
// border rows.
//
// Patches ("patches" in the calibration) wrinkle places that have no grid, on any head with the
// feature points they name (the bridge of the nose with raise_nose): a patch's axis runs from the
// mean neutral position of its `from` points to that of its `to` points, and each vertex of its
// areas within its extent along the axis (s) and its half-width across it (perpendicular to the
// axis and to z) has its normal tilted toward the axis by A * fade * sin(2 pi (s / period +
// phase)); A = min(max_tilt, tilt_per_unit * I), I the positive part of the patch's FAP sum. A
// model without the points, the FAPU or the areas gets no patch. Calibration:
// data/wrinkles.json, read and re-read as vtkSFAEEffectFilter says. Runs after
// vtkSFAEPointNormals: the input needs point normals named Normals (it tilts fresh ones).
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkSFAEEffectFilter.h"

#include <memory>

class SFAEFILTERS_EXPORT vtkSFAEWrinkleFilter : public vtkSFAEEffectFilter
{
public:
  static vtkSFAEWrinkleFilter* New();
  vtkTypeMacro(vtkSFAEWrinkleFilter, vtkSFAEEffectFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Multiplies the tilt (0 switches the wrinkles off). Default 1.
  vtkSetClampMacro(AmplitudeScale, double, 0.0, 10.0);
  vtkGetMacro(AmplitudeScale, double);

protected:
  vtkSFAEWrinkleFilter();
  ~vtkSFAEWrinkleFilter() override;
  void ReadCalibration(const std::string& file) override;
  int Precompute(vtkPolyData* input) override;
  int Execute(vtkPolyData* input, const double* faps, vtkPolyData* output) override;

  double AmplitudeScale = 1.0;

private:
  struct Cache;
  std::unique_ptr<Cache> State;

  vtkSFAEWrinkleFilter(const vtkSFAEWrinkleFilter&) = delete;
  void operator=(const vtkSFAEWrinkleFilter&) = delete;
};
