// Rigid head rotation by FAPs 48-50 (head_pitch, head_yaw, head_roll, in AU = 1e-5 rad), read
// from the "FAPValues" field array written by vtkSFAEFapDeformFilter, about feature point 7.1
// (top of the spine, from "FeaturePointPositions"). It runs last in the pipeline, after the
// normals and the wrinkles, so it rotates the points AND the point normals.
//
// Composition: roll first, then pitch, then yaw, all about the head's axes at rest:
//   R = Ry(yaw) * Rx(pitch) * Rz(roll)
// (right-hand rotations; fact sheet §8: positive pitch nods down, positive yaw turns to the
// face's left, positive roll tilts the top of the head to the face's right).
// Neck blend: the head ends at a line in the y-z plane from 7.1 at the back, along the jaw's
// corners (2.13/2.14) to the bottom of the chin (2.1) at the front; points above it turn fully
// and below it the rotation angle fades smoothly (smoothstep) to 0 at NeckFadeLength cm below
// 7.1 (the nape fades over that length, the throat over what is left below the chin), so the
// neck twists and bends instead of tearing or folding and the cut at the bottom stays still. The
// weight follows each point's neutral position (NeutralPoints when present). The blended
// rotation is the same axis with a w-scaled angle, so a point and its normal turn alike.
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

  /// How far (cm) below 7.1 the neck is still: the turn fades from the head's lower edge to
  /// nothing there. Default 14 cm (the built-in face's neck is 14.6 cm long from 7.1 to its
  /// cut); 0 = no blend (everything turns, including the neck).
  vtkSetClampMacro(NeckFadeLength, double, 0.0, 1000.0);
  vtkGetMacro(NeckFadeLength, double);

  /// The rotation matrix (row major) for pitch, yaw, roll in radians, in the order above.
  static void RotationMatrix(double pitch, double yaw, double roll, double m[3][3]);

protected:
  vtkSFAEHeadPoseFilter();
  ~vtkSFAEHeadPoseFilter() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double NeckFadeLength = 14.0;

private:
  struct Recycler; // output points and normals, reused once no one holds them
  std::unique_ptr<Recycler> Arrays;

  vtkSFAEHeadPoseFilter(const vtkSFAEHeadPoseFilter&) = delete;
  void operator=(const vtkSFAEHeadPoseFilter&) = delete;
};
