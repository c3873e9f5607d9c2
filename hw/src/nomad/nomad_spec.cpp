#include "cohort/hw/nomad/nomad_spec.hpp"

#include "cohort/hw/serial_port_stream.hpp"
#include "cohort/support/parse_number.hpp"

#include <vector>

namespace cohort::hw::nomad {

bool parse_nomad_spec(std::string_view spec, NomadSpec* out, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  std::vector<std::string_view> items;
  for (std::size_t at = 0; at <= spec.size();) {
    const auto comma = spec.find(',', at);
    const auto end = comma == std::string_view::npos ? spec.size() : comma;
    items.push_back(spec.substr(at, end - at));
    at = end + 1;
  }
  NomadSpec s;
  if (items.empty() || items[0].empty() || items[0].find('=') != std::string_view::npos)
    return fail("needs the base's device first (nomad150:DEVICE[,KEY=VALUE...])");
  s.body.device = std::string(items[0]);
  bool has_x = false, has_y = false, has_heading = false;
  for (std::size_t i = 1; i < items.size(); ++i) {
    const std::string_view item = items[i];
    const auto eq = item.find('=');
    if (eq == std::string_view::npos) return fail("'" + std::string(item) + "': needs KEY=VALUE");
    const std::string key(item.substr(0, eq));
    const std::string_view value = item.substr(eq + 1);
    double x = 0;
    const bool number = support::parse_finite_number(value, &x);
    auto need = [&](bool ok, const std::string& what) { return ok ? true : fail(std::string(item) + ": " + what); };
    if (key == "baud") {
      if (!need(number && x == static_cast<std::int32_t>(x) && is_supported_baud(static_cast<std::int32_t>(x)),
                "needs a baud rate a serial line takes (4800, 9600, 19200, 38400, ...)"))
        return false;
      s.body.baud = static_cast<std::int32_t>(x);
    } else if (key == "timeout") {
      if (!need(number && x == static_cast<int>(x) && x >= 1 && x <= 255, "needs whole seconds, 1 to 255")) return false;
      s.body.command_timeout_s = static_cast<std::uint8_t>(x);
    } else if (key == "max_speed") {
      if (!need(number && x > 0, "needs a speed in m/s > 0")) return false;
      s.body.max_speed_mps = x;
    } else if (key == "x" || key == "y") {
      if (!need(number, "needs a number (metres)")) return false;
      (key == "x" ? s.body.start_pose.position_m.x() : s.body.start_pose.position_m.y()) = x;
      (key == "x" ? has_x : has_y) = true;
    } else if (key == "heading") {
      if (!need(number, "needs a number (degrees)")) return false;
      s.body.start_pose.heading_rad = runtime::wrap_angle(runtime::deg_to_rad(x));
      has_heading = true;
    } else if (key == "teammates") {
      if (value == "status") s.teammates_from_status = true;
      else if (value == "vision") s.teammates_from_status = false;
      else return fail(std::string(item) + ": teammates=status or teammates=vision");
    } else {
      return fail("'" + key + "': no such setting (baud, timeout, max_speed, x, y, heading, teammates)");
    }
  }
  if (has_x != has_y) return fail(has_x ? "x= without y=" : "y= without x=");
  if (has_heading && !has_x) return fail("heading= without x= and y=");
  s.body.has_start_pose = has_x;
  s.body.start_heading_from_compass = has_x && !has_heading;
  *out = s;
  return true;
}

}  // namespace cohort::hw::nomad
