#include "sfaeJsonParse.h"

#include "sfaeDiagnostics.h"

#include <algorithm>
#include <map>
#include <vector>

namespace sfae
{
namespace
{
int lineOfByte(const std::string& text, std::size_t byte)
{
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + byte, '\n'));
}

/// One object or array open at the scanner's position.
struct Level
{
  bool object = false;
  std::string path;                ///< where it sits, e.g. "faps.open_jaw" or "visemes[3]"
  std::map<std::string, int> keys; ///< the keys seen so far (object) and their lines
  std::string lastKey;             ///< the key whose value comes next (object)
  int index = 0;                   ///< the element being read (array)

  std::string childPath() const
  {
    if (!object) return path + "[" + std::to_string(index) + "]";
    return path.empty() ? lastKey : path + "." + lastKey;
  }
};

} // namespace

std::string decodeJsonString(const std::string& raw)
{
  if (raw.find('\\') == std::string::npos) return raw;
  // The whole text has parsed, so the token decodes; should a scan ever be out of step with
  // the parser, comparing the raw text still finds most duplicates and never escapes as a crash.
  const nlohmann::json decoded = nlohmann::json::parse("\"" + raw + "\"", nullptr, false);
  return decoded.is_string() ? decoded.get<std::string>() : raw;
}

void checkJsonUniqueKeys(const std::string& text, const std::string& file)
{
  std::vector<Level> open;
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (c == '\n')
      ++line;
    else if (c == '"')
    {
      const int keyLine = line;
      std::size_t end = i + 1;
      for (; end < text.size() && text[end] != '"'; ++end)
        if (text[end] == '\\') ++end;
      const std::string raw = text.substr(i + 1, end - i - 1);
      i = end;
      std::size_t next = text.find_first_not_of(" \t\r\n", end + 1);
      if (open.empty() || !open.back().object || next == std::string::npos || text[next] != ':')
        continue;
      Level& level = open.back();
      level.lastKey = decodeJsonString(raw);
      const auto [seen, fresh] = level.keys.emplace(level.lastKey, keyLine);
      if (!fresh)
        throw InputError(file, keyLine,
                         "key '" + level.childPath() +
                             "' is given twice in one object (also on line " +
                             std::to_string(seen->second) +
                             "): only one of them could be used; remove or rename one");
    }
    else if (c == '{' || c == '[')
    {
      Level level;
      level.object = c == '{';
      level.path = open.empty() ? std::string() : open.back().childPath();
      open.push_back(std::move(level));
    }
    else if (c == '}' || c == ']')
    {
      if (!open.empty()) open.pop_back();
    }
    else if (c == ',' && !open.empty() && !open.back().object)
      ++open.back().index;
  }
}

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
  // nlohmann takes a NUL byte outside a string for the end of the input: "{...}\0garbage"
  // would load, and the scan for duplicate keys would read past what was parsed. JSON has no
  // place for a raw NUL anywhere, so a file holding one is not JSON text.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw InputError(file, lineOfByte(text, nul),
                     "invalid JSON: a NUL byte at byte " + std::to_string(nul + 1) +
                         " (a data file is UTF-8 text: is this a binary file?)");
  checkJsonDepth(text, file);
  nlohmann::json value;
  try
  {
    value = nlohmann::json::parse(text);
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
  // nlohmann keeps the last of two equal keys; a copied block edited in one place would lose
  // the other without a word. The text is known to be valid JSON here, which the scan relies on.
  checkJsonUniqueKeys(text, file);
  return value;
}

} // namespace sfae
