// Runs the sfae executable from tests, capturing its exit status, stdout and stderr.
#pragma once

#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace sfae::test
{

struct CliRun
{
  int status = -1;
  std::string out, err;
};

inline std::string slurpFile(const std::filesystem::path& p)
{
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A scratch directory of this test process (ctest runs tests in parallel processes).
inline std::filesystem::path scratchDir(const std::string& name)
{
  const auto dir = std::filesystem::path(SFAE_BINARY_DIR) / "test_tmp" /
                   (name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string shellQuote(const std::string& s)
{
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `sfae <args>` (args already shell-quoted where needed).
inline CliRun runSfae(const std::string& args)
{
  static int counter = 0;
  const auto dir = scratchDir("cli");
  const std::string tag = std::to_string(++counter);
  const auto out = dir / ("stdout" + tag + ".txt"), err = dir / ("stderr" + tag + ".txt");
  const std::string cmd = shellQuote(SFAE_EXE) + " " + args + " >" + shellQuote(out.string()) +
                          " 2>" + shellQuote(err.string()) + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurpFile(out);
  r.err = slurpFile(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// Starts `sfae <args>` in a child process without waiting for it (for tests that signal it or
/// talk to its window): stderr goes to `errFile`, stdout to /dev/null. Returns the child's pid.
inline pid_t spawnSfae(std::vector<std::string> args, const std::filesystem::path& errFile)
{
  args.insert(args.begin(), SFAE_EXE);
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    const int fd = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::execv(SFAE_EXE, argv.data());
    ::_exit(127);
  }
  return pid;
}

} // namespace sfae::test
