#include "contact_counter.hpp"

#include <box2d/b2_contact.h>
#include <box2d/b2_fixture.h>

namespace cohort::sim {

void ContactCounter::BeginContact(b2Contact* contact) {
  const std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
  const std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
  std::vector<RobotBody>& robots = *robots_;
  if (a != 0 && b != 0) {
    ++robots[a - 1].robot_collisions;
    ++robots[b - 1].robot_collisions;
    ++robot_collisions_;
  } else if (a != 0 || b != 0) {
    ++robots[(a != 0 ? a : b) - 1].obstacle_collisions;
    ++obstacle_collisions_;
  }
}

}  // namespace cohort::sim
