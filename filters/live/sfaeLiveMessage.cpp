#include "sfaeLiveMessage.h"

#include "sfaeFapFile.h"
#include "sfaeFapRecords.h"
#include "sfaeJsonDocument.h"
#include "sfaeMpeg4Tables.h"

#include <array>
#include <cctype>
#include <cmath>
#include <sstream>

namespace sfae::live
{
namespace
{
constexpr const char* kWhat = "a .fap frame (its mask line and value line) or a JSON object";

/// A frame of a .fap file: the reader's own rules, behind a header made for it (so its line
/// numbers are one too many).
LiveMessage fapFrame(std::string_view text, const MessageContext& context)
{
  std::ostringstream header;
  header.precision(17);
  header << "2.1 live " << context.fps << " 1\n";
  std::istringstream in(header.str() + std::string(text));
  FapReadResult read;
  try
  {
    read = readFap(in, "message");
  }
  catch (const InputError& e)
  {
    throw MessageError((e.line() > 1 ? "line " + std::to_string(e.line() - 1) + ": " : "") +
                       e.message());
  }
  if (read.sequence.frames.size() != 1)
    throw MessageError("expected one frame (a mask line and a value line), found " +
                       std::to_string(read.sequence.frames.size()));
  LiveMessage m;
  m.frame = read.sequence.frames.front();
  m.time = m.frame.frameNumber / context.fps;
  return m;
}

/// The FAP numbers a set of shapes moves, with the weighted sum of their values.
void addShapes(const JsonValue& weights, const ShapeSet* set, const char* standard, FapFrame& frame)
{
  if (!set) weights.error(std::string("this server has no ") + standard + " shapes");
  std::vector<double> w(set->shapes.size(), 0.0);
  std::vector<bool> named(set->shapes.size(), false);
  for (const JsonValue& entry : weights.members())
  {
    const auto index = set->find(entry.key());
    if (!index) entry.error("'" + entry.key() + "' is not one of the " + standard + " shapes");
    w[*index] = entry.number(0, 1);
    named[*index] = true;
  }
  // Every FAP a named shape moves is sent, with the weighted sum of the named shapes (a weight of
  // 0 sends the neutral value: jawOpen 0 closes the jaw); the standards add up.
  const FapVector sum = set->faps(w);
  std::array<bool, kNumFaps> touched{};
  for (std::size_t s = 0; s < set->shapes.size(); ++s)
    if (named[s])
      for (int n = 3; n <= kNumFaps; ++n)
        touched[n - 1] = touched[n - 1] || set->shapes[s].faps[n - 1] != 0;
  for (int n = 3; n <= kNumFaps; ++n)
    if (touched[n - 1]) frame.set(n, (frame.mask[n - 1] ? frame[n] : 0.0) + sum[n - 1]);
}

LiveMessage jsonMessage(std::string_view text, const MessageContext& context)
{
  std::shared_ptr<const JsonDocument> doc;
  try
  {
    doc = JsonDocument::parse(std::string(text), "message");
  }
  catch (const InputError& e)
  {
    throw MessageError(e.message());
  }
  LiveMessage m;
  try
  {
    const JsonValue root = doc->root();
    if (!root.isObject()) root.fail("a JSON object");
    root.allowOnly({"t", "faps", "arkit", "facs", "visemes", "viseme", "expression", "hold", "say",
                    "voice", "pictures"});
    if (const auto p = root.optional("pictures"))
    {
      // Asked of the server, not of the face: it comes alone.
      for (const JsonValue& entry : root.members())
        if (entry.key() != "pictures")
          entry.error("\"pictures\" asks for the rendered frames and comes alone");
      m.kind = LiveMessage::Kind::Pictures;
      m.pictures = p->string();
      if (m.pictures == "none")
        m.pictures.clear();
      else if (m.pictures != "jpeg" && m.pictures != "png")
        p->error("expected \"jpeg\", \"png\" or \"none\", got \"" +
                 (m.pictures.size() > 24 ? m.pictures.substr(0, 24) + "..." : m.pictures) + "\"");
      return m;
    }
    if (const auto t = root.optional("t")) m.time = t->number(0, 1e7);
    if (const auto say = root.optional("say"))
    {
      for (const char* key : {"faps", "arkit", "facs", "visemes", "viseme", "expression", "hold"})
        if (root.has(key)) root[key].error("a \"say\" message carries no FAPs");
      m.kind = LiveMessage::Kind::Say;
      m.say = say->string();
      if (m.say.find_first_not_of(" \t\r\n") == std::string::npos)
        say->fail("the words to speak, not an empty text");
      if (const auto v = root.optional("voice")) m.voice = v->string();
      return m;
    }
    if (root.has("voice")) root["voice"].error("\"voice\" goes with \"say\"");
    if (const auto h = root.optional("hold")) m.hold = h->boolean();
    if (const auto a = root.optional("arkit")) addShapes(*a, context.arkit, "ARKit", m.frame);
    if (const auto f = root.optional("facs")) addShapes(*f, context.facs, "FACS", m.frame);
    if (const auto v = root.optional("visemes"))
      addShapes(*v, context.visemes, "Oculus viseme", m.frame);
    if (const auto faps = root.optional("faps"))
      for (const JsonValue& entry : faps->members())
      {
        // By name, or by number as the .fap mask counts them ("3" is open_jaw).
        const std::string& key = entry.key();
        const bool digits = !key.empty() && key.size() <= 2 &&
                            key.find_first_not_of("0123456789") == std::string::npos;
        const int n = digits ? std::stoi(key) : entry.keyFapNumber();
        if (n < 1 || n > kNumFaps) entry.error("FAP number " + key + " is not in 1..68");
        if (n < 3) entry.error("FAP 1 and 2 are sent as \"viseme\" and \"expression\"");
        m.frame.set(n, entry.number(-detail::kMaxAbsFapValue, detail::kMaxAbsFapValue));
      }
    if (const auto v = root.optional("viseme"))
    {
      VisemeRecord& r = m.frame.viseme;
      if (v->isString())
      {
        const auto code = visemeByName(v->string());
        if (!code) v->fail("a viseme name (sil, PP, FF, ... ou) or [V1, V2, BLEND]");
        r.select1 = *code;
        r.blend = 63;
      }
      else
      {
        if (!v->isArray() || v->size() != 3) v->fail("a viseme name or [V1, V2, BLEND]");
        r.select1 = (*v)[0].integer(0, kNumVisemes - 1);
        r.select2 = (*v)[1].integer(0, kNumVisemes - 1);
        r.blend = (*v)[2].integer(0, 63);
      }
      m.frame.markSent(1);
    }
    if (const auto e = root.optional("expression"))
    {
      ExpressionRecord& r = m.frame.expression;
      if (e->isString())
      {
        const auto code = expressionByName(e->string());
        if (!code) e->fail("an expression name (joy, sadness, ...) or [E1, I1, E2, I2]");
        r.select1 = *code;
        r.intensity1 = 63;
      }
      else
      {
        if (!e->isArray() || e->size() != 4) e->fail("an expression name or [E1, I1, E2, I2]");
        r.select1 = (*e)[0].integer(0, kNumExpressions - 1);
        r.intensity1 = (*e)[1].integer(0, 63);
        r.select2 = (*e)[2].integer(0, kNumExpressions - 1);
        r.intensity2 = (*e)[3].integer(0, 63);
      }
      m.frame.markSent(2);
    }
  }
  catch (const InputError& e)
  {
    throw MessageError(e.message());
  }
  return m;
}
} // namespace

LiveMessage parseLiveMessage(std::string_view text, const MessageContext& context)
{
  if (text.size() > context.maxBytes)
    throw MessageError("a message of " + std::to_string(text.size()) + " bytes: the limit is " +
                       std::to_string(context.maxBytes));
  std::size_t first = 0;
  while (first < text.size() && std::isspace(static_cast<unsigned char>(text[first])))
    ++first;
  if (first == text.size()) throw MessageError(std::string("an empty message: expected ") + kWhat);
  if (text[first] == '{') return jsonMessage(text, context);
  if (text[first] == '0' || text[first] == '1') return fapFrame(text, context);
  throw MessageError(std::string("expected ") + kWhat + ", found '" +
                     printable(std::string(text.substr(first, 12))) + "'");
}

} // namespace sfae::live
