// Figure 5: batch rendering. Writes a 100-frame FAP file (every low-level FAP moving, 25 fps) with
// sfae::writeFapFile, then times `sfae render --fap FILE --out DIR --size 1280x720` as a child
// process, several runs, and reports the median frames per second and the child's peak resident
// memory (wait4's ru_maxrss).
//
//   sfae_bench_batch --sfae PATH [--quick] [--frames N] [--runs N] [--work DIR] [--json FILE]
#include "bench_common.h"
#include "sfaeMath.h"

#include "sfaeFapFile.h"
#include "sfaeFapSequence.h"
#include "sfaeMpeg4Tables.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
struct Options
{
  std::string sfae;
  int frames = 100;
  int runs = 3;
  std::string work = "bench_batch";
  std::string json;
};

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string
    {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--quick")
      o.frames = 5, o.runs = 1;
    else if (a == "--sfae")
      o.sfae = next();
    else if (a == "--frames")
      o.frames = std::max(1, std::atoi(next().c_str()));
    else if (a == "--runs")
      o.runs = std::max(1, std::atoi(next().c_str()));
    else if (a == "--work")
      o.work = next();
    else if (a == "--json")
      o.json = next();
    else
      throw std::runtime_error("unknown option " + a);
  }
  if (o.sfae.empty()) throw std::runtime_error("--sfae PATH (the sfae executable) is required");
  return o;
}

// Every low-level FAP swings about a third of its typical range with its own phase, so each
// frame moves the whole face (and the head a little).
sfae::FapSequence animation(int frames)
{
  sfae::FapSequence seq;
  seq.name = "sfae batch benchmark";
  seq.fps = 25;
  for (int f = 0; f < frames; ++f)
  {
    sfae::FapFrame frame;
    frame.frameNumber = f;
    const double t = f / seq.fps;
    for (int n = 3; n <= sfae::kNumFaps; ++n)
    {
      const sfae::FapInfo& info = sfae::fap(n);
      const double top = info.maxValue > 0 ? info.maxValue : info.minValue;
      const double s = 0.5 + 0.5 * std::sin(2 * sfae::kPi * (0.8 * t + 0.37 * n));
      frame.set(n, std::round(0.33 * top * (info.bidirectional ? 2 * s - 1 : s)));
    }
    seq.frames.push_back(frame);
  }
  seq.declaredFrames = frames;
  return seq;
}

struct Run
{
  double seconds = 0;
  double cpuSeconds = 0; // the child's user + system time, all its threads
  long maxRssKb = 0;
};

Run renderOnce(const Options& o, const std::string& fap, const std::string& out,
               bool antialias = true)
{
  fs::remove_all(out);
  const std::vector<std::string> args = {
      o.sfae, "render", "--fap",    fap,           "--out",
      out,    "--size", "1280x720", "--antialias", antialias ? "fxaa" : "off"};
  std::vector<char*> argv;
  for (const auto& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0)
  {
    // The progress bar and the summary line would interleave with the table: keep them quiet.
    std::freopen("/dev/null", "w", stdout);
    execv(argv[0], argv.data());
    std::perror("execv");
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) throw std::runtime_error("wait4 failed");
  Run r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.maxRssKb = usage.ru_maxrss;
  r.cpuSeconds = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
                 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("sfae render failed (status " + std::to_string(status) + ")");
  return r;
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    const Options o = parse(argc, argv);
    fs::create_directories(o.work);
    const std::string fap = (fs::path(o.work) / "batch.fap").string();
    const std::string out = (fs::path(o.work) / "frames").string();
    sfae::writeFapFile(fap, animation(o.frames));

    std::vector<double> fps, seconds, cpu, fpsNoAa, cpuNoAa;
    long peakKb = 0;
    // Warm-up on a short file: libraries in the page cache, Mesa's shader cache filled.
    const std::string warmFap = (fs::path(o.work) / "warmup.fap").string();
    sfae::writeFapFile(warmFap, animation(std::min(o.frames, 5)));
    renderOnce(o, warmFap, out);
    // The default (FXAA) and "--antialias off" alternate, so both see the same machine.
    for (int r = 0; r < o.runs; ++r)
    {
      const Run plain = renderOnce(o, fap, out, false);
      fpsNoAa.push_back(o.frames / plain.seconds);
      cpuNoAa.push_back(plain.cpuSeconds / o.frames);
      const Run run = renderOnce(o, fap, out);
      seconds.push_back(run.seconds);
      fps.push_back(o.frames / run.seconds);
      cpu.push_back(run.cpuSeconds / o.frames);
      peakKb = std::max({peakKb, run.maxRssKb, plain.maxRssKb});
    }
    size_t written = 0;
    for (const auto& e : fs::directory_iterator(out))
      written += e.path().extension() == ".png";
    if (written != size_t(o.frames))
      throw std::runtime_error("expected " + std::to_string(o.frames) + " pictures in " + out +
                               ", found " + std::to_string(written));
    const double med = sfaebench::median(fps);
    const double cpuMed = sfaebench::median(cpu);
    const double medNoAa = sfaebench::median(fpsNoAa);
    const double cpuNoAaMed = sfaebench::median(cpuNoAa);
    std::printf("batch: %s, %d frames at 1280x720, %d runs: median %.1f fps (%.2f s, %.1f ms CPU "
                "per frame), --antialias off %.1f fps (%.1f ms CPU per frame), peak RSS %.0f MB\n",
                sfaebench::machineLine().c_str(), o.frames, o.runs, med, sfaebench::median(seconds),
                cpuMed * 1e3, medNoAa, cpuNoAaMed * 1e3, peakKb / 1024.0);
    if (!o.json.empty())
    {
      std::ofstream js(o.json);
      js << "{\"fps_median\": " << med << ", \"seconds_median\": " << sfaebench::median(seconds)
         << ", \"cpu_ms_per_frame\": " << cpuMed * 1e3 << ", \"fps_median_no_aa\": " << medNoAa
         << ", \"cpu_ms_per_frame_no_aa\": " << cpuNoAaMed * 1e3 << ", \"frames\": " << o.frames
         << ", \"peak_rss_mb\": " << peakKb / 1024.0 << ", \"machine\": \""
         << sfaebench::machineLine() << "\"}\n";
      if (!js) throw std::runtime_error(o.json + ": cannot write");
    }
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "sfae_bench_batch: error: " << e.what() << "\n";
    return 1;
  }
}
