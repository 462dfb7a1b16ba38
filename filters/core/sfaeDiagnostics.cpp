#include "sfaeDiagnostics.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <unistd.h>

namespace sfae
{

std::string printable(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for (const char c : text)
  {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n' && c != '\t') || u == 0x7f)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", u);
      out += escaped;
    }
    else
      out += c;
  }
  return out;
}

namespace
{
std::string location(const std::string& file, int line)
{
  return line > 0 ? file + ":" + std::to_string(line) : file;
}
} // namespace

InputError::InputError(std::string file, int line, std::string message)
    : std::runtime_error(location(printable(file), line) + ": " + printable(message)),
      File(printable(file)), Line(line), Message(printable(message))
{
}

std::string Warning::text() const
{
  return printable(location(file, line) + ": warning: " + message);
}

void checkReadableFile(const std::string& path, const std::string& expected)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw InputError(path, 0, "no such file (expected " + expected + ")");
  if (fs::is_directory(st)) throw InputError(path, 0, "is a directory, expected " + expected);
  // access() answers for the real user, which is what open() will check; root passes anyway.
  if (::access(path.c_str(), R_OK) != 0)
    throw InputError(path, 0, std::string("cannot be opened for reading: ") + std::strerror(errno));
}

std::string lowercaseExtension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string readWholeFile(const std::string& path, const std::string& expected)
{
  checkReadableFile(path, expected);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f)
    throw InputError(path, 0, std::string("cannot be opened for reading: ") + std::strerror(errno));
  std::string text;
  char buffer[65536];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0)
    text.append(buffer, got);
  const bool failed = std::ferror(f) != 0;
  const int error = errno;
  std::fclose(f);
  if (failed) throw InputError(path, 0, std::string("read error: ") + std::strerror(error));
  return text;
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tmpPath)>& writer)
{
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw std::runtime_error(path + ": output directory '" + dir.string() + "' does not exist");
  if (fs::is_directory(target, ec))
    throw std::runtime_error(path + ": is a directory, expected the name of a file to write");
  if (::access(dir.c_str(), W_OK) != 0)
    throw std::runtime_error(path + ": output directory '" + dir.string() +
                             "' is not writable: " + std::strerror(errno));
  // Same directory, so the rename is atomic; the pid keeps parallel writers apart, the leading
  // dot keeps the temporary out of globs over the output folder, and the extension stays last
  // because some writers (OpenImageIO) choose the format from it.
  const fs::path tmp = dir / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                              target.extension().string());
  try
  {
    writer(tmp.string());
    if (!fs::exists(tmp, ec)) throw std::runtime_error(path + ": the writer produced no file");
    fs::rename(tmp, target);
  }
  catch (...)
  {
    fs::remove(tmp, ec);
    throw;
  }
}

void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes,
                const std::string& shownAs)
{
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(shownAs + ": cannot write: " + std::strerror(errno));
  const std::size_t wrote = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), f);
  const int writeErrno = errno;
  const bool flushed = std::fflush(f) == 0;
  const int flushErrno = errno;
  const bool closed = std::fclose(f) == 0;
  if (wrote != bytes.size() || !flushed || !closed)
  {
    const int e = wrote != bytes.size() ? writeErrno : flushed ? errno : flushErrno;
    throw std::runtime_error(shownAs + ": write failed: " +
                             (e == ENOSPC || e == EFBIG
                                  ? std::string("disk full (") + std::strerror(e) + ")"
                                  : std::string(std::strerror(e))));
  }
}

void writeTextAtomically(const std::string& path, const std::string& text)
{
  const std::vector<unsigned char> bytes(text.begin(), text.end());
  writeFileAtomically(path, [&](const std::string& tmp) { writeBytes(tmp, bytes, path); });
}

} // namespace sfae
