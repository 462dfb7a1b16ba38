#include "sfaeVtkMessages.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <cctype>
#include <cstring>

namespace sfae
{
namespace
{
/// "Algorithm vtkPolyDataReader(0x55a8d5d83340) returned failure" without the "(0x...)": an
/// address means nothing to the user.
std::string withoutPointers(std::string m)
{
  for (std::size_t at; (at = m.find("(0x")) != std::string::npos;)
  {
    const std::size_t end = m.find(')', at);
    if (end == std::string::npos) break;
    m.erase(at, end - at + 1);
  }
  return m;
}

class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);
  // Every entry point is overridden: the base class forwards errors and warnings to vtkLogger,
  // which prints them itself.
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override
  {
    if (!text) return;
    // The executive's "Algorithm X returned failure for request: <information dump>" follows
    // the algorithm's own message, or stands alone when the algorithm said nothing: it is kept
    // only as the last resort.
    const bool generic = std::strstr(text, "returned failure for request") != nullptr;
    std::string& slot = generic ? Generic : FirstError;
    if (slot.empty())
      slot = generic ? std::string(text).substr(0, std::string(text).find(" for request")) : text;
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  std::string FirstError, Generic;
};
vtkStandardNewMacro(CapturingOutputWindow);
} // namespace

VtkErrorCapture::VtkErrorCapture()
    : Previous(vtkOutputWindow::GetInstance()),
      Window(vtkSmartPointer<CapturingOutputWindow>::New())
{
  vtkOutputWindow::SetInstance(Window);
  // VTK 9 also sends every error to vtkLogger, which writes to stderr on its own.
  PreviousVerbosity = static_cast<int>(vtkLogger::GetCurrentVerbosityCutoff());
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkErrorCapture::~VtkErrorCapture()
{
  vtkOutputWindow::SetInstance(Previous);
  vtkLogger::SetStderrVerbosity(static_cast<vtkLogger::Verbosity>(PreviousVerbosity));
}

std::string VtkErrorCapture::firstError() const
{
  const auto* w = static_cast<CapturingOutputWindow*>(Window.Get());
  std::string m = w->FirstError.empty() ? w->Generic : w->FirstError;
  if (const auto p = m.find("): "); p != std::string::npos) m = m.substr(p + 3);
  m = withoutPointers(m);
  while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back())))
    m.pop_back();
  return m;
}

} // namespace sfae
