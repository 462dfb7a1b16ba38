#include "sfaeJsonParse.h"

#include "sfaeDiagnostics.h"

#include <algorithm>

namespace sfae
{
namespace
{
int lineOfByte(const std::string& text, std::size_t byte)
{
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + byte, '\n'));
}
} // namespace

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
                         "invalid JSON: nested deeper than " + std::to_string(kMaxJsonDepth) +
                             " levels (the data files need a few)");
    }
    else if ((c == ']' || c == '}') && depth > 0)
      --depth;
  }
}

nlohmann::json parseJsonText(const std::string& text, const std::string& file)
{
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(file, 0, "empty file: expected a JSON object");
  checkJsonDepth(text, file);
  try
  {
    return nlohmann::json::parse(text);
  }
  catch (const nlohmann::json::parse_error& e)
  {
    // nlohmann reports a byte offset; editors want a line.
    throw InputError(file, lineOfByte(text, e.byte), std::string("invalid JSON: ") + e.what());
  }
  catch (const nlohmann::json::out_of_range& e)
  {
    // "number overflow parsing '1e400'": no offset, so find the number's line by its text.
    std::string line;
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    std::size_t at = std::string::npos;
    if (open != std::string::npos && close > open)
      at = text.find(what.substr(open + 1, close - open - 1));
    throw InputError(file, at == std::string::npos ? 0 : lineOfByte(text, at),
                     "invalid JSON: a number too large for a double (" +
                         (open != std::string::npos && close > open
                              ? what.substr(open + 1, close - open - 1)
                              : std::string("?")) +
                         ")");
  }
  catch (const nlohmann::json::exception& e)
  {
    throw InputError(file, 0, std::string("invalid JSON: ") + e.what());
  }
}

} // namespace sfae
