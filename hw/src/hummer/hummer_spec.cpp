#include "cohort/hw/hummer/hummer_spec.hpp"

#include "cohort/support/parse_number.hpp"

namespace cohort::hw::hummer {

bool parse_hummer_spec(std::string_view spec, HummerSpec* out, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  HummerSpec s;
  bool has_x = false, has_y = false;
  for (std::size_t at = 0; at < spec.size();) {
    const auto comma = spec.find(',', at);
    const auto end = comma == std::string_view::npos ? spec.size() : comma;
    const std::string_view item = spec.substr(at, end - at);
    at = end + 1;
    const auto eq = item.find('=');
    if (eq == std::string_view::npos) return fail("'" + std::string(item) + "': needs KEY=VALUE");
    const std::string key(item.substr(0, eq));
    const std::string_view value = item.substr(eq + 1);
    double x = 0;
    const bool number = support::parse_finite_number(value, &x);
    auto need = [&](bool ok, const std::string& what) { return ok ? true : fail(std::string(item) + ": " + what); };
    if (key == "serial" || key == "port") {
      if (!need(!value.empty(), "needs a device")) return false;
      (key == "serial" ? s.serial : s.port) = std::string(value);
    } else if (key == "timeout") {
      if (!need(number && x > 0 && x <= 60, "needs seconds, more than 0 and at most 60")) return false;
      s.reply_timeout_s = x;
    } else if (key == "x" || key == "y") {
      if (!need(number, "needs a number (metres)")) return false;
      (key == "x" ? s.body.start_position_m.x() : s.body.start_position_m.y()) = x;
      (key == "x" ? has_x : has_y) = true;
    } else if (key == "heading") {
      if (!need(number, "needs a number (degrees)")) return false;
      s.body.start_heading_given = true;
      s.body.start_heading_rad = runtime::wrap_angle(runtime::deg_to_rad(x));
    } else if (key == "max_speed") {
      if (!need(number && x > 0, "needs a speed in m/s > 0")) return false;
      s.body.max_speed_mps = x;
    } else {
      return fail("unknown key '" + key + "' (serial, timeout, port, x, y, heading, max_speed)");
    }
  }
  if (has_x != has_y) return fail(has_x ? "x= without y=" : "y= without x=");
  *out = s;
  return true;
}

}  // namespace cohort::hw::hummer
