#include "cohort/runtime/aura/competitive.hpp"
#include "cohort/runtime/aura/cooperative.hpp"
#include "cohort/runtime/schemas/avoid_static_obstacle.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <limits>

using namespace cohort::runtime;

namespace {
void check_vec(const Vec2& got, const Vec2& want) {
  CHECK(got.x() == Approx(want.x()).margin(1e-12));
  CHECK(got.y() == Approx(want.y()).margin(1e-12));
}
}  // namespace

TEST_CASE("cooperative coordination sums gain-weighted vectors, scales by base speed, clips to max") {
  DriveLimits limits;  // base 5, max 7
  CooperativeSum sum;
  sum.add(Vec2(1, 0), 0.8);
  sum.add(Vec2(0, 1), 0.1);
  check_vec(sum.sum(), Vec2(0.8, 0.1));
  check_vec(sum.velocity(limits), Vec2(4.0, 0.5));
  sum.add(Vec2(1, 0), 1.0);  // |sum| = 1.8 -> 9 m/s, clipped to 7
  const Vec2 v = sum.velocity(limits);
  CHECK(v.norm() == Approx(7.0));
  check_vec(v.normalized(), Vec2(1.8, 0.1).normalized());
  sum.clear();
  check_vec(sum.velocity(limits), Vec2(0, 0));
}

TEST_CASE("cooperative coordination keeps the direction of an infinite repulsion and skips non-finite terms") {
  DriveLimits limits;
  CooperativeSum sum;
  sum.add(Vec2(1, 0), 0.8);
  sum.add(Vec2(0, -kInfiniteRepulsion), 1.5);
  sum.add(Vec2(std::numeric_limits<double>::quiet_NaN(), 0), 1.0);
  const Vec2 v = sum.velocity(limits);
  CHECK(is_finite(v));
  CHECK(v.norm() == Approx(7.0));
  CHECK(v.y() < -6.99);
  CHECK(sum.skipped() == 1);
}

TEST_CASE("drive limits are validated") {
  DriveLimits limits;
  limits.max_speed_mps = 0;
  std::string error;
  CHECK_FALSE(validate(limits, &error));
  CHECK(error == "drive.max_speed_mps = 0: must be > 0");
}

TEST_CASE("competitive coordination by priority: the highest-priority active behavior wins") {
  DriveLimits limits;
  const std::array c{Competitor{Vec2(1, 0), 1.0, 1}, Competitor{Vec2(0, 1), 0.2, 5}, Competitor{Vec2(0, 0), 9.0, 9}};
  const auto r = compete(CompetitionRule::priority, c, limits);
  REQUIRE(r.has_winner);
  CHECK(r.winner == 1);  // index 2 has the top priority but no output
  check_vec(r.velocity_mps, Vec2(0, 1.0));
}

TEST_CASE("competitive coordination by strength: the longest weighted output wins, ties to the first") {
  DriveLimits limits;
  const std::array c{Competitor{Vec2(1, 0), 0.5, 0}, Competitor{Vec2(0, 2), 0.5, 0}, Competitor{Vec2(0, -1), 1.0, 0}};
  const auto r = compete(CompetitionRule::strongest, c, limits);
  REQUIRE(r.has_winner);
  CHECK(r.winner == 1);
  check_vec(r.velocity_mps, Vec2(0, 5.0));
  const std::array equal_priority{Competitor{Vec2(1, 0), 1.0, 3}, Competitor{Vec2(0, 2), 1.0, 3}};
  CHECK(compete(CompetitionRule::priority, equal_priority, limits).winner == 1);
  const std::array none{Competitor{Vec2(0, 0), 1.0, 3}};
  CHECK_FALSE(compete(CompetitionRule::strongest, none, limits).has_winner);
}
