// A panel of vtkSliderWidgets that scrubs every FAP, one FAP group per page.
//
// Page 1 holds the high-level FAPs as pickers (viseme 1 and 2 with their blend, expression 1
// and 2 with their intensities); pages 2..10 hold one slider per low-level FAP of that group,
// titled "number name", ranging over the table's typical range (sfae::fap(n).minValue/maxValue).
// Values outside that range (from a file, say) are shown clamped with the title in red.
// Dragging a slider invokes FapChangedEvent with the FAP number (int*) as call data; releasing
// it invokes vtkCommand::EndInteractionEvent (the slider widget renders right after it).
#pragma once

#include "SFAEWidgetsModule.h"
#include "sfaeFapFrame.h"

#include <vtkCommand.h>
#include <vtkObject.h>

#include <memory>

class vtkRenderWindowInteractor;
class vtkSliderWidget;

class SFAEWIDGETS_EXPORT vtkSFAEFapSliderPanel : public vtkObject
{
public:
  static vtkSFAEFapSliderPanel* New();
  vtkTypeMacro(vtkSFAEFapSliderPanel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum
  {
    FapChangedEvent = vtkCommand::UserEvent + 101,
    PageChangedEvent
  };

  void SetInteractor(vtkRenderWindowInteractor* interactor);
  /// The group shown, 1..10.
  void SetPage(int group);
  int GetPage() const;
  void NextPage();
  void PreviousPage();
  void SetEnabled(bool on);
  bool GetEnabled() const;

  /// Horizontal extent of the panel in normalized viewport coordinates (default 0.01..0.27).
  void SetPanelExtent(double x0, double x1);

  /// The values the sliders hold (a slider moved marks its FAP sent and defined; a frame shown
  /// keeps its own mask and defined flags).
  const sfae::FapFrame& GetFrame() const;
  /// Shows another frame's values (playback, reset) without invoking FapChangedEvent.
  void SetFrame(const sfae::FapFrame& frame);
  void SetFapValue(int fapNumber, double value);

  /// Widget of a slider on the current page (0-based row), for tests and recorded events.
  vtkSliderWidget* GetSlider(int row) const;
  int GetNumberOfSliders() const;
  /// Display coordinates of a slider's knob at value t in [0,1] of its range (for tests).
  void GetKnobDisplayPosition(int row, double t, int xy[2]) const;

protected:
  vtkSFAEFapSliderPanel();
  ~vtkSFAEFapSliderPanel() override;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;

  vtkSFAEFapSliderPanel(const vtkSFAEFapSliderPanel&) = delete;
  void operator=(const vtkSFAEFapSliderPanel&) = delete;
};
