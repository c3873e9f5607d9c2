// Teammates' position reports: delay, loss, maximum age, death, reset.

#include "sensors_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace sensors_test;

namespace {

// Where robot 2 is at step k of the hand-made runs.
Vec2 sender_at(int k) { return {static_cast<double>(k), 2.0 * k}; }
// Where robot 1 (the receiver) is at step k.
Vec2 receiver_at(int k) { return {0.0, -static_cast<double>(k)}; }

WorldState step_state(int k, double period_s, bool sender_alive = true) {
  WorldState w;
  w.tick = static_cast<std::uint64_t>(k);
  w.time_s = k * period_s;
  w.robots.push_back(robot(1, receiver_at(k)));
  RobotBody s = robot(2, sender_at(k), 0.125 * k, 0.5 * k);
  s.alive = sender_alive;
  w.robots.push_back(s);
  return w;
}

SensorConfig reports(double delay_s, double drop_rate, double max_age_s = 10.0, std::uint64_t seed = 1) {
  SensorConfig c;
  c.teammate_delay_s = delay_s;
  c.teammate_drop_rate = drop_rate;
  c.teammate_max_age_s = max_age_s;
  c.seed = seed;
  return c;
}

}  // namespace

TEST_CASE("a delayed teammate report gives the position, heading and speed of delay_s ago, with its age") {
  // 4 Hz: every time is exact in binary, so the ages are exact too.
  Sensors sensors(rate(4.0), std::vector{setup(1, reports(1.0, 0.0)), setup(2)});
  REQUIRE(sensors.valid());
  CHECK(sensors.history_capacity() == 7);  // (1 s + one period) at 4 Hz, plus two
  for (int k = 0; k < 20; ++k) {
    const WorldState w = step_state(k, 0.25);
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    if (k < 4) {
      CHECK(p.teammates.empty());  // no report has arrived yet
      continue;
    }
    REQUIRE(p.teammates.size() == 1);
    const auto& t = p.teammates[0];
    CHECK(t.id == 2);
    CHECK(t.age_s == 1.0);
    CHECK(t.offset_m == sender_at(k - 4) - receiver_at(k));
    CHECK(t.heading_rad == 0.125 * (k - 4));
    CHECK(t.speed_mps == 0.5 * (k - 4));
  }
  CHECK(sensors.history_overruns() == 0);
}

TEST_CASE("a delay between ticks gives the newest report that has arrived") {
  Sensors sensors(rate(4.0), std::vector{setup(1, reports(0.3, 0.0)), setup(2)});
  for (int k = 0; k < 12; ++k) {
    const WorldState w = step_state(k, 0.25);
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    if (k < 2) {
      CHECK(p.teammates.empty());
      continue;
    }
    REQUIRE(p.teammates.size() == 1);
    CHECK(p.teammates[0].age_s == 0.5);  // the report of two ticks ago; one tick ago is 0.05 s short
    CHECK(p.teammates[0].offset_m == sender_at(k - 2) - receiver_at(k));
  }
}

TEST_CASE("a delay of whole ticks at 10 Hz picks the report of exactly that many ticks ago despite rounding") {
  Sensors sensors(rate(10.0), std::vector{setup(1, reports(0.7, 0.0)), setup(2)});
  for (int k = 0; k < 40; ++k) {
    const WorldState w = step_state(k, 0.1);
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    if (k < 7) {
      CHECK(p.teammates.empty());
      continue;
    }
    REQUIRE(p.teammates.size() == 1);
    CHECK(p.teammates[0].age_s == Approx(0.7).margin(1e-12));
    CHECK(p.teammates[0].offset_m == sender_at(k - 7) - receiver_at(k));
  }
}

TEST_CASE("drop rate 0 delivers every report and drop rate 1 delivers none") {
  Sensors sensors(rate(8.0), std::vector{setup(1, reports(0.0, 0.0)), setup(2, reports(0.0, 1.0))});
  for (int k = 0; k < 500; ++k) {
    const WorldState w = step_state(k, 0.125);
    sensors.update(w);
    Perception p1, p2;
    REQUIRE(sensors.sense(w, 1, p1));
    REQUIRE(sensors.sense(w, 2, p2));
    REQUIRE(p1.teammates.size() == 1);
    CHECK(p1.teammates[0].age_s == 0.0);
    CHECK(p1.teammates[0].offset_m == sender_at(k) - receiver_at(k));
    CHECK(p2.teammates.empty());
  }
}

TEST_CASE("a seeded drop rate of 0.3 loses about 30 percent of reports, keeping the last one received") {
  const double period = 0.125;
  Sensors sensors(rate(8.0), std::vector{setup(1, reports(0.0, 0.3, 10.0, 2024)), setup(2)});
  const int steps = 10000;
  int lost = 0;
  for (int k = 0; k < steps; ++k) {
    const WorldState w = step_state(k, period);
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    REQUIRE(p.teammates.size() == 1);  // 80 losses in a row (10 s) never happen
    const auto& t = p.teammates[0];
    if (t.age_s > 0.0) ++lost;
    // The report kept is one taken a whole number of ticks ago, showing where the
    // sender was then.
    const double ticks_back = t.age_s / period;
    REQUIRE(ticks_back == std::floor(ticks_back));
    CHECK(t.offset_m == sender_at(k - static_cast<int>(ticks_back)) - receiver_at(k));
  }
  const double fraction = static_cast<double>(lost) / steps;
  CHECK(fraction > 0.28);
  CHECK(fraction < 0.32);
}

TEST_CASE("a report older than teammate_max_age_s is no longer given") {
  const double period = 0.125;
  // Losing 70 %: all of the last five reports (ages 0 to 0.5 s) lost about 0.7^5 = 17 % of the time.
  Sensors sensors(rate(8.0), std::vector{setup(1, reports(0.0, 0.7, 0.5, 5)), setup(2)});
  CHECK(sensors.history_capacity() == 6);  // 0.5 s at 8 Hz, plus two
  const int steps = 5000;
  int absent = 0;
  for (int k = 0; k < steps; ++k) {
    const WorldState w = step_state(k, period);
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    if (p.teammates.empty()) {
      ++absent;
      continue;
    }
    CHECK(p.teammates[0].age_s <= 0.5);
  }
  const double fraction = static_cast<double>(absent) / steps;
  CHECK(fraction > 0.14);
  CHECK(fraction < 0.20);
}

TEST_CASE("a stale teammate report is repeated exactly, noise included") {
  SensorConfig c = reports(0.0, 0.5, 10.0, 77);
  c.position_noise_m = 0.5;
  Sensors sensors(rate(8.0), std::vector{setup(1, c), setup(2)});
  int repeats = 0;
  cohort::runtime::TeammateReading last;
  for (int k = 0; k < 400; ++k) {
    WorldState w = step_state(k, 0.125);
    w.robots[0].pose.position_m = Vec2(0.0, 0.0);  // the receiver stays put
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    REQUIRE(p.teammates.size() == 1);
    const auto& t = p.teammates[0];
    if (k > 0 && t.age_s == last.age_s + 0.125) {
      ++repeats;
      CHECK(same_bits(t.offset_m, last.offset_m));
    }
    last = t;
  }
  CHECK(repeats > 100);
}

TEST_CASE("a dead teammate is not reported, nor are reports taken while it was dead") {
  // 1 s delay at 4 Hz: a report arrives 4 ticks after it is taken. The sender is
  // dead at ticks 10 and 11.
  Sensors sensors(rate(4.0), std::vector{setup(1, reports(1.0, 0.0)), setup(2)});
  for (int k = 0; k < 24; ++k) {
    const bool alive = k < 10 || k >= 12;
    const WorldState w = step_state(k, 0.25, alive);
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    // Dead now (10, 11): nothing. Alive again, reports 8 and 9 arrive (12, 13); the
    // ones of 10 and 11 were never sent (14, 15): nothing, not the older report 9.
    const bool expected = (k >= 4 && k < 10) || k == 12 || k == 13 || k >= 16;
    CHECK(p.teammates.size() == (expected ? 1u : 0u));
    if (expected && !p.teammates.empty()) {
      CHECK(p.teammates[0].offset_m == sender_at(k - 4) - receiver_at(k));
      CHECK(p.teammates[0].age_s == 1.0);
    }
  }
}

TEST_CASE("a lossy receiver keeps the report it got before a teammate's death gap, up to the max age") {
  // Losing almost nothing (the seed keeps every report here), a lossy receiver looks
  // past reports that were never sent.
  Sensors sensors(rate(4.0), std::vector{setup(1, reports(1.0, 1e-12, 10.0)), setup(2)});
  for (int k = 0; k < 20; ++k) {
    const WorldState w = step_state(k, 0.25, k < 10 || k >= 12);
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    if (k == 14 || k == 15) {
      REQUIRE(p.teammates.size() == 1);
      CHECK(p.teammates[0].offset_m == sender_at(9) - receiver_at(k));
      CHECK(p.teammates[0].age_s == 0.25 * (k - 9));
    }
  }
}

TEST_CASE("a world reset (time going back) forgets every report") {
  Sensors sensors(rate(4.0), std::vector{setup(1, reports(1.0, 0.0)), setup(2)});
  for (int k = 0; k < 10; ++k) sensors.update(step_state(k, 0.25));
  for (int k = 0; k < 8; ++k) {
    const WorldState w = step_state(k, 0.25);
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    CHECK(p.teammates.size() == (k >= 4 ? 1u : 0u));
  }
}

TEST_CASE("updates faster than the configured rate are counted as history overruns") {
  Sensors slow(rate(4.0), std::vector{setup(1, reports(1.0, 0.0)), setup(2)});
  Sensors fast(rate(4.0), std::vector{setup(1, reports(1.0, 0.0)), setup(2)});
  for (int k = 0; k < 40; ++k) {
    slow.update(step_state(k, 0.25));
    fast.update(step_state(k, 0.125));
  }
  CHECK(slow.history_overruns() == 0);
  CHECK(fast.history_overruns() == 40 - 7 + 1);  // once the ring is full, every update
  CHECK(fast.updates() == 40);
}
