// Events in the viewer's window as X would deliver them, through its interactor: how the viewer
// and shading tests press keys (press, character, release) and drag the mouse.
#pragma once

#include "sfaeFaceViewer.h"

#include <vtkInteractorEventRecorder.h>
#include <vtkNew.h>

#include <sstream>
#include <string>
#include <string_view>

namespace sfae::test
{

/// Plays a recorded event log ("# StreamVersion 1.1" and vtkInteractorEventRecorder's lines) into
/// the viewer's window.
inline void playEvents(sfae::FaceViewer& viewer, const std::string& log)
{
  vtkNew<vtkInteractorEventRecorder> rec;
  rec->SetInteractor(viewer.interactor());
  rec->ReadFromInputStringOn();
  rec->SetInputString(log.c_str());
  rec->Play();
  rec->Off();
}

/// `code` is the key's character (0 for keys that have none, like "Left"); by default the
/// keysym's own when it is one character.
inline void pressKey(sfae::FaceViewer& viewer, std::string_view keysym, int code = -1)
{
  if (code < 0) code = keysym.size() == 1 ? keysym[0] : 0;
  std::ostringstream log;
  log << "# StreamVersion 1.1\n";
  for (const char* event : {"KeyPressEvent", "CharEvent", "KeyReleaseEvent"})
    log << event << " 500 300 0 " << code << " 1 " << keysym << "\n";
  playEvents(viewer, log.str());
}

} // namespace sfae::test
