// The flat polygonal lattice of the paper's demonstrations (Pasquariello & Pelachaud 2002,
// Figs. 16-27) as a VTK source (no input): a square grid of triangles in the z = 0 plane facing
// +z, with the point and field arrays of the model contract (as vtkSFAEFaceSource: FeaturePoint,
// SpecificArea, Part, BaseColor, Normals, ForeheadRow, ForeheadU; SpecificAreaNames, PartNames,
// FeaturePointCodes, FeaturePointPositions, FAPU, and the furrow line FurrowLine), so SFAE's own
// filters deform it unchanged: an area of influence on flat skin, a furrow line with a bulge on
// one side, wrinkles on the bulge.
//
// The layout comes from a parameter file (data/lattice.json by default), which also names the
// calibration the filters need on the lattice (data/lattice/*.json): GetCalibrationFile().
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <map>
#include <string>

class SFAEFILTERS_EXPORT vtkSFAELatticeSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSFAELatticeSource* New();
  vtkTypeMacro(vtkSFAELatticeSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The lattice parameter file; empty (default) means sfae::dataFile("lattice.json").
  vtkSetStdStringFromCharMacro(ParameterFile);
  vtkGetCharFromStdStringMacro(ParameterFile);

  /// The file RequestData reads: ParameterFile, or the default when it is empty.
  std::string ResolvedParameterFile() const;

  /// The calibration file of one filter on the lattice ("influence", "rigid", "auxiliary",
  /// "furrows" or "wrinkles"), as the parameter file names it, resolved against the parameter
  /// file's folder. Empty before a successful update or for an unknown kind.
  std::string GetCalibrationFile(const std::string& kind) const;

protected:
  vtkSFAELatticeSource();
  ~vtkSFAELatticeSource() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ParameterFile;
  std::map<std::string, std::string> Calibration;

private:
  vtkSFAELatticeSource(const vtkSFAELatticeSource&) = delete;
  void operator=(const vtkSFAELatticeSource&) = delete;
};
