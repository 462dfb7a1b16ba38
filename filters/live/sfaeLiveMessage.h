// The messages a live client sends `sfae serve` (examples/docs/live-protocol.md), read into what
// the server applies. A message is one WebSocket text message:
//  - a frame of a .fap 2.1 file: its mask line (68 flags) and its value line ("FRAME values"),
//    at time FRAME / the session's fps;
//  - a JSON object: {"t": seconds, "faps": {"open_jaw": 400, ...}, "arkit": {"jawOpen": 0.5},
//    "facs": {...}, "visemes": {...}, "viseme": [...], "expression": [...], "hold": true}, or
//    {"say": "text", "voice": "en"} for the face to speak.
// Everything a client sends is refused with a message naming what was wrong (MessageError),
// never with a crash, and nothing is kept of a refused message.
#pragma once

#include "SFAEFiltersModule.h"
#include "sfaeFapFrame.h"
#include "sfaeShapeSet.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sfae::live
{

/// A message the server refuses: what() is the reply's "error" text.
class MessageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct LiveMessage
{
  enum class Kind
  {
    Frame,   ///< FAP values to apply
    Say,     ///< text for the face to speak (eSpeak NG), with its voice
    Pictures ///< the rendered pictures this client wants back: a format, or none
  };
  Kind kind = Kind::Frame;
  /// Seconds on the client's timeline; none: apply on arrival.
  std::optional<double> time;
  /// The FAPs the message sends (FapFrame::mask) with their values, and FAP 1/2 records.
  FapFrame frame;
  /// FAPs the message does not send keep the value they had (else they return to neutral, as
  /// in a .fap frame read with the zero policy).
  bool hold = false;
  std::string say, voice;
  /// For Kind::Pictures: "jpeg", "png", or "" to stop them.
  std::string pictures;
};

/// What reading a message needs: the session's frame rate (for .fap frame numbers), the face
/// standards' shapes (ARKit, FACS, Oculus visemes) and the size limit.
struct MessageContext
{
  double fps = 25;
  const ShapeSet* arkit = nullptr;
  const ShapeSet* facs = nullptr;
  const ShapeSet* visemes = nullptr;
  std::size_t maxBytes = 64 * 1024;
};

/// Reads one message. Throws MessageError naming what was wrong (the JSON key or the .fap line
/// and what was expected) when it is not a message of the protocol.
SFAEFILTERS_EXPORT LiveMessage parseLiveMessage(std::string_view text,
                                                const MessageContext& context);

} // namespace sfae::live
