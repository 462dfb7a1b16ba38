#include "sfaeCaptureCsv.h"

#include "sfaeMpeg4Tables.h"
#include "sfaeShapeSet.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace sfae
{
namespace
{
// Live Link Face's nine angle columns after the 52 shapes, and the FAP each drives (0: none;
// MPEG-4 has no eye roll).
struct AngleColumn
{
  const char* name;
  const char* fap;
};
constexpr AngleColumn kLiveLinkAngles[] = {{"HeadYaw", "head_yaw"},
                                           {"HeadPitch", "head_pitch"},
                                           {"HeadRoll", "head_roll"},
                                           {"LeftEyeYaw", "yaw_l_eyeball"},
                                           {"LeftEyePitch", "pitch_l_eyeball"},
                                           {"LeftEyeRoll", nullptr},
                                           {"RightEyeYaw", "yaw_r_eyeball"},
                                           {"RightEyePitch", "pitch_r_eyeball"},
                                           {"RightEyeRoll", nullptr}};
// Live Link Face's usual rates, for a rate read from the timecodes' frame field.
constexpr double kLiveLinkRates[] = {24, 25, 30, 48, 50, 60};
constexpr double kDefaultLiveLinkRate = 60;
// OpenFace's AU intensity scale: 0 (absent) .. 5 (maximum, FACS intensity E).
constexpr double kOpenFaceMaxIntensity = 5;
// The longest stream a capture becomes (4 hours at 25 fps): two rows with far-apart times must
// not ask for billions of frames.
constexpr double kMaxFrames = 360000;

struct Table
{
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines; ///< line of each row
};

std::string trim(const std::string& s)
{
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a])))
    ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1])))
    --b;
  return s.substr(a, b - a);
}

std::vector<std::string> splitFields(const std::string& line)
{
  std::vector<std::string> out;
  std::string cur;
  for (char c : line)
  {
    if (c == ',')
    {
      out.push_back(trim(cur));
      cur.clear();
    }
    else
      cur += c;
  }
  out.push_back(trim(cur));
  return out;
}

Table readTable(const std::string& path)
{
  const std::string text = readWholeFile(path, "a face-capture CSV file (OpenFace or Live Link)");
  Table t;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line))
  {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const size_t nul = line.find('\0'); nul != std::string::npos)
      throw InputError(path, number, "binary data (a NUL byte) where CSV text was expected");
    if (trim(line).empty()) continue;
    if (t.header.empty())
    {
      t.header = splitFields(line);
      continue;
    }
    std::vector<std::string> fields = splitFields(line);
    if (fields.size() != t.header.size())
      throw InputError(path, number,
                       "expected " + std::to_string(t.header.size()) +
                           " comma-separated columns as in the header, found " +
                           std::to_string(fields.size()));
    t.rows.push_back(std::move(fields));
    t.lines.push_back(number);
  }
  if (t.header.empty()) throw InputError(path, 0, "empty file: expected a CSV header line");
  if (t.rows.empty()) throw InputError(path, 1, "the file holds a header but no rows");
  return t;
}

std::optional<size_t> column(const Table& t, const std::string& name)
{
  for (size_t i = 0; i < t.header.size(); ++i)
    if (t.header[i] == name) return i;
  return std::nullopt;
}

double number(const std::string& path, const Table& t, size_t row, size_t col)
{
  const std::string& text = t.rows[row][col];
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(path, t.lines[row],
                     "column " + std::to_string(col + 1) + " (" + t.header[col] +
                         "): expected a finite number, found '" + text + "'");
  return v;
}

int fapNumber(const char* name)
{
  return *fapByName(name);
}

// A row of the capture: its time and the FAP values it gives, with the FAPs the format drives.
struct Sample
{
  double time = 0;
  FapVector faps{};
};

FapSequence resample(const std::string& path, const std::vector<Sample>& samples,
                     const std::vector<int>& driven, double fps)
{
  FapSequence seq;
  seq.fps = fps;
  seq.name = std::filesystem::path(path).stem().string();
  const double t0 = samples.front().time, span = samples.back().time - t0;
  if (!(span * fps < kMaxFrames))
    throw InputError(path, 0,
                     "the rows span " + std::to_string(span) + " s: at " + std::to_string(fps) +
                         " fps that is more than " +
                         std::to_string(static_cast<long long>(kMaxFrames)) +
                         " frames (split the file, or check its times)");
  const long long count = static_cast<long long>(std::floor(span * fps + 1e-9)) + 1;
  size_t i = 0;
  for (long long k = 0; k < count; ++k)
  {
    const double t = t0 + k / fps;
    while (i + 1 < samples.size() && samples[i + 1].time <= t)
      ++i;
    const Sample& a = samples[i];
    const Sample& b = samples[std::min(i + 1, samples.size() - 1)];
    const double u = b.time > a.time ? std::clamp((t - a.time) / (b.time - a.time), 0.0, 1.0) : 0;
    FapFrame f;
    f.frameNumber = static_cast<int>(k);
    for (int n : driven)
      f.set(n, a.faps[n - 1] + u * (b.faps[n - 1] - a.faps[n - 1]));
    seq.frames.push_back(f);
  }
  seq.declaredFrames = count;
  return seq;
}

std::vector<int> drivenBy(const ShapeSet& set, std::vector<int> extra)
{
  for (const Shape& s : set.shapes)
    for (int f = 0; f < kNumFaps; ++f)
      if (s.faps[f] != 0) extra.push_back(f + 1);
  std::sort(extra.begin(), extra.end());
  extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
  return extra;
}

void checkTimeGoesOn(const std::string& path, const Table& t, const std::vector<Sample>& samples,
                     size_t row, size_t col)
{
  if (samples.size() >= 2 && samples.back().time <= samples[samples.size() - 2].time)
    throw InputError(path, t.lines[row],
                     "column " + std::to_string(col + 1) + " (" + t.header[col] +
                         "): the time does not increase (the row before is at the same or a "
                         "later time)");
}

FapSequence readOpenFace(const std::string& path, const Table& t, double fps,
                         std::vector<Warning>* warnings)
{
  const ShapeSet facs = loadShapeSet(ShapeStandard::Facs);
  const size_t timeCol = *column(t, "timestamp");
  const auto success = column(t, "success");
  // AU columns: "AU01_r" -> the FACS shape "AU1".
  std::vector<std::pair<size_t, int>> auColumns; // column, shape index
  for (size_t c = 0; c < t.header.size(); ++c)
  {
    const std::string& h = t.header[c];
    if (h.size() == 6 && h.compare(0, 2, "AU") == 0 && h.compare(4, 2, "_r") == 0 &&
        std::isdigit(static_cast<unsigned char>(h[2])) &&
        std::isdigit(static_cast<unsigned char>(h[3])))
    {
      const auto shape = facs.find("AU" + std::to_string(std::stoi(h.substr(2, 2))));
      if (shape)
        auColumns.emplace_back(c, *shape);
      else if (warnings)
        warnings->push_back({path, 1,
                             "column " + h +
                                 ": no FACS mapping for this action unit "
                                 "(data/facs.json); ignored"});
    }
  }
  const auto rx = column(t, "pose_Rx"), ry = column(t, "pose_Ry"), rz = column(t, "pose_Rz");
  const auto gx = column(t, "gaze_angle_x"), gy = column(t, "gaze_angle_y");
  const int headPitch = fapNumber("head_pitch"), headYaw = fapNumber("head_yaw"),
            headRoll = fapNumber("head_roll");
  const int eyeYaw[2] = {fapNumber("yaw_l_eyeball"), fapNumber("yaw_r_eyeball")};
  const int eyePitch[2] = {fapNumber("pitch_l_eyeball"), fapNumber("pitch_r_eyeball")};
  std::vector<int> extra;
  if (rx && ry && rz) extra.insert(extra.end(), {headPitch, headYaw, headRoll});
  if (gx && gy) extra.insert(extra.end(), {eyeYaw[0], eyeYaw[1], eyePitch[0], eyePitch[1]});
  std::vector<Sample> samples;
  int skipped = 0;
  for (size_t r = 0; r < t.rows.size(); ++r)
  {
    if (success && number(path, t, r, *success) == 0)
    {
      ++skipped; // the tracker lost the face: the frames around it carry on
      continue;
    }
    Sample s;
    s.time = number(path, t, r, timeCol);
    std::vector<double> w(facs.shapes.size(), 0.0);
    for (const auto& [c, shape] : auColumns)
      w[shape] = std::clamp(number(path, t, r, c) / kOpenFaceMaxIntensity, 0.0, 1.0);
    s.faps = facs.faps(w);
    if (rx && ry && rz)
    {
      s.faps[headPitch - 1] = number(path, t, r, *rx) / kAngleUnit;
      s.faps[headYaw - 1] = -number(path, t, r, *ry) / kAngleUnit;
      s.faps[headRoll - 1] = -number(path, t, r, *rz) / kAngleUnit;
    }
    if (gx && gy)
    {
      const double yaw = number(path, t, r, *gx) / kAngleUnit;
      const double pitch = number(path, t, r, *gy) / kAngleUnit;
      for (int n : eyeYaw)
        s.faps[n - 1] = yaw;
      for (int n : eyePitch)
        s.faps[n - 1] = pitch;
    }
    samples.push_back(s);
    checkTimeGoesOn(path, t, samples, r, timeCol);
  }
  if (samples.empty())
    throw InputError(path, t.lines.front(), "no row has success 1: the tracker found no face");
  if (skipped && warnings)
    warnings->push_back(
        {path, 0, std::to_string(skipped) + " row(s) with success 0 (no face tracked) left out"});
  return resample(path, samples, drivenBy(facs, extra), fps);
}

// "HH:MM:SS:FF" or "HH:MM:SS:FF.fff": whole seconds, and the frame with its fraction.
bool parseTimecode(const std::string& text, double& seconds, double& frame)
{
  int h = 0, m = 0, s = 0, ff = 0, used = 0;
  if (std::sscanf(text.c_str(), "%d:%d:%d:%d%n", &h, &m, &s, &ff, &used) != 4) return false;
  double fraction = 0;
  if (text[used] == '.')
  {
    char* end = nullptr;
    fraction = std::strtod(text.c_str() + used, &end);
    if (*end != '\0') return false;
  }
  else if (text[used] != '\0')
    return false;
  if (h < 0 || m < 0 || m > 59 || s < 0 || s > 59 || ff < 0 || fraction < 0 || fraction >= 1)
    return false;
  seconds = h * 3600.0 + m * 60.0 + s;
  frame = ff + fraction;
  return true;
}

FapSequence readLiveLink(const std::string& path, const Table& t, const CaptureReadOptions& o,
                         std::vector<Warning>* warnings)
{
  const ShapeSet arkit = loadShapeSet(ShapeStandard::Arkit);
  std::vector<std::pair<size_t, int>> shapeColumns;
  std::vector<std::pair<size_t, int>> angleColumns; // column, FAP
  for (size_t c = 2; c < t.header.size(); ++c)
  {
    std::string name = t.header[c];
    bool known = false;
    for (const AngleColumn& a : kLiveLinkAngles)
      if (name == a.name)
      {
        known = true;
        if (a.fap) angleColumns.emplace_back(c, fapNumber(a.fap));
      }
    if (known) continue;
    if (!name.empty())
      name[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
    const auto shape = arkit.find(name);
    if (!shape)
      throw InputError(path, 1,
                       "column " + std::to_string(c + 1) + " (" + t.header[c] +
                           "): not an ARKit blendshape or Live Link angle");
    shapeColumns.emplace_back(c, *shape);
  }
  // The rate: given, or the frame field's largest value + 1 where the seconds roll over.
  std::vector<std::pair<double, double>> stamps; // seconds, frame
  for (size_t r = 0; r < t.rows.size(); ++r)
  {
    double s = 0, f = 0;
    if (!parseTimecode(t.rows[r][0], s, f))
      throw InputError(path, t.lines[r],
                       "column 1 (Timecode): expected HH:MM:SS:FF or HH:MM:SS:FF.fff, found '" +
                           t.rows[r][0] + "'");
    stamps.emplace_back(s, f);
  }
  double rate = o.inputFps;
  if (!(rate > 0))
  {
    double maxFrame = -1;
    bool rolled = false;
    for (size_t r = 0; r < stamps.size(); ++r)
    {
      maxFrame = std::max(maxFrame, std::floor(stamps[r].second));
      if (r > 0 && stamps[r].first > stamps[r - 1].first) rolled = true;
    }
    rate = kDefaultLiveLinkRate;
    if (rolled)
      for (double candidate : kLiveLinkRates)
        if (candidate >= maxFrame + 1)
        {
          rate = candidate;
          break;
        }
    if (!rolled && warnings)
      warnings->push_back({path, 0,
                           "the timecodes stay within one second: their frame rate is "
                           "taken as 60 (give --input-fps if it is another)"});
  }
  std::vector<Sample> samples;
  for (size_t r = 0; r < t.rows.size(); ++r)
  {
    if (stamps[r].second >= rate)
      throw InputError(path, t.lines[r],
                       "column 1 (Timecode): frame " + std::to_string(int(stamps[r].second)) +
                           " does not exist at " + std::to_string(int(rate)) +
                           " frames per second");
    Sample s;
    s.time = stamps[r].first + stamps[r].second / rate;
    std::vector<double> w(arkit.shapes.size(), 0.0);
    for (const auto& [c, shape] : shapeColumns)
      w[shape] = std::clamp(number(path, t, r, c), 0.0, 1.0);
    s.faps = arkit.faps(w);
    // Measured angles replace what the eyeLook shapes say of the eyeballs (their lids stay).
    for (const auto& [c, fap] : angleColumns)
      s.faps[fap - 1] = number(path, t, r, c) / kAngleUnit;
    samples.push_back(s);
    checkTimeGoesOn(path, t, samples, r, 0);
  }
  std::vector<int> extra;
  for (const auto& [c, fap] : angleColumns)
    extra.push_back(fap);
  return resample(path, samples, drivenBy(arkit, extra), o.fps);
}

std::string liveLinkName(const std::string& arkitName)
{
  std::string s = arkitName;
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}
} // namespace

std::vector<std::string> liveLinkColumns()
{
  std::vector<std::string> out;
  for (const Shape& s : loadShapeSet(ShapeStandard::Arkit).shapes)
    out.push_back(liveLinkName(s.name));
  for (const AngleColumn& a : kLiveLinkAngles)
    out.emplace_back(a.name);
  return out;
}

bool isCaptureCsv(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return false;
  const std::vector<std::string> h = splitFields(line);
  const bool liveLink = h.size() >= 2 && h[0] == "Timecode" && h[1] == "BlendShapeCount";
  const bool openFace =
      std::find(h.begin(), h.end(), "timestamp") != h.end() &&
      std::any_of(h.begin(), h.end(),
                  [](const std::string& c) { return c.size() == 6 && c.compare(0, 2, "AU") == 0; });
  return liveLink || openFace;
}

FapSequence readCaptureCsv(const std::string& path, const CaptureReadOptions& options,
                           std::vector<Warning>* warnings, CaptureFormat* format)
{
  if (!(options.fps > 0 && options.fps <= 1000))
    throw std::runtime_error("the output rate must be within 0..1000 frames per second");
  const Table t = readTable(path);
  if (t.header.size() >= 2 && t.header[0] == "Timecode" && t.header[1] == "BlendShapeCount")
  {
    if (format) *format = CaptureFormat::LiveLinkFace;
    return readLiveLink(path, t, options, warnings);
  }
  if (column(t, "timestamp"))
  {
    if (format) *format = CaptureFormat::OpenFace;
    return readOpenFace(path, t, options.fps, warnings);
  }
  throw InputError(path, 1,
                   "not a face-capture CSV: expected Live Link Face's header "
                   "(Timecode,BlendShapeCount,...) or OpenFace's (frame, face_id, "
                   "timestamp, ..., AU01_r, ...)");
}

long long writeLiveLinkCsv(const std::string& path, const FapSequence& sequence,
                           const HighLevelLibrary& library)
{
  const ShapeSet arkit = loadShapeSet(ShapeStandard::Arkit);
  std::ostringstream out;
  out.precision(9);
  out << "Timecode,BlendShapeCount";
  for (const std::string& c : liveLinkColumns())
    out << "," << c;
  out << "\n";
  const int count = static_cast<int>(arkit.shapes.size() + std::size(kLiveLinkAngles));
  // Rows at Live Link's own rate, each the frame in effect then (a .fap frame holds until the
  // next): the rate a reader assumes when the timecodes stay within a second.
  const int rate = static_cast<int>(kDefaultLiveLinkRate);
  const long long rows =
      sequence.empty()
          ? 0
          : std::max(1LL, static_cast<long long>(std::ceil(sequence.duration() * rate - 1e-9)));
  std::vector<int> angleFaps; // per angle column its FAP, 0 for none
  for (const AngleColumn& a : kLiveLinkAngles)
    angleFaps.push_back(a.fap ? fapNumber(a.fap) : 0);
  size_t fitted = sequence.size(); // the frame whose fit `w` and `v` hold
  FapVector v{};
  std::vector<double> w;
  for (long long k = 0; k < rows; ++k)
  {
    const size_t i = sequence.frameAtTime(static_cast<double>(k) / rate);
    if (i != fitted)
    {
      v = effectiveFaps(sequence.frames[i], library);
      w = fitShapeWeights(arkit, v);
      fitted = i;
    }
    const long long seconds = k / rate;
    char timecode[64];
    std::snprintf(timecode, sizeof timecode, "%02lld:%02lld:%02lld:%02lld.000", seconds / 3600,
                  seconds / 60 % 60, seconds % 60, k % rate);
    out << timecode << "," << count;
    for (double x : w)
      out << "," << x;
    for (int n : angleFaps)
      out << "," << (n ? v[n - 1] * kAngleUnit : 0.0);
    out << "\n";
  }
  writeTextAtomically(path, out.str());
  return rows;
}

} // namespace sfae
