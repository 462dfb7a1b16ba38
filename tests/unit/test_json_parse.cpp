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

} // namespace
