// The X server the rendering tests get (tests/with-display.sh, scripts/test.sh) must survive a
// process that opens windows one after another, as the picture tests do. Xvfb's default resets
// the server whenever its last client disconnects, and a window opened during the reset aborts
// in VTK with "bad X server connection" (the picture tests failed at random): the servers are
// started with -noreset, and this test is the check.
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

TEST(Display, WindowsOneAfterAnotherInOneProcess)
{
  for (int k = 0; k < 8; ++k)
  {
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(64, 48);
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.1 * k, 0.5, 0.2);
    window->AddRenderer(renderer);
    window->Render();
    vtkNew<vtkUnsignedCharArray> pixels;
    window->GetPixelData(0, 0, 63, 47, 0, pixels);
    ASSERT_EQ(pixels->GetNumberOfTuples(), 64 * 48) << "window " << k;
    EXPECT_NEAR(pixels->GetValue(0), 25.5 * k, 1.5) << "window " << k << " drew its background";
  }
}
