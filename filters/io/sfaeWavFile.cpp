#include "sfaeWavFile.h"

#include "sfaeDiagnostics.h"

#include <stdexcept>

namespace sfae
{
namespace
{
void put16(std::vector<unsigned char>& b, unsigned v)
{
  b.push_back(static_cast<unsigned char>(v & 0xff));
  b.push_back(static_cast<unsigned char>((v >> 8) & 0xff));
}
void put32(std::vector<unsigned char>& b, unsigned long v)
{
  put16(b, unsigned(v & 0xffff));
  put16(b, unsigned((v >> 16) & 0xffff));
}
} // namespace

WavAudio readWav(const std::string& path)
{
  throw InputError(path, 0, "reading WAV is not available in this build");
}

void writeWav(const std::string& path, const WavAudio& audio)
{
  if (audio.channels < 1 || audio.sampleRate < 1)
    throw std::runtime_error(path + ": cannot write audio without channels or rate");
  const unsigned long dataBytes = audio.samples.size() * 2;
  std::vector<unsigned char> b;
  b.reserve(44 + dataBytes);
  for (char c : std::string("RIFF"))
    b.push_back(c);
  put32(b, 36 + dataBytes);
  for (char c : std::string("WAVEfmt "))
    b.push_back(c);
  put32(b, 16);
  put16(b, 1);
  put16(b, unsigned(audio.channels));
  put32(b, static_cast<unsigned long>(audio.sampleRate));
  put32(b, static_cast<unsigned long>(audio.sampleRate) * audio.channels * 2);
  put16(b, unsigned(audio.channels * 2));
  put16(b, 16);
  for (char c : std::string("data"))
    b.push_back(c);
  put32(b, dataBytes);
  for (std::int16_t s : audio.samples)
    put16(b, static_cast<unsigned>(static_cast<std::uint16_t>(s)));
  writeFileAtomically(path, [&](const std::string& tmp) { writeBytes(tmp, b, path); });
}
} // namespace sfae
