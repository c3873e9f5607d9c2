#pragma once
/// Where a robot's link goes: its perceptions (simulator or driver -> robot) and its
/// commands (robot -> simulator or driver), the only traffic of every tick. On a udpm
/// URL "udpm://GROUP:PORT?OPTIONS" (the run's, for everything else) robot `id`'s link
/// is "udpm://GROUP:(PORT + 1 + id)?OPTIONS": LCM's udpm hands a socket every datagram
/// of its port, whatever the channel or the group, so a port of its own is what keeps
/// the n robots' perceptions from reaching every robot process (n^2 a tick).
/// docs/messages.md has the rule.

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace cohort::lcmtypes {

/// LCM's URL when none is given: $LCM_DEFAULT_URL, else LCM's own default.
inline std::string resolved_lcm_url(std::string_view url) {
  if (!url.empty()) return std::string(url);
  const char* env = std::getenv("LCM_DEFAULT_URL");
  return env != nullptr && *env != '\0' ? std::string(env) : std::string("udpm://239.255.76.67:7667");
}

/// Robot `robot_id`'s link URL on the run's `team_url` ("" is LCM's default) into
/// `*link`: the port 1 + robot_id above the run's. True with `*link` empty when the
/// URL is not udpm (memq://, ...): the link is then the run's own LCM. False when the
/// id is negative, the URL's port cannot be read, or the link's port is above 65535.
inline bool robot_link_url(std::string_view team_url, std::int32_t robot_id, std::string* link) {
  const std::string url = resolved_lcm_url(team_url);
  link->clear();
  constexpr std::string_view scheme = "udpm://";
  if (url.compare(0, scheme.size(), scheme) != 0) return true;
  if (robot_id < 0) return false;
  const std::size_t end = url.find('?', scheme.size());
  const std::size_t colon = url.rfind(':', end == std::string::npos ? std::string::npos : end);
  if (colon == std::string::npos || colon < scheme.size()) return false;
  const std::size_t digits_end = end == std::string::npos ? url.size() : end;
  if (digits_end == colon + 1 || digits_end - colon - 1 > 5) return false;
  long port = 0;
  for (std::size_t i = colon + 1; i < digits_end; ++i) {
    if (url[i] < '0' || url[i] > '9') return false;
    port = port * 10 + (url[i] - '0');
  }
  const long link_port = port + 1 + static_cast<long>(robot_id);
  if (port > 65535 || link_port > 65535) return false;
  *link = url.substr(0, colon + 1) + std::to_string(link_port) + url.substr(digits_end);
  return true;
}

}  // namespace cohort::lcmtypes
