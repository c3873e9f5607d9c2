#include "cohort/runtime/formation/formation_position.hpp"

#include "cohort/runtime/formation/stations.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

namespace cohort::runtime {
namespace {

// World position of robot `id` as this robot knows it, if it does.
std::optional<Vec2> member_position(std::int32_t id, const Perception& p) {
  if (id == p.robot_id) return p.pose.position_m;
  for (const auto& t : p.teammates)
    if (t.id == id) return p.pose.position_m + t.offset_m;
  return std::nullopt;
}

}  // namespace

bool validate(const FormationConfig& config, std::size_t unit_size, std::string* error) {
  if (!validate_formation(config.shape, unit_size, config.spacing_m, error)) return false;
  if (!(config.slop_m > 0.0) || !std::isfinite(config.slop_m)) {
    if (error) {
      std::ostringstream msg;
      msg << "formation.slop_m = " << config.slop_m << ": must be > 0";
      *error = msg.str();
    }
    return false;
  }
  return true;
}

void collect_unit_members(const Perception& p, BoundedList<std::int32_t, kMaxUnitMembers>& members) {
  members.clear();
  if (!p.mission.unit_members.empty()) {
    for (auto id : p.mission.unit_members) members.push_back(id);
    return;
  }
  members.push_back(p.robot_id);
  for (const auto& t : p.teammates)
    if (t.id != p.robot_id && std::find(members.begin(), members.end(), t.id) == members.end())
      members.push_back(t.id);
  std::sort(members.begin(), members.end());
}

Vec2 unit_mean_position(std::span<const std::int32_t> members, const Perception& p) {
  Vec2 sum = Vec2::Zero();
  std::size_t seen = 0;
  for (auto id : members) {
    if (auto pos = member_position(id, p)) {
      sum += *pos;
      ++seen;
    }
  }
  return seen == 0 ? p.pose.position_m : Vec2(sum / static_cast<double>(seen));
}

FormationPosition detect_formation_position(const FormationConfig& config, std::span<const std::int32_t> members,
                                            const Perception& p, double heading_rad) {
  FormationPosition out;
  out.heading_rad = std::isfinite(heading_rad) ? heading_rad : 0.0;
  const std::size_t n = members.size();
  const auto self = std::find(members.begin(), members.end(), p.robot_id);
  if (config.shape == FormationShape::none || n < 2 || self == members.end() || !(config.spacing_m > 0.0))
    return out;
  out.index = static_cast<std::size_t>(self - members.begin());
  const double theta = out.heading_rad;
  const Vec2 own_offset = rotate(station_offset(config.shape, n, out.index, config.spacing_m), theta);

  // Station of member `j` hangs off that member's known position.
  auto hang_off = [&](std::size_t j) -> bool {
    const auto pos = member_position(members[j], p);
    if (!pos) return false;
    out.reference_m = *pos;
    out.station_m = *pos + own_offset - rotate(station_offset(config.shape, n, j, config.spacing_m), theta);
    out.members_seen = 1;
    out.has_station = true;
    return true;
  };

  switch (config.reference) {
    case FormationReference::unit_center: {
      Vec2 sum = Vec2::Zero();
      for (std::size_t j = 0; j < n; ++j) {
        if (auto pos = member_position(members[j], p)) {
          sum += *pos - rotate(station_offset(config.shape, n, j, config.spacing_m), theta);
          ++out.members_seen;
        }
      }
      // The robot itself is always seen, so members_seen >= 1.
      out.reference_m = sum / static_cast<double>(out.members_seen);
      out.station_m = out.reference_m + own_offset;
      out.has_station = true;
      break;
    }
    case FormationReference::leader:
      if (out.index != 0) hang_off(0);
      break;
    case FormationReference::neighbor:
      if (out.index != 0) hang_off(out.index - 1);
      break;
  }
  return out;
}

bool in_formation(const FormationConfig& config, const FormationPosition& position, const Vec2& robot_m) {
  if (!position.has_station) return true;
  return (position.station_m - robot_m).norm() <= config.slop_m;
}

double FormationHeading::update(const Vec2& from_m, const Vec2& goal_m, double hold_distance_m) {
  const Vec2 d = goal_m - from_m;
  if (is_finite(d) && d.norm() > hold_distance_m) heading_rad_ = std::atan2(d.y(), d.x());
  return heading_rad_;
}

}  // namespace cohort::runtime
