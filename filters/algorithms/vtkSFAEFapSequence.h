// A FAP stream (sfae::FapSequence) as a vtkObject, so scripts (Python through VTK's wrapping)
// can read, inspect, edit and write .fap files and play them through vtkSFAEFapDeformFilter.
//
// The C++ reader and writer throw on bad input; here every failure is a VTK error plus a return
// value of 0 (or false), and the message the reader gave ("FILE:LINE: what was expected") is kept
// in GetErrorMessage() so a script can report it (the Python package's sfae.read_fap raises it
// as an exception). A failed read leaves the previous sequence untouched.
//
// Frames are addressed by index (0 .. GetNumberOfFrames()-1, in frame-number order); FAPs by
// their MPEG-4 number (3..68 for values; FAP 1 / 2 are the viseme and expression records).
#pragma once

#include "SFAEFiltersModule.h"
#include "vtkObject.h"

#include <memory>
#include <string>

class vtkSFAEFapDeformFilter;
#ifndef __VTK_WRAP__
namespace sfae
{
struct FapSequence;
}
#endif

class SFAEFILTERS_EXPORT vtkSFAEFapSequence : public vtkObject
{
public:
  static vtkSFAEFapSequence* New();
  vtkTypeMacro(vtkSFAEFapSequence, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What a frame holds for the FAPs it does not send (sfae::UnmaskedPolicy), used by ReadFile.
  enum UnmaskedPolicies
  {
    UnmaskedZero = 0, ///< unsent = 0, what text-file players do (default)
    UnmaskedHold = 1  ///< unsent = last sent value, what a bitstream decoder does
  };
  vtkSetClampMacro(UnmaskedPolicy, int, UnmaskedZero, UnmaskedHold);
  vtkGetMacro(UnmaskedPolicy, int);
  /// Optional fill-ins of the reader (sfaeFapFile.h), off by default.
  vtkSetMacro(InterpolateLeftRight, bool);
  vtkGetMacro(InterpolateLeftRight, bool);
  vtkBooleanMacro(InterpolateLeftRight, bool);
  vtkSetMacro(InterpolateInnerOuterLip, bool);
  vtkGetMacro(InterpolateInnerOuterLip, bool);
  vtkBooleanMacro(InterpolateInnerOuterLip, bool);

  /// Reads a .fap file (all dialects sfae reads). 1 on success; 0 with GetErrorMessage() set.
  int ReadFile(const char* path);
  /// Writes a version 2.1 .fap file atomically. 1 on success; 0 with GetErrorMessage() set.
  int WriteFile(const char* path);
  /// The message of the last failed ReadFile/WriteFile/edit ("" after a success).
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }
  /// Warnings of the last successful read ("FILE:LINE: warning: ...").
  int GetNumberOfWarnings() const;
  const char* GetWarning(int index) const;

  /// An empty sequence with the given name and frame rate.
  void Initialize(const char* name, double fps);
  const char* GetName() const;
  /// Frames per second; must be finite and > 0 (else an error, nothing changes).
  void SetFps(double fps);
  double GetFps() const;

  vtkIdType GetNumberOfFrames() const;
  /// Seconds from the first frame's start to the last frame's end (0 when empty).
  double GetDuration() const;
  /// Start time (s) of frame `index`, relative to the first frame.
  double GetFrameTime(vtkIdType index) const;
  /// The frame number written in the file.
  int GetFrameNumber(vtkIdType index) const;
  /// The index of the frame in effect at time t (s); -1 when empty.
  vtkIdType GetFrameAtTime(double t) const;

  /// Value of FAP n (3..68) in frame `index` (after the unmasked policy); 0 for a bad argument
  /// (with an error).
  double GetValue(vtkIdType index, int fap) const;
  /// Whether frame `index` sent FAP n (1..68): what the file carried.
  bool IsSent(vtkIdType index, int fap) const;
  /// Whether frame `index` defines FAP n (1..68): sent, held by UnmaskedHold, or filled in by an
  /// interpolation option. What ApplyFrame poses the face with.
  bool IsDefined(vtkIdType index, int fap) const;
  /// FAP 1 of frame `index`: {select1, select2, blend, def}.
  void GetViseme(vtkIdType index, int record[4]) const;
  /// FAP 2 of frame `index`: {select1, intensity1, select2, intensity2, init_face, def}.
  void GetExpression(vtkIdType index, int record[6]) const;

  /// Appends a frame numbered `frameNumber` (must be above the last one; -1 = last + 1) with
  /// nothing sent. Returns its index, or -1 (with an error) for a bad number.
  vtkIdType AddFrame(int frameNumber);
  /// Sets FAP n (3..68) of frame `index` and marks it sent (and defined). Later frames that held
  /// the old value keep it: the unmasked policy ran when the file was read.
  void SetValue(vtkIdType index, int fap, double value);
  /// Sets FAP 1 (visemes 0..14, blend 0..63) / FAP 2 (expressions 0..6, intensities 0..63) of a
  /// frame and marks it sent. Out-of-range fields are an error (nothing changes).
  void SetViseme(vtkIdType index, int select1, int select2, int blend);
  void SetExpression(vtkIdType index, int select1, int intensity1, int select2, int intensity2);

  /// Poses `filter` with frame `index` (vtkSFAEFapDeformFilter::SetFrame). false for a bad
  /// index or a null filter.
  bool ApplyFrame(vtkIdType index, vtkSFAEFapDeformFilter* filter) const;

#ifndef __VTK_WRAP__
  /// The sequence itself, for C++ callers.
  const sfae::FapSequence& GetSequence() const;
  void SetSequence(const sfae::FapSequence& sequence);
#endif

protected:
  vtkSFAEFapSequence();
  ~vtkSFAEFapSequence() override;

  int UnmaskedPolicy = UnmaskedZero;
  bool InterpolateLeftRight = false;
  bool InterpolateInnerOuterLip = false;

private:
  bool CheckFrame(vtkIdType index, const char* what) const;
  void Fail(const std::string& message) const;

  std::unique_ptr<sfae::FapSequence> Sequence;
  struct WarningList;
  std::unique_ptr<WarningList> Warnings;
  mutable std::string ErrorMessage;

  vtkSFAEFapSequence(const vtkSFAEFapSequence&) = delete;
  void operator=(const vtkSFAEFapSequence&) = delete;
};
