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
#include "vtkSFAEAuxiliaryDeformFilter.h"
#include "vtkSFAEFapDeformFilter.h"
#include "vtkSFAEFurrowFilter.h"
#include "vtkSFAEHeadPoseFilter.h"
#include "vtkSFAEPointNormals.h"
#include "vtkSFAEWrinkleFilter.h"

#include <benchmark/benchmark.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include <memory>
#include <utility>
#include <vector>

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

// Where a frame of the largest mesh goes on two threads: each stage's elapsed time.
void BM_ScaleStages(benchmark::State& state)
{
  Scaled& s = scaled(state.range(0));
  const int threads = sfaebench::useThreads(static_cast<int>(state.range(1)));
  sfae::FacePipeline& p = *s.pipeline;
  const std::pair<const char*, vtkAlgorithm*> stages[] = {
      {"deform", p.deformFilter()},   {"auxiliary", p.auxiliaryFilter()},
      {"furrow", p.furrowFilter()},   {"normals", p.normalsFilter()},
      {"wrinkle", p.wrinkleFilter()}, {"headpose", p.headPoseFilter()}};
  std::vector<std::unique_ptr<sfaebench::StageClock>> clocks;
  for (const auto& [name, algorithm] : stages)
    clocks.push_back(std::make_unique<sfaebench::StageClock>(name, algorithm, true));
  int k = 0;
  for (auto _ : state)
  {
    p.setFrame(frame(++k));
    benchmark::DoNotOptimize(p.update());
  }
  for (const auto& c : clocks)
    state.counters[c->name + "_ms"] = c->seconds * 1e3 / static_cast<double>(state.iterations());
  for (const auto& [name, algorithm] : stages)
    algorithm->RemoveAllObservers();
  state.counters["threads"] = threads;

  // What bounds a frame of this size: the bytes the stages write (arrays an output has and its
  // input has not: each stage reads at least as much) against the rate the threads can stream
  // memory that does not fit the caches.
  double written = 0;
  for (const auto& [name, algorithm] : stages)
  {
    auto* in = vtkPolyData::SafeDownCast(algorithm->GetInputDataObject(0, 0));
    auto* out = vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(0));
    if (!in || !out) continue;
    auto bytes = [](vtkDataArray* a)
    { return static_cast<double>(a->GetNumberOfValues()) * a->GetDataTypeSize(); };
    if (out->GetPoints() &&
        (!in->GetPoints() || out->GetPoints()->GetData() != in->GetPoints()->GetData()))
      written += bytes(out->GetPoints()->GetData());
    vtkPointData* opd = out->GetPointData();
    for (int a = 0; a < opd->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* arr = opd->GetArray(a);
      if (!arr) continue;
      bool shared = false;
      for (int b = 0; b < in->GetPointData()->GetNumberOfArrays() && !shared; ++b)
        shared = in->GetPointData()->GetArray(b) == arr;
      if (!shared) written += bytes(arr);
    }
  }
  const double copyRate = sfaebench::streamingCopyBytesPerSecond();
  state.counters["written_MB"] = written / 1e6;
  state.counters["copy_GBps"] = copyRate / 1e9;
  state.counters["stream_floor_ms"] = 2 * written / copyRate * 1e3; // read + write once
}

BENCHMARK(BM_ScaleFrame)
    ->Name("Scale/Frame")
    ->ArgNames({"ktris", "threads"})
    ->ArgsProduct({{0, 60, 250, 1000}, {1, 2}})
    ->UseRealTime()
    ->MeasureProcessCPUTime() // cpu_time = all threads' CPU time, to read the load apart
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScaleStages)
    ->Name("Scale/Stages")
    ->ArgNames({"ktris", "threads"})
    ->Args({1000, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
} // namespace
