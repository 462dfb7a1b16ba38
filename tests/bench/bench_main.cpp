// main() of every Google Benchmark binary of SFAE: the standard one plus the machine line
// (cores, CPU model) in the context every report carries, so a table always says where it ran.
#include "bench_common.h"

#include <benchmark/benchmark.h>

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("machine", sfaebench::machineLine());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
