#include "cohort/hw/nomad/nomad_spec.hpp"

#include "cohort/hw/serial_port_stream.hpp"
#include "cohort/support/parse_number.hpp"

#include <array>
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
  double fov_deg = 60.0;
  std::array<bool, cognachrome::kChannels> sized{};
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
    } else if (key == "vision") {
      if (!need(!value.empty(), "needs the vision board's device")) return false;
      s.body.has_vision = true;
      s.body.vision.device = std::string(value);
    } else if (key == "vision_baud") {
      if (!need(number && x == static_cast<std::int32_t>(x) && is_supported_baud(static_cast<std::int32_t>(x)),
                "needs a baud rate a serial line takes"))
        return false;
      s.body.vision.baud = static_cast<std::int32_t>(x);
    } else if (key == "fov") {
      if (!need(number && x > 0 && x < 180, "needs a field of view in degrees, 0 to 180")) return false;
      fov_deg = x;
    } else if (key.size() >= 1 && key[0] >= 'a' && key[0] <= 'c' && (key.size() == 1 || key[1] == '_')) {
      auto& channel = s.body.calibration.channels[static_cast<std::size_t>(key[0] - 'a')];
      const std::string what = key.substr(1);
      if (what.empty()) {
        if (!need(!value.empty() && value.size() <= runtime::Label::kMaxLength, "needs a colour")) return false;
        channel.colour = runtime::Label(value);
      } else if (what == "_size") {
        if (!need(number && x > 0, "needs a blob size in pixels > 0")) return false;
        channel.size_at_1m = x;
        sized[static_cast<std::size_t>(key[0] - 'a')] = true;
      } else if (what == "_robot") {
        if (!need(number && x == static_cast<std::int32_t>(x) && x >= 0, "needs a robot id >= 0")) return false;
        channel.robot_id = static_cast<std::int32_t>(x);
      } else {
        return fail("'" + key + "': no such setting (a, a_size, a_robot, and the same for b and c)");
      }
    } else {
      return fail("'" + key +
                  "': no such setting (baud, timeout, max_speed, x, y, heading, teammates, vision, vision_baud, fov, "
                  "a, a_size, a_robot, b..., c...)");
    }
  }
  if (has_x != has_y) return fail(has_x ? "x= without y=" : "y= without x=");
  if (has_heading && !has_x) return fail("heading= without x= and y=");
  if (!s.teammates_from_status && !s.body.has_vision) return fail("teammates=vision without vision=");
  // A channel's size at 1 m follows the field of view unless it was given.
  s.body.calibration.fov_rad = runtime::deg_to_rad(fov_deg);
  for (std::size_t k = 0; k < cognachrome::kChannels; ++k)
    if (!sized[k]) s.body.calibration.channels[k].size_at_1m =
        cognachrome::blob_size_at_1m(cognachrome::kNomad150Diameter_m, s.body.calibration.fov_rad);
  s.body.has_start_pose = has_x;
  s.body.start_heading_from_compass = has_x && !has_heading;
  *out = s;
  return true;
}

}  // namespace cohort::hw::nomad
