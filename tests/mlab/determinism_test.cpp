// Determinism, pinned: Cohort's demo mission (missions/dogleg) run in process by mlab's
// library, as `mlab run --inproc missions/dogleg` runs it, must give one trajectory hash,
// written here as a literal (as Box2D's determinism test pins its own). Every build
// compiles with -ffp-contract=off (cmake/CohortFloatingPoint.cmake), so the hash is the
// same on every machine and compiler; a change that moves any robot by any amount fails
// here instead of drifting silently.

#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/run/sim_run.hpp"
#include "cohort/support/diagnostic.hpp"
#include "scouts.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>

using namespace cohort;

namespace {

// missions/dogleg, seed 1, in process: what `mlab run --inproc missions/dogleg` prints as
// "trajectory hash", and the ticks the mission takes.
constexpr std::uint64_t kDoglegTrajectoryHash = 0x689dfafbfa4e7432;
constexpr std::uint64_t kDoglegTicks = 4493;

const std::string kDogleg = std::string(COHORT_MISSIONS_DIR) + "/dogleg";

std::string hex(std::uint64_t v) {
  char text[32];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(v));
  return text;
}

mlab::Plan load(const std::string& path, support::Diagnostics& diags) {
  mlab::Plan plan;
  const bool ok = mlab::load_plan(path, &plan, diags);
  INFO(diags.render());
  REQUIRE(ok);
  return plan;
}

// Runs `plan` as mlab run --inproc does with its default options: the scouts in process, seed 1.
mlab::RunResult run_in_process(const mlab::Plan& plan) {
  mlab::SimRunOptions options;
  options.inproc = true;
  options.quiet = true;
  options.default_controller = &generated::scout::make_controller;
  options.kinds.assign(plan.kinds.size(), mlab::ResolvedKind{"", true});
  const std::atomic<bool> stop{false};
  std::ostringstream out, err;
  mlab::RunResult result;
  std::string error;
  const bool ran = mlab::run_in_simulator(plan, options, stop, out, err, &result, &error);
  INFO(error << err.str());
  REQUIRE(ran);
  return result;
}

}  // namespace

TEST_CASE("the demo mission loads with no diagnostic at all") {
  support::Diagnostics diags;
  const mlab::Plan plan = load(kDogleg, diags);
  INFO(diags.render());
  CHECK(diags.all().empty());
  CHECK(plan.robots.size() == 4);
  CHECK(plan.steps.size() == 6);
}

TEST_CASE("the demo mission's trajectory hash is the pinned value") {
  support::Diagnostics diags;
  const mlab::RunResult result = run_in_process(load(kDogleg, diags));
  REQUIRE(result.completed);
  CHECK(result.obstacle_collisions == 0);
  CHECK(result.robot_collisions == 0);
  INFO("missions/dogleg run in process now gives trajectory hash " << hex(result.trajectory_hash) << " in "
       << result.ticks << " ticks; pinned: " << hex(kDoglegTrajectoryHash) << " in " << kDoglegTicks << " ticks.\n"
       << "A change moved a robot. If it is meant to (a robot, schema, sensor, world or mission change), set "
          "kDoglegTrajectoryHash and kDoglegTicks in tests/mlab/determinism_test.cpp to the new values in the same "
          "commit, and say in its message why the trajectory changed. If it is not meant to, the change broke "
          "behaviour or determinism: find out why before going on.");
  CHECK(result.trajectory_hash == kDoglegTrajectoryHash);
  CHECK(result.ticks == kDoglegTicks);
}
