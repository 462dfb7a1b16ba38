// WAV in and out (sfaeWavFile.h): what writeWav writes reads back equal; every encoding the
// reader takes (8, 16, 24, 32-bit integer, 32-bit float, WAVE_FORMAT_EXTENSIBLE) gives the 16-bit
// samples it stands for; unknown chunks and odd-sized padding are stepped over; malformed files
// are refused with a message naming the file and what was expected.
#include "sfaeDiagnostics.h"
#include "sfaeWavFile.h"

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;

void put16(Bytes& b, unsigned v)
{
  b.push_back(static_cast<unsigned char>(v & 0xFF));
  b.push_back(static_cast<unsigned char>((v >> 8) & 0xFF));
}

void put32(Bytes& b, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i)
    b.push_back(static_cast<unsigned char>((v >> (8 * i)) & 0xFF));
}

/// A chunk; `claimed` (when not -1) is the size its header says instead of the real one.
Bytes chunk(const char* id, const Bytes& body, std::int64_t claimed = -1)
{
  Bytes b(id, id + 4);
  put32(b, claimed < 0 ? std::uint32_t(body.size()) : std::uint32_t(claimed));
  b.insert(b.end(), body.begin(), body.end());
  if (body.size() % 2) b.push_back(0); // the pad byte after an odd-sized chunk
  return b;
}

/// The 16 bytes of a plain 'fmt ' chunk body.
Bytes fmtBody(unsigned tag, unsigned channels, std::uint32_t rate, unsigned bits)
{
  Bytes b;
  put16(b, tag);
  put16(b, channels);
  put32(b, rate);
  put32(b, rate * channels * bits / 8);
  put16(b, channels * bits / 8);
  put16(b, bits);
  return b;
}

/// A WAVE_FORMAT_EXTENSIBLE 'fmt ' body whose sub-format is `subTag` (1 PCM, 3 float).
Bytes extensibleBody(unsigned subTag, unsigned channels, std::uint32_t rate, unsigned bits,
                     unsigned validBits)
{
  Bytes b = fmtBody(0xFFFE, channels, rate, bits);
  put16(b, 22);        // cbSize
  put16(b, validBits); // wValidBitsPerSample
  put32(b, channels == 2 ? 3 : 4);
  put16(b, subTag);
  const unsigned char tail[14] = {0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80,
                                  0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71};
  b.insert(b.end(), tail, tail + 14);
  return b;
}

Bytes riff(const std::vector<Bytes>& chunks, std::int64_t claimedSize = -1)
{
  Bytes body = {'W', 'A', 'V', 'E'};
  for (const Bytes& c : chunks)
    body.insert(body.end(), c.begin(), c.end());
  Bytes b = {'R', 'I', 'F', 'F'};
  put32(b, claimedSize < 0 ? std::uint32_t(body.size()) : std::uint32_t(claimedSize));
  b.insert(b.end(), body.begin(), body.end());
  return b;
}

fs::path writeFile(const std::string& name, const Bytes& bytes)
{
  static const fs::path dir = sfae::test::scratchDir("wav");
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return p;
}

std::string readError(const fs::path& p)
{
  try
  {
    sfae::readWav(p.string());
  }
  catch (const sfae::InputError& e)
  {
    EXPECT_EQ(e.file(), p.string());
    return e.what();
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << p << " was accepted";
  return "";
}

} // namespace

TEST(WavFile, WhatIsWrittenReadsBackEqual)
{
  for (const int channels : {1, 2, 6})
  {
    SCOPED_TRACE(channels);
    sfae::WavAudio a;
    a.sampleRate = channels == 1 ? 22050 : 48000;
    a.channels = channels;
    for (int i = 0; i < 1001 * channels; ++i)
      a.samples.push_back(std::int16_t(std::lround(32767 * std::sin(i * 0.01))));
    a.samples.push_back(-32768);
    a.samples.resize(a.samples.size() / channels * channels);
    const fs::path p = sfae::test::scratchDir("wav_round") / "round.wav";
    sfae::writeWav(p.string(), a);
    EXPECT_EQ(fs::file_size(p), 44 + 2 * a.samples.size()); // the canonical 44-byte header
    const sfae::WavAudio b = sfae::readWav(p.string());
    EXPECT_EQ(b.sampleRate, a.sampleRate);
    EXPECT_EQ(b.channels, a.channels);
    EXPECT_EQ(b.samples, a.samples);
    EXPECT_EQ(b.frameCount(), a.frameCount());
    for (const auto& e : fs::directory_iterator(p.parent_path()))
      EXPECT_EQ(e.path().filename(), "round.wav") << "a temporary was left: " << e.path();
  }
  sfae::WavAudio empty;
  const fs::path p = sfae::test::scratchDir("wav_round") / "empty.wav";
  sfae::writeWav(p.string(), empty);
  EXPECT_TRUE(sfae::readWav(p.string()).samples.empty());
}

TEST(WavFile, EveryEncodingGivesTheSixteenBitSamplesItStandsFor)
{
  // Full scale down, quarter scale up, zero, for each encoding (mono).
  const std::vector<std::int16_t> expected = {-32768, 8192, 0};
  struct Case
  {
    const char* name;
    Bytes fmt;
    Bytes data;
  };
  Bytes u8 = {0, 160, 128};
  Bytes s16, s24, s32, f32;
  for (const int v : {-32768, 8192, 0})
  {
    put16(s16, unsigned(v) & 0xFFFF);
    const std::uint32_t v24 = std::uint32_t(v * 256) & 0xFFFFFF;
    s24.insert(s24.end(), {static_cast<unsigned char>(v24 & 0xFF),
                           static_cast<unsigned char>((v24 >> 8) & 0xFF),
                           static_cast<unsigned char>(v24 >> 16)});
    put32(s32, std::uint32_t(std::int64_t(v) * 65536));
  }
  for (const float x : {-1.5f, 0.25f, 0.0f}) // beyond full scale clips
  {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &x, 4);
    put32(f32, bits);
  }
  const std::vector<Case> cases = {
      {"8-bit", fmtBody(1, 1, 8000, 8), u8},
      {"16-bit", fmtBody(1, 1, 8000, 16), s16},
      {"24-bit", fmtBody(1, 1, 8000, 24), s24},
      {"32-bit", fmtBody(1, 1, 8000, 32), s32},
      {"float", fmtBody(3, 1, 8000, 32), f32},
      {"extensible 24-bit", extensibleBody(1, 1, 8000, 24, 24), s24},
      {"extensible 20 of 24 bits", extensibleBody(1, 1, 8000, 24, 20), s24},
      {"extensible float", extensibleBody(3, 1, 8000, 32, 32), f32},
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.name);
    const fs::path p = writeFile("enc.wav", riff({chunk("fmt ", c.fmt), chunk("data", c.data)}));
    const sfae::WavAudio a = sfae::readWav(p.string());
    EXPECT_EQ(a.sampleRate, 8000);
    EXPECT_EQ(a.channels, 1);
    std::vector<std::int16_t> want = expected;
    if (std::string(c.name) == "8-bit") want[1] = (160 - 128) * 256;
    EXPECT_EQ(a.samples, want);
  }
  // Stereo 24-bit keeps the interleaving.
  Bytes stereo;
  for (const int v : {100, -100, 200, -200})
  {
    const std::uint32_t v24 = std::uint32_t(v * 256) & 0xFFFFFF;
    stereo.insert(stereo.end(), {static_cast<unsigned char>(v24 & 0xFF),
                                 static_cast<unsigned char>((v24 >> 8) & 0xFF),
                                 static_cast<unsigned char>(v24 >> 16)});
  }
  const fs::path p = writeFile(
      "stereo.wav", riff({chunk("fmt ", fmtBody(1, 2, 44100, 24)), chunk("data", stereo)}));
  const sfae::WavAudio a = sfae::readWav(p.string());
  EXPECT_EQ(a.channels, 2);
  EXPECT_EQ(a.frameCount(), 2u);
  EXPECT_EQ(a.samples, (std::vector<std::int16_t>{100, -100, 200, -200}));
  EXPECT_DOUBLE_EQ(a.duration(), 2.0 / 44100);
}

TEST(WavFile, UnknownChunksAndOddPaddingAreSteppedOver)
{
  Bytes s16;
  for (const int v : {1, -2, 3})
    put16(s16, unsigned(v) & 0xFFFF);
  const Bytes odd = {'a', 'b', 'c'}; // three bytes, padded to four
  const Bytes fmt = fmtBody(1, 1, 16000, 16);
  const std::vector<std::vector<Bytes>> layouts = {
      {chunk("LIST", odd), chunk("fmt ", fmt), chunk("junk", odd), chunk("data", s16)},
      {chunk("data", s16), chunk("fmt ", fmt)}, // fmt after data is legal
      {chunk("fmt ", fmt), chunk("fact", {1, 0, 0, 0}), chunk("data", s16), chunk("id3 ", odd)},
  };
  for (std::size_t i = 0; i < layouts.size(); ++i)
  {
    SCOPED_TRACE(i);
    const sfae::WavAudio a = sfae::readWav(writeFile("chunks.wav", riff(layouts[i])).string());
    EXPECT_EQ(a.sampleRate, 16000);
    EXPECT_EQ(a.samples, (std::vector<std::int16_t>{1, -2, 3}));
  }
  // An odd-sized data chunk of 8-bit samples, then a chunk after its pad byte.
  const sfae::WavAudio a =
      sfae::readWav(writeFile("odd.wav", riff({chunk("fmt ", fmtBody(1, 1, 8000, 8)),
                                               chunk("data", {128, 255, 0}), chunk("LIST", odd)}))
                        .string());
  EXPECT_EQ(a.samples, (std::vector<std::int16_t>{0, 127 * 256, -128 * 256}));
  // A stream writer's RIFF size (0xFFFFFFFF, or 0) is taken as "to the end of the file".
  for (const std::int64_t claimed : {std::int64_t(0xFFFFFFFF), std::int64_t(0)})
  {
    const Bytes streamed = riff({chunk("fmt ", fmt), chunk("data", s16)}, claimed);
    EXPECT_EQ(sfae::readWav(writeFile("streamed.wav", streamed).string()).samples.size(), 3u);
  }
  // A partial frame at the end of the data is dropped.
  const Bytes partial = {1, 0, 2, 0, 3};
  EXPECT_EQ(sfae::readWav(writeFile("partial.wav", riff({chunk("fmt ", fmtBody(1, 2, 8000, 16)),
                                                         chunk("data", partial)}))
                              .string())
                .samples,
            (std::vector<std::int16_t>{1, 2}));
}

TEST(WavFile, MalformedFilesAreRefusedWithWhatWasExpected)
{
  const Bytes fmt = fmtBody(1, 1, 8000, 16);
  const Bytes data = chunk("data", {0, 0, 1, 0});
  Bytes badGuid = extensibleBody(1, 1, 8000, 16, 16);
  badGuid.back() = 0x72;
  Bytes shortExtensible = extensibleBody(1, 1, 8000, 16, 16);
  shortExtensible.resize(24);
  Bytes wrongAlign = fmt;
  wrongAlign[12] = 4;
  struct Case
  {
    const char* name;
    Bytes bytes;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"empty", {}, "empty file: expected a WAV file (RIFF/WAVE)"},
      {"short", {'R', 'I', 'F', 'F', 0}, "not a WAV file: 5 bytes, too short for a RIFF/WAVE"},
      {"text", Bytes(40, 'x'), "not a WAV file: expected 'RIFF' and 'WAVE' at its start"},
      {"avi",
       []
       {
         Bytes b = riff({chunk("fmt ", fmtBody(1, 1, 8000, 16))});
         std::memcpy(&b[8], "AVI ", 4);
         return b;
       }(),
       "not a WAV file: expected 'RIFF' and 'WAVE' at its start"},
      {"rf64",
       []
       {
         Bytes b = riff({});
         std::memcpy(&b[0], "RF64", 4);
         return b;
       }(),
       "an RF64 file (WAV over 4 GB), which SFAE does not read"},
      {"no fmt", riff({data}), "no 'fmt ' chunk: expected one before the end of the file"},
      {"no data", riff({chunk("fmt ", fmt)}), "no 'data' chunk: the file holds no samples"},
      {"short fmt", riff({chunk("fmt ", Bytes(fmt.begin(), fmt.begin() + 14)), data}),
       "the 'fmt ' chunk holds 14 bytes, expected at least 16"},
      {"adpcm", riff({chunk("fmt ", fmtBody(2, 1, 8000, 4)), data}),
       "unsupported encoding: format tag 0x0002 (Microsoft ADPCM), expected PCM (1), IEEE float "
       "(3) or WAVE_FORMAT_EXTENSIBLE with either"},
      {"a-law", riff({chunk("fmt ", fmtBody(6, 1, 8000, 8)), data}),
       "unsupported encoding: format tag 0x0006 (A-law)"},
      {"12-bit", riff({chunk("fmt ", fmtBody(1, 1, 8000, 12)), data}),
       "unsupported sample size: 12-bit integer samples, expected 8, 16, 24 or 32-bit integer or "
       "32-bit float"},
      {"double", riff({chunk("fmt ", fmtBody(3, 1, 8000, 64)), data}),
       "unsupported sample size: 64-bit float samples"},
      {"no channels", riff({chunk("fmt ", fmtBody(1, 0, 8000, 16)), data}),
       "0 channels: expected 1 to 8"},
      {"many channels", riff({chunk("fmt ", fmtBody(1, 9, 8000, 16)), data}),
       "9 channels: expected 1 to 8"},
      {"no rate", riff({chunk("fmt ", fmtBody(1, 1, 0, 16)), data}),
       "sample rate 0 Hz: expected 1 to 768000 Hz"},
      {"block align", riff({chunk("fmt ", wrongAlign), data}),
       "block align 4 does not match 1 channel(s) of 16-bit samples (expected 2)"},
      {"data past the end", riff({chunk("fmt ", fmt), chunk("data", {0, 0}, 1000000)}),
       "the 'data' chunk at byte 36 claims 1000000 bytes, but the file holds 2 after its header "
       "(truncated?)"},
      {"data of 4 GB", riff({chunk("fmt ", fmt), chunk("data", {0, 0}, 0xFFFFFFF0)}),
       "claims 4294967280 bytes, but the file holds 2 after its header"},
      {"fmt past the end", riff({chunk("fmt ", fmt, 4000)}),
       "the 'fmt ' chunk at byte 12 claims 4000 bytes"},
      {"guid", riff({chunk("fmt ", badGuid), data}),
       "WAVE_FORMAT_EXTENSIBLE with an unknown sub-format GUID: expected PCM or IEEE float"},
      {"short extensible", riff({chunk("fmt ", shortExtensible), data}),
       "a WAVE_FORMAT_EXTENSIBLE 'fmt ' chunk of 24 bytes, expected 40 (with the sub-format)"},
      {"valid bits", riff({chunk("fmt ", extensibleBody(1, 1, 8000, 16, 24)), data}),
       "declares 24 valid bits in a 16-bit sample"},
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.name);
    const fs::path p = writeFile("bad.wav", c.bytes);
    const std::string what = readError(p);
    EXPECT_EQ(what.rfind(p.string() + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << what;
  }
  const fs::path dir = sfae::test::scratchDir("wav_missing");
  EXPECT_NE(readError(dir / "none.wav").find("no such file (expected a WAV file)"),
            std::string::npos);
  EXPECT_NE(readError(dir).find("is a directory, expected a WAV file"), std::string::npos);
}

TEST(WavFile, AFailedWriteLeavesNoFile)
{
  const fs::path dir = sfae::test::scratchDir("wav_write");
  sfae::WavAudio a;
  a.channels = 2;
  a.samples = {1, 2, 3}; // not whole frames
  EXPECT_THROW(sfae::writeWav((dir / "half.wav").string(), a), std::runtime_error);
  a.channels = 0;
  EXPECT_THROW(sfae::writeWav((dir / "none.wav").string(), a), std::runtime_error);
  a.channels = 1;
  EXPECT_THROW(sfae::writeWav((dir / "nowhere" / "x.wav").string(), a), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WavFile, ASegmentIsCutOrPaddedWithSilenceToItsLength)
{
  sfae::WavAudio a;
  a.sampleRate = 10;
  a.channels = 2;
  for (int i = 1; i <= 10; ++i) // one second: frames (i, -i)
    a.samples.insert(a.samples.end(), {std::int16_t(i), std::int16_t(-i)});
  const sfae::WavAudio inside = sfae::audioSegment(a, 0.2, 0.3);
  EXPECT_EQ(inside.sampleRate, 10);
  EXPECT_EQ(inside.channels, 2);
  EXPECT_EQ(inside.samples, (std::vector<std::int16_t>{3, -3, 4, -4, 5, -5}));
  // Past the end: the last frames, then silence to the length asked for.
  EXPECT_EQ(sfae::audioSegment(a, 0.8, 0.4).samples,
            (std::vector<std::int16_t>{9, -9, 10, -10, 0, 0, 0, 0}));
  // Before the start: silence first.
  EXPECT_EQ(sfae::audioSegment(a, -0.1, 0.2).samples, (std::vector<std::int16_t>{0, 0, 1, -1}));
  EXPECT_EQ(sfae::audioSegment(a, 5, 0.1).samples, (std::vector<std::int16_t>{0, 0}));
  EXPECT_TRUE(sfae::audioSegment(a, 0, 0).samples.empty());
}
