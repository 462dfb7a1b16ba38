// Figure 3: scale. The built-in face midpoint-subdivided (arrays carried along, see
// bench_subdivide.h) to about 60k, 250k and 1M triangles; one full frame (sfae::FacePipeline:
// deformation, auxiliary deformations, furrows, normals, wrinkles, head pose) with all 66
// low-level FAPs at mid-range values, on one and on two threads (vtkSMPTools, TBB). Counters give
// the triangles, points and influenced points (points some FAP's area of influence reaches), so
// the cost per influenced point can be read across sizes.
//
// Arguments: target triangles in thousands (0 = the built-in face as it is), threads.
#include "bench_common.h"
#include "bench_subdivide.h"

#include "sfaeFacePipeline.h"
#include "vtkSFAEFapDeformFilter.h"

#include <benchmark/benchmark.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <cmath>
#include <map>
#include <memory>

namespace
{
using sfaebench::allFapsFrame;

const sfae::FapFrame& frame(int k)
{
  static const sfae::FapFrame frames[2] = {allFapsFrame(0.5), allFapsFrame(0.45)};
  return frames[k & 1];
}

struct Scaled
{
  vtkNew<vtkTrivialProducer> producer;
  std::unique_ptr<sfae::FacePipeline> pipeline;
  double triangles = 0, points = 0, influenced = 0;
};

// Subdivision levels so that 4^level * (built-in triangles) is nearest the target.
int levelFor(long targetThousands)
{
  if (targetThousands <= 0) return 0;
  const double base = static_cast<double>(sfaebench::builtInFace()->GetNumberOfPolys());
  return std::max(
      0, static_cast<int>(std::lround(std::log(targetThousands * 1e3 / base) / std::log(4.0))));
}

// Built once per size and kept: the subdivision and the first update (every filter's
// precomputation) are model set-up, not frame cost.
Scaled& scaled(long targetThousands)
{
  static std::map<int, std::unique_ptr<Scaled>> cache;
  const int level = levelFor(targetThousands);
  auto& slot = cache[level];
  if (!slot)
  {
    slot = std::make_unique<Scaled>();
    vtkSmartPointer<vtkPolyData> model = sfaebench::subdivide(sfaebench::builtInFace(), level);
    slot->producer->SetOutput(model);
    slot->pipeline = std::make_unique<sfae::FacePipeline>(slot->producer->GetOutputPort());
    slot->pipeline->setFrame(frame(0));
    slot->pipeline->update();
    slot->triangles = static_cast<double>(model->GetNumberOfPolys());
    slot->points = static_cast<double>(model->GetNumberOfPoints());
    std::vector<char> touched(model->GetNumberOfPoints(), 0);
    for (int n = 3; n <= sfae::kNumFaps; ++n)
      if (const auto* inf = slot->pipeline->deformFilter()->GetInfluence(n))
        for (vtkIdType id : inf->PointIds)
          touched[id] = 1;
    for (char t : touched)
      slot->influenced += t;
  }
  return *slot;
}

void BM_ScaleFrame(benchmark::State& state)
{
  Scaled& s = scaled(state.range(0));
  const int threads = sfaebench::useThreads(static_cast<int>(state.range(1)));
  int k = 0;
  for (auto _ : state)
  {
    s.pipeline->setFrame(frame(++k));
    benchmark::DoNotOptimize(s.pipeline->update());
  }
  state.counters["triangles"] = s.triangles;
  state.counters["points"] = s.points;
  state.counters["influenced"] = s.influenced;
  state.counters["threads"] = threads;
}

BENCHMARK(BM_ScaleFrame)
    ->Name("Scale/Frame")
    ->ArgNames({"ktris", "threads"})
    ->ArgsProduct({{0, 60, 250, 1000}, {1, 2}})
    ->UseRealTime()
    ->MeasureProcessCPUTime() // cpu_time = all threads' CPU time, to read the load apart
    ->Unit(benchmark::kMillisecond);
} // namespace
