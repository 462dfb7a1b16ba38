// VTK reports errors by printing them (vtkErrorMacro -> vtkOutputWindow) and returning failure.
// The command line wants one clear message and an exit status instead, so code that runs VTK
// readers or the pipeline on user input captures what VTK would print while it runs.
#pragma once

#include "SFAEFiltersModule.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkOutputWindow;

namespace sfae
{

/// While alive, VTK's errors are recorded instead of printed (warnings and other text are
/// dropped: they never decide whether a step failed). Not thread-safe (VTK's output window is
/// process-global); nest freely.
class SFAEFILTERS_EXPORT VtkErrorCapture
{
public:
  VtkErrorCapture();
  ~VtkErrorCapture();
  VtkErrorCapture(const VtkErrorCapture&) = delete;
  VtkErrorCapture& operator=(const VtkErrorCapture&) = delete;

  /// The first error without VTK's "ERROR: In FILE, line N\nvtkClass (0x...): " prefix; empty
  /// when there was none.
  std::string firstError() const;

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<vtkOutputWindow> Window;
  int PreviousVerbosity = 0;
};

} // namespace sfae
