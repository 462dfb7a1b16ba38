#include "bench_common.h"

#include "sfaeMpeg4Tables.h"
#include "vtkSFAEFaceSource.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <fstream>
#include <thread>

namespace sfaebench
{

vtkPolyData* builtInFace()
{
  static vtkSmartPointer<vtkPolyData> face = []
  {
    vtkNew<vtkSFAEFaceSource> source;
    source->Update();
    vtkSmartPointer<vtkPolyData> out = source->GetOutput();
    return out;
  }();
  return face;
}

sfae::FapFrame allFapsFrame(double fraction)
{
  sfae::FapFrame f;
  for (int n = 3; n <= sfae::kNumFaps; ++n)
  {
    const sfae::FapInfo& info = sfae::fap(n);
    const double top = info.maxValue > 0 ? info.maxValue : info.minValue;
    f.set(n, fraction * top);
  }
  return f;
}

std::string machineLine()
{
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0)
    {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return std::to_string(cores) + (cores == 1 ? " core, " : " cores, ") + model;
}

double median(std::vector<double> v)
{
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2) return v[mid];
  const double upper = v[mid];
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + mid));
}

int useThreads(int n)
{
  vtkSMPTools::Initialize(n);
  return vtkSMPTools::GetEstimatedNumberOfThreads();
}

} // namespace sfaebench
