// The .fap writer: version 2.1, 68-flag masks, FAP 1/2 as 4/6-integer records, the shortest
// decimal that reads back to the same double (std::to_chars), so write-then-read is exact.
#include "sfaeFapFile.h"

#include "sfaeFapRecords.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <stdexcept>

namespace sfae
{
namespace
{

std::string number(double v)
{
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string headerName(const std::string& name)
{
  const std::size_t b = name.find_first_not_of(" \t");
  if (b == std::string::npos) return "untitled";
  const std::size_t e = name.find_last_not_of(" \t");
  return name.substr(b, e - b + 1);
}

[[noreturn]] void invalid(const std::string& what)
{
  throw std::invalid_argument("writeFap: " + what);
}

template <std::size_t N>
void checkRecord(const std::array<int, N>& values, const std::array<detail::RecordField, N>& fields,
                 int frameNumber)
{
  for (std::size_t i = 0; i < N; ++i)
    if (values[i] < 0 || values[i] > fields[i].maxValue)
      invalid("frame " + std::to_string(frameNumber) + ": " + std::string(fields[i].name) + " = " +
              std::to_string(values[i]) + ", expected 0.." + std::to_string(fields[i].maxValue));
}

/// Everything that would make the file unreadable, or read back differently, is refused here,
/// before the first byte is written.
void validate(const FapSequence& seq)
{
  if (!std::isfinite(seq.fps) || !(seq.fps > 0.0))
    invalid("fps " + number(seq.fps) + " is not a finite number > 0");
  for (char c : seq.name)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
      invalid("the name contains a control character (line break?)");
  int prev = -1;
  for (const FapFrame& f : seq.frames)
  {
    if (f.frameNumber <= prev)
      invalid("frame number " + std::to_string(f.frameNumber) + " does not increase (previous " +
              std::to_string(prev) + ")");
    prev = f.frameNumber;
    if (f.mask[0]) checkRecord(detail::fieldsOf(f.viseme), detail::kVisemeFields, f.frameNumber);
    if (f.mask[1])
      checkRecord(detail::fieldsOf(f.expression), detail::kExpressionFields, f.frameNumber);
    for (int n = 3; n <= kNumFaps; ++n)
      if (f.mask[n - 1] && !(std::fabs(f[n]) <= detail::kMaxAbsFapValue))
        invalid("frame " + std::to_string(f.frameNumber) + ": FAP " + std::to_string(n) + " = " +
                number(f[n]) + " is not finite or beyond 1e9");
  }
}

void writeValidated(std::ostream& out, const FapSequence& seq)
{
  out << "# MPEG-4 FAP file written by sfae: header '<version> <name> <fps> <nframes>', then per\n"
         "# frame a mask line (68 flags) and '<frame> <values of the flagged FAPs>'.\n";
  out << "2.1 " << headerName(seq.name) << ' ' << number(seq.fps) << ' ' << seq.frames.size()
      << '\n';
  std::string line;
  for (const FapFrame& f : seq.frames)
  {
    line.clear();
    for (int i = 0; i < kNumFaps; ++i)
    {
      if (i) line += ' ';
      line += f.mask[i] ? '1' : '0';
    }
    line += '\n';
    line += std::to_string(f.frameNumber);
    if (f.mask[0])
      for (int v : detail::fieldsOf(f.viseme))
        line += ' ' + std::to_string(v);
    if (f.mask[1])
      for (int v : detail::fieldsOf(f.expression))
        line += ' ' + std::to_string(v);
    for (int n = 3; n <= kNumFaps; ++n)
      if (f.mask[n - 1]) line += ' ' + number(f[n]);
    line += '\n';
    out << line;
  }
}

} // namespace

void writeFap(std::ostream& out, const FapSequence& seq)
{
  validate(seq);
  writeValidated(out, seq);
}

void writeFapFile(const std::string& path, const FapSequence& seq)
{
  validate(seq);
  writeFileAtomically(path,
                      [&](const std::string& tmp)
                      {
                        std::ofstream out(tmp, std::ios::binary);
                        if (!out) throw std::runtime_error(path + ": cannot create '" + tmp + "'");
                        writeValidated(out, seq);
                        out.close();
                        if (!out) throw std::runtime_error(path + ": write failed (disk full?)");
                      });
}

} // namespace sfae
