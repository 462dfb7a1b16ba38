// A window's picture read back as RGB bytes, and the comparisons the rendering tests make on it
// (shared by the viewer and shading tests).
#pragma once

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <vector>

namespace sfae::test
{

struct Shot
{
  int w = 0, h = 0;
  std::vector<unsigned char> rgb; // rows from the bottom, as VTK reads them
  const unsigned char* at(int x, int y) const { return &rgb[3 * (size_t(y) * w + x)]; }
  double luminance(int x, int y) const
  {
    const unsigned char* p = at(x, y);
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
  }
  // Pixels whose colour differs by more than `threshold` in some channel.
  long changed(const Shot& o, int threshold = 12) const
  {
    long n = 0;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3)
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(rgb[i + c]) - int(o.rgb[i + c])) > threshold)
        {
          ++n;
          break;
        }
    return n;
  }
  // Mean absolute difference over a rectangle of normalized coordinates.
  double diff(const Shot& o, double x0 = 0, double y0 = 0, double x1 = 1, double y1 = 1) const
  {
    double s = 0;
    long n = 0;
    for (int y = int(y0 * h); y < int(y1 * h); ++y)
      for (int x = int(x0 * w); x < int(x1 * w); ++x)
        for (int c = 0; c < 3; ++c, ++n)
          s += std::abs(int(rgb[3 * (y * w + x) + c]) - int(o.rgb[3 * (y * w + x) + c]));
    return n ? s / n : 0;
  }
};

// Renders the window and reads its back buffer.
inline Shot grab(vtkRenderWindow* win)
{
  win->Render();
  vtkNew<vtkWindowToImageFilter> f;
  f->SetInput(win);
  f->SetInputBufferTypeToRGB();
  f->ReadFrontBufferOff();
  f->Update();
  Shot s;
  int* d = f->GetOutput()->GetDimensions();
  s.w = d[0];
  s.h = d[1];
  auto* p = static_cast<unsigned char*>(f->GetOutput()->GetScalarPointer());
  s.rgb.assign(p, p + size_t(s.w) * s.h * 3);
  return s;
}

} // namespace sfae::test
