// The one JSON entry point of the data files (filters/core/sfaeJsonParse.h): equal keys in one
// object are refused with the key's path and both lines, and nothing else is mistaken for them.
#include "sfaeDiagnostics.h"
#include "sfaeJsonParse.h"

#include <gtest/gtest.h>

#include <string>

namespace
{

/// The message of the InputError parsing `text` gives, or "" when it parses.
std::string errorOf(const std::string& text, int* line = nullptr)
{
  try
  {
    sfae::parseJsonText(text, "t.json");
  }
  catch (const sfae::InputError& e)
  {
    if (line) *line = e.line();
    return e.what();
  }
  return "";
}

TEST(JsonParse, EqualKeysInOneObjectAreRefusedWithTheirPathAndLines)
{
  int line = 0;
  const std::string top = errorOf("{\n \"a\": 1,\n \"b\": 2,\n \"a\": 3\n}", &line);
  EXPECT_EQ(line, 4) << top;
  EXPECT_NE(top.find("key 'a' is given twice in one object (also on line 2)"), std::string::npos)
      << top;

  const std::string nested =
      errorOf("{\"faps\": {\"open_jaw\": {\"radii\": [1, 1, 1],\n \"radii\": [2, 2, 2]}}}", &line);
  EXPECT_EQ(line, 2) << nested;
  EXPECT_NE(nested.find("key 'faps.open_jaw.radii'"), std::string::npos) << nested;

  // Inside arrays the path names the element; an escaped spelling is the same key.
  const std::string inArray = errorOf("{\"v\": [{\"x\": 1}, [0, {\"y\": 1, \"\\u0079\": 2}]]}");
  EXPECT_NE(inArray.find("key 'v[1][1].y'"), std::string::npos) << inArray;
}

TEST(JsonParse, EqualKeysInDifferentObjectsAndValuesLikeKeysAreFine)
{
  EXPECT_EQ(errorOf("{\"a\": {\"x\": 1}, \"b\": {\"x\": 2}}"), "");
  EXPECT_EQ(errorOf("[{\"x\": 1}, {\"x\": 2}]"), "");
  EXPECT_EQ(errorOf("{\"a\": \"a\", \"b\": [\"a\", \"b\"], \"c\": \"a:\"}"), "");
  // A string holding quotes and colons is one token, not keys.
  EXPECT_EQ(errorOf("{\"a\": \"\\\"a\\\": 1\", \"b\": \"\\\\\", \"c\": 1}"), "");
  // Case matters in JSON keys.
  EXPECT_EQ(errorOf("{\"A\": 1, \"a\": 2}"), "");
}

// fuzz_json_parse: a key holding "\u0000" decodes to a NUL, which ended what() inside the
// duplicate-key message ("key 'key" and nothing more). Messages show control characters as JSON
// escapes, so the key and the rest of the message survive.
TEST(JsonParse, AKeyWithAnEscapedNulIsShownWhole)
{
  EXPECT_EQ(errorOf("{\"key\\u0000tail\": 1,\n \"key\\u0000tail\": 2}"),
            "t.json:2: key 'key\\u0000tail' is given twice in one object (also on line 1): only "
            "one of them could be used; remove or rename one");
  // distinct keys that differ after the NUL are distinct
  EXPECT_EQ(errorOf("{\"k\\u0000a\": 1, \"k\\u0000b\": 2}"), "");
}

TEST(Diagnostics, MessagesShowControlCharactersAsEscapes)
{
  const std::string raw = std::string("a") + '\0' + "b" + '\x01' + "c" + '\x7f' + '\r' + "d";
  EXPECT_EQ(sfae::printable(raw), "a\\u0000b\\u0001c\\u007f\\u000dd");
  EXPECT_EQ(sfae::printable("line one\n\tline two"), "line one\n\tline two");
  const sfae::InputError e("f\x1b.json", 3, std::string("bad '") + '\0' + "'");
  EXPECT_STREQ(e.what(), "f\\u001b.json:3: bad '\\u0000'");
  EXPECT_EQ(e.message(), "bad '\\u0000'");
}

} // namespace
