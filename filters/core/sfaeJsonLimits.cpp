#include "sfaeJsonLimits.h"

#include "sfaeDiagnostics.h"

namespace sfae
{

void checkJsonDepth(const std::string& text, const std::string& file)
{
  int depth = 0, line = 1;
  bool inString = false, escaped = false;
  for (const char c : text)
  {
    if (c == '\n') ++line;
    if (inString)
    {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"')
      inString = true;
    else if (c == '[' || c == '{')
    {
      if (++depth > kMaxJsonDepth)
        throw InputError(file, line,
                         "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                             " levels (the data files need a few): not a calibration file?");
    }
    else if ((c == ']' || c == '}') && depth > 0)
      --depth;
  }
}

} // namespace sfae
