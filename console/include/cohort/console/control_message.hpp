#pragma once
/// The messages a page sends to take control, and mlab's answers (docs/console.md):
///   page -> mlab  {"type":"action","id":7,"text":"joystick 0.5 0 unit scouts"}
///   mlab -> page  {"type":"reply","id":7,"text":"...","ok":false,"reason":"..."}
/// The text is an operator action in its words (docs/operator.md).

#include <cstdint>
#include <string>
#include <string_view>

namespace cohort::console {

/// The longest action text a page may send.
inline constexpr std::size_t kMaxActionTextLength = 512;

struct ControlRequest {
  std::int64_t id = 0;  ///< The page's number for it, echoed in the reply.
  std::string text;     ///< The action, in its words.
};

/// Reads a page's message. False, with `reason` naming what is wrong (not JSON, not
/// an object, a type other than "action", an id that is not a whole number, a text
/// that is missing, not a string or longer than kMaxActionTextLength), and the id in
/// `out` when it could be read.
bool parse_control_message(std::string_view message, ControlRequest* out, std::string* reason);

/// The answer to request `id` (about `text`): carried out (`ok`) or refused for `reason`.
std::string reply_json(std::int64_t id, std::string_view text, bool ok, std::string_view reason);

}  // namespace cohort::console
