// Errors and warnings about user input, and the atomic file writes every output goes through.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sfae
{

/// `text` as a message can show it: control characters other than newline and tab become
/// \u00XX, as JSON writes them. A NUL decoded from a JSON "\u0000" would otherwise end what()
/// and cut the message short; other control characters would garble the terminal.
std::string printable(const std::string& text);

/// Bad input: names the file, the line (0 when the problem is not tied to a line) and what was
/// expected. what() reads "FILE:LINE: MESSAGE", the form compilers use, so editors can jump there.
/// The file name and the message are kept printable().
class InputError : public std::runtime_error
{
public:
  InputError(std::string file, int line, std::string message);
  const std::string& file() const { return File; }
  int line() const { return Line; }
  const std::string& message() const { return Message; }

private:
  std::string File;
  int Line;
  std::string Message;
};

/// A problem that did not stop the reader.
struct Warning
{
  std::string file;
  int line = 0;
  std::string message;
  std::string text() const; ///< "FILE:LINE: warning: MESSAGE"
};

/// Throws InputError(path, 0, ...) unless `path` is an existing file this process can open for
/// reading: "no such file (expected WHAT)", "is a directory, expected WHAT", "cannot be opened
/// for reading: REASON". `expected` reads like "a .fap file".
void checkReadableFile(const std::string& path, const std::string& expected);

/// The extension of a file name, lowercased, with its dot: ".vtp" for "Face.VTP", "" for none.
/// How every reader and writer tells formats apart.
std::string lowercaseExtension(const std::string& path);

/// checkReadableFile, then the whole content (bytes as they are). A read error names the file.
std::string readWholeFile(const std::string& path, const std::string& expected);

/// Writes `path` through `writer`, which receives a temporary name beside it; the temporary is
/// renamed over `path` only when `writer` returns without throwing, so an existing file is never
/// left half-overwritten. The temporary is removed on failure. Throws std::runtime_error with the
/// path and the reason when the directory does not exist or is not writable.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tmpPath)>& writer);

/// Writes `bytes` to the file `path` (created or truncated), checking every write and the close,
/// so a full disk is an error rather than a short file. Messages name `shownAs` (the user's name
/// for the file, not a temporary). Throws std::runtime_error.
void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes,
                const std::string& shownAs);

/// Writes a text file atomically (writeFileAtomically) with checked writes (writeBytes).
void writeTextAtomically(const std::string& path, const std::string& text);

} // namespace sfae
