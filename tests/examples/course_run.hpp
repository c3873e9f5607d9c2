#pragma once
// A team of generated controllers driving the course of testdata/hummer_course.ovl
// in the simulator (in process, fixed seed): one MOVETO per leg with the leg's
// formation, the next step sent when the unit's centre is near the leg's waypoint.
// Shared by the hummer_platoon and two_robots example tests.

#include "cohort/odl/find_point.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/runtime/formation/stations.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/sim/server/in_process_team.hpp"
#include "cohort/sim/server/scenario.hpp"
#include "cohort/sim/server/simulation.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace course {

using cohort::runtime::FormationShape;
using cohort::sim::Vec2;

/// What one leg of the course showed.
struct LegResult {
  bool arrived = false;
  double time_s = 0.0;            ///< How long the leg took.
  double mean_station_error_m = 0.0;  ///< Mean over the leg's settled samples of each robot's error.
  double max_station_error_m = 0.0;   ///< The worst settled sample.
  double sim_mean_formation_error_m = 0.0;  ///< The simulator's own measure, over this leg.
  std::size_t samples = 0;
};

class Team {
 public:
  /// `Agent` is a generated controller class (create(seed, &error), state()).
  template <typename Agent>
  static std::unique_ptr<Team> create(cohort::sim::VehicleKind vehicle, int robots, double spacing_m,
                                      std::vector<Agent*>* agents) {
    auto t = std::unique_ptr<Team>(new Team);
    cohort::support::Diagnostics diagnostics;
    REQUIRE(cohort::odl::load_overlay(std::string(COHORT_EXAMPLES_TESTDATA) + "/hummer_course.ovl", &t->overlay_,
                                           diagnostics));
    cohort::sim::ScenarioOptions options;
    options.robots = robots;
    options.vehicle = vehicle;
    options.robot_radius_m = vehicle == cohort::sim::VehicleKind::ackermann ? 2.0 : 1.0;
    options.start = "PP-Start";
    options.goal = "PP-Alpha";
    options.start_spacing_m = spacing_m;
    options.formation_spacing_m = spacing_m;
    options.seed = 7;
    std::string error;
    const auto config = cohort::sim::make_scenario(t->overlay_, options, &error);
    INFO(error);
    REQUIRE(config);
    t->simulation_ = cohort::sim::Simulation::create(t->overlay_, *config, &error);
    INFO(error);
    REQUIRE(t->simulation_);
    std::vector<std::unique_ptr<cohort::runtime::Controller>> controllers;
    for (auto id : t->simulation_->robot_ids()) {
      auto agent = Agent::create(options.seed + static_cast<std::uint64_t>(id), &error);
      INFO(error);
      REQUIRE(agent);
      if (agents != nullptr) agents->push_back(agent.get());
      controllers.push_back(std::move(agent));
    }
    t->team_ = std::make_unique<cohort::sim::InProcessTeam>(*t->simulation_, std::move(controllers));
    t->spacing_m_ = spacing_m;
    t->previous_ = t->point("PP-Start");
    return t;
  }

  cohort::sim::Simulation& simulation() { return *simulation_; }
  Vec2 point(const char* name) const { return *cohort::odl::find_point(overlay_, name); }

  Vec2 position(std::int32_t id) const {
    for (const auto& r : simulation_->state().robots)
      if (r.id == id) return r.pose.position_m;
    return Vec2::Zero();
  }
  Vec2 centre() const {
    Vec2 sum = Vec2::Zero();
    for (auto id : simulation_->robot_ids()) sum += position(id);
    return sum / static_cast<double>(simulation_->robot_ids().size());
  }

  /// The largest distance of a robot from its station: the unit-centred offsets of
  /// `shape` turned to `heading_rad`, about the unit's centre.
  double station_error_m(FormationShape shape, double heading_rad) const {
    const auto& ids = simulation_->robot_ids();
    double worst = 0.0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const Vec2 offset = cohort::runtime::station_offset(shape, ids.size(), i, spacing_m_);
      const Vec2 station = centre() + cohort::runtime::rotate(offset, heading_rad);
      worst = std::max(worst, (position(ids[i]) - station).norm());
    }
    return worst;
  }

  void step_to(cohort::runtime::MissionCommand command, const char* goal, FormationShape shape) {
    cohort::runtime::MissionStep m;
    m.step_index = ++step_index_;
    m.command = command;
    m.has_goal = goal != nullptr;
    if (goal != nullptr) m.goal_m = point(goal);
    m.formation = shape;
    m.reference = cohort::runtime::FormationReference::unit_center;
    for (auto id : simulation_->robot_ids()) m.unit_members.push_back(id);
    for (auto id : simulation_->robot_ids()) simulation_->set_mission(id, m);
  }

  /// Drives the leg to `goal` in `shape` until the centre is within `radius_m` of it
  /// (or `limit_s` passes). The formation is sampled once a second after `settle_s`
  /// into the leg, while the centre is farther than `radius_m` + spacing from the goal
  /// (along the leg's heading: from the previous waypoint to this one).
  LegResult leg(const char* goal, FormationShape shape, double radius_m, double settle_s, double limit_s) {
    step_to(cohort::runtime::MissionCommand::moveto, goal, shape);
    const auto& before = simulation_->metrics();
    const double sim_sum0 = before.mean_formation_error_m * static_cast<double>(before.formation_samples);
    const auto sim_n0 = before.formation_samples;
    const double start = before.time_s;
    const Vec2 target = point(goal);
    const double heading = cohort::runtime::direction_of(target - previous_);
    LegResult r;
    double sum = 0.0;
    std::uint64_t next_sample = 0;
    while (simulation_->metrics().time_s < start + limit_s) {
      team_->tick();
      const double t = simulation_->metrics().time_s - start;
      const double to_go = (centre() - target).norm();
      if (to_go < radius_m) {
        r.arrived = true;
        break;
      }
      if (t >= settle_s && t >= static_cast<double>(next_sample) && to_go > radius_m + spacing_m_) {
        const double e = station_error_m(shape, heading);
        sum += e;
        r.max_station_error_m = std::max(r.max_station_error_m, e);
        ++r.samples;
        next_sample = static_cast<std::uint64_t>(t) + 1;
      }
    }
    const auto& after = simulation_->metrics();
    r.time_s = after.time_s - start;
    r.mean_station_error_m = r.samples > 0 ? sum / static_cast<double>(r.samples) : 0.0;
    if (after.formation_samples > sim_n0)
      r.sim_mean_formation_error_m =
          (after.mean_formation_error_m * static_cast<double>(after.formation_samples) - sim_sum0) /
          static_cast<double>(after.formation_samples - sim_n0);
    previous_ = target;
    return r;
  }

  void run_for(double seconds) {
    const double end = simulation_->metrics().time_s + seconds;
    while (simulation_->metrics().time_s < end) team_->tick();
  }
  double fastest_mps() const {
    double v = 0;
    for (const auto& r : simulation_->state().robots) v = std::max(v, r.velocity_mps.norm());
    return v;
  }

 private:
  Team() = default;
  cohort::odl::Overlay overlay_;
  std::unique_ptr<cohort::sim::Simulation> simulation_;
  std::unique_ptr<cohort::sim::InProcessTeam> team_;
  double spacing_m_ = 25.0;
  int step_index_ = 0;
  Vec2 previous_ = Vec2::Zero();
};

/// Prints a leg's numbers (the test's output, not an assertion).
inline void report(const char* team, const char* leg, const LegResult& r) {
  std::printf("%s %-14s arrived %d in %6.1f s  station error mean %5.2f m max %5.2f m (%zu samples)  sim %5.2f m\n",
              team, leg, r.arrived ? 1 : 0, r.time_s, r.mean_station_error_m, r.max_station_error_m, r.samples,
              r.sim_mean_formation_error_m);
}

}  // namespace course
