// Rigid head rotation by FAPs 48-50 (head_pitch, head_yaw, head_roll, in AU = 1e-5 rad), read
// from the "FAPValues" field array written by vtkSFAEFapDeformFilter, about feature point 7.1
// (top of the spine, from "FeaturePointPositions"). It runs last in the pipeline, after the
// normals and the wrinkles, so it rotates the points AND the point normals.
//
// Composition: roll first, then pitch, then yaw, all about the head's axes at rest:
//   R = Ry(yaw) * Rx(pitch) * Rz(roll)
// (right-hand rotations; fact sheet §8: positive pitch nods down, positive yaw turns to the
// face's left, positive roll tilts the top of the head to the face's right).
// Neck blend: points at or above 7.1 turn fully; below it the rotation angle fades smoothly
// (smoothstep) to 0 over NeckFadeLength cm, so the neck twists instead of tearing and the cut
// at the bottom of the neck stays still. The blended rotation is the same axis with a
// w-scaled angle (w = 1 above 7.1), so a point and its normal use the same rotation.
// "FeaturePointPositions" is replaced by the rotated positions; other arrays pass through.
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>

class SFAEFILTERS_EXPORT vtkSFAEHeadPoseFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSFAEHeadPoseFilter* New();
  vtkTypeMacro(vtkSFAEHeadPoseFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Length (cm) below 7.1 over which the neck fades to still. Default 5 cm; 0 = no blend
  /// (everything turns, including the neck).
  vtkSetClampMacro(NeckFadeLength, double, 0.0, 1000.0);
  vtkGetMacro(NeckFadeLength, double);

  /// The rotation matrix (row major) for pitch, yaw, roll in radians, in the order above.
  static void RotationMatrix(double pitch, double yaw, double roll, double m[3][3]);

protected:
  vtkSFAEHeadPoseFilter();
  ~vtkSFAEHeadPoseFilter() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double NeckFadeLength = 5.0;

private:
  struct Recycler; // output points and normals, reused once no one holds them
  std::unique_ptr<Recycler> Arrays;

  vtkSFAEHeadPoseFilter(const vtkSFAEHeadPoseFilter&) = delete;
  void operator=(const vtkSFAEHeadPoseFilter&) = delete;
};
