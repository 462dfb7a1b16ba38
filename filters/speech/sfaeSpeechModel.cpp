#include "sfaeSpeechModel.h"

#include "sfaeDataPath.h"
#include "sfaeJsonDocument.h"
#include "sfaeMpeg4Tables.h"

namespace sfae::speech
{
namespace
{
constexpr double kMs = 0.001;

Dominance readDominance(const JsonValue& v, Dominance d)
{
  v.allowOnly({"alpha", "before", "after", "power", "hold"});
  if (const auto a = v.optional("alpha")) d.alpha = a->number(0, 1000);
  if (const auto b = v.optional("before")) d.before = b->number(1, 5000) * kMs;
  if (const auto a = v.optional("after")) d.after = a->number(1, 5000) * kMs;
  if (const auto p = v.optional("power")) d.power = p->number(0.5, 4);
  if (const auto h = v.optional("hold")) d.hold = h->boolean();
  return d;
}

int visemeCode(const JsonValue& v)
{
  if (const auto code = visemeByName(v.key())) return *code;
  v.error("'" + v.key() + "' is not an MPEG-4 viseme name (sil, PP, FF, ... ou)");
}
} // namespace

SpeechModel SpeechModel::load(const std::string& path)
{
  const auto doc = JsonDocument::load(path, "a speech model (data/speech.json)");
  const JsonValue root = doc->root();
  root.allowOnly({"window", "channels", "default", "dominance", "reduction", "nonverbal"});
  SpeechModel m;
  m.window = root["window"].number(10, 5000) * kMs;
  std::array<bool, kNumFaps> taken{};
  for (const JsonValue& c : root["channels"].members())
  {
    Channel ch{c.key(), {}};
    for (const JsonValue& f : c.elements())
    {
      const int n = f.fapNumber();
      if (n < 3) f.fail("a low-level FAP name (3..68)");
      if (taken[n - 1]) f.error("a FAP belongs to one channel only");
      taken[n - 1] = true;
      ch.faps.push_back(n);
    }
    m.channels.push_back(std::move(ch));
  }
  if (m.channels.empty()) root["channels"].fail("at least one channel of FAPs");
  const Dominance fallback = readDominance(root["default"], Dominance{});
  for (auto& perViseme : m.dominance)
    perViseme.assign(m.channels.size(), fallback);
  for (const JsonValue& v : root["dominance"].members())
  {
    const int code = visemeCode(v);
    std::vector<std::string> names;
    for (const Channel& c : m.channels)
      names.push_back(c.name);
    v.allowOnly(names);
    for (std::size_t c = 0; c < m.channels.size(); ++c)
      if (const auto d = v.optional(m.channels[c].name))
        m.dominance[code][c] = readDominance(*d, fallback);
  }
  const JsonValue r = root["reduction"];
  r.allowOnly({"maxDuration", "target", "alpha"});
  m.reduction.maxDuration = r["maxDuration"].number(0, 1000) * kMs;
  m.reduction.target = r["target"].number(0, 1);
  m.reduction.alpha = r["alpha"].number(0, 1);

  const JsonValue nv = root["nonverbal"];
  nv.allowOnly({"seed", "blinks", "head", "brows"});
  m.seed = unsigned(nv["seed"].integer(0, 2147483647));
  const JsonValue b = nv["blinks"];
  b.allowOnly({"perMinute", "minInterval", "closing", "closed", "opening", "faps"});
  m.blinks.perMinute = b["perMinute"].number(0.1, 120);
  m.blinks.minInterval = b["minInterval"].number(0, 60000) * kMs;
  m.blinks.closing = b["closing"].number(1, 2000) * kMs;
  m.blinks.closed = b["closed"].number(0, 2000) * kMs;
  m.blinks.opening = b["opening"].number(1, 2000) * kMs;
  m.blinks.faps = readFapVector(b["faps"]);
  const JsonValue h = nv["head"];
  h.allowOnly({"amplitude", "periods"});
  const JsonValue amp = h["amplitude"];
  amp.allowOnly({"head_pitch", "head_yaw", "head_roll"});
  m.head.amplitude = {amp["head_pitch"].number(0, 100000), amp["head_yaw"].number(0, 100000),
                      amp["head_roll"].number(0, 100000)};
  for (const JsonValue& p : h["periods"].elements())
    m.head.periods.push_back(p.number(100, 600000) * kMs);
  if (m.head.periods.empty()) h["periods"].fail("at least one period (ms)");
  const JsonValue br = nv["brows"];
  br.allowOnly({"minVowel", "minInterval", "rise", "hold", "fall", "faps"});
  m.brows.minVowel = br["minVowel"].number(0, 5000) * kMs;
  m.brows.minInterval = br["minInterval"].number(0, 60000) * kMs;
  m.brows.rise = br["rise"].number(1, 5000) * kMs;
  m.brows.hold = br["hold"].number(0, 5000) * kMs;
  m.brows.fall = br["fall"].number(1, 5000) * kMs;
  m.brows.faps = readFapVector(br["faps"]);
  return m;
}

const SpeechModel& SpeechModel::standard()
{
  static const SpeechModel model = load(dataFile("speech.json"));
  return model;
}

} // namespace sfae::speech
