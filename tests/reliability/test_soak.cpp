// Soak and extremes: the pipeline played for 100,000 frames keeps its memory flat and its
// geometry finite, and FAP values far outside the usual ranges (up to the reader's limit, 1e9)
// never produce NaN or Inf.
//
// SFAE_SOAK_FRAMES overrides the frame count (scripts/sanitize.sh runs fewer under ASan, where
// every frame costs ten times as much); the memory figure is printed for the notes.
#include "sfaeFacePipeline.h"
#include "sfaeFapRecords.h"
#include "sfaeMpeg4Tables.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <unistd.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SFAE_SOAK_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SFAE_SOAK_UNDER_ASAN 1
#endif
#ifdef SFAE_SOAK_UNDER_ASAN
#include <sanitizer/allocator_interface.h>
constexpr const char* kMeasured = "heap in use";
#else
constexpr const char* kMeasured = "resident memory";
#endif

namespace
{

/// Resident memory of this process in MB (from /proc/self/statm).
double residentMb()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// The memory a leak would grow, in MB: resident memory; under AddressSanitizer the heap bytes in
/// use instead, because ASan keeps freed blocks in a quarantine (256 MB by default) that fills
/// while the pipeline plays, and resident memory grows with it though nothing leaks.
double liveMb()
{
#ifdef SFAE_SOAK_UNDER_ASAN
  return __sanitizer_get_current_allocated_bytes() / (1024.0 * 1024.0);
#else
  return residentMb();
#endif
}

/// The first non-finite coordinate of the points and normals, or -1.
vtkIdType firstNonFinite(vtkPolyData* mesh)
{
  vtkDataArray* arrays[2] = {mesh->GetPoints()->GetData(), mesh->GetPointData()->GetNormals()};
  for (vtkDataArray* a : arrays)
  {
    if (!a) continue;
    const vtkIdType n = a->GetNumberOfTuples();
    double t[3];
    for (vtkIdType i = 0; i < n; ++i)
    {
      a->GetTuple(i, t);
      if (!std::isfinite(t[0]) || !std::isfinite(t[1]) || !std::isfinite(t[2])) return i;
    }
  }
  return -1;
}

/// Frame k of a sequence that moves every FAP through its usual range and back, with a
/// viseme and an expression changing on their own periods (like speech over an expression).
sfae::FapFrame frameAt(long k)
{
  sfae::FapFrame f;
  f.frameNumber = int(k);
  for (const sfae::FapInfo& info : sfae::fapTable())
  {
    if (info.number < 3) continue;
    const double phase = 0.013 * k * (1 + info.number % 7) + info.number;
    const double mid = 0.5 * (info.minValue + info.maxValue);
    const double half = 0.5 * (info.maxValue - info.minValue);
    f.set(info.number, mid + half * std::sin(phase));
  }
  f.viseme = {int(k / 7 % sfae::kNumVisemes), int(k / 11 % sfae::kNumVisemes), int(k % 64), 0};
  f.expression = {int(k / 50 % sfae::kNumExpressions),
                  int(k % 64),
                  int(k / 80 % sfae::kNumExpressions),
                  int((k / 3) % 64),
                  0,
                  0};
  f.markSent(1);
  f.markSent(2);
  return f;
}

long soakFrames()
{
  const char* env = std::getenv("SFAE_SOAK_FRAMES");
  return env ? std::atol(env) : 100000;
}

} // namespace

TEST(Soak, HundredThousandFramesKeepMemoryFlatAndGeometryFinite)
{
  const long frames = soakFrames();
  ASSERT_GE(frames, 2000);
  sfae::FacePipeline pipeline;
  const long warmUp = 1000; // caches, the rig, VTK's array pools settle first
  double before = 0, peak = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < frames; ++k)
  {
    pipeline.setFrame(frameAt(k));
    vtkPolyData* out = pipeline.update();
    ASSERT_TRUE(out && out->GetNumberOfPoints() > 0) << "frame " << k;
    const vtkIdType bad = firstNonFinite(out);
    ASSERT_EQ(bad, -1) << "frame " << k << ": vertex " << bad << " is not finite";
    if (k == warmUp) before = liveMb();
    if (k > warmUp && k % 1000 == 0) peak = std::max(peak, liveMb());
  }
  const double after = liveMb();
  peak = std::max(peak, after);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "soak: " << frames << " frames in " << seconds << " s (" << 1000.0 * seconds / frames
            << " ms/frame); " << kMeasured << " " << before << " MB after " << warmUp << " frames, "
            << after << " MB at the end, peak " << peak << " MB (resident " << residentMb()
            << " MB)\n";
  // Loose: a leak of even 100 bytes a frame would add ~10 MB over 100,000 frames.
  EXPECT_LT(peak - before, 8.0) << "memory grows while playing";
}

TEST(ExtremeFaps, EveryFapAtTheReadersLimitGivesFiniteGeometry)
{
  sfae::FacePipeline pipeline;
  const double limit = sfae::detail::kMaxAbsFapValue;
  for (int n = 3; n <= sfae::kNumFaps; ++n)
    for (const double v : {limit, -limit})
    {
      pipeline.reset();
      pipeline.setFap(n, v);
      vtkPolyData* out = pipeline.update();
      ASSERT_TRUE(out && out->GetNumberOfPoints() > 0);
      EXPECT_EQ(firstNonFinite(out), -1) << "FAP " << n << " = " << v;
    }
}

TEST(ExtremeFaps, AllFapsAtOnceAtTheLimitGiveFiniteGeometry)
{
  sfae::FacePipeline pipeline;
  const double limit = sfae::detail::kMaxAbsFapValue;
  for (int pattern = 0; pattern < 3; ++pattern)
  {
    sfae::FapFrame f;
    for (int n = 3; n <= sfae::kNumFaps; ++n)
      f.set(n, pattern == 0 ? limit : pattern == 1 ? -limit : (n % 2 ? limit : -limit));
    f.viseme = {14, 1, 63, 1};
    f.expression = {6, 63, 3, 63, 1, 1};
    f.markSent(1);
    f.markSent(2);
    pipeline.setFrame(f);
    vtkPolyData* out = pipeline.update();
    ASSERT_TRUE(out && out->GetNumberOfPoints() > 0);
    EXPECT_EQ(firstNonFinite(out), -1) << "pattern " << pattern;
  }
}
