// VTK reports errors by printing them (vtkErrorMacro -> vtkOutputWindow) and returning failure.
// The command line wants one clear message and an exit status instead, and sfae::FacePipeline
// wants to throw it, so code that runs VTK readers or pipelines on user input records what VTK
// would print. One recorder, two ways to listen:
//
//   - VtkErrorCapture errors;                 everything VTK prints, process-wide, while alive
//                                             (readers and writers run inside one function)
//   - VtkErrorCapture errors(VtkErrorCapture::WatchedOnly);
//     errors.watch(algorithm);                what these algorithms report, on every update
//                                             while alive (a pipeline kept for many frames)
//
// Either way the first error is kept, cleaned for a person to read.
#pragma once

#include "SFAEFiltersModule.h"

#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;
class vtkObject;
class vtkOutputWindow;

namespace sfae
{

/// While alive, VTK's errors are recorded instead of printed (warnings and other text are
/// dropped: they never decide whether a step failed). Not thread-safe (VTK's output window is
/// process-global); nest freely.
class SFAEFILTERS_EXPORT VtkErrorCapture
{
public:
  enum Scope
  {
    WholeProcess, ///< every error printed anywhere while this object lives
    WatchedOnly   ///< only the errors of the algorithms given to watch()
  };
  explicit VtkErrorCapture(Scope scope = WholeProcess);
  ~VtkErrorCapture();
  VtkErrorCapture(const VtkErrorCapture&) = delete;
  VtkErrorCapture& operator=(const VtkErrorCapture&) = delete;

  /// Records the errors `algorithm` reports (and silences its executive's "returned failure"
  /// echo, which is kept only for when the algorithm said nothing), until this object dies.
  void watch(vtkAlgorithm* algorithm);

  /// The first error without VTK's "ERROR: In FILE, line N\nvtkClass (0x...): " prefix or
  /// object addresses; empty when there was none.
  std::string firstError() const;
  /// firstError(), then forgotten: the next update's error is its own.
  std::string takeFirstError();

  struct Record; ///< what was heard (shared with the listeners)

private:
  std::unique_ptr<Record> Heard;
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<vtkOutputWindow> Window;
  int PreviousVerbosity = 0;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> Observers;
};

} // namespace sfae
