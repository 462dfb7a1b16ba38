// The FAP slider panel under a real (Xvfb) window: pages follow the FAP groups, a recorded drag
// moves a value and fires FapChangedEvent, out-of-range values are flagged.
#include "vtkSFAEFapSliderPanel.h"

#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkInteractorEventRecorder.h>
#include <vtkNew.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkTextProperty.h>

#include <sstream>
#include <vector>

namespace
{
struct Window
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  Window()
  {
    window->SetSize(1280, 720);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    interactor->SetRenderWindow(window);
    interactor->Initialize();
    window->Render();
  }
};
} // namespace

TEST(SliderPanel, PagesFollowFapGroups)
{
  Window w;
  vtkNew<vtkSFAEFapSliderPanel> panel;
  panel->SetInteractor(w.interactor);
  EXPECT_EQ(panel->GetPage(), 2);
  EXPECT_EQ(panel->GetNumberOfSliders(), 16);
  const int counts[] = {7, 16, 12, 8, 4, 5, 3, 10, 4, 4}; // page 1: the FAP 1/2 record fields
  for (int g = 1; g <= 10; ++g)
  {
    panel->SetPage(g);
    EXPECT_EQ(panel->GetNumberOfSliders(), counts[g - 1]) << "group " << g;
  }
  panel->SetPage(2);
  auto* rep = vtkSliderRepresentation2D::SafeDownCast(panel->GetSlider(0)->GetRepresentation());
  EXPECT_STREQ(rep->GetTitleText(), "3 open_jaw = 0");
  EXPECT_EQ(rep->GetMinimumValue(), 0);
  EXPECT_EQ(rep->GetMaximumValue(), 1080);
  panel->NextPage();
  EXPECT_EQ(panel->GetPage(), 3);
  panel->SetPage(10);
  panel->NextPage();
  EXPECT_EQ(panel->GetPage(), 1);
  panel->PreviousPage();
  EXPECT_EQ(panel->GetPage(), 10);
}

TEST(SliderPanel, RecordedDragChangesTheValue)
{
  Window w;
  vtkNew<vtkSFAEFapSliderPanel> panel;
  panel->SetInteractor(w.interactor);
  panel->SetPage(2);
  std::vector<int> changed;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&changed);
  cb->SetCallback([](vtkObject*, unsigned long, void* cd, void* call)
                  { static_cast<std::vector<int>*>(cd)->push_back(*static_cast<int*>(call)); });
  panel->AddObserver(vtkSFAEFapSliderPanel::FapChangedEvent, cb);

  int from[2], to[2];
  panel->GetKnobDisplayPosition(0, 0.0, from);
  panel->GetKnobDisplayPosition(0, 0.5, to);
  std::ostringstream log;
  log << "# StreamVersion 1.1\n";
  log << "MouseMoveEvent " << from[0] << " " << from[1] << " 0 0 0 0 0\n";
  log << "LeftButtonPressEvent " << from[0] << " " << from[1] << " 0 0 0 0 0\n";
  for (int x = from[0]; x <= to[0]; x += 6)
    log << "MouseMoveEvent " << x << " " << from[1] << " 0 0 0 0 0\n";
  log << "MouseMoveEvent " << to[0] << " " << to[1] << " 0 0 0 0 0\n";
  log << "LeftButtonReleaseEvent " << to[0] << " " << to[1] << " 0 0 0 0 0\n";
  vtkNew<vtkInteractorEventRecorder> rec;
  rec->SetInteractor(w.interactor);
  rec->ReadFromInputStringOn();
  rec->SetInputString(log.str().c_str());
  rec->Play();
  rec->Off();

  ASSERT_FALSE(changed.empty());
  EXPECT_EQ(changed.back(), 3);
  // Half-way along open_jaw's 0..1080 range, within a couple of pixels of travel.
  EXPECT_NEAR(panel->GetFrame()[3], 540, 25);
  EXPECT_TRUE(panel->GetFrame().mask[2]);
  EXPECT_TRUE(panel->GetFrame().defined[2]);
  EXPECT_EQ(panel->GetFrame()[4], 0);
}

TEST(SliderPanel, HighLevelPickersAndOutOfRangeValues)
{
  Window w;
  vtkNew<vtkSFAEFapSliderPanel> panel;
  panel->SetInteractor(w.interactor);
  sfae::FapFrame f;
  f.viseme.select1 = 10;
  f.markSent(1);
  f.set(4, 5000); // far beyond lower_t_midlip's +-600
  panel->SetFrame(f);
  auto rep = [&](int row)
  { return vtkSliderRepresentation2D::SafeDownCast(panel->GetSlider(row)->GetRepresentation()); };
  EXPECT_EQ(rep(1)->GetValue(), 600); // shown clamped
  double c[3];
  rep(1)->GetTitleProperty()->GetColor(c);
  EXPECT_GT(c[0], 0.9);
  EXPECT_LT(c[1], 0.5); // flagged red
  rep(0)->GetTitleProperty()->GetColor(c);
  EXPECT_GT(c[1], 0.9); // open_jaw at 0 is in range
  panel->SetPage(1);
  EXPECT_STREQ(rep(0)->GetTitleText(), "1 viseme 1: aa");
  EXPECT_EQ(rep(2)->GetMaximumValue(), 63);
}
