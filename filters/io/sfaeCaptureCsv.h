// The animation files of face trackers, read as FAP streams and written from them:
//  - OpenFace 2 CSV (FeatureExtraction's output): the AU intensities AUxx_r (0..5) through the
//    FACS mapping (data/facs.json, intensity 5 = weight 1), the head's pose_Rx/Ry/Rz and the
//    eyes' gaze_angle_x/y (radians);
//  - Live Link Face CSV (Epic's iPhone app): Timecode, BlendShapeCount, ARKit's 52 blendshape
//    weights through the ARKit mapping (data/arkit.json), then the head's and each eye's yaw,
//    pitch and roll (radians).
// The two are told apart by their header. Rows are resampled to the output rate by linear
// interpolation of the FAP values between the rows around each output time.
//
// Frames: an ARKit / Live Link angle is about ARKit's face frame (+x the face's own left, +y up,
// +z out of the face: MPEG-4's), right-handed, so yaw, pitch and roll map onto head_yaw
// (+left), head_pitch (+down, a rotation about +x takes +z down) and head_roll (+right) with
// their signs as they are. OpenFace's camera frame has +x to the image's right, +y down and +z
// away from the camera, a face looking at it: pose_Rx (+: the face looks down) is head_pitch,
// pose_Ry and pose_Rz change sign (head_yaw -Ry, head_roll -Rz); gaze_angle_y (+: down) is the
// eyes' pitch and gaze_angle_x (+: to the face's own left) their yaw. Decided from the two
// tools' descriptions of their frames, not measured on a recording (examples/docs/
// face-standards.md).
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeDiagnostics.h"
#include "sfaeFapSequence.h"
#include "sfaeHighLevelFaps.h"

#include <string>
#include <vector>

namespace sfae
{

enum class CaptureFormat
{
  OpenFace,
  LiveLinkFace
};

struct CaptureReadOptions
{
  double fps = 25;     ///< the FAP stream's rate (> 0)
  double inputFps = 0; ///< Live Link Face's frame rate; 0: from the timecodes (else 60)
};

/// Whether `path` looks like a capture CSV (by its first line), so --anim can tell it from .fap.
SFAEFILTERS_EXPORT bool isCaptureCsv(const std::string& path);

/// Reads an OpenFace 2 or Live Link Face CSV as a FAP stream at `options.fps`. Throws
/// sfae::InputError naming the file, the line and the column of what is wrong (a missing
/// column, a value that is not a number, time going backwards, no rows).
SFAEFILTERS_EXPORT FapSequence readCaptureCsv(const std::string& path,
                                              const CaptureReadOptions& options = {},
                                              std::vector<Warning>* warnings = nullptr,
                                              CaptureFormat* format = nullptr);

/// Writes `sequence` as Live Link Face CSV (atomically): each frame's effective FAP values
/// (FAP 1 and 2 expanded through `library`) fitted to ARKit's shapes (fitShapeWeights), the
/// head and eye angles from their FAPs. Rows at 60 fps (Live Link Face's rate, which readers
/// assume when a file's timecodes do not show it) from 00:00:00:00, each the frame in effect at
/// its time, covering the stream's duration.
/// Returns the number of rows written.
SFAEFILTERS_EXPORT long long writeLiveLinkCsv(const std::string& path, const FapSequence& sequence,
                                              const HighLevelLibrary& library);

/// The Live Link Face column names after Timecode and BlendShapeCount: ARKit's 52 shapes as
/// Live Link spells them (EyeBlinkLeft, ...) then the nine angles.
SFAEFILTERS_EXPORT std::vector<std::string> liveLinkColumns();

} // namespace sfae
