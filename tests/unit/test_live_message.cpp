// The messages of the live protocol (sfaeLiveMessage.h, examples/docs/live-protocol.md): a .fap
// frame reads as the file reader reads it, at its frame's time; JSON frames send FAPs by name or
// number, the face standards' shapes by weight, FAP 1 and 2 by name or record; speech carries
// its text; and everything else is refused with the reply the protocol page promises.
#include "sfaeLiveMessage.h"
#include "sfaeMpeg4Tables.h"
#include "sfaeShapeSet.h"

#include <gtest/gtest.h>

#include <string>

namespace
{
using sfae::live::LiveMessage;
using sfae::live::MessageContext;
using sfae::live::MessageError;
using sfae::live::parseLiveMessage;

const MessageContext& context()
{
  static const sfae::ShapeSet arkit = sfae::loadShapeSet(sfae::ShapeStandard::Arkit);
  static const sfae::ShapeSet facs = sfae::loadShapeSet(sfae::ShapeStandard::Facs);
  static const sfae::ShapeSet visemes = sfae::loadShapeSet(sfae::ShapeStandard::Visemes);
  static const MessageContext c = []
  {
    MessageContext m;
    m.arkit = &arkit;
    m.facs = &facs;
    m.visemes = &visemes;
    return m;
  }();
  return c;
}

int fap(const char* name)
{
  return *sfae::fapByName(name);
}

std::string errorOf(const std::string& text)
{
  try
  {
    parseLiveMessage(text, context());
  }
  catch (const MessageError& e)
  {
    return e.what();
  }
  return "(accepted)";
}

std::string maskLine(std::initializer_list<int> faps)
{
  std::string s;
  for (int n = 1; n <= sfae::kNumFaps; ++n)
  {
    bool on = false;
    for (int f : faps)
      on = on || f == n;
    s += std::string(n > 1 ? " " : "") + (on ? "1" : "0");
  }
  return s;
}

TEST(LiveMessage, AFapFrameReadsAtItsFramesTime)
{
  const LiveMessage m = parseLiveMessage(maskLine({3, 5}) + "\n50 400 -300\n", context());
  EXPECT_EQ(m.kind, LiveMessage::Kind::Frame);
  ASSERT_TRUE(m.time.has_value());
  EXPECT_DOUBLE_EQ(*m.time, 2.0);
  EXPECT_EQ(m.frame[3], 400);
  EXPECT_EQ(m.frame[5], -300);
  EXPECT_TRUE(m.frame.mask[2]);
  EXPECT_FALSE(m.frame.mask[3]);
  EXPECT_FALSE(m.hold);
}

TEST(LiveMessage, JsonFramesSendFapsShapesVisemesAndExpressions)
{
  LiveMessage m = parseLiveMessage(
      R"({"t": 1.5, "faps": {"open_jaw": 400, "5": -120}, "hold": true})", context());
  EXPECT_DOUBLE_EQ(*m.time, 1.5);
  EXPECT_EQ(m.frame[3], 400);
  EXPECT_EQ(m.frame[5], -120);
  EXPECT_TRUE(m.hold);

  // A shape sends every FAP it moves at its weight; two shapes that move one FAP add up.
  const sfae::ShapeSet& arkit = *context().arkit;
  const auto& jaw = arkit.shapes[*arkit.find("jawOpen")].faps;
  m = parseLiveMessage(R"({"arkit": {"jawOpen": 0.5}})", context());
  EXPECT_FALSE(m.time.has_value());
  for (int n = 3; n <= sfae::kNumFaps; ++n)
  {
    EXPECT_EQ(m.frame.mask[n - 1], jaw[n - 1] != 0) << n;
    if (jaw[n - 1] != 0)
    {
      EXPECT_DOUBLE_EQ(m.frame[n], 0.5 * jaw[n - 1]) << n;
    }
  }
  m = parseLiveMessage(R"({"arkit": {"jawOpen": 0}})", context());
  EXPECT_TRUE(m.frame.mask[fap("open_jaw") - 1]) << "weight 0 sends the neutral jaw";
  EXPECT_EQ(m.frame[fap("open_jaw")], 0);
  // faps given beside shapes replace their values.
  m = parseLiveMessage(R"({"arkit": {"jawOpen": 1}, "faps": {"open_jaw": 10}})", context());
  EXPECT_EQ(m.frame[fap("open_jaw")], 10);
  m = parseLiveMessage(R"({"facs": {"AU12": 1}})", context());
  EXPECT_TRUE(m.frame.mask[fap("stretch_l_cornerlip") - 1] ||
              m.frame.mask[fap("raise_l_cornerlip") - 1]);

  m = parseLiveMessage(R"({"viseme": "aa", "expression": [1, 40, 0, 0]})", context());
  EXPECT_TRUE(m.frame.mask[0] && m.frame.mask[1]);
  EXPECT_EQ(m.frame.viseme.select1, 10);
  EXPECT_EQ(m.frame.viseme.blend, 63);
  EXPECT_EQ(m.frame.expression.select1, 1);
  EXPECT_EQ(m.frame.expression.intensity1, 40);
  m = parseLiveMessage(R"({"viseme": [1, 10, 20], "expression": "surprise"})", context());
  EXPECT_EQ(m.frame.viseme.select2, 10);
  EXPECT_EQ(m.frame.expression.select1, 6);
}

TEST(LiveMessage, SpeechCarriesItsTextAndVoice)
{
  const LiveMessage m = parseLiveMessage(R"({"say": "Hello there.", "voice": "de"})", context());
  EXPECT_EQ(m.kind, LiveMessage::Kind::Say);
  EXPECT_EQ(m.say, "Hello there.");
  EXPECT_EQ(m.voice, "de");
}

TEST(LiveMessage, AClientAsksForPicturesInAFormatOrForNone)
{
  EXPECT_EQ(parseLiveMessage(R"({"pictures": "jpeg"})", context()).kind,
            LiveMessage::Kind::Pictures);
  EXPECT_EQ(parseLiveMessage(R"({"pictures": "jpeg"})", context()).pictures, "jpeg");
  EXPECT_EQ(parseLiveMessage(R"({"pictures": "png"})", context()).pictures, "png");
  EXPECT_EQ(parseLiveMessage(R"({"pictures": "none"})", context()).pictures, "");
  EXPECT_EQ(errorOf(R"({"pictures": "gif"})"),
            "key 'pictures': expected \"jpeg\", \"png\" or \"none\", got \"gif\"");
  EXPECT_NE(errorOf(R"({"pictures": "png", "t": 1})").find("comes alone"), std::string::npos);
}

TEST(LiveMessage, WhatIsNoMessageIsRefusedWithTheProtocolsReply)
{
  EXPECT_EQ(errorOf(""), "an empty message: expected a .fap frame (its mask line and value line) "
                         "or a JSON object");
  EXPECT_EQ(errorOf("hello"), "expected a .fap frame (its mask line and value line) or a JSON "
                              "object, found 'hello'");
  EXPECT_EQ(errorOf(R"({"faps": {"open_jaw": "wide"}})"),
            "key 'faps.open_jaw': expected a number, got \"wide\"");
  EXPECT_EQ(errorOf(R"({"arkit": {"jawOpened": 1}})"),
            "key 'arkit.jawOpened': 'jawOpened' is not one of the ARKit shapes");
  EXPECT_EQ(errorOf(R"({"say": "hi", "faps": {}})"),
            "key 'faps': a \"say\" message carries no FAPs");
  EXPECT_NE(errorOf(R"({"fap": {"open_jaw": 1}})").find("'fap'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"faps": {"open_jaw": 1e12}})").find("faps.open_jaw"), std::string::npos);
  EXPECT_NE(errorOf(R"({"faps": {"viseme": 1}})").find("FAP 1 and 2"), std::string::npos);
  EXPECT_NE(errorOf(R"({"arkit": {"jawOpen": 1.5}})").find("arkit.jawOpen"), std::string::npos);
  EXPECT_NE(errorOf(R"({"say": "  "})").find("empty"), std::string::npos);
  EXPECT_NE(errorOf(R"({"voice": "en"})").find("goes with \"say\""), std::string::npos);
  EXPECT_NE(errorOf(R"([1, 2])").find("expected"), std::string::npos);
  EXPECT_NE(errorOf(R"({"faps": )").find("(accepted)"), 0u);
  // A .fap frame's errors name its own lines: 1 the mask, 2 the values.
  EXPECT_EQ(errorOf("0 1 0\n5 1\n").rfind("line 1: ", 0), 0u) << errorOf("0 1 0\n5 1\n");
  EXPECT_EQ(errorOf(maskLine({3}) + "\n5 wide\n").rfind("line 2: ", 0), 0u)
      << errorOf(maskLine({3}) + "\n5 wide\n");
  EXPECT_NE(errorOf(maskLine({3}) + "\n5 1\n" + maskLine({3}) + "\n6 2\n").find("one frame"),
            std::string::npos);
  // The size limit comes first: a huge message is not parsed.
  EXPECT_EQ(errorOf(std::string(100 * 1024, ' ')), "a message of 102400 bytes: the limit is 65536");
}
} // namespace
