#include "sfaeVtkMessages.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <cctype>
#include <cstring>

namespace sfae
{

struct VtkErrorCapture::Record
{
  std::string First, Generic;

  void hear(const char* text)
  {
    if (!text) return;
    // The executive's "Algorithm X returned failure for request: <information dump>" follows
    // the algorithm's own message, or stands alone when the algorithm said nothing: it is kept
    // only as the last resort.
    const bool generic = std::strstr(text, "returned failure for request") != nullptr;
    std::string& slot = generic ? Generic : First;
    if (slot.empty())
      slot = generic ? std::string(text).substr(0, std::string(text).find(" for request")) : text;
  }
};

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
    if (Heard) Heard->hear(text);
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  VtkErrorCapture::Record* Heard = nullptr;
};
vtkStandardNewMacro(CapturingOutputWindow);

// An ErrorEvent's call data is the text vtkErrorMacro would have printed.
void onError(vtkObject*, unsigned long, void* record, void* text)
{
  static_cast<VtkErrorCapture::Record*>(record)->hear(static_cast<const char*>(text));
}
} // namespace

VtkErrorCapture::VtkErrorCapture(Scope scope) : Heard(std::make_unique<Record>())
{
  if (scope != WholeProcess) return;
  Previous = vtkOutputWindow::GetInstance();
  auto window = vtkSmartPointer<CapturingOutputWindow>::New();
  window->Heard = Heard.get();
  Window = window;
  vtkOutputWindow::SetInstance(Window);
  // VTK 9 also sends every error to vtkLogger, which writes to stderr on its own.
  PreviousVerbosity = static_cast<int>(vtkLogger::GetCurrentVerbosityCutoff());
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkErrorCapture::~VtkErrorCapture()
{
  for (auto& [object, tag] : Observers)
    if (object) object->RemoveObserver(tag);
  if (Window)
  {
    static_cast<CapturingOutputWindow*>(Window.Get())->Heard = nullptr;
    vtkOutputWindow::SetInstance(Previous);
    vtkLogger::SetStderrVerbosity(static_cast<vtkLogger::Verbosity>(PreviousVerbosity));
  }
}

void VtkErrorCapture::watch(vtkAlgorithm* algorithm)
{
  vtkNew<vtkCallbackCommand> command;
  command->SetClientData(Heard.get());
  command->SetCallback(&onError);
  // An observed error is not printed (vtkErrorMacro prints only when no one listens).
  for (vtkObject* object :
       {static_cast<vtkObject*>(algorithm), static_cast<vtkObject*>(algorithm->GetExecutive())})
    Observers.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, command));
}

std::string VtkErrorCapture::firstError() const
{
  std::string m = Heard->First.empty() ? Heard->Generic : Heard->First;
  if (const auto p = m.find("): "); p != std::string::npos) m = m.substr(p + 3);
  m = withoutPointers(m);
  while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back())))
    m.pop_back();
  return m;
}

std::string VtkErrorCapture::takeFirstError()
{
  std::string m = firstError();
  Heard->First.clear();
  Heard->Generic.clear();
  return m;
}

} // namespace sfae
