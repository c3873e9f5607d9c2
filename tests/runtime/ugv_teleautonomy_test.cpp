// The UGV forms of the operator's joystick and of noise: teleautonomy-steer votes to
// steer the way the stick is pushed, teleautonomy-speed votes the push's length at 10
// mph for a full push, noise-steer a random angle held for some cycles.
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/runtime/ugv/noise_steer.hpp"
#include "cohort/runtime/ugv/speed_arbiter.hpp"
#include "cohort/runtime/ugv/teleautonomy_speed.hpp"
#include "cohort/runtime/ugv/teleautonomy_steer.hpp"
#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <string>

using namespace cohort::runtime;
using namespace cohort::runtime::ugv;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

Teleautonomy held(double east, double north) { return {true, Vec2(east, north)}; }

}  // namespace

TEST_CASE("teleautonomy-steer votes a full vote for the angle that turns the vehicle the way the stick is pushed") {
  const TeleautonomySteerConfig config{2.0, 0.2};
  const Pose2 facing_east{Vec2(10, 10), 0.0};
  // Pushed north-east: 45 degrees left, clipped to the 32-degree limit; a short push
  // steers as hard as a full one.
  const auto ne = teleautonomy_steer(config, facing_east, held(0.1, 0.1), kHummerMaxSteerRad);
  CHECK(ne.votes);
  CHECK(ne.push_direction_rad == Approx(kPi / 4));
  CHECK(ne.steer_rad == Approx(kHummerMaxSteerRad));
  CHECK(ne.vote.centre_rad == Approx(kHummerMaxSteerRad));
  CHECK(ne.vote.value == 1.0);
  CHECK(ne.vote.weight == 2.0);
  CHECK(ne.vote.sigma_rad == 0.2);
  // Pushed a little right of ahead: that small angle, right (negative).
  const auto right = teleautonomy_steer(config, facing_east, held(1.0, -0.1), kHummerMaxSteerRad);
  CHECK(right.steer_rad == Approx(std::atan2(-0.1, 1.0)));
  // The vehicle's heading counts: facing north, a push east is a right turn.
  const auto north = teleautonomy_steer(config, {Vec2(0, 0), kPi / 2}, held(1, 0), kHummerMaxSteerRad);
  CHECK(north.steer_rad == Approx(-kHummerMaxSteerRad));
}

TEST_CASE("teleautonomy-steer casts no vote released, at the centre, or for a non-finite input") {
  const Pose2 pose{Vec2(0, 0), 0.0};
  CHECK_FALSE(teleautonomy_steer({}, pose, Teleautonomy{false, Vec2(1, 0)}, 0.5).votes);
  CHECK_FALSE(teleautonomy_steer({}, pose, held(0, 0), 0.5).votes);
  const auto nan_push = teleautonomy_steer({}, pose, held(kNaN, 0), 0.5);
  CHECK_FALSE(nan_push.votes);
  CHECK_FALSE(nan_push.input_valid);
  CHECK_FALSE(teleautonomy_steer({}, {Vec2(0, 0), kNaN}, held(1, 0), 0.5).votes);
  // On the arbiter: only a held, pushed stick is a vote.
  TurnArbiter arbiter;
  teleautonomy_steer({}, pose, Teleautonomy{false, Vec2(0, 1)}, arbiter);
  CHECK(arbiter.accepted_votes() == 0);
  teleautonomy_steer({}, pose, held(0, 1), arbiter);
  CHECK(arbiter.accepted_votes() == 1);
  CHECK(arbiter.decide().steer_rad > 0.5);  // a hard left, toward north
}

TEST_CASE("teleautonomy-speed votes the push's length at 10 mph for a full push, clipped to the vehicle's limit") {
  CHECK(kTeleautonomyFullSpeedMps == Approx(4.4704));
  // joystick heading 90 speed 8: a push of 0.8, asked for as 8 mph.
  const auto eight = teleautonomy_speed({}, held(0.8, 0.0), 5.0);
  CHECK(eight.votes);
  CHECK(eight.speed_vote_mps == Approx(8 * 0.44704));
  // Held at the centre: stop. A push beyond 1 counts as 1; a vehicle limit clips.
  CHECK(teleautonomy_speed({}, held(0, 0), 5.0).speed_vote_mps == 0.0);
  CHECK(teleautonomy_speed({}, held(3, 4), 10.0).speed_vote_mps == Approx(kTeleautonomyFullSpeedMps));
  CHECK(teleautonomy_speed({}, held(1, 0), 2.0).speed_vote_mps == 2.0);
  CHECK(teleautonomy_speed({3.0}, held(0, -0.5), 5.0).speed_vote_mps == Approx(1.5));
  // Released: no vote; a garbled stick held: stop.
  CHECK_FALSE(teleautonomy_speed({}, Teleautonomy{false, Vec2(1, 0)}, 5.0).votes);
  const auto garbled = teleautonomy_speed({}, held(kNaN, 1), 5.0);
  CHECK(garbled.votes);
  CHECK_FALSE(garbled.input_valid);
  CHECK(garbled.speed_vote_mps == 0.0);
}

TEST_CASE("on the speed arbiter the joystick's speed wins when it is the lowest, and no vote leaves the others") {
  auto arbiter = SpeedArbiter::create({5.0}, nullptr);
  REQUIRE(arbiter);
  arbiter->vote("goal_speed", 4.0);
  teleautonomy_speed({}, held(0.5, 0), *arbiter);
  const SpeedDecision d = arbiter->decide();
  CHECK(d.speed_mps == Approx(5 * 0.44704));
  CHECK(std::string(d.winner.view()) == "teleautonomy_speed");
  arbiter->clear();
  arbiter->vote("goal_speed", 4.0);
  teleautonomy_speed({}, Teleautonomy{}, *arbiter);
  CHECK(arbiter->decide().speed_mps == 4.0);
}

TEST_CASE("noise-steer holds a random angle within the limit for its persistence, the same from the same seed") {
  NoiseSteer a(NoiseSteerConfig{0.1, 0.25, 3.0, 7});
  NoiseSteer b(NoiseSteerConfig{0.1, 0.25, 3.0, 7});
  std::set<double> centres;
  for (int cycle = 0; cycle < 30; ++cycle) {
    const GaussianVote va = a.step(0.5);
    const GaussianVote vb = b.step(0.5);
    CHECK(va.centre_rad == vb.centre_rad);
    CHECK(std::abs(va.centre_rad) <= 0.5);
    CHECK(va.weight == 0.1);
    CHECK(va.value == 1.0);
    centres.insert(va.centre_rad);
  }
  CHECK(centres.size() == 10);  // a new angle every third cycle
  const double first = NoiseSteer(NoiseSteerConfig{0.1, 0.25, 3.0, 7}).step(0.5).centre_rad;
  CHECK(NoiseSteer(NoiseSteerConfig{0.1, 0.25, 3.0, 8}).step(0.5).centre_rad != first);
  // Reseeded, the sequence starts again; on the arbiter, the vote is cast.
  a.reseed(7);
  TurnArbiter arbiter;
  CHECK(a.step(arbiter).centre_rad == Approx(first * arbiter.arcs().max_steer_rad() / 0.5));
  CHECK(arbiter.accepted_votes() == 1);
}

TEST_CASE("the teleautonomy and noise configurations are checked, naming the parameter") {
  std::string error;
  CHECK(validate(TeleautonomySteerConfig{}, &error));
  CHECK(validate(TeleautonomySpeedConfig{}, &error));
  CHECK(validate(NoiseSteerConfig{}, &error));
  CHECK_FALSE(validate(TeleautonomySteerConfig{-1.0}, &error));
  CHECK(error == "teleautonomy_steer.weight = -1: must be >= 0");
  CHECK_FALSE(validate(TeleautonomySpeedConfig{0.0}, &error));
  CHECK(error == "teleautonomy_speed.full_speed_mps = 0: must be > 0");
  CHECK_FALSE(validate(NoiseSteerConfig{1.0, 0.25, 0.5}, &error));
  CHECK(error == "noise_steer.persistence_cycles = 0.5: must be >= 1");
}
