// Steering arcs, the turn arbiter and the speed arbiter of the UGV architecture.
#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/ugv/speed_arbiter.hpp"
#include "cohort/runtime/ugv/steering_arcs.hpp"
#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>

using namespace cohort::runtime;
using namespace cohort::runtime::ugv;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Five arcs at -0.4, -0.2, 0, 0.2, 0.4 rad; plain "most votes wins" unless asked.
TurnArbiter five_arcs(double smoothing_sigma_arcs = 0.0, bool interpolate = false) {
  std::string error;
  auto arbiter = TurnArbiter::create({5, 0.4, smoothing_sigma_arcs, interpolate}, &error);
  REQUIRE(arbiter);
  return *arbiter;
}

void check_totals(const TurnArbiter& arbiter, const std::array<double, 5>& want) {
  REQUIRE(arbiter.totals().size() == 5);
  for (std::size_t k = 0; k < 5; ++k) {
    INFO("arc " << k);
    CHECK(arbiter.totals()[k] == Approx(want[k]).epsilon(1e-12).margin(1e-15));
  }
}

}  // namespace

TEST_CASE("steering arcs default to 30 angles over the Hummer's 32 degrees") {
  const SteeringArcs arcs;
  REQUIRE(arcs.count() == 30);
  CHECK(arcs.max_steer_rad() == deg_to_rad(32.0));
  CHECK(arcs.angle_rad(0) == Approx(-deg_to_rad(32.0)).epsilon(1e-14));
  CHECK(arcs.angle_rad(29) == Approx(deg_to_rad(32.0)).epsilon(1e-14));
  CHECK(arcs.spacing_rad() == Approx(deg_to_rad(64.0 / 29.0)).epsilon(1e-14));
  // No straight-ahead arc with an even count: the middle two are +-32/29 degrees.
  CHECK(arcs.angle_rad(15) == Approx(deg_to_rad(32.0 / 29.0)).epsilon(1e-14));
  CHECK(arcs.straight_index() == 15);
  for (std::size_t k = 0; k < 30; ++k) CHECK(arcs.angle_rad(k) == -arcs.angle_rad(29 - k));
  for (std::size_t k = 1; k < 30; ++k)
    CHECK(arcs.angle_rad(k) - arcs.angle_rad(k - 1) == Approx(arcs.spacing_rad()).epsilon(1e-12));
}

TEST_CASE("steering arcs are evenly spaced, right to left, with an odd count holding straight ahead") {
  const SteeringArcs arcs({5, 0.4});
  REQUIRE(arcs.count() == 5);
  CHECK(arcs.angle_rad(0) == -0.4);
  CHECK(arcs.angle_rad(1) == Approx(-0.2).epsilon(1e-15));
  CHECK(arcs.angle_rad(2) == 0.0);
  CHECK(arcs.angle_rad(3) == Approx(0.2).epsilon(1e-15));
  CHECK(arcs.angle_rad(4) == 0.4);
  CHECK(arcs.straight_index() == 2);
  const SteeringArcs two({2, 0.3});
  CHECK(two.angle_rad(0) == -0.3);
  CHECK(two.angle_rad(1) == 0.3);
}

TEST_CASE("nearest arc rounds half-way angles to the left and clips beyond the limit") {
  const SteeringArcs arcs({5, 0.4});
  CHECK(arcs.nearest(0.0) == 2);
  CHECK(arcs.nearest(0.09) == 2);
  CHECK(arcs.nearest(0.11) == 3);
  CHECK(arcs.nearest(0.1) == 3);   // half-way between 0 and 0.2: left
  CHECK(arcs.nearest(-0.1) == 2);  // half-way between -0.2 and 0: left
  CHECK(arcs.nearest(1.0) == 4);
  CHECK(arcs.nearest(-1.0) == 0);
  CHECK(arcs.nearest(kNaN) == 2);
  CHECK(arcs.clip(0.5) == 0.4);
  CHECK(arcs.clip(-0.5) == -0.4);
  CHECK(arcs.clip(0.25) == 0.25);
  CHECK(arcs.clip(kNaN) == 0.0);
}

TEST_CASE("steering arcs built from an invalid config fall back to the defaults") {
  const SteeringArcs arcs({1, 0.4});
  CHECK(arcs.count() == 30);
  CHECK(arcs.max_steer_rad() == kHummerMaxSteerRad);
}

TEST_CASE("turn arbiter spreads a Gaussian vote over the neighbouring arcs") {
  TurnArbiter arbiter = five_arcs();
  REQUIRE(arbiter.vote_gaussian(0.0, 1.0, 0.2, 1.0));
  // exp(-d^2 / (2 sigma^2)) at d = 0, 0.2 (one sigma), 0.4 (two sigma).
  check_totals(arbiter, {std::exp(-2.0), std::exp(-0.5), 1.0, std::exp(-0.5), std::exp(-2.0)});
  CHECK(arbiter.accepted_votes() == 1);
}

TEST_CASE("turn arbiter multiplies each Gaussian vote by its value and weight and sums them") {
  TurnArbiter arbiter = five_arcs();
  REQUIRE(arbiter.vote(GaussianVote{0.2, 0.5, 0.2, 2.0}));  // weight * value = 1 at arc 3
  check_totals(arbiter, {std::exp(-4.5), std::exp(-2.0), std::exp(-0.5), 1.0, std::exp(-0.5)});
  REQUIRE(arbiter.vote_gaussian(-0.4, -1.0, 0.2, 0.5));  // -0.5 at arc 0
  check_totals(arbiter, {std::exp(-4.5) - 0.5, std::exp(-2.0) - 0.5 * std::exp(-0.5),
                         std::exp(-0.5) - 0.5 * std::exp(-2.0), 1.0 - 0.5 * std::exp(-4.5),
                         std::exp(-0.5) - 0.5 * std::exp(-8.0)});
  const TurnDecision d = arbiter.decide();
  CHECK_FALSE(d.no_votes);
  CHECK(d.arc_index == 3);
  CHECK(d.steer_rad == Approx(0.2).epsilon(1e-15));
  CHECK(d.vote == Approx(1.0 - 0.5 * std::exp(-4.5)).epsilon(1e-12));
  CHECK(d.raw_vote == d.vote);
}

TEST_CASE("turn arbiter clips vote values to [-1, 1]") {
  TurnArbiter arbiter = five_arcs();
  REQUIRE(arbiter.vote_gaussian(0.0, 3.0, 0.2, 1.0));
  check_totals(arbiter, {std::exp(-2.0), std::exp(-0.5), 1.0, std::exp(-0.5), std::exp(-2.0)});
  arbiter.clear();
  REQUIRE(arbiter.vote_gaussian(0.0, -5.0, 0.2, 2.0));
  check_totals(arbiter, {-2.0 * std::exp(-2.0), -2.0 * std::exp(-0.5), -2.0, -2.0 * std::exp(-0.5),
                         -2.0 * std::exp(-2.0)});
  arbiter.clear();
  REQUIRE(arbiter.vote_gaussian(0.0, kInf, 0.2, 1.0));
  CHECK(arbiter.totals()[2] == 1.0);
}

TEST_CASE("turn arbiter ignores and counts NaN votes and bad weights") {
  TurnArbiter arbiter = five_arcs();
  CHECK_FALSE(arbiter.vote_gaussian(0.0, kNaN, 0.2, 1.0));
  CHECK_FALSE(arbiter.vote_gaussian(kNaN, 1.0, 0.2, 1.0));
  CHECK_FALSE(arbiter.vote_gaussian(0.0, 1.0, kNaN, 1.0));
  CHECK_FALSE(arbiter.vote_gaussian(0.0, 1.0, 0.2, kNaN));
  CHECK_FALSE(arbiter.vote_gaussian(0.0, 1.0, 0.2, -1.0));
  CHECK_FALSE(arbiter.vote_gaussian(kInf, 1.0, 0.2, 1.0));
  CHECK(arbiter.ignored_values() == 6);
  CHECK(arbiter.accepted_votes() == 0);
  check_totals(arbiter, {0, 0, 0, 0, 0});
  CHECK(arbiter.decide().no_votes);
}

TEST_CASE("turn arbiter puts a zero-sigma vote on the nearest arc only") {
  TurnArbiter arbiter = five_arcs();
  REQUIRE(arbiter.vote_gaussian(0.15, 0.8, 0.0, 1.0));
  check_totals(arbiter, {0, 0, 0, 0.8, 0});
}

TEST_CASE("turn arbiter adds a full array of per-arc votes times the weight") {
  TurnArbiter arbiter = five_arcs();
  const std::array<double, 5> votes{0.1, -0.5, 0.3, 2.0, kNaN};
  REQUIRE(arbiter.vote_arcs(votes, 0.5));
  check_totals(arbiter, {0.05, -0.25, 0.15, 0.5, 0.0});  // 2.0 clipped to 1; NaN skipped
  CHECK(arbiter.ignored_values() == 1);
  CHECK(arbiter.accepted_votes() == 1);

  ArcVotes more;
  more.count = 5;
  more.values = {};
  more.values[0] = 1.0;
  more.weight = 2.0;
  REQUIRE(arbiter.vote(more));
  check_totals(arbiter, {2.05, -0.25, 0.15, 0.5, 0.0});
  CHECK(arbiter.decide().arc_index == 0);
  CHECK(arbiter.decide().steer_rad == -0.4);
}

TEST_CASE("turn arbiter refuses an array of the wrong size or a bad weight as one ignored call") {
  TurnArbiter arbiter = five_arcs();
  const std::array<double, 4> short_votes{1, 1, 1, 1};
  CHECK_FALSE(arbiter.vote_arcs(short_votes, 1.0));
  const std::array<double, 5> votes{1, 1, 1, 1, 1};
  CHECK_FALSE(arbiter.vote_arcs(votes, -0.1));
  CHECK_FALSE(arbiter.vote_arcs(votes, kInf));
  const std::array<double, 5> all_nan{kNaN, kNaN, kNaN, kNaN, kNaN};
  CHECK_FALSE(arbiter.vote_arcs(all_nan, 1.0));
  CHECK(arbiter.ignored_values() == 3 + 5);
  CHECK(arbiter.accepted_votes() == 0);
  CHECK(arbiter.decide().no_votes);
}

TEST_CASE("turn arbiter picks the arc with the most votes") {
  TurnArbiter arbiter = five_arcs();
  const std::array<double, 5> votes{0.2, 0.9, 0.1, -1.0, 0.3};
  REQUIRE(arbiter.vote_arcs(votes, 1.0));
  const TurnDecision d = arbiter.decide();
  CHECK(d.arc_index == 1);
  CHECK(d.steer_rad == Approx(-0.2).epsilon(1e-15));
  CHECK(d.vote == 0.9);
  CHECK(d.raw_vote == 0.9);
  CHECK_FALSE(d.no_votes);
}

TEST_CASE("turn arbiter with no votes steers straight ahead and says so") {
  TurnArbiter arbiter = five_arcs(1.0, true);
  const TurnDecision d = arbiter.decide();
  CHECK(d.no_votes);
  CHECK(d.steer_rad == 0.0);
  CHECK(d.arc_index == 2);
  const TurnDecision d30 = TurnArbiter().decide();
  CHECK(d30.no_votes);
  CHECK(d30.steer_rad == 0.0);
  CHECK(d30.arc_index == 15);
}

TEST_CASE("turn arbiter breaks ties toward the smallest angle, then to the left") {
  TurnArbiter arbiter = five_arcs();
  SECTION("mirror arcs: the left one") {
    REQUIRE(arbiter.vote_arcs(std::array<double, 5>{1, 0, 0, 0, 1}, 1.0));
    CHECK(arbiter.decide().arc_index == 4);
    CHECK(arbiter.decide().steer_rad == 0.4);
  }
  SECTION("inner mirror arcs: the left one") {
    REQUIRE(arbiter.vote_arcs(std::array<double, 5>{0.5, 1, 0, 1, 0.5}, 1.0));
    CHECK(arbiter.decide().arc_index == 3);
  }
  SECTION("a flat vote: straight ahead") {
    REQUIRE(arbiter.vote_arcs(std::array<double, 5>{0.3, 0.3, 0.3, 0.3, 0.3}, 1.0));
    CHECK(arbiter.decide().arc_index == 2);
    CHECK(arbiter.decide().steer_rad == 0.0);
  }
  SECTION("different angles: the smaller one, even on the right") {
    REQUIRE(arbiter.vote_arcs(std::array<double, 5>{0, 1, 0, 0, 1}, 1.0));
    CHECK(arbiter.decide().arc_index == 1);
  }
  SECTION("a difference within the tie tolerance is a tie") {
    REQUIRE(arbiter.vote_arcs(std::array<double, 5>{0, 0.5 + 1e-12, 0, 0.5, 0}, 1.0));
    CHECK(arbiter.decide().arc_index == 3);
  }
  SECTION("a difference beyond the tie tolerance is not") {
    REQUIRE(arbiter.vote_arcs(std::array<double, 5>{0, 0.5 + 1e-6, 0, 0.5, 0}, 1.0));
    CHECK(arbiter.decide().arc_index == 1);
  }
  SECTION("the default 30 arcs: a vote straight ahead ties the middle two, left wins without interpolation") {
    auto plain = TurnArbiter::create({30, kHummerMaxSteerRad, 0.0, false}, nullptr);
    REQUIRE(plain);
    REQUIRE(plain->vote_gaussian(0.0, 1.0, 0.1, 1.0));
    CHECK(plain->decide().arc_index == 15);
    CHECK(plain->decide().steer_rad == plain->arcs().angle_rad(15));
  }
}

TEST_CASE("turn arbiter smoothing averages the summed votes with a Gaussian over arcs") {
  // sigma 1 arc: kernel radius 3, weights w_d = exp(-d^2 / 2), renormalised over the
  // arcs that exist.
  const double w0 = 1.0, w1 = std::exp(-0.5), w2 = std::exp(-2.0), w3 = std::exp(-4.5);
  SECTION("a lone spike") {
    TurnArbiter arbiter = five_arcs(1.0);
    REQUIRE(arbiter.vote_arcs(std::array<double, 5>{0, 0, 1, 0, 0}, 1.0));
    const TurnDecision d = arbiter.decide();
    CHECK(d.arc_index == 2);
    CHECK(d.vote == Approx(1.0 / (w0 + 2 * w1 + 2 * w2)).epsilon(1e-12));
    CHECK(d.raw_vote == 1.0);
  }
  SECTION("a broad block beats a narrow spike once smoothed") {
    const std::array<double, 5> votes{1.0, 0.0, 0.9, 0.9, 0.9};
    TurnArbiter raw = five_arcs(0.0);
    REQUIRE(raw.vote_arcs(votes, 1.0));
    CHECK(raw.decide().arc_index == 0);
    TurnArbiter smooth = five_arcs(1.0);
    REQUIRE(smooth.vote_arcs(votes, 1.0));
    const TurnDecision d = smooth.decide();
    CHECK(d.arc_index == 4);
    CHECK(d.vote == Approx(0.9 * (w0 + w1 + w2) / (w0 + w1 + w2 + w3)).epsilon(1e-12));
    CHECK(d.raw_vote == 0.9);
  }
  SECTION("a uniform vote stays uniform up to the ends") {
    TurnArbiter arbiter = five_arcs(2.0);
    REQUIRE(arbiter.vote_arcs(std::array<double, 5>{0.7, 0.7, 0.7, 0.7, 0.7}, 1.0));
    const TurnDecision d = arbiter.decide();
    CHECK(d.vote == Approx(0.7).epsilon(1e-12));
    CHECK(d.arc_index == 2);
  }
}

TEST_CASE("turn arbiter interpolates the peak with a parabola through its neighbours") {
  const std::array<double, 5> votes{0.0, 0.5, 1.0, 0.75, 0.0};
  TurnArbiter off = five_arcs(0.0, false);
  REQUIRE(off.vote_arcs(votes, 1.0));
  CHECK(off.decide().steer_rad == 0.0);
  TurnArbiter on = five_arcs(0.0, true);
  REQUIRE(on.vote_arcs(votes, 1.0));
  const TurnDecision d = on.decide();
  CHECK(d.arc_index == 2);
  // Vertex offset 0.5 (0.5 - 0.75) / (0.5 - 2 + 0.75) = 1/6 of an arc (0.2 rad).
  CHECK(d.steer_rad == Approx(0.2 / 6.0).epsilon(1e-12));
  CHECK(d.vote == 1.0);

  SECTION("not at the outermost arc") {
    TurnArbiter edge = five_arcs(0.0, true);
    REQUIRE(edge.vote_arcs(std::array<double, 5>{0.0, 0.0, 0.0, 0.5, 1.0}, 1.0));
    CHECK(edge.decide().steer_rad == 0.4);
  }
  SECTION("a plateau of three stays on the middle arc") {
    TurnArbiter flat = five_arcs(0.0, true);
    REQUIRE(flat.vote_arcs(std::array<double, 5>{0.0, 1.0, 1.0, 1.0, 0.0}, 1.0));
    CHECK(flat.decide().steer_rad == 0.0);
  }
}

TEST_CASE("default turn arbiter drives straight for a straight-ahead vote despite having no straight arc") {
  TurnArbiter arbiter;
  REQUIRE(arbiter.vote_gaussian(0.0, 1.0, 0.1, 1.0));
  const TurnDecision d = arbiter.decide();
  CHECK(d.arc_index == 15);
  CHECK(d.steer_rad == Approx(0.0).margin(1e-12));
  // And a vote between arcs lands between them, near its centre.
  arbiter.clear();
  REQUIRE(arbiter.vote_gaussian(0.1, 1.0, 0.1, 1.0));
  const TurnDecision between = arbiter.decide();
  CHECK(between.steer_rad == Approx(0.1).margin(0.1 * arbiter.arcs().spacing_rad()));
}

TEST_CASE("turn arbiter clear forgets every vote and counter") {
  TurnArbiter arbiter = five_arcs();
  REQUIRE(arbiter.vote_gaussian(0.4, 1.0, 0.2, 1.0));
  CHECK_FALSE(arbiter.vote_gaussian(kNaN, 1.0, 0.2, 1.0));
  arbiter.clear();
  check_totals(arbiter, {0, 0, 0, 0, 0});
  CHECK(arbiter.accepted_votes() == 0);
  CHECK(arbiter.ignored_values() == 0);
  CHECK(arbiter.decide().no_votes);
}

TEST_CASE("speed arbiter takes the lowest vote and reports who cast it") {
  SpeedArbiter arbiter;
  REQUIRE(arbiter.vote("goal_speed", 3.0));
  REQUIRE(arbiter.vote("maintain_formation_speed", 1.5));
  REQUIRE(arbiter.vote("obstacle_speed", 2.0));
  const SpeedDecision d = arbiter.decide();
  CHECK(d.speed_mps == 1.5);
  CHECK(d.raw_vote_mps == 1.5);
  CHECK(d.winner_index == 1);
  CHECK(d.winner.view() == "maintain_formation_speed");
  CHECK_FALSE(d.clipped);
  CHECK_FALSE(d.no_votes);
  CHECK(arbiter.accepted_votes() == 3);
}

TEST_CASE("speed arbiter gives a tie to the earlier vote") {
  SpeedArbiter arbiter;
  REQUIRE(arbiter.vote("first", 2.0));
  REQUIRE(arbiter.vote("second", 2.0));
  CHECK(arbiter.decide().winner.view() == "first");
  CHECK(arbiter.decide().winner_index == 0);
}

TEST_CASE("speed arbiter clips the winning vote to [0, max_speed]") {
  auto arbiter = SpeedArbiter::create({4.0}, nullptr);
  REQUIRE(arbiter);
  REQUIRE(arbiter->vote("fast", 7.0));
  SpeedDecision d = arbiter->decide();
  CHECK(d.speed_mps == 4.0);
  CHECK(d.raw_vote_mps == 7.0);
  CHECK(d.clipped);
  REQUIRE(arbiter->vote("reverse", -1.0));
  d = arbiter->decide();
  CHECK(d.speed_mps == 0.0);
  CHECK(d.raw_vote_mps == -1.0);
  CHECK(d.clipped);
  CHECK(d.winner.view() == "reverse");
  arbiter->clear();
  REQUIRE(arbiter->vote("exactly max", 4.0));
  CHECK_FALSE(arbiter->decide().clipped);
  arbiter->clear();
  REQUIRE(arbiter->vote("unbounded", kInf));
  CHECK(arbiter->decide().speed_mps == 4.0);
}

TEST_CASE("speed arbiter with no votes stops and says so") {
  SpeedArbiter arbiter;
  SpeedDecision d = arbiter.decide();
  CHECK(d.no_votes);
  CHECK(d.speed_mps == 0.0);
  CHECK(d.winner_index == -1);
  CHECK(d.winner.empty());
  CHECK_FALSE(arbiter.vote("broken", kNaN));
  CHECK(arbiter.ignored_values() == 1);
  CHECK(arbiter.decide().no_votes);
  REQUIRE(arbiter.vote("goal_speed", 1.0));
  arbiter.clear();
  d = arbiter.decide();
  CHECK(d.no_votes);
  CHECK(d.speed_mps == 0.0);
  CHECK(arbiter.ignored_values() == 0);
}
