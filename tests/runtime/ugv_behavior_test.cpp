// The UGV course-driving behaviors: swept paths, steer-to-goal, avoid-obstacles-steer,
// goal-speed and obstacle-speed.
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/ugv/avoid_obstacles_steer.hpp"
#include "cohort/runtime/ugv/goal_speed.hpp"
#include "cohort/runtime/ugv/hold_steer.hpp"
#include "cohort/runtime/ugv/obstacle_speed.hpp"
#include "cohort/runtime/ugv/speed_arbiter.hpp"
#include "cohort/runtime/ugv/steer_to_goal.hpp"
#include "cohort/runtime/ugv/swept_path.hpp"
#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

using namespace cohort::runtime;
using namespace cohort::runtime::ugv;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// First arc length at which the path comes within `clearance` of `p`, by walking the
// path in 0.1 mm steps: an independent check of the closed form.
std::optional<double> sampled_contact(double curvature, const Vec2& p, double clearance, double lookahead) {
  constexpr double step = 1e-4;
  const auto steps = static_cast<int>(std::ceil(lookahead / step));
  for (int i = 0; i <= steps; ++i) {
    const double s = std::min(lookahead, i * step);
    if ((path_point_m(curvature, s) - p).norm() <= clearance) return s;
  }
  return std::nullopt;
}

ObstacleReading obstacle(double x, double y, double radius) {
  ObstacleReading o;
  o.offset_m = Vec2(x, y);
  o.radius_m = radius;
  return o;
}

// Nine arcs, 8 degrees apart, over the Hummer's +-32.
SteeringArcs nine_arcs() { return SteeringArcs({9, kHummerMaxSteerRad}); }

}  // namespace

TEST_CASE("swept path follows the circle of curvature tan(steer) / wheelbase") {
  CHECK(path_curvature_per_m(0.0, 3.3) == 0.0);
  CHECK(path_curvature_per_m(kPi / 4.0, 2.0) == Approx(0.5).epsilon(1e-15));
  CHECK(path_curvature_per_m(-kPi / 4.0, 2.0) == Approx(-0.5).epsilon(1e-15));
  const Vec2 straight = path_point_m(0.0, 7.0);
  CHECK(straight.x() == 7.0);
  CHECK(straight.y() == 0.0);
  const Vec2 quarter_left = path_point_m(0.1, 10.0 * kPi / 2.0);  // radius 10
  CHECK(quarter_left.x() == Approx(10.0).epsilon(1e-14));
  CHECK(quarter_left.y() == Approx(10.0).epsilon(1e-14));
  const Vec2 half_left = path_point_m(0.1, 10.0 * kPi);
  CHECK(half_left.x() == Approx(0.0).margin(1e-12));
  CHECK(half_left.y() == Approx(20.0).epsilon(1e-14));
  const Vec2 quarter_right = path_point_m(-0.1, 10.0 * kPi / 2.0);
  CHECK(quarter_right.x() == Approx(10.0).epsilon(1e-14));
  CHECK(quarter_right.y() == Approx(-10.0).epsilon(1e-14));
}

TEST_CASE("swept path contact on a straight path is where the clearance circle is entered") {
  CHECK(*first_contact_m(0.0, Vec2(10, 0), 2.5, 15.0) == 7.5);
  CHECK(*first_contact_m(0.0, Vec2(10, 2), 2.5, 15.0) == Approx(8.5).epsilon(1e-15));  // 10 - sqrt(6.25 - 4)
  CHECK(*first_contact_m(0.0, Vec2(10, -2), 2.5, 15.0) == Approx(8.5).epsilon(1e-15));
  CHECK(*first_contact_m(0.0, Vec2(10, 2.5), 2.5, 15.0) == 10.0);  // grazing
  CHECK_FALSE(first_contact_m(0.0, Vec2(10, 2.501), 2.5, 15.0));
  CHECK(*first_contact_m(0.0, Vec2(17.5, 0), 2.5, 15.0) == 15.0);  // exactly at the lookahead
  CHECK_FALSE(first_contact_m(0.0, Vec2(17.501, 0), 2.5, 15.0));
  CHECK_FALSE(first_contact_m(0.0, Vec2(-10, 0), 2.5, 15.0));  // behind
  CHECK(*first_contact_m(0.0, Vec2(1, 1), 2.5, 15.0) == 0.0);    // already within
  CHECK(*first_contact_m(0.0, Vec2(0, 0), 0.0, 15.0) == 0.0);    // on top of the robot
}

TEST_CASE("swept path contact on a circle is closed-form exact") {
  // Radius 10 left turn; obstacle at the top of the circle (0, 20), clearance 1: the
  // chord 2 r sin(a / 2) = 1 before the half circle.
  const double want = (kPi - 2.0 * std::asin(0.05)) * 10.0;
  const std::optional<double> s = first_contact_m(0.1, Vec2(0, 20), 1.0, 40.0);
  REQUIRE(s);
  CHECK(*s == Approx(want).epsilon(1e-12));
  CHECK((path_point_m(0.1, *s) - Vec2(0, 20)).norm() == Approx(1.0).epsilon(1e-12));
  // The mirror image for a right turn.
  CHECK(*first_contact_m(-0.1, Vec2(0, -20), 1.0, 40.0) == Approx(want).epsilon(1e-12));
  // Out of reach of the lookahead.
  CHECK_FALSE(first_contact_m(0.1, Vec2(0, 20), 1.0, want - 1e-6));
  // The far side of the circle is never reached on the near side's turn.
  CHECK_FALSE(first_contact_m(-0.1, Vec2(0, 20), 1.0, 40.0));
  // An obstacle on the turn centre: touched only if the clearance covers the radius.
  CHECK_FALSE(first_contact_m(0.1, Vec2(0, 10), 9.5, 100.0));
  CHECK(*first_contact_m(0.1, Vec2(0, 10), 10.5, 100.0) == 0.0);
}

TEST_CASE("swept path contact agrees with walking the path") {
  const std::vector<double> curvatures{0.19, 0.05, 0.004, 1e-9, -0.012, -0.08, -0.19};
  const std::vector<Vec2> points{Vec2(10, 0), Vec2(8, 3), Vec2(4, -5), Vec2(2, 6), Vec2(12, -1), Vec2(-3, 1)};
  for (double k : curvatures) {
    for (const Vec2& p : points) {
      INFO("curvature " << k << " point " << p.x() << "," << p.y());
      const std::optional<double> got = first_contact_m(k, p, 2.6, 15.0);
      const std::optional<double> want = sampled_contact(k, p, 2.6, 15.0);
      REQUIRE(got.has_value() == want.has_value());
      if (got) CHECK(*got == Approx(*want).margin(2e-4));
    }
  }
}

TEST_CASE("swept path contact is finite or absent for degenerate input") {
  CHECK_FALSE(first_contact_m(kNaN, Vec2(10, 0), 2.5, 15.0));
  CHECK_FALSE(first_contact_m(0.1, Vec2(kNaN, 0), 2.5, 15.0));
  CHECK_FALSE(first_contact_m(0.1, Vec2(10, 0), kNaN, 15.0));
  CHECK_FALSE(first_contact_m(0.1, Vec2(10, 0), 2.5, -1.0));
  CHECK(*first_contact_m(0.0, Vec2(10, 0), -3.0, 15.0) == 10.0);  // negative clearance taken as 0
  // A curvature so small it is a straight line gives the straight answer.
  CHECK(*first_contact_m(1e-15, Vec2(10, 0), 2.5, 15.0) == Approx(7.5).epsilon(1e-12));
  // Either side of the switch from the straight to the circle formulas (|k| * reach
  // = 1e-8, reach = 15 + |p| + 2.5 here) the answers agree.
  const double straight = 10.0 - std::sqrt(2.5 * 2.5 - 1.0);
  CHECK(*first_contact_m(3e-10, Vec2(10, 1), 2.5, 15.0) == Approx(straight).margin(1e-6));
  CHECK(*first_contact_m(5e-10, Vec2(10, 1), 2.5, 15.0) == Approx(straight).margin(1e-6));
  CHECK(*first_contact_m(-5e-10, Vec2(10, 1), 2.5, 15.0) == Approx(straight).margin(1e-6));
}

TEST_CASE("steer-to-goal votes the wrapped, clipped direction to the goal") {
  const SteerToGoalConfig config{0.7, 0.05};
  const SteerToGoalResult r = steer_to_goal(config, Pose2{Vec2(0, 0), 0.0}, Vec2(10, 10), 1.5);
  CHECK(r.goal_direction_rad == Approx(kPi / 4.0).epsilon(1e-15));
  CHECK(r.steer_rad == Approx(kPi / 4.0).epsilon(1e-15));
  CHECK(r.distance_m == Approx(std::sqrt(200.0)).epsilon(1e-15));
  CHECK(r.vote.centre_rad == r.steer_rad);
  CHECK(r.vote.value == 1.0);
  CHECK(r.vote.weight == 0.7);
  CHECK(r.vote.sigma_rad == 0.05);
  CHECK(steer_to_goal(config, Pose2{Vec2(0, 0), 0.0}, Vec2(10, 10), kHummerMaxSteerRad).steer_rad ==
        kHummerMaxSteerRad);
  CHECK(steer_to_goal(config, Pose2{Vec2(0, 0), 0.0}, Vec2(10, -10), kHummerMaxSteerRad).steer_rad ==
        -kHummerMaxSteerRad);
  // Heading 170, goal at -170: +20 (left), not -340.
  const Vec2 goal = 10.0 * unit_vector(deg_to_rad(-170.0));
  CHECK(steer_to_goal(config, Pose2{Vec2(0, 0), deg_to_rad(170.0)}, goal, 1.5).steer_rad ==
        Approx(deg_to_rad(20.0)).epsilon(1e-12));
  // Straight behind wraps to -180 and clips to a hard right.
  CHECK(steer_to_goal(config, Pose2{Vec2(0, 0), 0.0}, Vec2(-10, 0), 0.5).steer_rad == -0.5);
}

TEST_CASE("steer-to-goal on the goal votes no preference and stays finite") {
  TurnArbiter arbiter;
  const SteerToGoalResult r = steer_to_goal(SteerToGoalConfig{}, Pose2{Vec2(3, 4), 1.0}, Vec2(3, 4), arbiter);
  CHECK(r.at_goal);
  CHECK(r.steer_rad == 0.0);
  CHECK(r.vote.value == 0.0);
  CHECK(arbiter.accepted_votes() == 1);
  CHECK(arbiter.decide().vote == 0.0);
  const SteerToGoalResult bad = steer_to_goal(SteerToGoalConfig{}, Pose2{Vec2(3, 4), kNaN}, Vec2(0, 0), arbiter);
  CHECK_FALSE(bad.input_valid);
  CHECK(bad.steer_rad == 0.0);
  CHECK(arbiter.accepted_votes() == 1);
}

TEST_CASE("steer-to-goal casts a Gaussian vote on the arbiter at its steering angle") {
  auto arbiter = TurnArbiter::create({5, 0.4, 0.0, false}, nullptr);
  REQUIRE(arbiter);
  const Vec2 goal = 10.0 * unit_vector(-0.2);
  const SteerToGoalResult r = steer_to_goal(SteerToGoalConfig{2.0, 0.2}, Pose2{Vec2(0, 0), 0.0}, goal, *arbiter);
  CHECK(r.steer_rad == Approx(-0.2).epsilon(1e-14));
  CHECK(arbiter->totals()[1] == Approx(2.0).epsilon(1e-12));
  CHECK(arbiter->totals()[2] == Approx(2.0 * std::exp(-0.5)).epsilon(1e-12));
  CHECK(arbiter->decide().arc_index == 1);
}

TEST_CASE("avoid-obstacles-steer blocks the arcs that hit an obstacle straight ahead") {
  const AvoidObstaclesSteerConfig config;  // wheelbase 3.3, half width 1.1, margin 0.5, lookahead 15
  const SteeringArcs arcs = nine_arcs();
  const std::vector<ObstacleReading> obstacles{obstacle(10, 0, 1.0)};
  const AvoidObstaclesSteerResult r = avoid_obstacles_steer(config, Pose2{Vec2(5, 5), 0.0}, obstacles, arcs);
  REQUIRE(r.votes.count == 9);
  CHECK(r.votes.weight == 2.0);
  // Straight ahead: clearance 1 + 1.1 + 0.5 = 2.6, contact at 10 - 2.6 = 7.4 m.
  CHECK(r.contact_m[4] == Approx(7.4).epsilon(1e-12));
  CHECK(r.votes.values[4] == Approx(-(1.0 - 7.4 / 15.0)).epsilon(1e-12));
  // +-8 degrees still hit it, later; +-16 and beyond pass clear.
  CHECK(r.blocked_arcs == 3);
  for (std::size_t k : {3u, 5u}) {
    INFO("arc " << k);
    const double curvature = path_curvature_per_m(arcs.angle_rad(k), 3.3);
    const std::optional<double> walked = sampled_contact(curvature, Vec2(10, 0), 2.6, 15.0);
    REQUIRE(walked);
    CHECK(r.contact_m[k] == Approx(*walked).margin(2e-4));
    CHECK(r.contact_m[k] > 7.4);
    CHECK(r.votes.values[k] == Approx(-(1.0 - r.contact_m[k] / 15.0)).epsilon(1e-12));
  }
  CHECK(r.votes.values[3] == Approx(r.votes.values[5]).epsilon(1e-12));
  for (std::size_t k : {0u, 1u, 2u, 6u, 7u, 8u}) {
    INFO("arc " << k);
    CHECK(r.votes.values[k] == 0.0);
    CHECK(r.contact_m[k] == 15.0);
  }
}

TEST_CASE("avoid-obstacles-steer turns world-aligned offsets into the robot's frame") {
  const AvoidObstaclesSteerConfig config;
  const SteeringArcs arcs = nine_arcs();
  // Heading north, obstacle 10 m north: straight ahead, as above.
  const std::vector<ObstacleReading> north{obstacle(0, 10, 1.0)};
  const AvoidObstaclesSteerResult r = avoid_obstacles_steer(config, Pose2{Vec2(0, 0), kPi / 2.0}, north, arcs);
  CHECK(r.contact_m[4] == Approx(7.4).epsilon(1e-12));
  CHECK(r.blocked_arcs == 3);
  // Heading east, the same obstacle is 90 degrees to the left: out of reach of
  // every arc within 15 m except the hardest left turns.
  const AvoidObstaclesSteerResult east = avoid_obstacles_steer(config, Pose2{Vec2(0, 0), 0.0}, north, arcs);
  CHECK(east.votes.values[4] == 0.0);
  CHECK(east.votes.values[0] == 0.0);
}

TEST_CASE("avoid-obstacles-steer leaves the clear side free") {
  const AvoidObstaclesSteerConfig config;
  const SteeringArcs arcs = nine_arcs();
  // Ahead and to the left: clearance 0.5 + 1.1 + 0.5 = 2.1, 3 m left of the straight path.
  const std::vector<ObstacleReading> obstacles{obstacle(8, 3, 0.5)};
  const AvoidObstaclesSteerResult r = avoid_obstacles_steer(config, Pose2{}, obstacles, arcs);
  for (std::size_t k = 0; k <= 4; ++k) {
    INFO("arc " << k);
    CHECK(r.votes.values[k] == 0.0);
  }
  CHECK(r.votes.values[5] < 0.0);  // +8 degrees bends into it
  CHECK(r.blocked_arcs >= 1);
  for (std::size_t k = 5; k < 9; ++k) {
    INFO("arc " << k);
    const double curvature = path_curvature_per_m(arcs.angle_rad(k), 3.3);
    const std::optional<double> walked = sampled_contact(curvature, Vec2(8, 3), 2.1, 15.0);
    CHECK(walked.has_value() == (r.votes.values[k] < 0.0));
    if (walked) CHECK(r.contact_m[k] == Approx(*walked).margin(2e-4));
  }
}

TEST_CASE("avoid-obstacles-steer takes the nearest contact over several obstacles") {
  const AvoidObstaclesSteerConfig config;
  const SteeringArcs arcs = nine_arcs();
  const std::vector<ObstacleReading> obstacles{obstacle(12, 0, 1.0), obstacle(6, 0, 0.4), obstacle(14, 0, 3.0)};
  const AvoidObstaclesSteerResult r = avoid_obstacles_steer(config, Pose2{}, obstacles, arcs);
  CHECK(r.contact_m[4] == Approx(6.0 - 2.0).epsilon(1e-12));  // 0.4 + 1.1 + 0.5
}

TEST_CASE("avoid-obstacles-steer with no obstacles, or one on top of the robot, stays finite") {
  const AvoidObstaclesSteerConfig config;
  const SteeringArcs arcs = nine_arcs();
  const AvoidObstaclesSteerResult none = avoid_obstacles_steer(config, Pose2{}, {}, arcs);
  CHECK(none.blocked_arcs == 0);
  for (std::size_t k = 0; k < 9; ++k) CHECK(none.votes.values[k] == 0.0);
  const std::vector<ObstacleReading> on_top{obstacle(0, 0, 0.0)};
  const AvoidObstaclesSteerResult all = avoid_obstacles_steer(config, Pose2{}, on_top, arcs);
  CHECK(all.blocked_arcs == 9);
  for (std::size_t k = 0; k < 9; ++k) {
    CHECK(all.votes.values[k] == -1.0);
    CHECK(all.contact_m[k] == 0.0);
  }
}

TEST_CASE("held clearance is the whole clearance outside it, touching inside it, and a quarter less once touching") {
  // Touching at 3, margin 1: the clearance is 4.
  CHECK(held_clearance_m(5.0, 3.0, 1.0) == 4.0);
  CHECK(held_clearance_m(4.0, 3.0, 1.0) == 4.0);  // on the edge: still outside
  CHECK(held_clearance_m(3.5, 3.0, 1.0) == 3.0);  // inside the margin: not nearer than touching
  CHECK(held_clearance_m(3.0, 3.0, 1.0) == 2.0);  // touching: 3 - 4 / 4
  CHECK(held_clearance_m(2.0, 3.0, 1.0) == 1.0);
  CHECK(held_clearance_m(0.5, 3.0, 1.0) == 0.0);
  CHECK(held_clearance_m(0.0, 3.0, 1.0) == 0.0);
  // A wide margin: a quarter of the clearance is less than the margin.
  CHECK(held_clearance_m(9.0, 2.0, 8.0) == 6.5);
}

TEST_CASE("avoid-obstacles-steer inside an obstacle's clearance frees the arcs that lead away and blocks the way in") {
  const AvoidObstaclesSteerConfig config;  // half width 1.1, margin 0.5: clearance radius + 1.6
  const SteeringArcs arcs = nine_arcs();    // arc 0 is the hardest right, 8 the hardest left
  // A teammate (radius 2) 2 m away, 30 degrees to the left: the bodies overlap, and
  // the held clearance is 2 - 3.6 / 4 = 1.1.
  const double bearing = 30.0 * kPi / 180.0;
  const std::vector<ObstacleReading> left{obstacle(2.0 * std::cos(bearing), 2.0 * std::sin(bearing), 2.0)};
  const AvoidObstaclesSteerResult r = avoid_obstacles_steer(config, Pose2{}, left, arcs);
  CHECK(r.votes.values[0] == 0.0);   // hard right: away
  CHECK(r.votes.values[4] < -0.9);   // straight: into it at once
  CHECK(r.votes.values[8] < -0.9);   // hard left: the same
  // Straight ahead and inside: every arc leads in.
  const std::vector<ObstacleReading> ahead{obstacle(2.0, 0.0, 2.0)};
  CHECK(avoid_obstacles_steer(config, Pose2{}, ahead, arcs).blocked_arcs == 9);
  // Behind and inside: nothing is blocked.
  const std::vector<ObstacleReading> behind{obstacle(-2.0, 0.0, 2.0)};
  CHECK(avoid_obstacles_steer(config, Pose2{}, behind, arcs).blocked_arcs == 0);
  // Inside the margin only (3.4 m: touching at 3.1): a path may not come nearer
  // than touching, so straight at it is blocked where the bodies would meet.
  const std::vector<ObstacleReading> margin{obstacle(3.4, 0.0, 2.0)};
  const AvoidObstaclesSteerResult m = avoid_obstacles_steer(config, Pose2{}, margin, arcs);
  CHECK(m.contact_m[4] == Approx(0.3).epsilon(1e-12));
}

TEST_CASE("two Hummers stopped inside each other's clearance each have a way out at speed") {
  // Where the corpus democ left two emulated Hummers for good before the clearance
  // was held: (558, 88.3) heading 37.2 and (558, 90.9) heading -177.6 degrees, 2.6 m
  // apart, each 2 m in radius (touching at 3.1), avoid_robots' margin 1 m.
  AvoidObstaclesSteerConfig steer;
  steer.margin_m = 1.0;
  ObstacleSpeedConfig speed;
  speed.margin_m = 1.0;
  const SteeringArcs arcs = nine_arcs();
  const Pose2 a{Vec2(558.0, 88.3), 37.2 * kPi / 180.0}, b{Vec2(558.0, 90.9), -177.6 * kPi / 180.0};
  for (const auto& [self, other] : {std::pair{a, b}, std::pair{b, a}}) {
    const std::vector<ObstacleReading> teammate{obstacle(other.position_m.x() - self.position_m.x(),
                                                         other.position_m.y() - self.position_m.y(), 2.0)};
    const AvoidObstaclesSteerResult r = avoid_obstacles_steer(steer, self, teammate, arcs);
    std::size_t free_arc = arcs.count();
    for (std::size_t k = 0; k < arcs.count(); ++k)
      if (r.votes.values[k] == 0.0) free_arc = k;
    REQUIRE(free_arc < arcs.count());
    CHECK(obstacle_speed(speed, self, arcs.angle_rad(free_arc), teammate, 5.0).speed_vote_mps == 5.0);
  }
}

TEST_CASE("avoid-obstacles-steer skips non-finite readings and counts them") {
  const AvoidObstaclesSteerConfig config;
  const SteeringArcs arcs = nine_arcs();
  const std::vector<ObstacleReading> obstacles{obstacle(kNaN, 0, 1.0), obstacle(10, 0, kNaN), obstacle(10, 0, 1.0),
                                               obstacle(10, 0, -5.0)};
  const AvoidObstaclesSteerResult r = avoid_obstacles_steer(config, Pose2{}, obstacles, arcs);
  CHECK(r.ignored_obstacles == 2);
  CHECK(r.contact_m[4] == Approx(7.4).epsilon(1e-12));
  const AvoidObstaclesSteerResult lost = avoid_obstacles_steer(config, Pose2{Vec2(0, 0), kNaN}, obstacles, arcs);
  CHECK(lost.ignored_obstacles == 4);
  CHECK(lost.blocked_arcs == 0);
}

TEST_CASE("avoid-obstacles-steer with steer-to-goal drives around an obstacle in the way") {
  TurnArbiter arbiter;  // defaults: 30 arcs, smoothing 1 arc, interpolation
  const std::vector<ObstacleReading> obstacles{obstacle(10, 0, 1.0)};
  const Pose2 robot{Vec2(0, 0), 0.0};
  steer_to_goal(SteerToGoalConfig{}, robot, Vec2(50, 0), arbiter);
  const AvoidObstaclesSteerResult avoid = avoid_obstacles_steer(AvoidObstaclesSteerConfig{}, robot, obstacles, arbiter);
  REQUIRE(avoid.votes.count == 30);
  CHECK(avoid.votes.values[14] < 0.0);
  CHECK(avoid.votes.values[15] < 0.0);
  const TurnDecision d = arbiter.decide();
  CHECK(avoid.votes.values[d.arc_index] == 0.0);  // the chosen arc is clear
  const double curvature = path_curvature_per_m(d.steer_rad, 3.3);
  CHECK_FALSE(first_contact_m(curvature, Vec2(10, 0), 2.6, 15.0));
  // Without the obstacle it would have gone straight.
  arbiter.clear();
  steer_to_goal(SteerToGoalConfig{}, robot, Vec2(50, 0), arbiter);
  CHECK(arbiter.decide().steer_rad == Approx(0.0).margin(1e-12));
}

TEST_CASE("goal-speed cruises, slows linearly toward the goal and stops at the success radius") {
  const GoalSpeedConfig config{3.0, 10.0, 2.0};
  auto at = [&](double d) { return goal_speed(config, Vec2(0, 0), Vec2(0, d), 5.0); };
  CHECK(at(50.0).speed_vote_mps == 3.0);
  CHECK(at(10.001).speed_vote_mps == 3.0);
  CHECK(at(10.0).speed_vote_mps == 3.0);
  CHECK(at(9.999).speed_vote_mps == Approx(3.0 * 0.9999).epsilon(1e-12));
  CHECK(at(6.0).speed_vote_mps == Approx(1.8).epsilon(1e-15));
  CHECK(at(6.0).distance_m == 6.0);
  // Still moving at the success radius (3 * 2 / 10), so the vehicle arrives...
  CHECK(at(2.001).speed_vote_mps == Approx(3.0 * 0.2001).epsilon(1e-12));
  CHECK_FALSE(at(2.001).at_goal);
  // ...and stops there.
  CHECK(at(2.0).speed_vote_mps == 0.0);
  CHECK(at(2.0).at_goal);
  CHECK(at(1.999).speed_vote_mps == 0.0);
  CHECK(at(0.0).speed_vote_mps == 0.0);
  CHECK(at(0.0).at_goal);
}

TEST_CASE("goal-speed is clipped to the arbiter's max speed and votes under its name") {
  auto arbiter = SpeedArbiter::create({2.5}, nullptr);
  REQUIRE(arbiter);
  const GoalSpeedResult r = goal_speed(GoalSpeedConfig{}, Vec2(0, 0), Vec2(100, 0), *arbiter);
  CHECK(r.speed_vote_mps == 2.5);
  CHECK(arbiter->decide().winner.view() == "goal_speed");
  CHECK(arbiter->decide().speed_mps == 2.5);
  const GoalSpeedResult bad = goal_speed(GoalSpeedConfig{}, Vec2(kNaN, 0), Vec2(100, 0), 5.0);
  CHECK_FALSE(bad.input_valid);
  CHECK(bad.speed_vote_mps == 0.0);
}

TEST_CASE("obstacle-speed is full beyond the caution distance and falls linearly to 0 at the stop distance") {
  const ObstacleSpeedConfig config;  // margin 0.5, caution 10, stop 3; half width 1.1
  // Radius 0.4: clearance 2.0, so an obstacle at x is first touched at x - 2.
  auto ahead = [&](double x) {
    const std::vector<ObstacleReading> obstacles{obstacle(x, 0, 0.4)};
    return obstacle_speed(config, Pose2{}, 0.0, obstacles, 5.0);
  };
  CHECK(ahead(14.0).speed_vote_mps == 5.0);
  CHECK_FALSE(ahead(14.0).obstacle_ahead);
  CHECK(ahead(14.0).contact_m == 10.0);
  CHECK(ahead(12.0).speed_vote_mps == 5.0);  // contact exactly at the caution distance
  CHECK(ahead(11.999).speed_vote_mps == Approx(5.0 * 6.999 / 7.0).epsilon(1e-12));
  CHECK(ahead(11.999).obstacle_ahead);
  CHECK(ahead(8.5).speed_vote_mps == Approx(2.5).epsilon(1e-12));
  CHECK(ahead(8.5).contact_m == Approx(6.5).epsilon(1e-12));
  CHECK(ahead(5.001).speed_vote_mps == Approx(5.0 * 0.001 / 7.0).epsilon(1e-9));
  CHECK(ahead(5.0).speed_vote_mps == 0.0);
  CHECK(ahead(4.0).speed_vote_mps == 0.0);
  CHECK(ahead(0.0).speed_vote_mps == 0.0);  // on top of the robot
  CHECK(ahead(0.0).contact_m == 0.0);
}

TEST_CASE("obstacle-speed looks along the arc the vehicle is steering") {
  const ObstacleSpeedConfig config;
  const double steer = 0.3;
  const double curvature = path_curvature_per_m(steer, 3.3);
  const double rho = 1.0 / curvature;
  // An obstacle on the left arc 8.5 m along it: touched where the chord to it is 2.
  const Vec2 on_arc = path_point_m(curvature, 8.5);
  const std::vector<ObstacleReading> obstacles{obstacle(on_arc.x(), on_arc.y(), 0.4)};
  const double contact = 8.5 - 2.0 * rho * std::asin(1.0 / rho);
  const ObstacleSpeedResult r = obstacle_speed(config, Pose2{}, steer, obstacles, 5.0);
  CHECK(r.contact_m == Approx(contact).epsilon(1e-12));
  CHECK(r.speed_vote_mps == Approx(5.0 * (contact - 3.0) / 7.0).epsilon(1e-12));
  // Steering straight or right, it is not in the way.
  CHECK(obstacle_speed(config, Pose2{}, -0.3, obstacles, 5.0).speed_vote_mps == 5.0);
  // Rotated with the robot: heading north, the same obstacle offset turned by 90.
  const std::vector<ObstacleReading> turned{obstacle(-on_arc.y(), on_arc.x(), 0.4)};
  CHECK(obstacle_speed(config, Pose2{Vec2(1, 2), kPi / 2.0}, steer, turned, 5.0).speed_vote_mps ==
        Approx(r.speed_vote_mps).epsilon(1e-12));
}

TEST_CASE("obstacle-speed votes full speed without obstacles and a stop for a broken pose") {
  const ObstacleSpeedConfig config;
  SpeedArbiter arbiter;
  const ObstacleSpeedResult clear = obstacle_speed(config, Pose2{}, 0.0, {}, arbiter);
  CHECK(clear.speed_vote_mps == arbiter.max_speed_mps());
  CHECK(arbiter.decide().winner.view() == "obstacle_speed");
  const ObstacleSpeedResult bad = obstacle_speed(config, Pose2{}, kNaN, {}, 5.0);
  CHECK_FALSE(bad.input_valid);
  CHECK(bad.speed_vote_mps == 0.0);
  CHECK_FALSE(obstacle_speed(config, Pose2{Vec2(0, 0), kNaN}, 0.0, {}, 5.0).input_valid);
  CHECK_FALSE(obstacle_speed(config, Pose2{}, kPi / 2.0, {}, 5.0).input_valid);
  const std::vector<ObstacleReading> broken{obstacle(kNaN, 1, 1)};
  CHECK(obstacle_speed(config, Pose2{}, 0.0, broken, 5.0).ignored_obstacles == 1);
  CHECK(obstacle_speed(config, Pose2{}, 0.0, broken, 5.0).speed_vote_mps == 5.0);
}

TEST_CASE("hold-steer votes weakly for the current steering angle, clipped to the limit") {
  auto arbiter = TurnArbiter::create({5, 0.4, 0.0, false}, nullptr);
  REQUIRE(arbiter);
  const HoldSteerResult r = hold_steer(HoldSteerConfig{}, 0.2, *arbiter);
  CHECK(r.steer_rad == 0.2);
  CHECK(r.vote.weight == 0.3);
  CHECK(r.vote.sigma_rad == 0.1);
  CHECK(arbiter->totals()[3] == Approx(0.3).epsilon(1e-12));
  CHECK(arbiter->totals()[2] == Approx(0.3 * std::exp(-2.0)).epsilon(1e-12));
  CHECK(hold_steer(HoldSteerConfig{}, 0.9, 0.4).steer_rad == 0.4);
  CHECK(hold_steer(HoldSteerConfig{}, -0.9, 0.4).steer_rad == -0.4);
  const HoldSteerResult bad = hold_steer(HoldSteerConfig{}, kNaN, *arbiter);
  CHECK_FALSE(bad.input_valid);
  CHECK(bad.steer_rad == 0.0);
  CHECK(arbiter->accepted_votes() == 1);
}
