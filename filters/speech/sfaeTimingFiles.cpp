#include "sfaeTimingFiles.h"

#include <iomanip>

#include "sfaeJsonDocument.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>

namespace sfae::speech
{
namespace
{

// The longest track a file may describe, a day: far beyond any recording, and a bound that keeps
// sums of durations, and the frames a consumer makes of them, finite and countable.
constexpr double kMaxSeconds = 24 * 3600.0;
// The most phones a file may hold: a day of speech at a dozen phones a second.
constexpr std::size_t kMaxPhones = 1000000;
// An MBROLA pitch target above the range of hearing is no voice.
constexpr double kMaxPitchHz = 20000;
// The longest token a message quotes, in bytes.
constexpr std::size_t kMaxQuoted = 40;

// Rhubarb Lip Sync's mouth shapes: A-F the basic ones, G H X the extended ones (X: at rest).
const std::vector<std::string> kRhubarbShapes = {"A", "B", "C", "D", "E", "F", "G", "H", "X"};
const char* const kRhubarbRest = "X";
const char* const kRhubarbShapeList = "A, B, C, D, E, F, G, H or X";

const char* const kUtf8Bom = "\xEF\xBB\xBF";

/// The length of the UTF-8 sequence starting at text[at]; 0 when the bytes there are not one (a
/// stray continuation byte, an overlong form, a surrogate, a code point beyond U+10FFFF, a
/// sequence cut short).
std::size_t utf8Length(std::string_view text, std::size_t at)
{
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF; // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF)
    length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF)
  {
    length = 3;
    if (lead == 0xE0) low = 0xA0;  // overlong below U+0800
    if (lead == 0xED) high = 0x9F; // the surrogates U+D800..DFFF
  }
  else if (lead >= 0xF0 && lead <= 0xF4)
  {
    length = 4;
    if (lead == 0xF0) low = 0x90;  // overlong below U+10000
    if (lead == 0xF4) high = 0x8F; // beyond U+10FFFF
  }
  else
    return 0;
  if (at + length > text.size()) return 0;
  for (std::size_t i = 1; i < length; ++i)
  {
    const unsigned char b = byte(at + i);
    if (b < (i == 1 ? low : 0x80) || b > (i == 1 ? high : 0xBF)) return 0;
  }
  return length;
}

bool isUtf8(std::string_view text)
{
  for (std::size_t i = 0; i < text.size();)
  {
    const std::size_t n = utf8Length(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

/// `token` as a message quotes it: in single quotes, control characters and bytes that are not
/// UTF-8 written \xNN, cut after kMaxQuoted bytes.
std::string quotedToken(std::string_view token)
{
  std::string out = "'";
  std::size_t i = 0;
  while (i < token.size() && i < kMaxQuoted)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    const std::size_t n = utf8Length(token, i);
    if (n == 0 || c < 0x20 || c == 0x7f)
    {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
      ++i;
    }
    else
    {
      out.append(token.substr(i, n));
      i += n;
    }
  }
  if (i < token.size()) out += "...";
  return out + "'";
}

/// "0.45 s".
std::string secondsText(double seconds)
{
  std::ostringstream out;
  out << seconds << " s";
  return out.str();
}

/// The whole token read as a decimal number (sign, digits, fraction, exponent), finite; nullopt
/// otherwise. from_chars, unlike strtod, ignores the locale and reads no hexadecimal.
std::optional<double> decimal(std::string_view token)
{
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(value))
    return std::nullopt;
  return value + 0.0; // "-0" is time 0
}

std::string column(std::size_t number)
{
  return "column " + std::to_string(number) + ": ";
}

/// How a text timing format writes its lines.
struct TextSyntax
{
  const char* expected;    ///< "a MBROLA .pho file", for messages
  std::string_view cuts;   ///< characters that start a comment running to the end of the line
  char command = '\0';     ///< a line whose first field starts with it is skipped ('\0': none)
  const char* rowExpected; ///< "lines 'SYMBOL DURATION ...'", for a file without any
};

const TextSyntax kPhoSyntax = {"a MBROLA .pho file", ";", '#',
                               "lines 'SYMBOL DURATION [POSITION PITCH]...' (durations in "
                               "milliseconds)"};
const TextSyntax kTsvSyntax = {"a Rhubarb Lip Sync TSV file", "", '\0',
                               "lines 'START<TAB>SHAPE' (times in seconds)"};
const TextSyntax kListSyntax = {"a phoneme list", "#", '\0',
                                "lines 'START END PHONEME' (times in seconds)"};

/// A line of a text timing file that holds something: its number and its fields.
struct TextRow
{
  int number = 0;
  std::vector<std::string_view> fields;
};

/// Calls `row` for every line of `text` with fields left once its comment is cut off. Fields are
/// separated by spaces and tabs; a UTF-8 byte-order mark and CR LF line ends are taken as text
/// editors write them; other control characters are binary data, refused.
void forEachRow(const std::string& text, const std::string& path, const TextSyntax& syntax,
                const std::function<void(const TextRow&)>& row)
{
  std::string_view rest(text);
  if (rest.compare(0, 3, kUtf8Bom) == 0) rest.remove_prefix(3);
  TextRow current;
  long long number = 0;
  while (!rest.empty())
  {
    if (++number == INT_MAX)
      throw InputError(path, 0, "more than " + std::to_string(INT_MAX - 1) + " lines");
    const std::size_t eol = rest.find('\n');
    std::string_view line = rest.substr(0, eol);
    rest.remove_prefix(eol == std::string_view::npos ? rest.size() : eol + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    current.number = static_cast<int>(number);
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if (c == '\r')
        throw InputError(path, current.number,
                         "a carriage return (byte '\\x0d') inside the line: expected lines "
                         "ending in LF or CR LF");
      if ((c < 0x20 && c != '\t') || c == 0x7f)
        throw InputError(path, current.number,
                         "binary data (byte " + quotedToken(line.substr(i, 1)) +
                             ") where text was expected (" + syntax.expected + ")");
    }
    if (!syntax.cuts.empty())
      if (const std::size_t cut = line.find_first_of(syntax.cuts); cut != std::string_view::npos)
        line = line.substr(0, cut);
    current.fields.clear();
    for (std::size_t at = 0;;)
    {
      at = line.find_first_not_of(" \t", at);
      if (at == std::string_view::npos) break;
      const std::size_t end = std::min(line.find_first_of(" \t", at), line.size());
      current.fields.push_back(line.substr(at, end - at));
      at = end;
    }
    if (current.fields.empty()) continue;
    if (syntax.command != '\0' && current.fields[0][0] == syntax.command) continue;
    row(current);
  }
}

void addPhone(PhonemeTrack& track, Phone phone)
{
  if (track.phones.size() >= kMaxPhones)
    throw InputError(track.source, phone.line,
                     "more than " + std::to_string(kMaxPhones) +
                         " phones (a day of speech has fewer): is this a timing file?");
  track.phones.push_back(std::move(phone));
}

void requirePhones(const PhonemeTrack& track, const TextSyntax& syntax)
{
  if (track.phones.empty())
    throw InputError(track.source, 0,
                     std::string("no phones: expected ") + syntax.rowExpected + ", found none");
}

/// The field of `row` numbered `number` (from 1) as a time in seconds, 0..kMaxSeconds; `what`
/// names it in the message ("a start time").
double timeAt(const TextRow& row, std::size_t number, const char* what, const std::string& path)
{
  const std::string_view field = row.fields[number - 1];
  const auto value = decimal(field);
  if (!value || !(*value >= 0 && *value <= kMaxSeconds))
    throw InputError(path, row.number,
                     column(number) + "expected " + what + " in seconds (0..86400), found " +
                         quotedToken(field));
  return *value;
}

/// The field of `row` numbered `number` (from 1) as a phoneme symbol: UTF-8 text.
std::string symbolAt(const TextRow& row, std::size_t number, const std::string& path)
{
  const std::string_view symbol = row.fields[number - 1];
  if (!isUtf8(symbol))
    throw InputError(path, row.number,
                     column(number) + "the phoneme " + quotedToken(symbol) +
                         " is not UTF-8 text (a file in another encoding?)");
  return std::string(symbol);
}

/// One warning for all the phones of no length a track holds, at the first of them.
class EmptyPhones
{
public:
  void note(const Phone& phone)
  {
    if (Count++ == 0) First = phone;
  }
  void report(const std::string& path, const char* what, std::vector<Warning>* warnings) const
  {
    if (Count == 0 || !warnings) return;
    warnings->push_back({path, First.line,
                         std::to_string(Count) + " " + what + "(s) of no length (start = end), " +
                             "the first " + quotedToken(First.symbol) + " at " +
                             secondsText(First.start) + ": kept, lasting no time"});
  }

private:
  std::size_t Count = 0;
  Phone First;
};

// ---- MBROLA .pho ----

PhonemeTrack parsePho(const std::string& text, const std::string& path)
{
  PhonemeTrack track;
  track.set = PhonemeSet::Sampa;
  track.source = path;
  double startMs = 0; // the phones follow one another: each starts where the one before ends
  const auto readPhone = [&](const TextRow& row)
  {
    const auto& f = row.fields;
    Phone phone;
    phone.line = row.number;
    phone.symbol = symbolAt(row, 1, path);
    const std::string expectedDuration =
        column(2) + "expected a duration in milliseconds (a positive number), found ";
    if (f.size() < 2)
      throw InputError(path, row.number,
                       expectedDuration + "nothing after the phoneme " + quotedToken(f[0]));
    const auto ms = decimal(f[1]);
    if (!ms || !(*ms > 0)) throw InputError(path, row.number, expectedDuration + quotedToken(f[1]));
    // Pitch points come in pairs: a position in percent of the phone, a pitch in Hz. The face
    // does not use them; they are checked so a broken line is not read as another phone's numbers.
    if ((f.size() - 2) % 2 != 0)
      throw InputError(path, row.number,
                       column(f.size()) +
                           "a pitch position without its pitch: after the duration come pairs "
                           "POSITION PITCH (percent of the phone's duration, Hz), found " +
                           std::to_string(f.size() - 2) + " number(s)");
    for (std::size_t c = 2; c + 1 < f.size(); c += 2)
    {
      const auto position = decimal(f[c]);
      if (!position || !(*position >= 0 && *position <= 100))
        throw InputError(path, row.number,
                         column(c + 1) +
                             "expected a position in percent of the phone's duration (0..100), "
                             "found " +
                             quotedToken(f[c]));
      const auto pitch = decimal(f[c + 1]);
      if (!pitch || !(*pitch > 0 && *pitch <= kMaxPitchHz))
        throw InputError(path, row.number,
                         column(c + 2) + "expected a pitch in Hz (a positive number up to " +
                             std::to_string(static_cast<int>(kMaxPitchHz)) + "), found " +
                             quotedToken(f[c + 1]));
    }
    if (!(startMs + *ms <= kMaxSeconds * 1000))
      throw InputError(path, row.number,
                       column(2) + "with this phone's " + quotedToken(f[1]) +
                           " ms the phones last more than 24 hours: is this a duration in "
                           "milliseconds?");
    phone.start = startMs / 1000;
    startMs += *ms;
    phone.end = startMs / 1000;
    addPhone(track, std::move(phone));
  };
  forEachRow(text, path, kPhoSyntax, readPhone);
  requirePhones(track, kPhoSyntax);
  track.duration = track.phones.back().end;
  return track;
}

// ---- Rhubarb Lip Sync TSV ----

bool isRhubarbShape(std::string_view symbol)
{
  return std::find(kRhubarbShapes.begin(), kRhubarbShapes.end(), symbol) != kRhubarbShapes.end();
}

PhonemeTrack parseRhubarbTsv(const std::string& text, const std::string& path,
                             std::vector<Warning>* warnings)
{
  PhonemeTrack track;
  track.set = PhonemeSet::Rhubarb;
  track.source = path;
  const auto readCue = [&](const TextRow& row)
  {
    const auto& f = row.fields;
    if (f.size() != 2)
      throw InputError(path, row.number,
                       "expected two columns, START (seconds) and SHAPE, found " +
                           std::to_string(f.size()));
    const double start = timeAt(row, 1, "a start time", path);
    if (!track.phones.empty() && start < track.phones.back().start)
      throw InputError(path, row.number,
                       column(1) + "the cue starts at " + secondsText(start) +
                           ", before the cue of line " + std::to_string(track.phones.back().line) +
                           " (at " + secondsText(track.phones.back().start) +
                           "): the times must not decrease");
    if (!isRhubarbShape(f[1]))
      throw InputError(path, row.number,
                       column(2) + "expected a Rhubarb mouth shape (" + kRhubarbShapeList +
                           "), found " + quotedToken(f[1]));
    Phone phone;
    phone.line = row.number;
    phone.start = phone.end = start;
    phone.symbol = std::string(f[1]);
    addPhone(track, std::move(phone));
  };
  forEachRow(text, path, kTsvSyntax, readCue);
  requirePhones(track, kTsvSyntax);
  // Each cue lasts until the next one starts; the last one closes the track.
  EmptyPhones empty;
  for (std::size_t i = 0; i + 1 < track.phones.size(); ++i)
  {
    track.phones[i].end = track.phones[i + 1].start;
    if (track.phones[i].end == track.phones[i].start) empty.note(track.phones[i]);
  }
  empty.report(path, "cue", warnings);
  const Phone& last = track.phones.back();
  track.duration = last.start;
  if (last.symbol != kRhubarbRest && warnings)
    warnings->push_back({path, last.line,
                         "the last cue is " + quotedToken(last.symbol) +
                             ", not X (rest): it closes the track at " + secondsText(last.start) +
                             " and lasts no time, as Rhubarb's closing X does"});
  return track;
}

// ---- Rhubarb Lip Sync JSON ----

/// A time in seconds, 0..kMaxSeconds, from a JSON value.
double jsonSeconds(const JsonValue& value)
{
  const double seconds = value.isNumber() ? value.json().get<double>() : std::nan("");
  if (!(seconds >= 0 && seconds <= kMaxSeconds))
    value.fail("a time in seconds (0..86400), got " + JsonValue::describe(value.json()));
  return seconds + 0.0; // -0 is time 0
}

// Keys Rhubarb does not write are ignored, with one warning naming the first. The data-file
// readers refuse unknown keys because a misspelt optional key would pass unnoticed; here every
// key that matters is required (a misspelt "start" is reported missing), and a later Rhubarb
// adding a field to its cues must not make its files unreadable.
class UnknownKeys
{
public:
  void check(const JsonValue& object, std::initializer_list<const char*> known)
  {
    if (!object.isObject()) return;
    for (auto it = object.json().begin(); it != object.json().end(); ++it)
    {
      if (std::find_if(known.begin(), known.end(), [&](const char* k) { return it.key() == k; }) !=
          known.end())
        continue;
      if (Count++ == 0)
      {
        FirstPath = jsonMemberPath(object.path(), it.key());
        FirstLine = object[it.key()].line();
      }
    }
  }
  void report(const std::string& path, std::vector<Warning>* warnings) const
  {
    if (Count == 0 || !warnings) return;
    warnings->push_back(
        {path, FirstLine,
         "key '" + FirstPath + "': not a key Rhubarb Lip Sync writes; ignored" +
             (Count > 1 ? " (as are " + std::to_string(Count - 1) + " more unknown key(s))"
                        : std::string())});
  }

private:
  std::size_t Count = 0;
  std::string FirstPath;
  int FirstLine = 0;
};

PhonemeTrack parseRhubarbJson(const std::string& text, const std::string& path,
                              std::vector<Warning>* warnings)
{
  PhonemeTrack track;
  track.set = PhonemeSet::Rhubarb;
  track.source = path;
  // The line mapper of JsonDocument starts at the first value: a byte-order mark goes first.
  const std::string_view body =
      std::string_view(text).compare(0, 3, kUtf8Bom) == 0 ? std::string_view(text).substr(3) : text;
  const auto document = JsonDocument::parse(std::string(body), path);
  const JsonValue root = document->root();
  const JsonValue cues = root["mouthCues"];
  UnknownKeys unknown;
  unknown.check(root, {"metadata", "mouthCues"});
  std::optional<double> declared;
  if (const auto metadata = root.optional("metadata"))
  {
    if (!metadata->isObject())
      metadata->fail("an object {\"soundFile\", \"duration\"}, got " +
                     JsonValue::describe(metadata->json()));
    unknown.check(*metadata, {"soundFile", "duration"});
    if (const auto duration = metadata->optional("duration")) declared = jsonSeconds(*duration);
  }
  if (cues.size() > kMaxPhones)
    cues.error("more than " + std::to_string(kMaxPhones) +
               " cues (a day of speech has fewer): is this a Rhubarb file?");
  if (cues.size() == 0)
    cues.error("no cues: expected at least one {\"start\": s, \"end\": s, \"value\": shape}");
  EmptyPhones empty;
  for (const JsonValue& cue : cues.elements())
  {
    Phone phone;
    phone.line = cue.line();
    phone.start = jsonSeconds(cue["start"]);
    phone.end = jsonSeconds(cue["end"]);
    if (phone.end < phone.start)
      cue["end"].error("the cue ends at " + secondsText(phone.end) + ", before it starts (" +
                       secondsText(phone.start) + ")");
    if (!track.phones.empty() && phone.start < track.phones.back().end)
      cue["start"].error("the cue starts at " + secondsText(phone.start) +
                         ", before the cue of line " + std::to_string(track.phones.back().line) +
                         " ends (" + secondsText(track.phones.back().end) +
                         "): cues must be in time order and must not overlap");
    phone.symbol = cue["value"].oneOf(kRhubarbShapes);
    unknown.check(cue, {"start", "end", "value"});
    if (phone.end == phone.start) empty.note(phone);
    track.phones.push_back(std::move(phone));
  }
  empty.report(path, "cue", warnings);
  unknown.report(path, warnings);
  const Phone& last = track.phones.back();
  track.duration = last.end;
  if (declared && *declared >= last.end)
    track.duration = *declared;
  else if (declared && warnings)
    warnings->push_back({path, root["metadata"]["duration"].line(),
                         "key 'metadata.duration': the sound lasts " + secondsText(*declared) +
                             ", less than the cues (the last, line " + std::to_string(last.line) +
                             ", ends at " + secondsText(last.end) +
                             "): the track lasts until the cues end"});
  return track;
}

// ---- plain phoneme lists ----

PhonemeTrack parsePhonemeList(const std::string& text, const std::string& path,
                              std::vector<Warning>* warnings)
{
  PhonemeTrack track;
  track.set = PhonemeSet::Ipa;
  track.source = path;
  EmptyPhones empty;
  const auto readPhone = [&](const TextRow& row)
  {
    const auto& f = row.fields;
    if (f.size() < 3 || f.size() > 4)
      throw InputError(path, row.number,
                       "expected START END PHONEME [STRESS] (times in seconds), found " +
                           std::to_string(f.size()) + " column(s)");
    Phone phone;
    phone.line = row.number;
    phone.start = timeAt(row, 1, "a start time", path);
    phone.end = timeAt(row, 2, "an end time", path);
    if (phone.end < phone.start)
      throw InputError(path, row.number,
                       column(2) + "the phone ends at " + secondsText(phone.end) +
                           ", before it starts (" + secondsText(phone.start) + ")");
    if (!track.phones.empty() && phone.start < track.phones.back().end)
      throw InputError(path, row.number,
                       column(1) + "the phone starts at " + secondsText(phone.start) +
                           ", before the phone of line " +
                           std::to_string(track.phones.back().line) + " ends (" +
                           secondsText(track.phones.back().end) +
                           "): phones must be in time order and must not overlap");
    phone.symbol = symbolAt(row, 3, path);
    // The stress digits of the CMU dictionary and ARPAbet: 0 none, 1 primary, 2 secondary.
    if (f.size() == 4)
    {
      if (f[3] == "0")
        phone.stress = Stress::Unstressed;
      else if (f[3] == "1")
        phone.stress = Stress::Primary;
      else if (f[3] == "2")
        phone.stress = Stress::Secondary;
      else
        throw InputError(path, row.number,
                         column(4) + "expected a stress: 0 (unstressed), 1 (primary) or 2 " +
                             "(secondary), found " + quotedToken(f[3]));
    }
    if (phone.end == phone.start) empty.note(phone);
    addPhone(track, std::move(phone));
  };
  forEachRow(text, path, kListSyntax, readPhone);
  requirePhones(track, kListSyntax);
  empty.report(path, "phone", warnings);
  track.duration = track.phones.back().end;
  return track;
}

const char* expectedOf(TimingFormat format)
{
  switch (format)
  {
  case TimingFormat::MbrolaPho:
    return kPhoSyntax.expected;
  case TimingFormat::RhubarbJson:
    return "a Rhubarb Lip Sync JSON file";
  case TimingFormat::RhubarbTsv:
    return kTsvSyntax.expected;
  case TimingFormat::PhonemeList:
    break;
  }
  return kListSyntax.expected;
}

std::optional<TimingFormat> formatOfExtension(const std::string& path)
{
  const std::string ext = lowercaseExtension(path);
  if (ext == ".pho") return TimingFormat::MbrolaPho;
  if (ext == ".json") return TimingFormat::RhubarbJson;
  if (ext == ".tsv") return TimingFormat::RhubarbTsv;
  if (ext == ".txt" || ext == ".phonemes") return TimingFormat::PhonemeList;
  return std::nullopt;
}

PhonemeTrack read(const std::string& path, TimingFormat format, std::vector<Warning>* warnings)
{
  const std::string text = readWholeFile(path, expectedOf(format));
  switch (format)
  {
  case TimingFormat::MbrolaPho:
    return parsePho(text, path);
  case TimingFormat::RhubarbJson:
    return parseRhubarbJson(text, path, warnings);
  case TimingFormat::RhubarbTsv:
    return parseRhubarbTsv(text, path, warnings);
  case TimingFormat::PhonemeList:
    break;
  }
  return parsePhonemeList(text, path, warnings);
}

} // namespace

TimingFormat timingFormatOf(const std::string& path)
{
  if (const auto format = formatOfExtension(path)) return *format;
  const std::string ext = lowercaseExtension(path);
  throw InputError(
      path, 0,
      (ext.empty() ? std::string("no extension") : "unknown timing-file format '" + ext + "'") +
          " (expected .pho, .json, .tsv, .txt or .phonemes)");
}

bool isTimingFile(const std::string& path)
{
  return formatOfExtension(path).has_value();
}

PhonemeTrack readMbrolaPho(const std::string& path)
{
  return read(path, TimingFormat::MbrolaPho, nullptr);
}

PhonemeTrack readRhubarbJson(const std::string& path)
{
  return read(path, TimingFormat::RhubarbJson, nullptr);
}

PhonemeTrack readRhubarbTsv(const std::string& path)
{
  return read(path, TimingFormat::RhubarbTsv, nullptr);
}

PhonemeTrack readPhonemeList(const std::string& path)
{
  return read(path, TimingFormat::PhonemeList, nullptr);
}

PhonemeTrack readTimingFile(const std::string& path, std::vector<Warning>* warnings)
{
  return read(path, timingFormatOf(path), warnings);
}

namespace
{
std::string phonemeListText(const PhonemeTrack& track)
{
  std::ostringstream s;
  s << "# sfae speak: " << track.source
    << "; START END (s) PHONEME (IPA) STRESS (1 primary, "
       "2 secondary, 0 unstressed; none: a pause)\n";
  s << std::fixed << std::setprecision(3);
  for (const Phone& p : track.phones)
  {
    // Times are written to the millisecond: a phone shorter than that would read back as one
    // of no length.
    if (std::llround(p.end * 1000) <= std::llround(p.start * 1000)) continue;
    s << p.start << ' ' << p.end << ' ' << (p.symbol.empty() ? "_" : p.symbol);
    switch (p.stress)
    {
    case Stress::Primary:
      s << " 1";
      break;
    case Stress::Secondary:
      s << " 2";
      break;
    case Stress::Unstressed:
      s << " 0";
      break;
    case Stress::Unknown:
      break;
    }
    s << '\n';
  }
  return s.str();
}
} // namespace

void writePhonemeList(const std::string& path, const PhonemeTrack& track)
{
  writeTextAtomically(path, phonemeListText(track));
}

} // namespace sfae::speech
