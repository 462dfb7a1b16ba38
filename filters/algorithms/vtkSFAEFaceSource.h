// The built-in neutral face as a VTK source (no input).
//
// Output: triangles in cm, MPEG-4 frame (+x the face's own left, +y up, +z gaze), with point
// arrays FeaturePoint, SpecificArea, Part, BaseColor, Normals, TCoords, ForeheadRow, ForeheadU
// and field data SpecificAreaNames, PartNames, FeaturePointCodes, FeaturePointPositions, FAPU,
// EyeballCenters, EyeballRadius, NasolabialLineL/R, FrontFacesOutward (1: back faces may be
// culled). The shape comes from a parameter file
// (data/face.json by default, documented in data/face.md).
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class SFAEFILTERS_EXPORT vtkSFAEFaceSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSFAEFaceSource* New();
  vtkTypeMacro(vtkSFAEFaceSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The face parameter file; empty (default) means sfae::dataFile("face.json").
  vtkSetStdStringFromCharMacro(ParameterFile);
  vtkGetCharFromStdStringMacro(ParameterFile);

  /// The file RequestData reads: ParameterFile, or the default when it is empty.
  std::string ResolvedParameterFile() const;

protected:
  vtkSFAEFaceSource();
  ~vtkSFAEFaceSource() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ParameterFile;

private:
  vtkSFAEFaceSource(const vtkSFAEFaceSource&) = delete;
  void operator=(const vtkSFAEFaceSource&) = delete;
};
