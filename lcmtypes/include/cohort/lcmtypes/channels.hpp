#pragma once
/// The names of Cohort's LCM channels: one family per robot
/// ("COHORT/ROBOT/<id>/<KIND>"), one per team ("COHORT/TEAM/<unit>/<KIND>") and a
/// few global channels. Formatting into a caller's buffer never allocates; the
/// std::string forms are for setup time. See docs/messages.md for who sends what.

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace cohort::lcmtypes {

/// A channel of one robot's family, "COHORT/ROBOT/<id>/<KIND>".
enum class RobotChannel : std::uint8_t {
  perception,  ///< PERCEPTION: lcmt_perception, simulator or driver -> robot.
  command,     ///< COMMAND: lcmt_command, robot -> simulator or driver.
  status,      ///< STATUS: lcmt_robot_status, robot -> console.
  heartbeat,   ///< HEARTBEAT: lcmt_robot_heartbeat, robot -> console.
  mission,     ///< MISSION: lcmt_mission_step, console -> robot.
};

/// A channel of one team's (unit's) family, "COHORT/TEAM/<unit>/<KIND>".
enum class TeamChannel : std::uint8_t {
  teleop,  ///< TELEOP: lcmt_teleautonomy, console -> the unit's robots.
};

/// lcmt_robot_birth, every robot -> console.
inline constexpr std::string_view kBirthChannel = "COHORT/BIRTH";
/// lcmt_robot_death, every robot -> console.
inline constexpr std::string_view kDeathChannel = "COHORT/DEATH";
/// lcmt_parameter_change, console -> robots (the message names its target robot).
inline constexpr std::string_view kParamsChannel = "COHORT/PARAMS";
/// Robots -> console: a parameter change a robot refused (lcmt_parameter_refusal).
inline constexpr std::string_view kParamsRefusedChannel = "COHORT/PARAMS/REFUSED";
/// lcmt_sim_control, console -> simulation server.
inline constexpr std::string_view kSimControlChannel = "COHORT/SIM/CONTROL";
/// lcmt_sim_clock, simulation server -> everyone.
inline constexpr std::string_view kSimClockChannel = "COHORT/SIM/CLOCK";
/// lcmt_sim_state, the simulator (mlab's embedded one) -> everyone, after every tick.
inline constexpr std::string_view kSimStateChannel = "COHORT/SIM/STATE";
/// lcmt_run_info, console -> log and viewers, when a mission run starts.
inline constexpr std::string_view kRunInfoChannel = "COHORT/MLAB/RUN";
/// lcmt_mission_progress, console -> log and viewers, as steps start and end.
inline constexpr std::string_view kMissionProgressChannel = "COHORT/MLAB/PROGRESS";
/// lcmt_operator_action, console -> log and viewers, as operator actions are carried out.
inline constexpr std::string_view kOperatorChannel = "COHORT/MLAB/OPERATOR";
/// lcmt_operator_request, mlab send -> the console (mlab run --listen).
inline constexpr std::string_view kOperatorRequestChannel = "COHORT/MLAB/SEND";
/// lcmt_fault_event, mlab and simserver -> log: the faults put into a run (--fault).
inline constexpr std::string_view kFaultChannel = "COHORT/MLAB/FAULT";

/// What every robot channel starts with.
inline constexpr std::string_view kRobotChannelPrefix = "COHORT/ROBOT/";
/// What every team channel starts with.
inline constexpr std::string_view kTeamChannelPrefix = "COHORT/TEAM/";

/// Longest unit name a team channel takes (as runtime::Label keeps names).
inline constexpr std::size_t kMaxUnitNameLength = 31;
/// A buffer of this many chars holds any channel name of this file and its NUL.
inline constexpr std::size_t kChannelBufferSize = 64;
/// A fixed buffer for format_robot_channel / format_team_channel.
using ChannelBuffer = std::array<char, kChannelBufferSize>;

/// The channel's last path element: "PERCEPTION", "COMMAND", "STATUS", "HEARTBEAT", "MISSION".
constexpr std::string_view suffix(RobotChannel kind) noexcept {
  switch (kind) {
    case RobotChannel::perception: return "PERCEPTION";
    case RobotChannel::command: return "COMMAND";
    case RobotChannel::status: return "STATUS";
    case RobotChannel::heartbeat: return "HEARTBEAT";
    case RobotChannel::mission: return "MISSION";
  }
  return {};
}

/// The channel's last path element: "TELEOP".
constexpr std::string_view suffix(TeamChannel kind) noexcept {
  switch (kind) {
    case TeamChannel::teleop: return "TELEOP";
  }
  return {};
}

/// An LCM subscription pattern (LCM anchors it at both ends) that matches `kind`
/// for every robot, e.g. "COHORT/ROBOT/[0-9]+/STATUS".
constexpr std::string_view robot_channel_pattern(RobotChannel kind) noexcept {
  switch (kind) {
    case RobotChannel::perception: return "COHORT/ROBOT/[0-9]+/PERCEPTION";
    case RobotChannel::command: return "COHORT/ROBOT/[0-9]+/COMMAND";
    case RobotChannel::status: return "COHORT/ROBOT/[0-9]+/STATUS";
    case RobotChannel::heartbeat: return "COHORT/ROBOT/[0-9]+/HEARTBEAT";
    case RobotChannel::mission: return "COHORT/ROBOT/[0-9]+/MISSION";
  }
  return {};
}

/// An LCM subscription pattern that matches `kind` for every unit, e.g.
/// "COHORT/TEAM/[A-Za-z0-9_-]+/TELEOP".
constexpr std::string_view team_channel_pattern(TeamChannel kind) noexcept {
  switch (kind) {
    case TeamChannel::teleop: return "COHORT/TEAM/[A-Za-z0-9_-]+/TELEOP";
  }
  return {};
}

/// True when `name` can name a team channel: 1 to kMaxUnitNameLength characters,
/// each a letter, a digit, '_' or '-' (so it is neither a path separator nor a
/// regular-expression character in LCM's subscription patterns).
constexpr bool is_valid_unit_name(std::string_view name) noexcept {
  if (name.empty() || name.size() > kMaxUnitNameLength) return false;
  for (const char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

namespace detail {

/// Appends `text` at out[pos...]; false (nothing written) when it does not fit
/// with room left for the NUL.
constexpr bool append(std::span<char> out, std::size_t& pos, std::string_view text) noexcept {
  if (pos + text.size() + 1 > out.size()) return false;
  for (const char c : text) out[pos++] = c;
  return true;
}

/// Writes the NUL at `pos` and returns `pos`; on failure writes an empty string
/// (when there is room for one) and returns 0.
constexpr std::size_t finish(std::span<char> out, std::size_t pos, bool ok) noexcept {
  if (!ok) {
    if (!out.empty()) out[0] = '\0';
    return 0;
  }
  out[pos] = '\0';
  return pos;
}

}  // namespace detail

/// Writes "COHORT/ROBOT/<robot_id>/<KIND>" and a NUL into `out` and returns its
/// length (without the NUL). Returns 0 and writes "" when `robot_id` < 0 or the
/// name does not fit (a ChannelBuffer always fits). Never allocates.
constexpr std::size_t format_robot_channel(std::span<char> out, std::int32_t robot_id,
                                           RobotChannel kind) noexcept {
  if (robot_id < 0) return detail::finish(out, 0, false);
  // Digits of the id, least significant first.
  std::array<char, 10> digits{};
  std::size_t count = 0;
  std::uint32_t rest = static_cast<std::uint32_t>(robot_id);
  do {
    digits[count++] = static_cast<char>('0' + rest % 10U);
    rest /= 10U;
  } while (rest != 0U);
  std::array<char, 10> id_text{};
  for (std::size_t i = 0; i < count; ++i) id_text[i] = digits[count - 1 - i];

  std::size_t pos = 0;
  const bool ok = detail::append(out, pos, kRobotChannelPrefix) &&
                  detail::append(out, pos, std::string_view(id_text.data(), count)) &&
                  detail::append(out, pos, "/") && detail::append(out, pos, suffix(kind));
  return detail::finish(out, pos, ok);
}

/// Writes "COHORT/TEAM/<unit_name>/<KIND>" and a NUL into `out` and returns its
/// length (without the NUL). Returns 0 and writes "" when `unit_name` is not
/// is_valid_unit_name() or the name does not fit (a ChannelBuffer always fits).
/// The unit name is used as spelled (the CMDL script's UNIT declaration). Never allocates.
constexpr std::size_t format_team_channel(std::span<char> out, std::string_view unit_name,
                                          TeamChannel kind) noexcept {
  if (!is_valid_unit_name(unit_name)) return detail::finish(out, 0, false);
  std::size_t pos = 0;
  const bool ok = detail::append(out, pos, kTeamChannelPrefix) && detail::append(out, pos, unit_name) &&
                  detail::append(out, pos, "/") && detail::append(out, pos, suffix(kind));
  return detail::finish(out, pos, ok);
}

/// "COHORT/ROBOT/<robot_id>/<KIND>"; "" when `robot_id` < 0. Allocates: for setup.
inline std::string robot_channel(std::int32_t robot_id, RobotChannel kind) {
  ChannelBuffer buffer{};
  const std::size_t length = format_robot_channel(buffer, robot_id, kind);
  return std::string(buffer.data(), length);
}

/// "COHORT/TEAM/<unit_name>/<KIND>"; "" when `unit_name` is not valid. Allocates: for setup.
inline std::string team_channel(std::string_view unit_name, TeamChannel kind) {
  ChannelBuffer buffer{};
  const std::size_t length = format_team_channel(buffer, unit_name, kind);
  return std::string(buffer.data(), length);
}

/// A robot channel taken apart.
struct RobotChannelName {
  std::int32_t robot_id = -1;                    ///< >= 0 once parsed.
  RobotChannel kind = RobotChannel::perception;  ///< Which channel of the family.
};

/// A team channel taken apart; `unit_name` views the parsed text.
struct TeamChannelName {
  std::string_view unit_name;              ///< Points into the parsed channel name.
  TeamChannel kind = TeamChannel::teleop;  ///< Which channel of the family.
};

/// Takes apart a name that format_robot_channel makes, e.g. for a handler subscribed
/// with robot_channel_pattern(). nullopt for anything else: another prefix, an
/// unknown kind, an id with a sign, leading zeros or above the int32 range.
constexpr std::optional<RobotChannelName> parse_robot_channel(std::string_view channel) noexcept {
  if (!channel.starts_with(kRobotChannelPrefix)) return std::nullopt;
  channel.remove_prefix(kRobotChannelPrefix.size());
  const std::size_t slash = channel.find('/');
  if (slash == std::string_view::npos || slash == 0) return std::nullopt;
  const std::string_view id_text = channel.substr(0, slash);
  if (id_text.size() > 1 && id_text[0] == '0') return std::nullopt;
  std::int64_t id = 0;
  for (const char c : id_text) {
    if (c < '0' || c > '9') return std::nullopt;
    id = id * 10 + (c - '0');
    if (id > std::numeric_limits<std::int32_t>::max()) return std::nullopt;
  }
  const std::string_view kind_text = channel.substr(slash + 1);
  for (const RobotChannel kind : {RobotChannel::perception, RobotChannel::command, RobotChannel::status,
                                  RobotChannel::heartbeat, RobotChannel::mission}) {
    if (kind_text == suffix(kind)) return RobotChannelName{static_cast<std::int32_t>(id), kind};
  }
  return std::nullopt;
}

/// Takes apart a name that format_team_channel makes. nullopt for anything else:
/// another prefix, an invalid unit name, an unknown kind.
constexpr std::optional<TeamChannelName> parse_team_channel(std::string_view channel) noexcept {
  if (!channel.starts_with(kTeamChannelPrefix)) return std::nullopt;
  channel.remove_prefix(kTeamChannelPrefix.size());
  const std::size_t slash = channel.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const std::string_view unit = channel.substr(0, slash);
  if (!is_valid_unit_name(unit)) return std::nullopt;
  const std::string_view kind_text = channel.substr(slash + 1);
  for (const TeamChannel kind : {TeamChannel::teleop}) {
    if (kind_text == suffix(kind)) return TeamChannelName{unit, kind};
  }
  return std::nullopt;
}

}  // namespace cohort::lcmtypes
