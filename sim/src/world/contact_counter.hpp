#pragma once
// Private: counts contacts as Box2D reports them beginning. A robot's fixtures carry
// user data (robot slot + 1); static fixtures carry 0.

#include "cohort/sim/world_state.hpp"

#include <box2d/b2_world_callbacks.h>

#include <cstdint>

namespace cohort::sim {

class ContactCounter final : public b2ContactListener {
 public:
  /// `robots` is the state whose per-robot counters rise; it must outlive the counter
  /// (the vector may grow between steps: it is indexed afresh at every contact).
  explicit ContactCounter(std::vector<RobotBody>* robots) : robots_(robots) {}

  void BeginContact(b2Contact* contact) override;

  std::uint64_t robot_collisions() const { return robot_collisions_; }
  std::uint64_t obstacle_collisions() const { return obstacle_collisions_; }

 private:
  std::vector<RobotBody>* robots_;
  std::uint64_t robot_collisions_ = 0;
  std::uint64_t obstacle_collisions_ = 0;
};

}  // namespace cohort::sim
