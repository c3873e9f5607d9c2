#include "cohort/body/teammate_reports.hpp"

#include "cohort/lcmt_robot_status.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/runtime/lcm/convert.hpp"
#include "cohort/runtime/lcm/message_check.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <array>

namespace cohort::body {

TeammateReports::TeammateReports(::lcm::LCM& bus, const runtime::exec::Clock& clock) : clock_(clock) {
  bus.subscribe(std::string(lcmtypes::robot_channel_pattern(lcmtypes::RobotChannel::status)),
                &TeammateReports::on_status, this);
}

void TeammateReports::on_status(const ::lcm::ReceiveBuffer* rb, const std::string&) {
  lcmt_robot_status m;
  if (m.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0 || !runtime::lcm::refusal(m).empty())
    return void(++malformed_);
  if (m.loop.cycles <= 0) return;  // no step yet: its pose is not known (lcmt_robot_status)
  Report& r = latest_[m.robot_id];
  r.pose = runtime::lcm::from_message(m.pose);
  r.speed_mps = m.speed_mps;
  r.received_ns = clock_.now_ns();
}

void TeammateReports::fill(std::int32_t self_id, double max_age_s, runtime::Perception& out) const {
  const std::int64_t now = clock_.now_ns();
  std::array<runtime::TeammateReading, runtime::kMaxTeammates> found{};
  std::size_t n = 0;
  for (const auto& [id, r] : latest_) {
    const double age = static_cast<double>(now - r.received_ns) * 1e-9;
    if (id == self_id || age > max_age_s || n == found.size()) continue;
    runtime::TeammateReading& t = found[n++];
    t.id = id;
    t.offset_m = r.pose.position_m - out.pose.position_m;
    t.heading_rad = r.pose.heading_rad;
    t.speed_mps = r.speed_mps;
    t.age_s = age;
  }
  std::sort(found.begin(), found.begin() + static_cast<long>(n), [](const auto& a, const auto& b) {
    const double da = a.offset_m.squaredNorm(), db = b.offset_m.squaredNorm();
    return da != db ? da < db : a.id < b.id;
  });
  for (std::size_t i = 0; i < n; ++i) out.teammates.push_back(found[i]);
}

}  // namespace cohort::body
