// What the libFuzzer targets share: the loaders take file names, so each input is written to a
// scratch file of this process first (in /dev/shm when there is one: a RAM file keeps the
// executions per second up), and VTK's own error printing is switched off (every malformed
// input would otherwise print a block to stderr and slow the run down to the terminal's speed).
#pragma once

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace sfae::fuzz
{

/// A file name of this process with the given extension, e.g. "/dev/shm/sfae_fuzz_123.json".
inline std::string scratchFile(const std::string& extension)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir =
      fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
  return (dir / ("sfae_fuzz_" + std::to_string(::getpid()) + extension)).string();
}

/// Replaces the scratch file's content with the input. Aborts when it cannot (a fuzz run on a
/// broken scratch file would test nothing).
inline void writeInput(const std::string& path, const uint8_t* data, size_t size)
{
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0)
  {
    std::perror(path.c_str());
    std::abort();
  }
}

/// Ends the run when an input the reader accepted breaks one of its promises: libFuzzer keeps
/// the input as a crash and the message names the target (the program) and the promise.
inline void require(bool ok, const char* what)
{
  if (ok) return;
  std::fprintf(stderr, "%s: %s\n", program_invocation_short_name, what);
  std::abort();
}

} // namespace sfae::fuzz
