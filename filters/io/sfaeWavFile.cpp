#include "sfaeWavFile.h"

#include "sfaeDiagnostics.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

namespace sfae
{
namespace
{

constexpr std::uint16_t kFormatPcm = 0x0001;
constexpr std::uint16_t kFormatFloat = 0x0003;
constexpr std::uint16_t kFormatExtensible = 0xFFFE;
// What the rest of SFAE plays and encodes: SDL and AAC both take up to 8 channels.
constexpr int kMaxChannels = 8;
constexpr std::uint32_t kMaxSampleRate = 768000;
// The bytes 2..15 of every KSDATAFORMAT_SUBTYPE GUID (PCM, IEEE_FLOAT, ...); bytes 0..1 hold
// the format tag.
constexpr unsigned char kSubtypeGuidTail[14] = {0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80,
                                                0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71};

std::uint16_t le16(const unsigned char* p)
{
  return std::uint16_t(p[0] | (p[1] << 8));
}

std::uint32_t le32(const unsigned char* p)
{
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}

void putLe16(std::vector<unsigned char>& out, std::uint16_t v)
{
  out.push_back(static_cast<unsigned char>(v & 0xFF));
  out.push_back(static_cast<unsigned char>(v >> 8));
}

void putLe32(std::vector<unsigned char>& out, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i)
    out.push_back(static_cast<unsigned char>((v >> (8 * i)) & 0xFF));
}

/// A chunk id as a message shows it: 'fmt ', 'LIST'.
std::string quotedId(const unsigned char* id)
{
  return "'" + std::string(reinterpret_cast<const char*>(id), 4) + "'";
}

std::string formatTagName(std::uint16_t tag)
{
  switch (tag)
  {
  case 0x0002:
    return " (Microsoft ADPCM)";
  case 0x0006:
    return " (A-law)";
  case 0x0007:
    return " (mu-law)";
  case 0x0011:
    return " (IMA ADPCM)";
  case 0x0055:
    return " (MP3)";
  default:
    return "";
  }
}

std::string hexTag(std::uint16_t tag)
{
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", tag);
  return text;
}

struct FileCloser
{
  void operator()(std::FILE* f) const { std::fclose(f); }
};

/// The file with checked reads: every short read is the file's error, named by its offset.
class ByteSource
{
public:
  ByteSource(const std::string& path, std::FILE* file, std::uint64_t size)
      : Path(path), File(file), Size(size)
  {
  }
  std::uint64_t size() const { return Size; }
  void seek(std::uint64_t offset)
  {
    if (offset > Size || std::fseek(File, long(offset), SEEK_SET) != 0)
      throw InputError(Path, 0, "cannot seek to byte " + std::to_string(offset));
  }
  void read(void* into, std::size_t bytes)
  {
    if (bytes == 0) return;
    if (std::fread(into, 1, bytes, File) != bytes)
    {
      if (std::ferror(File))
        throw InputError(Path, 0, std::string("read error: ") + std::strerror(errno));
      throw InputError(Path, 0, "the file ends early (truncated?)");
    }
  }

private:
  const std::string& Path;
  std::FILE* File;
  std::uint64_t Size;
};

struct Format
{
  std::uint16_t tag = 0; ///< kFormatPcm or kFormatFloat once resolved
  int channels = 0;
  std::uint32_t sampleRate = 0;
  int bitsPerSample = 0; ///< the container size: 8, 16, 24, 32
  int blockAlign = 0;
};

Format parseFormat(const std::string& path, const std::vector<unsigned char>& fmt)
{
  if (fmt.size() < 16)
    throw InputError(path, 0,
                     "the 'fmt ' chunk holds " + std::to_string(fmt.size()) +
                         " bytes, expected at least 16");
  Format f;
  f.tag = le16(&fmt[0]);
  f.channels = le16(&fmt[2]);
  f.sampleRate = le32(&fmt[4]);
  f.blockAlign = le16(&fmt[12]);
  f.bitsPerSample = le16(&fmt[14]);
  if (f.tag == kFormatExtensible)
  {
    // cbSize (2), valid bits (2), channel mask (4), sub-format GUID (16).
    if (fmt.size() < 40)
      throw InputError(path, 0,
                       "a WAVE_FORMAT_EXTENSIBLE 'fmt ' chunk of " + std::to_string(fmt.size()) +
                           " bytes, expected 40 (with the sub-format)");
    const int validBits = le16(&fmt[18]);
    if (std::memcmp(&fmt[26], kSubtypeGuidTail, sizeof kSubtypeGuidTail) != 0)
      throw InputError(path, 0,
                       "WAVE_FORMAT_EXTENSIBLE with an unknown sub-format GUID: expected PCM or "
                       "IEEE float");
    f.tag = le16(&fmt[24]);
    if (validBits > f.bitsPerSample)
      throw InputError(path, 0,
                       "WAVE_FORMAT_EXTENSIBLE declares " + std::to_string(validBits) +
                           " valid bits in a " + std::to_string(f.bitsPerSample) +
                           "-bit sample: expected at most the sample size");
  }
  if (f.tag != kFormatPcm && f.tag != kFormatFloat)
    throw InputError(path, 0,
                     "unsupported encoding: format tag " + hexTag(f.tag) + formatTagName(f.tag) +
                         ", expected PCM (1), IEEE float (3) or WAVE_FORMAT_EXTENSIBLE with "
                         "either");
  const bool intSize = f.bitsPerSample == 8 || f.bitsPerSample == 16 || f.bitsPerSample == 24 ||
                       f.bitsPerSample == 32;
  if ((f.tag == kFormatPcm && !intSize) || (f.tag == kFormatFloat && f.bitsPerSample != 32))
    throw InputError(path, 0,
                     "unsupported sample size: " + std::to_string(f.bitsPerSample) + "-bit " +
                         (f.tag == kFormatPcm ? "integer" : "float") +
                         " samples, expected 8, 16, 24 or 32-bit integer or 32-bit float");
  if (f.channels < 1 || f.channels > kMaxChannels)
    throw InputError(path, 0,
                     std::to_string(f.channels) + " channels: expected 1 to " +
                         std::to_string(kMaxChannels));
  if (f.sampleRate < 1 || f.sampleRate > kMaxSampleRate)
    throw InputError(path, 0,
                     "sample rate " + std::to_string(f.sampleRate) + " Hz: expected 1 to " +
                         std::to_string(kMaxSampleRate) + " Hz");
  const int frameBytes = f.channels * (f.bitsPerSample / 8);
  if (f.blockAlign != frameBytes)
    throw InputError(path, 0,
                     "block align " + std::to_string(f.blockAlign) + " does not match " +
                         std::to_string(f.channels) + " channel(s) of " +
                         std::to_string(f.bitsPerSample) + "-bit samples (expected " +
                         std::to_string(frameBytes) + ")");
  return f;
}

std::int16_t toInt16(const unsigned char* p, const Format& f)
{
  switch (f.bitsPerSample)
  {
  case 8:
    return std::int16_t((int(p[0]) - 128) * 256); // 8-bit WAV is unsigned
  case 16:
    return std::int16_t(le16(p));
  case 24:
    return std::int16_t(le16(p + 1)); // the top 16 of 24 bits
  default:
    break;
  }
  const std::uint32_t bits = le32(p);
  if (f.tag == kFormatPcm) return std::int16_t(bits >> 16);
  float x = 0;
  std::memcpy(&x, &bits, sizeof x);
  if (!(x == x)) return 0; // NaN: silence rather than a click
  // Full scale is 1.0 = 2^15, as for the integer encodings; +1.0 itself clips to 32767.
  return std::int16_t(std::clamp(std::lround(double(x) * 32768.0), -32768L, 32767L));
}

} // namespace

WavAudio readWav(const std::string& path)
{
  checkReadableFile(path, "a WAV file");
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file)
    throw InputError(path, 0, std::string("cannot be opened for reading: ") + std::strerror(errno));
  if (std::fseek(file.get(), 0, SEEK_END) != 0)
    throw InputError(path, 0, "cannot be read as a file (not seekable)");
  const long end = std::ftell(file.get());
  if (end < 0) throw InputError(path, 0, "cannot be read as a file (not seekable)");
  ByteSource in(path, file.get(), std::uint64_t(end));
  in.seek(0);
  if (in.size() == 0) throw InputError(path, 0, "empty file: expected a WAV file (RIFF/WAVE)");
  if (in.size() < 12)
    throw InputError(path, 0,
                     "not a WAV file: " + std::to_string(in.size()) +
                         " bytes, too short for a RIFF/WAVE header");
  unsigned char header[12];
  in.read(header, sizeof header);
  if (std::memcmp(header, "RF64", 4) == 0 || std::memcmp(header, "BW64", 4) == 0)
    throw InputError(path, 0,
                     "an RF64 file (WAV over 4 GB), which SFAE does not read: expected RIFF/WAVE");
  if (std::memcmp(header, "RIFF", 4) != 0 || std::memcmp(header + 8, "WAVE", 4) != 0)
    throw InputError(path, 0, "not a WAV file: expected 'RIFF' and 'WAVE' at its start");
  // Writers that stream (to a pipe) leave the RIFF size at 0 or 0xFFFFFFFF; a size that ends
  // before the file does (tags appended after the RIFF) bounds the chunks read.
  const std::uint32_t riffSize = le32(header + 4);
  const std::uint64_t limit =
      riffSize < 4 ? in.size() : std::min<std::uint64_t>(in.size(), 8 + std::uint64_t(riffSize));

  std::vector<unsigned char> fmt;
  bool haveFmt = false, haveData = false;
  std::uint64_t dataOffset = 0, dataSize = 0;
  std::uint64_t at = 12;
  while (at + 8 <= limit && !(haveFmt && haveData))
  {
    unsigned char chunk[8];
    in.seek(at);
    in.read(chunk, sizeof chunk);
    const std::uint64_t size = le32(chunk + 4);
    const std::uint64_t body = at + 8;
    const bool isFmt = std::memcmp(chunk, "fmt ", 4) == 0;
    const bool isData = std::memcmp(chunk, "data", 4) == 0;
    if ((isFmt || isData) && body + size > in.size())
      throw InputError(path, 0,
                       "the " + quotedId(chunk) + " chunk at byte " + std::to_string(at) +
                           " claims " + std::to_string(size) + " bytes, but the file holds " +
                           std::to_string(in.size() - body) + " after its header (truncated?)");
    if (isFmt && !haveFmt)
    {
      // Only the first 40 bytes mean anything (EXTENSIBLE's size); the rest is skipped.
      fmt.resize(std::size_t(std::min<std::uint64_t>(size, 40)));
      in.read(fmt.data(), fmt.size());
      haveFmt = true;
    }
    else if (isData && !haveData)
    {
      dataOffset = body;
      dataSize = size;
      haveData = true;
    }
    // Chunks are padded to an even size; the pad byte is not counted in the size.
    at = body + size + (size & 1);
  }
  if (!haveFmt)
    throw InputError(path, 0, "no 'fmt ' chunk: expected one before the end of the file");
  const Format f = parseFormat(path, fmt);
  if (!haveData) throw InputError(path, 0, "no 'data' chunk: the file holds no samples");

  WavAudio audio;
  audio.sampleRate = int(f.sampleRate);
  audio.channels = f.channels;
  // A partial frame at the end of the data is dropped.
  const std::uint64_t frames = dataSize / std::uint64_t(f.blockAlign);
  audio.samples.resize(std::size_t(frames) * std::size_t(f.channels));
  in.seek(dataOffset);
  const int sampleBytes = f.bitsPerSample / 8;
  std::vector<unsigned char> block;
  constexpr std::uint64_t kFramesPerRead = 16384;
  std::size_t out = 0;
  for (std::uint64_t done = 0; done < frames;)
  {
    const std::uint64_t n = std::min(kFramesPerRead, frames - done);
    block.resize(std::size_t(n) * std::size_t(f.blockAlign));
    in.read(block.data(), block.size());
    for (std::size_t i = 0; i < block.size(); i += std::size_t(sampleBytes))
      audio.samples[out++] = toInt16(&block[i], f);
    done += n;
  }
  return audio;
}

void writeWav(const std::string& path, const WavAudio& audio)
{
  if (audio.sampleRate <= 0 || std::uint32_t(audio.sampleRate) > kMaxSampleRate ||
      audio.channels <= 0 || audio.channels > kMaxChannels)
    throw std::runtime_error(path + ": cannot write a WAV file of " +
                             std::to_string(audio.channels) + " channel(s) at " +
                             std::to_string(audio.sampleRate) + " Hz");
  if (audio.samples.size() % std::size_t(audio.channels) != 0)
    throw std::runtime_error(path + ": " + std::to_string(audio.samples.size()) +
                             " samples do not make whole frames of " +
                             std::to_string(audio.channels) + " channels");
  const std::uint64_t dataBytes = std::uint64_t(audio.samples.size()) * 2;
  const std::uint64_t byteRate = std::uint64_t(audio.sampleRate) * audio.channels * 2;
  if (dataBytes + 36 > std::numeric_limits<std::uint32_t>::max() ||
      byteRate > std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error(path + ": too much audio for a WAV file (4 GB at most)");
  std::vector<unsigned char> bytes;
  bytes.reserve(std::size_t(44 + dataBytes));
  bytes.insert(bytes.end(), {'R', 'I', 'F', 'F'});
  putLe32(bytes, std::uint32_t(36 + dataBytes));
  bytes.insert(bytes.end(), {'W', 'A', 'V', 'E', 'f', 'm', 't', ' '});
  putLe32(bytes, 16);
  putLe16(bytes, kFormatPcm);
  putLe16(bytes, std::uint16_t(audio.channels));
  putLe32(bytes, std::uint32_t(audio.sampleRate));
  putLe32(bytes, std::uint32_t(byteRate));
  putLe16(bytes, std::uint16_t(audio.channels * 2));
  putLe16(bytes, 16);
  bytes.insert(bytes.end(), {'d', 'a', 't', 'a'});
  putLe32(bytes, std::uint32_t(dataBytes));
  for (const std::int16_t s : audio.samples)
    putLe16(bytes, std::uint16_t(s));
  writeFileAtomically(path, [&](const std::string& tmp) { writeBytes(tmp, bytes, path); });
}

WavAudio audioSegment(const WavAudio& audio, double start, double seconds)
{
  WavAudio out;
  out.sampleRate = audio.sampleRate;
  out.channels = audio.channels;
  if (audio.sampleRate <= 0 || audio.channels <= 0 || !(seconds > 0)) return out;
  const long long first = std::llround(start * audio.sampleRate);
  const long long count = std::llround(seconds * audio.sampleRate);
  const long long have = static_cast<long long>(audio.frameCount());
  const auto ch = std::size_t(audio.channels);
  out.samples.assign(std::size_t(count) * ch, 0);
  for (long long i = std::max(0LL, -first); i < count && first + i < have; ++i)
    std::copy_n(&audio.samples[std::size_t(first + i) * ch], ch, &out.samples[std::size_t(i) * ch]);
  return out;
}

} // namespace sfae
