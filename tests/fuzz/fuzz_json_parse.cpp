// libFuzzer target: the JSON layer every data file and feature-point file goes through
// (sfae::parseJsonText: the NUL and depth checks, nlohmann's parse, the scan for duplicate keys).
//
// The scan for duplicate keys reads the text by hand to report lines, so it is checked here
// against a reference that cannot get out of step with the parser: nlohmann's own SAX events.
// For every input:
//  - parseJsonText either returns or throws sfae::InputError, nothing else;
//  - it returns exactly when the reference accepts the text (no NUL byte, nesting within
//    kMaxJsonDepth, valid JSON with finite numbers, no key twice in one object);
//  - when it refuses a key given twice, the reference found a key twice, and the path it names
//    is the path of the reference's first duplicate.
//  - what it accepts, sfae::JsonDocument accepts too, and the line it gives every value is a
//    line of the text: its line mapper walks the text by hand and must keep step with the parser.
// Each data-file target (fuzz_*_json) also goes through this layer, but spends most of its time
// in its loader; this one runs the layer alone, many times faster.
#include "fuzz_support.h"

#include "sfaeDiagnostics.h"
#include "sfaeJsonDocument.h"
#include "sfaeJsonParse.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace
{
using sfae::fuzz::require;
using json = nlohmann::json;

/// nlohmann's SAX events, with the objects' keys and the paths of values tracked.
class Reference : public json::json_sax_t
{
public:
  bool valid = true;
  int depth = 0, deepest = 0;
  std::string firstDuplicate; ///< the path of the first key given twice ("" when none)
  bool hasDuplicate = false;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t v, const string_t&) override
  {
    // nlohmann's DOM parser refuses a float that overflows to infinity; so does parseJsonText.
    if (!std::isfinite(v)) return valid = false;
    return value();
  }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override
  {
    Frame& f = frames.back();
    f.lastKey = k;
    if (!f.keys.insert(k).second && !hasDuplicate)
    {
      hasDuplicate = true;
      firstDuplicate = f.path.empty() ? k : f.path + "." + k;
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override
  {
    return valid = false;
  }

private:
  struct Frame
  {
    bool object = false;
    std::string path, lastKey;
    std::set<std::string> keys;
    int index = 0;
  };
  std::vector<Frame> frames;

  /// The path of the value starting now (and the array's next index moves on).
  std::string childPath()
  {
    if (frames.empty()) return "";
    Frame& f = frames.back();
    if (!f.object) return f.path + "[" + std::to_string(f.index++) + "]";
    return f.path.empty() ? f.lastKey : f.path + "." + f.lastKey;
  }
  bool value()
  {
    childPath();
    return true;
  }
  bool open(bool object)
  {
    Frame f;
    f.object = object;
    f.path = childPath();
    frames.push_back(std::move(f));
    deepest = std::max(deepest, ++depth);
    return true;
  }
  bool close()
  {
    frames.pop_back();
    --depth;
    return true;
  }
};

/// Every value under `v` (at `path`) has a line of the text, 1..`lines`.
void requireLines(const sfae::JsonLines& known, const json& v, const std::string& path, int lines)
{
  const int line = known.lineOf(path);
  require(line >= 1 && line <= lines, "a value without a line of the text");
  if (v.is_object())
    for (auto it = v.begin(); it != v.end(); ++it)
      requireLines(known, it.value(), sfae::jsonMemberPath(path, it.key()), lines);
  else if (v.is_array())
    for (std::size_t i = 0; i < v.size(); ++i)
      requireLines(known, v[i], sfae::jsonElementPath(path, i), lines);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);

  // The reference. A NUL ends nlohmann's input (the SAX pass would accept "1\0junk"); nlohmann's
  // parser keeps its own stack, so the SAX pass measures any depth without recursing.
  Reference ref;
  const bool acceptable = text.find('\0') == std::string::npos && json::sax_parse(text, &ref) &&
                          ref.valid && ref.deepest <= sfae::kMaxJsonDepth && !ref.hasDuplicate;

  std::string refused;
  try
  {
    const json value = sfae::parseJsonText(text, "fuzz.json");
    require(acceptable, "parseJsonText accepted a text the reference refuses");
    const auto document = sfae::JsonDocument::parse(text, "fuzz.json");
    require(document->json() == value, "JsonDocument parsed another value");
    requireLines(document->lines(), value, "",
                 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n')));
  }
  catch (const sfae::InputError& e)
  {
    refused = e.what();
    require(!acceptable, "parseJsonText refused a text the reference accepts");
  }
  // "fuzz.json:LINE: key 'PATH' is given twice ..." (other messages may quote such text).
  const auto afterLine = refused.find_first_not_of("0123456789", 10);
  if (refused.rfind("fuzz.json:", 0) == 0 && afterLine != std::string::npos &&
      refused.compare(afterLine, 7, ": key '") == 0)
  {
    const auto at = afterLine;
    require(ref.hasDuplicate, "a key refused as given twice where the reference saw none");
    const auto from = at + 7, to = refused.rfind("' is given twice in one object");
    require(to != std::string::npos && to >= from, "a duplicate-key message without its path");
    // the message shows control characters in a key as \u00XX (sfae::printable)
    require(refused.substr(from, to - from) == sfae::printable(ref.firstDuplicate),
            "the duplicate key's path differs from the reference's");
  }
  return 0;
}
