// libFuzzer target for the live protocol's message reader (sfaeLiveMessage.h): any bytes a
// client sends are a message or a MessageError, never a crash or another exception, and what is
// accepted holds finite values within the .fap reader's limit and records within their ranges.
#include "sfaeLiveMessage.h"
#include "sfaeShapeSet.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace
{
const sfae::live::MessageContext& context()
{
  static const sfae::ShapeSet arkit = sfae::loadShapeSet(sfae::ShapeStandard::Arkit);
  static const sfae::ShapeSet facs = sfae::loadShapeSet(sfae::ShapeStandard::Facs);
  static const sfae::ShapeSet visemes = sfae::loadShapeSet(sfae::ShapeStandard::Visemes);
  static const sfae::live::MessageContext c = []
  {
    sfae::live::MessageContext m;
    m.arkit = &arkit;
    m.facs = &facs;
    m.visemes = &visemes;
    return m;
  }();
  return c;
}

void check(bool ok, const char* what)
{
  if (ok) return;
  std::fprintf(stderr, "fuzz_live_message: accepted a message with %s\n", what);
  std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try
  {
    const sfae::live::LiveMessage m = sfae::live::parseLiveMessage(text, context());
    if (m.time) check(std::isfinite(*m.time) && *m.time >= 0, "a bad time");
    for (double v : m.frame.value)
      check(std::isfinite(v) && std::abs(v) <= 2e9, "a value beyond the limit");
    const auto& r = m.frame.viseme;
    check(r.select1 >= 0 && r.select1 <= 14 && r.select2 >= 0 && r.select2 <= 14 && r.blend >= 0 &&
              r.blend <= 63,
          "a viseme record out of range");
    if (m.kind == sfae::live::LiveMessage::Kind::Say) check(!m.say.empty(), "an empty text");
  }
  catch (const sfae::live::MessageError&)
  {
  }
  return 0;
}
