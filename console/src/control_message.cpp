#include "cohort/console/control_message.hpp"

#include <nlohmann/json.hpp>

namespace cohort::console {

bool parse_control_message(std::string_view message, ControlRequest* out, std::string* reason) {
  auto fail = [&](std::string why) {
    if (reason) *reason = std::move(why);
    return false;
  };
  *out = {};
  const auto j = nlohmann::json::parse(message, nullptr, false);
  if (j.is_discarded()) return fail("the message is not JSON");
  if (!j.is_object()) return fail("the message is not a JSON object");
  const auto id = j.find("id");
  if (id != j.end()) {
    if (!id->is_number_integer()) return fail("\"id\" is not a whole number");
    out->id = id->get<std::int64_t>();
  }
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string()) return fail("the message has no \"type\"");
  if (type->get_ref<const std::string&>() != "action")
    return fail("unknown message type \"" + type->get<std::string>() + "\" (a page sends \"action\")");
  if (id == j.end()) return fail("the action has no \"id\"");
  const auto text = j.find("text");
  if (text == j.end() || !text->is_string()) return fail("the action has no \"text\" string");
  if (text->get_ref<const std::string&>().size() > kMaxActionTextLength)
    return fail("the action's text is longer than " + std::to_string(kMaxActionTextLength) + " characters");
  out->text = text->get<std::string>();
  return true;
}

std::string reply_json(std::int64_t id, std::string_view text, bool ok, std::string_view reason) {
  nlohmann::json j{{"type", "reply"}, {"id", id}, {"text", text}, {"ok", ok}};
  if (!ok) j["reason"] = reason;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace cohort::console
