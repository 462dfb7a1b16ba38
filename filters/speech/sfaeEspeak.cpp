#include "sfaeEspeak.h"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace sfae::speech
{
namespace
{
std::mutex& espeakMutex()
{
  static std::mutex m;
  return m;
}

/// eSpeak is initialised once per process (espeak_Terminate frees what a second Initialize
/// would need again, and it is not reentrant).
int initialise()
{
  static const int rate = []
  {
    const int r = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                    espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_PHONEME_IPA |
                                        espeakINITIALIZE_DONT_EXIT);
    if (r <= 0)
      throw std::runtime_error("eSpeak NG could not start (is espeak-ng-data installed?)");
    return r;
  }();
  return rate;
}

struct Event
{
  double time = 0;
  std::string name;
  bool word = false;
};

struct Collector
{
  std::vector<std::int16_t> samples;
  std::vector<Event> events;
};

int collect(short* wav, int count, espeak_EVENT* ev)
{
  auto* c = static_cast<Collector*>(ev->user_data);
  if (wav && count > 0) c->samples.insert(c->samples.end(), wav, wav + count);
  for (; ev->type != espeakEVENT_LIST_TERMINATED; ++ev)
    if (ev->type == espeakEVENT_PHONEME)
      c->events.push_back({ev->audio_position / 1000.0, std::string(ev->id.string), false});
    else if (ev->type == espeakEVENT_WORD)
      c->events.push_back({ev->audio_position / 1000.0, "", true});
  return 0;
}

/// eSpeak's own IPA transcription of `text`, clause after clause, with its stress marks.
std::string transcription(const std::string& text)
{
  std::string out;
  const void* p = text.c_str();
  while (p)
  {
    const char* clause = espeak_TextToPhonemes(&p, espeakCHARS_UTF8, 0x02);
    if (clause) out += std::string(clause) + " ";
  }
  return out;
}

bool isAsciiSpace(char c)
{
  return c == ' ' || c == '\n' || c == '\t';
}

/// Stress for each phone, from the transcription: the phones' names appear in it in order, and
/// a stress mark (U+02C8 primary, U+02CC secondary) stands just before a stressed vowel. A phone
/// not found close ahead keeps Unknown and the search goes on from where it was.
void markStress(std::vector<Phone>& phones, const std::string& ipa)
{
  static const std::string primary = "\xCB\x88", secondary = "\xCB\x8C";
  std::size_t at = 0;
  for (Phone& ph : phones)
  {
    if (ph.symbol.empty()) continue;
    const std::size_t found = ipa.find(ph.symbol, at);
    if (found == std::string::npos || found - at > 12) continue;
    const std::string skipped = ipa.substr(at, found - at);
    if (skipped.find(primary) != std::string::npos)
      ph.stress = Stress::Primary;
    else if (skipped.find(secondary) != std::string::npos)
      ph.stress = Stress::Secondary;
    else
      ph.stress = Stress::Unstressed;
    at = found + ph.symbol.size();
    while (at < ipa.size() && isAsciiSpace(ipa[at]))
      ++at;
  }
}
} // namespace

Speech speakWithEspeak(const std::string& text, const EspeakOptions& options)
{
  if (std::all_of(text.begin(), text.end(), [](char c) { return isAsciiSpace(c) || c == '\r'; }))
    throw std::invalid_argument("the text is empty: give the words to speak");
  std::lock_guard<std::mutex> lock(espeakMutex());
  const int rate = initialise();
  if (espeak_SetVoiceByName(options.voice.c_str()) != EE_OK)
    throw std::invalid_argument("unknown voice '" + options.voice +
                                "': `sfae speak --list-voices` lists the voices eSpeak NG has");
  espeak_SetParameter(espeakRATE, options.wordsPerMinute > 0 ? options.wordsPerMinute : 175, 0);
  if (options.pitch >= 0) espeak_SetParameter(espeakPITCH, options.pitch, 0);
  Collector c;
  espeak_SetSynthCallback(collect);
  const espeak_ERROR err = espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0,
                                        espeakCHARS_UTF8, nullptr, &c);
  if (err != EE_OK || espeak_Synchronize() != EE_OK)
    throw std::runtime_error("eSpeak NG failed to speak the text");
  const std::string ipa = transcription(text);

  Speech s;
  s.audio.sampleRate = rate;
  s.audio.channels = 1;
  s.audio.samples = std::move(c.samples);
  s.track.set = PhonemeSet::Ipa;
  s.track.source = "espeak-ng (" + options.voice + ")";
  s.track.duration = s.audio.duration();
  // A phone lasts from its event to the next phoneme event (or the end of the audio).
  bool wordPending = false;
  for (std::size_t k = 0; k < c.events.size(); ++k)
  {
    const Event& e = c.events[k];
    if (e.word)
    {
      wordPending = true;
      continue;
    }
    double end = s.track.duration;
    for (std::size_t j = k + 1; j < c.events.size(); ++j)
      if (!c.events[j].word)
      {
        end = c.events[j].time;
        break;
      }
    Phone ph;
    ph.start = std::min(e.time, s.track.duration);
    ph.end = std::clamp(end, ph.start, s.track.duration);
    ph.symbol = e.name;
    ph.wordStart = wordPending && !e.name.empty();
    if (ph.wordStart) wordPending = false;
    if (!s.track.phones.empty() && s.track.phones.back().end > ph.start)
      s.track.phones.back().end = ph.start;
    s.track.phones.push_back(ph);
  }
  markStress(s.track.phones, ipa);
  return s;
}

std::vector<VoiceInfo> espeakVoices()
{
  std::lock_guard<std::mutex> lock(espeakMutex());
  initialise();
  std::vector<VoiceInfo> out;
  for (const espeak_VOICE** v = espeak_ListVoices(nullptr); v && *v; ++v)
  {
    VoiceInfo info;
    info.name = (*v)->identifier ? (*v)->identifier : (*v)->name;
    // languages: a priority byte then a NUL-terminated tag, repeated, ending with an empty tag.
    for (const char* l = (*v)->languages; l && *l; l += std::strlen(l + 1) + 2)
      info.languages += (info.languages.empty() ? "" : " ") + std::string(l + 1);
    out.push_back(info);
  }
  return out;
}

} // namespace sfae::speech
