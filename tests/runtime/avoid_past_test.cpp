#include "cohort/runtime/schemas/avoid_past.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace cohort::runtime;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Cells 5 m, radius 30 m, cruising at 5 m/s: one visit a second. Every visit
// counts (no free visits), 10 visits a unit, never forgets: the numbers are exact.
AvoidPastConfig exact_config() {
  AvoidPastConfig c;
  c.cell_size_m = 5;
  c.radius_m = 30;
  c.cruise_speed_mps = 5;
  c.free_visits = 0;
  c.unit_visits = 10;
  c.decay_time_s = 0;
  c.max_magnitude = 3;
  return c;
}

// Stays at `position_m` from `from_s` to `to_s` in steps of `dt_s`; returns the last vector.
Vec2 dwell(AvoidPast& memory, const Vec2& position_m, double from_s, double to_s, double dt_s = 0.5) {
  Vec2 v = Vec2::Zero();
  for (double t = from_s; t <= to_s + 1e-9; t += dt_s) v = memory.step(position_m, t);
  return v;
}

}  // namespace

TEST_CASE("avoid-past gives nothing when nothing is remembered") {
  AvoidPast memory(exact_config());
  CHECK(avoid_past_vector(memory.config(), memory.begin(), memory.size(), Vec2(1, 2)) == Vec2::Zero());
  // The first step credits no time: the memory knows the cell, but it holds nothing.
  CHECK(memory.step(Vec2(1, 2), 0.0) == Vec2::Zero());
  CHECK(memory.size() == 1);
  CHECK(memory.begin()->visits == 0.0);
  CHECK(memory.step(Vec2(12, 2), 0.0) == Vec2::Zero());
}

TEST_CASE("avoid-past points away from the cells the robot has been in") {
  AvoidPast memory(exact_config());
  // 20 s at the centre of cell (0, 0): the robot's own cell has no direction from
  // its centre, so nothing yet.
  CHECK(dwell(memory, Vec2(2.5, 2.5), 0, 20) == Vec2::Zero());
  REQUIRE(memory.size() == 1);
  CHECK(memory.begin()->visits == Approx(20));
  // Two cells east: away from (2.5, 2.5), 20 visits / 10 * (1 - 10/30) / (30^2 / (3 * 5^2)) = 1/9.
  const Vec2 east = memory.step(Vec2(12.5, 2.5), 20.5);
  CHECK(east.x() == Approx(1.0 / 9.0));
  CHECK(east.y() == Approx(0.0).margin(1e-15));
  // From a robot to the north-west of the cell, the push points north-west.
  AvoidPast other(exact_config());
  dwell(other, Vec2(2.5, 2.5), 0, 20);
  const Vec2 north_west = other.step(Vec2(-7.5, 12.5), 20.5);
  CHECK(north_west.x() < 0);
  CHECK(north_west.y() == Approx(-north_west.x()));
  // Beyond the radius the past no longer pushes.
  AvoidPast fresh(exact_config());
  dwell(fresh, Vec2(2.5, 2.5), 0, 20);
  CHECK(fresh.step(Vec2(2.5 + 30, 2.5), 21.0) == Vec2::Zero());
}

TEST_CASE("avoid-past pushes with magnitude about 1 from the edge of a remembered half-plane") {
  const AvoidPastConfig c = exact_config();
  std::vector<AvoidPastCell> cells;
  for (std::int32_t ix = -8; ix < 0; ++ix)
    for (std::int32_t iy = -8; iy < 8; ++iy) cells.push_back(AvoidPastCell{ix, iy, c.unit_visits, 0.0});
  const Vec2 v = avoid_past_vector(c, cells.data(), cells.size(), Vec2(0, 0));
  CHECK(v.x() == Approx(1.0).epsilon(0.05));
  CHECK(v.y() == Approx(0.0).margin(1e-12));
  // Twice the time, twice the push; clipped to max_magnitude.
  for (auto& cell : cells) cell.visits *= 2;
  CHECK(avoid_past_vector(c, cells.data(), cells.size(), Vec2(0, 0)).x() == Approx(2 * v.x()));
  AvoidPastConfig clipped = c;
  clipped.max_magnitude = 1.5;
  CHECK(avoid_past_vector(clipped, cells.data(), cells.size(), Vec2(0, 0)).norm() == Approx(1.5));
}

TEST_CASE("avoid-past forgets with its decay time") {
  AvoidPastConfig c = exact_config();
  c.decay_time_s = 100;
  AvoidPast memory(c);
  dwell(memory, Vec2(2.5, 2.5), 0, 20);
  const double held_s = memory.begin()->visits;
  // 20 s credited while forgetting: about 100 (1 - exp(-20 / 100)) s held.
  CHECK(held_s == Approx(100 * (1 - std::exp(-0.2))).epsilon(0.01));
  const Vec2 before = memory.step(Vec2(12.5, 2.5), 20.5);
  // 100 s elsewhere: cell (0, 0) keeps exp(-1) of what it held.
  dwell(memory, Vec2(500, 500), 21, 120.5);
  const Vec2 after = memory.step(Vec2(12.5, 2.5), 121.0);
  CHECK(after.x() == Approx(before.x() * std::exp(-100.5 / 100)).epsilon(1e-9));
}

TEST_CASE("avoid-past memory is bounded: a full memory forgets the cell visited longest ago") {
  AvoidPastConfig c = exact_config();
  c.capacity_cells = 4;
  AvoidPast memory(c);
  for (int i = 0; i < 10; ++i) memory.step(Vec2(2.5 + 5 * i, 2.5), i);
  CHECK(memory.size() == 4);
  std::vector<std::int32_t> kept;
  for (const auto& cell : memory) kept.push_back(cell.ix);
  std::sort(kept.begin(), kept.end());
  CHECK(kept == std::vector<std::int32_t>{6, 7, 8, 9});
  // Going back to a remembered cell refreshes it instead of taking a new one.
  memory.step(Vec2(32.5, 2.5), 10);
  CHECK(memory.size() == 4);
  memory.step(Vec2(100, 2.5), 11);  // new: cell 7 (visited at 7 s) goes
  kept.clear();
  for (const auto& cell : memory) kept.push_back(cell.ix);
  std::sort(kept.begin(), kept.end());
  CHECK(kept == std::vector<std::int32_t>{6, 8, 9, 20});
  // The full default capacity holds and never grows past kAvoidPastMaxCells.
  AvoidPast big(exact_config());
  for (int i = 0; i < 3000; ++i) big.step(Vec2(5.0 * (i % 60), 5.0 * (i / 60)), 0.1 * i);
  CHECK(big.size() == kAvoidPastMaxCells);
  // A smaller capacity set while running keeps the most recent cells.
  c.capacity_cells = 2;
  memory.configure(c);
  kept.clear();
  for (const auto& cell : memory) kept.push_back(cell.ix);
  std::sort(kept.begin(), kept.end());
  CHECK(kept == std::vector<std::int32_t>{6, 20});
}

TEST_CASE("avoid-past credits at most a second a step, nothing when time goes back") {
  AvoidPast memory(exact_config());  // one visit a second
  memory.step(Vec2(1, 1), 0);
  memory.step(Vec2(1, 1), 50);  // a paused clock
  CHECK(memory.begin()->visits == kAvoidPastMaxStepS);
  memory.step(Vec2(1, 1), 10);  // time went back: nothing
  CHECK(memory.begin()->visits == kAvoidPastMaxStepS);
  memory.step(Vec2(1, 1), 10.25);
  CHECK(memory.begin()->visits == kAvoidPastMaxStepS + 0.25);
}

TEST_CASE("avoid-past stays finite and remembers nothing for bad positions and times") {
  AvoidPast memory(exact_config());
  dwell(memory, Vec2(2.5, 2.5), 0, 5);
  CHECK(memory.step(Vec2(kNan, 0), 6) == Vec2::Zero());
  CHECK(memory.step(Vec2(1e300, 0), 7) == Vec2::Zero());
  CHECK(memory.size() == 1);
  const Vec2 v = memory.step(Vec2(7.5, 2.5), kNan);
  CHECK(is_finite(v));
  CHECK(v.x() > 0);
  CHECK(memory.size() == 2);
  // A new cell size starts afresh.
  AvoidPastConfig c = exact_config();
  c.cell_size_m = 2;
  memory.configure(c);
  CHECK(memory.size() == 0);
}

TEST_CASE("avoid-past repeats bit for bit") {
  AvoidPastConfig c;  // with decay
  AvoidPast a(c), b(c);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(40.0 * std::sin(0.01 * i), 25.0 * std::cos(0.013 * i));
    const Vec2 va = a.step(p, 0.1 * i);
    const Vec2 vb = b.step(p, 0.1 * i);
    REQUIRE(va == vb);
  }
}

TEST_CASE("avoid-past refuses a bad configuration, naming the parameter") {
  std::string error;
  AvoidPastConfig c;
  CHECK(validate(c, &error));
  c.cell_size_m = 0;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "avoid_past.cell_size_m = 0: must be > 0");
  c = AvoidPastConfig{};
  c.radius_m = 8;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "avoid_past.radius_m = 8: must be >= cell_size_m (10)");
  c = AvoidPastConfig{};
  c.decay_time_s = -1;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "avoid_past.decay_time_s = -1: must be >= 0");
  c = AvoidPastConfig{};
  c.capacity_cells = kAvoidPastMaxCells + 1;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "avoid_past.capacity_cells = 1025: must be in [1, 1024]");
  c = AvoidPastConfig{};
  c.unit_visits = 0;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "avoid_past.unit_visits = 0: must be > 0");
}

TEST_CASE("avoid-past counts visits, crossings at cruise speed, and lets the first ones pass") {
  AvoidPastConfig c = exact_config();
  c.free_visits = 1.5;
  AvoidPast memory(c);
  // 1 s at 5 m/s in a 5 m cell is one visit: still free.
  dwell(memory, Vec2(2.5, 2.5), 0, 1);
  CHECK(memory.begin()->visits == Approx(1.0));
  CHECK(memory.step(Vec2(12.5, 2.5), 1.0) == Vec2::Zero());
  // 3 visits: 1.5 beyond the free ones push as 1.5 visits would with none free.
  AvoidPast slow(c);
  dwell(slow, Vec2(2.5, 2.5), 0, 3);
  AvoidPast counted(exact_config());
  dwell(counted, Vec2(2.5, 2.5), 0, 1.5);
  const Vec2 v = slow.step(Vec2(12.5, 2.5), 3.0);
  CHECK(v.x() > 0);
  CHECK(v.x() == Approx(counted.step(Vec2(12.5, 2.5), 1.5).x()));
  // A lab robot at 5 cm/s in 5 cm cells leaves the same visits as the scout in 5 m cells.
  AvoidPastConfig lab = exact_config();
  lab.cell_size_m = 0.05;
  lab.radius_m = 0.3;
  lab.cruise_speed_mps = 0.05;
  AvoidPast small(lab);
  dwell(small, Vec2(0.025, 0.025), 0, 20);
  CHECK(small.begin()->visits == Approx(20));
  const Vec2 w = small.step(Vec2(0.125, 0.025), 20.5);
  CHECK(w.x() == Approx(1.0 / 9.0));
}
