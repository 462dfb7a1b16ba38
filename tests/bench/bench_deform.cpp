// Figure 1: the deformation of the built-in face, all 66 low-level FAPs at mid-range values,
// measured side by side (interleaved repetitions in one run) against two baselines:
//   Deform/SFAE    vtkSFAEFapDeformFilter::Update(): the precomputed per-point weight lists, plus
//                  everything else the filter does (jaw, eyes, lids, lips, tongue, output arrays)
//   Deform/Direct  baseline A: the paper's procedure evaluated every frame, written plainly: for
//                  each FAP, every vertex is tested against its ellipsoid, W and W'k computed,
//                  the displacement accumulated (eq. 3 only: it does less than the filter)
//   Deform/Floor   baseline B: the bytes a frame must move, copied with memcpy: the neutral
//                  points and the weight table read once, the output points written
#include "bench_common.h"
#include "sfaeMath.h"

#include "sfaeDataPath.h"
#include "sfaeFapu.h"
#include "sfaeFxModel.h"
#include "sfaeInfluenceConfig.h"
#include "sfaeRigConfig.h"
#include "vtkSFAEFapDeformFilter.h"

#include <benchmark/benchmark.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace
{
using sfaebench::allFapsFrame;
using sfaebench::builtInFace;

// Two frames close to mid-range, alternated so that every iteration deforms a new face.
const sfae::FapFrame& frame(int k)
{
  static const sfae::FapFrame frames[2] = {allFapsFrame(0.5), allFapsFrame(0.45)};
  return frames[k & 1];
}

// One FAP's area of influence as the paper states it: ellipsoid, W'k per specific area.
struct DirectFap
{
  int fap = 0;
  double centre[3], axes[3][3], radii[3];
  double step[3]; // FAPU size * direction: the displacement of FAP = 1 at W = W'k = 1
  std::vector<double> areaWeight; // W'k by SpecificArea id
  double otherAreas = 0;
};

struct DirectModel
{
  std::vector<float> neutral; // 3 per point
  std::vector<int> area;
  std::vector<DirectFap> faps;
};

// Built from the calibration files and the filter's ellipsoids (geometry set-up, not frame work).
DirectModel makeDirectModel(vtkSFAEFapDeformFilter* filter)
{
  vtkPolyData* face = builtInFace();
  DirectModel m;
  const vtkIdType n = face->GetNumberOfPoints();
  m.neutral.resize(3 * n);
  m.area.resize(n);
  vtkDataArray* area = face->GetPointData()->GetArray("SpecificArea");
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    face->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
      m.neutral[3 * i + c] = static_cast<float>(p[c]);
    m.area[i] = static_cast<int>(area->GetComponent(i, 0));
  }
  auto* names =
      vtkStringArray::SafeDownCast(face->GetFieldData()->GetAbstractArray("SpecificAreaNames"));
  const sfae::Fapu fapu = *sfae::fx::readFapu(face);
  const sfae::RigConfig rig = sfae::loadRigConfig(sfae::dataFile("rigid.json"));
  const sfae::InfluenceConfig cfg =
      sfae::loadInfluenceConfig(sfae::dataFile("influence.json"), rig.rigidFaps);
  for (const auto& [number, spec] : cfg.faps)
  {
    const vtkSFAEFapDeformFilter::Influence* inf = filter->GetInfluence(number);
    if (!inf) continue;
    DirectFap f;
    f.fap = number;
    for (int a = 0; a < 3; ++a)
    {
      f.centre[a] = inf->Centre[a];
      f.radii[a] = inf->Radii[a];
      for (int b = 0; b < 3; ++b)
        f.axes[a][b] = inf->Axes[a][b];
    }
    const sfae::FapInfo& info = sfae::fap(number);
    const double unit = fapu.unitSize(info.unit);
    f.step[0] = info.direction.x * unit;
    f.step[1] = info.direction.y * unit;
    f.step[2] = info.direction.z * unit;
    f.otherAreas = spec.otherAreas;
    f.areaWeight.assign(names->GetNumberOfValues(), spec.otherAreas);
    for (vtkIdType a = 0; a < names->GetNumberOfValues(); ++a)
    {
      auto it = spec.areas.find(names->GetValue(a));
      if (it != spec.areas.end()) f.areaWeight[a] = it->second;
    }
    m.faps.push_back(std::move(f));
  }
  return m;
}

// Baseline A, one frame.
void directFrame(const DirectModel& m, const sfae::FapFrame& frame, std::vector<float>& out)
{
  const size_t n = m.area.size();
  out = m.neutral;
  for (const DirectFap& f : m.faps)
  {
    const double v = frame[f.fap];
    if (v == 0) continue;
    for (size_t i = 0; i < n; ++i)
    {
      const float* p = &m.neutral[3 * i];
      const double q[3] = {p[0] - f.centre[0], p[1] - f.centre[1], p[2] - f.centre[2]};
      double d2 = 0;
      for (int a = 0; a < 3; ++a)
      {
        const double t =
            (q[0] * f.axes[a][0] + q[1] * f.axes[a][1] + q[2] * f.axes[a][2]) / f.radii[a];
        d2 += t * t;
      }
      if (d2 >= 1) continue;
      const double w = 0.5 * (1 + std::cos(sfae::kPi * std::sqrt(d2)));
      const double wk = m.area[i] >= 0 ? f.areaWeight[m.area[i]] : f.otherAreas;
      for (int c = 0; c < 3; ++c)
        out[3 * i + c] += static_cast<float>(w * wk * v * f.step[c]);
    }
  }
}

struct Setup
{
  vtkNew<vtkSFAEFapDeformFilter> filter;
  DirectModel direct;
  size_t weightEntries = 0; // (point, FAP) pairs with a non-zero weight
  size_t influencedPoints = 0;
  Setup()
  {
    filter->SetInputData(builtInFace());
    filter->SetFrame(frame(0));
    filter->Update();
    direct = makeDirectModel(filter);
    std::vector<char> touched(builtInFace()->GetNumberOfPoints(), 0);
    for (int n = 3; n <= sfae::kNumFaps; ++n)
      if (const auto* inf = filter->GetInfluence(n))
      {
        weightEntries += inf->PointIds.size();
        for (vtkIdType id : inf->PointIds)
          touched[id] = 1;
      }
    for (char t : touched)
      influencedPoints += t;
  }
};

Setup& setup()
{
  static Setup s;
  return s;
}

void counters(benchmark::State& state)
{
  const Setup& s = setup();
  state.counters["points"] = static_cast<double>(builtInFace()->GetNumberOfPoints());
  state.counters["triangles"] = static_cast<double>(builtInFace()->GetNumberOfPolys());
  state.counters["influenced"] = static_cast<double>(s.influencedPoints);
  state.counters["weights"] = static_cast<double>(s.weightEntries);
}

void BM_Deform_SFAE(benchmark::State& state)
{
  vtkSFAEFapDeformFilter* filter = setup().filter;
  int k = 0;
  for (auto _ : state)
  {
    filter->SetFrame(frame(++k));
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput()->GetPoints()->GetVoidPointer(0));
  }
  counters(state);
}

// The frames of real streams (the fold corpus), one after the other: the filter's own cost when
// values are those of other players' files (flows for the large ones, the relaxation where a
// frame still folds).
void BM_Deform_Streams(benchmark::State& state)
{
  static vtkSFAEFapDeformFilter* filter = []
  {
    auto* f = vtkSFAEFapDeformFilter::New();
    f->SetInputData(builtInFace());
    f->Update();
    return f;
  }();
  const std::vector<sfae::FapFrame>& frames = sfaebench::streamFrames();
  size_t k = 0;
  for (auto _ : state)
  {
    filter->SetFrame(frames[k++ % frames.size()]);
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput()->GetPoints()->GetVoidPointer(0));
  }
  state.counters["frames"] = static_cast<double>(frames.size());
}

void BM_Deform_Direct(benchmark::State& state)
{
  const DirectModel& m = setup().direct;
  std::vector<float> out;
  int k = 0;
  for (auto _ : state)
  {
    directFrame(m, frame(++k), out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  counters(state);
}

void BM_Deform_Floor(benchmark::State& state)
{
  const Setup& s = setup();
  const size_t n = s.direct.area.size();
  // What the precomputed frame reads and writes at the least: 3 floats per neutral point in,
  // per weight entry a float weight and a 32-bit FAP slot plus one 32-bit row offset per point,
  // 3 floats per output point out.
  const std::vector<float> neutral = s.direct.neutral;
  const std::vector<char> weights(8 * s.weightEntries + 4 * (n + 1), 1);
  std::vector<float> out(3 * n);
  std::vector<char> weightsRead(weights.size());
  for (auto _ : state)
  {
    std::memcpy(weightsRead.data(), weights.data(), weights.size());
    std::memcpy(out.data(), neutral.data(), neutral.size() * sizeof(float));
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(weightsRead.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(weights.size() + 2 * neutral.size() * 4));
  counters(state);
}

// One thread: the goal is stated per thread, and the ratio must not depend on the core count.
void oneThread(const benchmark::State&)
{
  sfaebench::useThreads(1);
}

BENCHMARK(BM_Deform_SFAE)->Name("Deform/SFAE")->Setup(oneThread)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Deform_Streams)
    ->Name("Deform/Streams")
    ->Setup(oneThread)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Deform_Direct)->Name("Deform/Direct")->Setup(oneThread)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Deform_Floor)->Name("Deform/Floor")->Setup(oneThread)->Unit(benchmark::kMicrosecond);
} // namespace
