// The .fap reader. What it accepts and why is written beside the declarations in sfaeFapFile.h.
// It works line by line (not token by token, as some players do) so that every error can name
// the line and the part of the frame it expected.
#include "sfaeFapFile.h"

#include "sfaeFapRecords.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <string_view>

namespace sfae
{
namespace
{

constexpr int kGretaMaskFlags = kNumFaps + 1;

struct Token
{
  std::string_view text;
  std::size_t begin; ///< offset in the line
};

std::vector<Token> tokenize(std::string_view line)
{
  std::vector<Token> tokens;
  std::size_t i = 0;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; };
  while (i < line.size())
  {
    while (i < line.size() && blank(line[i]))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && !blank(line[i]))
      ++i;
    if (i > start) tokens.push_back({line.substr(start, i - start), start});
  }
  return tokens;
}

/// A token as an error message shows it: quoted, shortened, control bytes escaped.
std::string quoted(std::string_view tok)
{
  constexpr std::size_t kMax = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < tok.size() && i < kMax; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(tok[i]);
    if (c < 0x20 || c == 0x7f)
    {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
    else
      out += char(c);
  }
  if (tok.size() > kMax) out += "...";
  return out + "'";
}

enum class NumberStatus
{
  Ok,
  NotANumber,
  NotFinite,
  OutOfRange
};

/// Decimal numbers only: from_chars is locale-independent and, unlike strtod, rejects hex;
/// it does accept "inf"/"nan", which are reported as not finite.
NumberStatus parseReal(std::string_view tok, double& out)
{
  if (tok.size() > 1 && tok[0] == '+' && tok[1] != '-') tok.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  if (ec == std::errc::result_out_of_range) return NumberStatus::OutOfRange;
  if (ec != std::errc() || ptr != tok.data() + tok.size()) return NumberStatus::NotANumber;
  return std::isfinite(out) ? NumberStatus::Ok : NumberStatus::NotFinite;
}

NumberStatus parseInteger(std::string_view tok, long long& out)
{
  if (tok.size() > 1 && tok[0] == '+' && tok[1] != '-') tok.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  if (ec == std::errc::result_out_of_range) return NumberStatus::OutOfRange;
  if (ec != std::errc() || ptr != tok.data() + tok.size()) return NumberStatus::NotANumber;
  return NumberStatus::Ok;
}

bool isFlag(std::string_view tok)
{
  return tok == "0" || tok == "1";
}

/// Lines of the file with comments, blank lines, CRs and a byte-order mark taken out; rejects
/// binary content (Flipper Zero application packages share the .fap extension).
class LineSource
{
public:
  LineSource(std::istream& in, const std::string& file) : In(in), File(file) {}

  bool next(std::string& line)
  {
    while (std::getline(In, line))
    {
      ++Line;
      if (Line == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      for (char ch : line)
      {
        const unsigned char c = static_cast<unsigned char>(ch);
        if ((c < 0x20 && c != '\t' && c != '\v' && c != '\f' && c != '\r') || c == 0x7f)
          throw InputError(File, Line,
                           "binary data (byte " + quoted(std::string_view(&ch, 1)) +
                               ") where text was expected: not an ASCII MPEG-4 FAP file");
      }
      const std::size_t first = line.find_first_not_of(" \t\v\f\r");
      if (first == std::string::npos || line[first] == '#') continue;
      return true;
    }
    if (In.bad()) throw InputError(File, Line, "read error");
    return false;
  }

  int line() const { return Line; }

private:
  std::istream& In;
  const std::string& File;
  int Line = 0;
};

class Reader
{
public:
  Reader(std::istream& in, const std::string& file) : File(file), Lines(in, file) {}

  FapReadResult read(const FapReadOptions& options)
  {
    readHeader();
    std::string maskLine, valueLine;
    while (Lines.next(maskLine))
    {
      const int maskLineNo = Lines.line();
      const std::vector<Token> maskTokens = tokenize(maskLine);
      const Mask mask = parseMask(maskTokens, maskLineNo);
      if (!Lines.next(valueLine))
        fail(maskLineNo, "mask line without its value line: the file ends in the middle of a "
                         "frame (expected '<frame> <values>' after it)");
      Result.sequence.frames.push_back(parseValues(valueLine, Lines.line(), mask, maskLineNo));
    }
    finish();
    applyUnmaskedPolicy(Result.sequence, options.unmasked);
    for (FapFrame& f : Result.sequence.frames)
    {
      if (options.interpolateInnerOuterLip) interpolateInnerOuterLip(f);
      if (options.interpolateLeftRight) interpolateLeftRight(f);
    }
    return std::move(Result);
  }

private:
  struct Mask
  {
    std::array<bool, kNumFaps> sent{};
    bool gretaSlot = false; ///< the 69th flag of a Greta mask
    bool greta = false;
    int valueCount = 0; ///< numbers the value line must hold after the frame number
  };

  [[noreturn]] void fail(int line, const std::string& message) const
  {
    throw InputError(File, line, message);
  }
  void warn(int line, std::string message)
  {
    Result.warnings.push_back({File, line, std::move(message)});
  }

  void readHeader()
  {
    static const char* kShape = "'<version> <name> <fps> <nframes>'";
    std::string line;
    if (!Lines.next(line))
      fail(Lines.line(), std::string(Lines.line() == 0 ? "empty file" : "no header") +
                             ": expected a header line " + kShape);
    const int n = Lines.line();
    HeaderLine = n;
    const std::vector<Token> t = tokenize(line);
    if ((t.size() == kNumFaps || t.size() == kGretaMaskFlags) &&
        std::all_of(t.begin(), t.end(), [](const Token& k) { return isFlag(k.text); }))
      fail(n, "found a mask line where the header was expected: " + std::string(kShape));
    if (t.size() < 4)
      fail(n, "header has " + std::to_string(t.size()) + " field(s), expected " + kShape);

    FapSequence& seq = Result.sequence;
    double version = 0;
    if (parseReal(t[0].text, version) != NumberStatus::Ok)
      fail(n, "expected a version number (2.0 or 2.1) as the header's first field, found " +
                  quoted(t[0].text));
    seq.version = std::string(t[0].text);
    if (version != 2.0 && version != 2.1)
      warn(n, "version " + seq.version + " is not 2.0 or 2.1; read as 2.1");

    const Token& fpsTok = t[t.size() - 2];
    const Token& countTok = t.back();
    const std::size_t nameBegin = t[0].begin + t[0].text.size();
    std::string name(std::string_view(line).substr(nameBegin, fpsTok.begin - nameBegin));
    // \v, \f and a stray \r separate tokens like blanks; in the name they become spaces, so
    // the name is one printable line that the writer can write back (found by fuzzing).
    for (char& c : name)
      if (c == '\v' || c == '\f' || c == '\r') c = ' ';
    const std::size_t b = name.find_first_not_of(" \t");
    seq.name = b == std::string::npos ? std::string()
                                      : name.substr(b, name.find_last_not_of(" \t") - b + 1);

    const NumberStatus fs = parseReal(fpsTok.text, seq.fps);
    if (fs != NumberStatus::Ok || !(seq.fps > 0.0))
      fail(n, "expected the frame rate (a finite number > 0) as the header's next-to-last field, "
              "found " +
                  quoted(fpsTok.text));
    const NumberStatus cs = parseInteger(countTok.text, seq.declaredFrames);
    if (cs == NumberStatus::OutOfRange)
      fail(n, "frame count " + quoted(countTok.text) + " is too large");
    if (cs != NumberStatus::Ok || seq.declaredFrames < 0)
      fail(n, "expected the frame count (an integer >= 0) as the header's last field, found " +
                  quoted(countTok.text));
  }

  Mask parseMask(const std::vector<Token>& t, int line)
  {
    if (t.size() != kNumFaps && t.size() != kGretaMaskFlags)
      fail(line, "mask line has " + std::to_string(t.size()) + " flag(s), expected " +
                     std::to_string(kNumFaps) + " flags (0/1, one per FAP 1.." +
                     std::to_string(kNumFaps) + ")");
    Mask m;
    m.greta = t.size() == kGretaMaskFlags;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (!isFlag(t[i].text))
        fail(line, "mask flag " + std::to_string(i + 1) +
                       (i < kNumFaps ? " (FAP " + std::to_string(i + 1) + ")"
                                     : std::string(" (Greta's unused slot)")) +
                       " is " + quoted(t[i].text) + ", expected 0 or 1");
    for (int i = 0; i < kNumFaps; ++i)
      m.sent[i] = t[i].text == "1";
    m.gretaSlot = m.greta && t[kNumFaps].text == "1";
    if (m.greta && !WarnedGreta)
    {
      WarnedGreta = true;
      warn(line, "69 mask flags (Greta's dialect): the 69th flag is ignored and FAP 1/2 are one "
                 "integer each, read as viseme_select1 / expression_select1 at full weight");
    }
    if (m.gretaSlot && !WarnedGretaSlot)
    {
      WarnedGretaSlot = true;
      warn(line, "69th mask flag set: its value is skipped");
    }
    const int recordSizes[2] = {m.greta ? 1 : int(detail::kVisemeFields.size()),
                                m.greta ? 1 : int(detail::kExpressionFields.size())};
    for (int i = 0; i < kNumFaps; ++i)
      if (m.sent[i]) m.valueCount += i < 2 ? recordSizes[i] : 1;
    if (m.gretaSlot) ++m.valueCount;
    return m;
  }

  /// One record field: an integer 0..field.maxValue.
  int recordField(const Token& tok, const detail::RecordField& field, int fapNumber, int line)
  {
    long long v = 0;
    if (parseInteger(tok.text, v) != NumberStatus::Ok || v < 0 || v > field.maxValue)
      fail(line, "FAP " + std::to_string(fapNumber) + " " + std::string(field.name) +
                     ": expected an integer 0.." + std::to_string(field.maxValue) + ", found " +
                     quoted(tok.text));
    return static_cast<int>(v);
  }

  FapFrame parseValues(const std::string& text, int line, const Mask& mask, int maskLine)
  {
    const std::vector<Token> t = tokenize(text);
    const int found = static_cast<int>(t.size()) - 1;
    if (found != mask.valueCount)
    {
      std::string msg = "value line has " + std::to_string(std::max(found, 0)) +
                        " value(s) after the frame number, the mask on line " +
                        std::to_string(maskLine) + " asks for " + std::to_string(mask.valueCount) +
                        (mask.greta ? " (one per flagged FAP)"
                                    : " (FAP 1 takes 4, FAP 2 takes 6, every other FAP 1)");
      const bool looksLikeMask =
          (t.size() == kNumFaps || t.size() == kGretaMaskFlags) &&
          std::all_of(t.begin(), t.end(), [](const Token& k) { return isFlag(k.text); });
      if (looksLikeMask) msg += "; this looks like a mask line: is a value line missing?";
      fail(line, msg);
    }

    FapFrame f;
    long long number = 0;
    const NumberStatus ns = parseInteger(t[0].text, number);
    if (ns != NumberStatus::Ok || number < 0 || number > INT_MAX)
      fail(line, "expected a frame number (an integer 0.." + std::to_string(INT_MAX) +
                     ") at the start of the value line, found " + quoted(t[0].text));
    f.frameNumber = static_cast<int>(number);
    const auto& frames = Result.sequence.frames;
    if (!frames.empty())
    {
      const int prev = frames.back().frameNumber;
      if (f.frameNumber == prev)
        fail(line, "frame number " + std::to_string(prev) +
                       " repeats the previous frame's number; expected a number > " +
                       std::to_string(prev));
      if (f.frameNumber < prev)
        fail(line, "frame number " + std::to_string(f.frameNumber) +
                       " goes backwards (previous frame is " + std::to_string(prev) +
                       "); expected a number > " + std::to_string(prev));
      if (f.frameNumber > prev + 1)
      {
        if (GapCount == 0) FirstGapLine = line;
        ++GapCount;
        SkippedFrames += f.frameNumber - prev - 1;
      }
    }

    f.mask = mask.sent;
    f.defined = mask.sent; // the unmasked policy adds what it holds
    std::size_t k = 1;
    if (mask.sent[0])
    {
      std::array<int, 4> v{};
      if (mask.greta)
        v = {recordField(t[k++], detail::kVisemeFields[0], 1, line), 0, 63, 0};
      else
        for (std::size_t i = 0; i < v.size(); ++i)
          v[i] = recordField(t[k++], detail::kVisemeFields[i], 1, line);
      f.viseme = detail::visemeFrom(v);
    }
    if (mask.sent[1])
    {
      std::array<int, 6> v{};
      if (mask.greta)
        v = {recordField(t[k++], detail::kExpressionFields[0], 2, line), 63, 0, 0, 0, 0};
      else
        for (std::size_t i = 0; i < v.size(); ++i)
          v[i] = recordField(t[k++], detail::kExpressionFields[i], 2, line);
      f.expression = detail::expressionFrom(v);
    }
    for (int n = 3; n <= kNumFaps; ++n)
    {
      if (!mask.sent[n - 1]) continue;
      const Token& tok = t[k++];
      double v = 0;
      const NumberStatus s = parseReal(tok.text, v);
      const std::string what = "FAP " + std::to_string(n) + " (" + std::string(fap(n).name) + ")";
      if (s == NumberStatus::NotANumber)
        fail(line, what + ": expected a number, found " + quoted(tok.text));
      if (s == NumberStatus::NotFinite)
        fail(line, what + ": expected a finite number, found " + quoted(tok.text));
      if (s == NumberStatus::OutOfRange || std::fabs(v) > detail::kMaxAbsFapValue)
        fail(line, what + ": value " + quoted(tok.text) +
                       " is out of range (expected |value| <= " + "1e9)");
      f[n] = v;
    }
    return f;
  }

  void finish()
  {
    const FapSequence& seq = Result.sequence;
    if (GapCount > 0)
      warn(FirstGapLine, "frame numbers skip " + std::to_string(SkippedFrames) + " frame(s) in " +
                             std::to_string(GapCount) +
                             " gap(s); the frame before a gap stays in effect");
    if (seq.declaredFrames != static_cast<long long>(seq.frames.size()))
      warn(HeaderLine, "header declares " + std::to_string(seq.declaredFrames) +
                           " frame(s), the file holds " + std::to_string(seq.frames.size()) +
                           "; using the frames read");
  }

  const std::string& File;
  LineSource Lines;
  FapReadResult Result;
  int HeaderLine = 0;
  bool WarnedGreta = false;
  bool WarnedGretaSlot = false;
  int GapCount = 0;
  long long SkippedFrames = 0;
  int FirstGapLine = 0;
};

} // namespace

FapReadResult readFap(std::istream& in, const std::string& fileName, const FapReadOptions& options)
{
  return Reader(in, fileName).read(options);
}

FapReadResult readFapFile(const std::string& path, const FapReadOptions& options)
{
  checkReadableFile(path, "a .fap file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot be opened for reading");
  return readFap(in, path, options);
}

} // namespace sfae
