// "Nothing lost": a `sfae render` or `sfae export` of a FAP file killed with SIGINT or SIGTERM
// stops at a frame boundary, says how far it got, exits 130, and leaves every output file either
// complete or untouched (each one is written under a temporary name and renamed). Runs the real
// executable under this test's X server (tests/gui run under Xvfb) and signals it once a few
// files exist.
#include "../unit/cli_runner.h"
#include "sfaeFapFile.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <regex>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace
{

constexpr int kFrames = 300;
const std::string kOld = "a picture from an earlier run\n";

/// A sequence long enough that the run is still going when the signal arrives.
fs::path writeLongFap(const fs::path& dir)
{
  sfae::FapSequence seq;
  seq.name = "interrupt test";
  for (int i = 0; i < kFrames; ++i)
  {
    sfae::FapFrame f;
    f.frameNumber = i;
    f.set(3, 400.0 * std::sin(i * 0.1));    // open_jaw
    f.set(48, 2000.0 * std::sin(i * 0.05)); // head_pitch
    seq.frames.push_back(f);
  }
  const fs::path path = dir / "long.fap";
  sfae::writeFapFile(path.string(), seq);
  return path;
}

/// What is run and how its files are named and checked.
struct Command
{
  std::string name;      ///< "render" or "export"
  std::string extension; ///< of the frame files
  std::vector<std::string> extraArgs;
  bool (*complete)(const fs::path&);
};

std::string frameName(int i, const std::string& ext)
{
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d%s", i, ext.c_str());
  return name;
}

bool isCompletePng(const fs::path& p)
{
  vtkNew<vtkPNGReader> r;
  if (!r->CanReadFile(p.string().c_str())) return false;
  r->SetFileName(p.string().c_str());
  r->Update();
  int dims[3];
  r->GetOutput()->GetDimensions(dims);
  return dims[0] == 160 && dims[1] == 120;
}

bool isCompleteVtp(const fs::path& p)
{
  vtkNew<vtkXMLPolyDataReader> r;
  if (!r->CanReadFile(p.string().c_str())) return false;
  r->SetFileName(p.string().c_str());
  r->Update();
  return r->GetErrorCode() == 0 && r->GetOutput()->GetNumberOfPoints() > 1000 &&
         r->GetOutput()->GetNumberOfPolys() > 1000;
}

const Command kRender{"render", ".png", {"--size", "160x120"}, isCompletePng};
const Command kExport{"export", ".vtp", {}, isCompleteVtp};

struct Killed
{
  int status = -1;
  std::string err;
};

/// Starts the command, waits until `filesBefore` files are new, sends `sig`, waits for the end.
Killed runAndKill(const Command& c, const fs::path& dir, const fs::path& fap, int sig,
                  int filesBefore)
{
  const fs::path out = dir / "frames", err = dir / "stderr.txt";
  std::vector<std::string> args = {c.name, "--fap", fap.string(), "--out", out.string()};
  args.insert(args.end(), c.extraArgs.begin(), c.extraArgs.end());
  const pid_t pid = sfae::test::spawnSfae(args, err);
  // A file is new when it is no longer the old content.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  for (;;)
  {
    int fresh = 0;
    for (int i = 0; i < kFrames; ++i)
      if (sfae::test::slurpFile(out / frameName(i, c.extension)) != kOld) ++fresh;
    if (fresh >= filesBefore || std::chrono::steady_clock::now() > deadline) break;
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ""};
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, sig);
  int st = 0;
  ::waitpid(pid, &st, 0);
  Killed k;
  k.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  k.err = sfae::test::slurpFile(err);
  return k;
}

void expectStopsCleanly(const Command& c, int sig)
{
  const fs::path dir = sfae::test::scratchDir("interrupt_" + c.name + std::to_string(sig));
  const fs::path fap = writeLongFap(dir);
  fs::create_directories(dir / "frames");
  for (int i = 0; i < kFrames; ++i)
    std::ofstream(dir / "frames" / frameName(i, c.extension)) << kOld;

  const Killed k = runAndKill(c, dir, fap, sig, 3);
  EXPECT_EQ(k.status, 130) << k.err;
  std::smatch m;
  const std::regex said("sfae: interrupted \\(signal " + std::to_string(sig) +
                        "\\) after ([0-9]+) of " + std::to_string(kFrames) +
                        " frames; every written file is complete");
  ASSERT_TRUE(std::regex_search(k.err, m, said)) << k.err;
  const int done = std::stoi(m[1]);
  EXPECT_GE(done, 3);
  EXPECT_LT(done, kFrames) << "the run should have been stopped early";

  // The first `done` files are new and complete; the others were never touched.
  for (int i = 0; i < kFrames; ++i)
  {
    const fs::path p = dir / "frames" / frameName(i, c.extension);
    if (i < done)
      EXPECT_TRUE(c.complete(p)) << p;
    else
      EXPECT_EQ(sfae::test::slurpFile(p), kOld) << p << " was changed after the stop";
  }
  for (const auto& e : fs::directory_iterator(dir / "frames"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << "temporary left behind: " << e.path();
  fs::remove_all(dir);
}

} // namespace

TEST(Interrupt, RenderStopsAtAFrameBoundaryOnSigint)
{
  expectStopsCleanly(kRender, SIGINT);
}

TEST(Interrupt, RenderStopsAtAFrameBoundaryOnSigterm)
{
  expectStopsCleanly(kRender, SIGTERM);
}

TEST(Interrupt, ExportStopsAtAFrameBoundaryOnSigint)
{
  expectStopsCleanly(kExport, SIGINT);
}

TEST(Interrupt, ExportStopsAtAFrameBoundaryOnSigterm)
{
  expectStopsCleanly(kExport, SIGTERM);
}
