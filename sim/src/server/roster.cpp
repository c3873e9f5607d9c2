#include "cohort/sim/server/roster.hpp"

#include <algorithm>

namespace cohort::sim {

Roster::Entry* Roster::lookup(std::int32_t id) {
  for (auto& e : entries_)
    if (e.id == id) return &e;
  return nullptr;
}

const Roster::Entry* Roster::find(std::int32_t id) const {
  for (const auto& e : entries_)
    if (e.id == id) return &e;
  return nullptr;
}

void Roster::expect(std::int32_t id) {
  if (lookup(id) != nullptr) return;
  Entry e;
  e.id = id;
  entries_.push_back(e);
}

void Roster::on_presence(std::int32_t id) {
  Entry* e = lookup(id);
  if (e != nullptr && e->liveness == RobotLiveness::expected) e->liveness = RobotLiveness::alive;
}

void Roster::on_death(std::int32_t id, const std::string& reason) {
  Entry* e = lookup(id);
  if (e == nullptr || e->liveness == RobotLiveness::lost) return;
  e->liveness = RobotLiveness::lost;
  e->lost_reason = reason;
}

bool Roster::on_command(std::int32_t id, std::uint64_t tick) {
  Entry* e = lookup(id);
  if (e == nullptr || tick != tick_ || e->liveness == RobotLiveness::lost) return false;
  e->answered = true;
  e->consecutive_misses = 0;
  if (e->liveness != RobotLiveness::alive) e->liveness = RobotLiveness::alive;
  return true;
}

void Roster::begin_tick(std::uint64_t tick) {
  tick_ = tick;
  for (auto& e : entries_) e.answered = false;
}

bool Roster::tick_complete() const {
  return std::all_of(entries_.begin(), entries_.end(),
                     [](const Entry& e) { return e.answered || e.liveness == RobotLiveness::lost; });
}

int Roster::end_tick_timeout() {
  int missed = 0;
  for (auto& e : entries_) {
    if (e.answered || e.liveness == RobotLiveness::lost) continue;
    ++missed;
    ++e.missed_ticks;
    if (++e.consecutive_misses >= config_.lost_after_misses) {
      e.liveness = RobotLiveness::lost;
      e.lost_reason = "no command for " + std::to_string(e.consecutive_misses) + " ticks";
    } else {
      e.liveness = RobotLiveness::unresponsive;
    }
  }
  return missed;
}

bool Roster::all_present() const {
  return std::none_of(entries_.begin(), entries_.end(),
                      [](const Entry& e) { return e.liveness == RobotLiveness::expected; });
}

std::size_t Roster::count(RobotLiveness liveness) const {
  return static_cast<std::size_t>(std::count_if(entries_.begin(), entries_.end(),
                                                [&](const Entry& e) { return e.liveness == liveness; }));
}

}  // namespace cohort::sim
