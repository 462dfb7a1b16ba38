#include "sfaeVtkMessages.h"

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <cctype>

namespace sfae
{
namespace
{
class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (FirstError.empty() && text && this->GetCurrentMessageType() == MESSAGE_TYPE_ERROR)
      FirstError = text;
  }
  std::string FirstError;
};
vtkStandardNewMacro(CapturingOutputWindow);
} // namespace

VtkErrorCapture::VtkErrorCapture()
    : Previous(vtkOutputWindow::GetInstance()),
      Window(vtkSmartPointer<CapturingOutputWindow>::New())
{
  vtkOutputWindow::SetInstance(Window);
}

VtkErrorCapture::~VtkErrorCapture()
{
  vtkOutputWindow::SetInstance(Previous);
}

std::string VtkErrorCapture::firstError() const
{
  std::string m = static_cast<CapturingOutputWindow*>(Window.Get())->FirstError;
  if (const auto p = m.find("): "); p != std::string::npos) m = m.substr(p + 3);
  while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back())))
    m.pop_back();
  return m;
}

} // namespace sfae
