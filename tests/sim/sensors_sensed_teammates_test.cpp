// Teammates sensed by the robot's own sensors (SensorConfig::teammate_source = sensed)
// instead of reported: in range only, now, with the sensor's noise.

#include "sensors_test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace sensors_test;
using cohort::runtime::TeammateSource;

namespace {

SensorConfig sensed(double range_m, double noise_m = 0.0, std::uint64_t seed = 1) {
  SensorConfig c;
  c.teammate_source = TeammateSource::sensed;
  c.obstacle_range_m = range_m;
  c.position_noise_m = noise_m;
  c.seed = seed;
  return c;
}

// Robot 1 at the origin; robot 2 at `far`, robot 3 at `near`, both of radius 0.5.
WorldState scene(Vec2 near, Vec2 far, std::uint64_t tick = 0, double period_s = 0.1) {
  WorldState w;
  w.tick = tick;
  w.time_s = static_cast<double>(tick) * period_s;
  w.robots.push_back(robot(1, {0.0, 0.0}));
  w.robots.push_back(robot(2, far, 1.0, 2.0));
  w.robots.push_back(robot(3, near, -1.0, 3.0));
  return w;
}

}  // namespace

TEST_CASE("a sensed teammate appears, noisy, only while its edge is within the sensor's range") {
  Sensors sensors(rate(10.0), std::vector{setup(1, sensed(30.0, 0.5)), setup(2), setup(3)});
  REQUIRE(sensors.valid());
  // Robot 3 at 20 m (in range); robot 2 at 30.4 m, its edge at 29.9 m (in range), then at 31 m (out).
  for (const double far_x : {30.4, 31.0}) {
    const WorldState w = scene({20.0, 0.0}, {far_x, 0.0});
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    const bool far_seen = far_x < 30.5;
    REQUIRE(p.teammates.size() == (far_seen ? 2u : 1u));
    const auto& t = p.teammates[0];
    CHECK(t.id == 3);
    CHECK(t.offset_m != Vec2(20.0, 0.0));              // noisy...
    CHECK((t.offset_m - Vec2(20.0, 0.0)).norm() < 4.3);  // ...by the sensor's sigma (|noise| < 8.6 sigma)
    CHECK(t.age_s == 0.0);
    CHECK(t.heading_rad == 0.0);  // a range sensor sees no heading nor speed
    CHECK(t.speed_mps == 0.0);
    if (far_seen) CHECK(p.teammates[1].id == 2);
  }
}

TEST_CASE("sensed teammates without noise are exact, and the same seed gives the same noise") {
  const WorldState w = scene({5.0, 5.0}, {100.0, 0.0}, 7);
  Sensors exact(rate(10.0), std::vector{setup(1, sensed(30.0)), setup(2), setup(3)});
  exact.update(w);
  Perception p;
  REQUIRE(exact.sense(w, 1, p));
  REQUIRE(p.teammates.size() == 1);
  CHECK(p.teammates[0].offset_m == Vec2(5.0, 5.0));

  Sensors a(rate(10.0), std::vector{setup(1, sensed(30.0, 1.0, 9)), setup(2), setup(3)});
  Sensors b(rate(10.0), std::vector{setup(1, sensed(30.0, 1.0, 9)), setup(2), setup(3)});
  Sensors other(rate(10.0), std::vector{setup(1, sensed(30.0, 1.0, 10)), setup(2), setup(3)});
  a.update(w);
  b.update(w);
  other.update(w);
  Perception pa, pb, po;
  REQUIRE(a.sense(w, 1, pa));
  REQUIRE(b.sense(w, 1, pb));
  REQUIRE(other.sense(w, 1, po));
  CHECK(same_perception(pa, pb));
  CHECK(pa.teammates[0].offset_m != po.teammates[0].offset_m);
}

TEST_CASE("with sensed teammates the report delay does not delay them: they are where they are now") {
  SensorConfig late = sensed(60.0);
  late.teammate_delay_s = 7.0;  // the report's UGV link
  SensorConfig reported = late;
  reported.teammate_source = TeammateSource::reported;
  Sensors sensors(rate(10.0), std::vector{setup(1, late), setup(4, reported), setup(2), setup(3)});
  REQUIRE(sensors.valid());
  for (std::uint64_t k = 0; k <= 80; ++k) {
    // Robot 3 walks east 0.5 m a tick; robot 4 stands beside robot 1.
    const double x = 0.5 * static_cast<double>(k);
    WorldState w = scene({x, 1.0}, {200.0, 0.0}, k);
    w.robots.push_back(robot(4, {0.0, 0.0}));
    sensors.update(w);
    Perception p, q;
    REQUIRE(sensors.sense(w, 1, p));
    REQUIRE(sensors.sense(w, 4, q));
    // Sensed: robot 3 (and robot 4 beside), now, from the first tick on.
    REQUIRE(p.teammates.size() == 2);
    CHECK(p.teammates[0].id == 4);
    CHECK(p.teammates[1].id == 3);
    CHECK(p.teammates[1].offset_m == Vec2(x, 1.0));
    CHECK(p.teammates[1].age_s == 0.0);
    // Reported: nothing for 7 s, then where robot 3 was 7 s ago.
    if (k < 70) {
      CHECK(q.teammates.empty());
    } else {
      const auto* t = std::find_if(q.teammates.begin(), q.teammates.end(), [](const auto& r) { return r.id == 3; });
      REQUIRE(t != q.teammates.end());
      CHECK(std::abs(t->age_s - 7.0) < 1e-9);
      CHECK(std::abs(t->offset_m.x() - 0.5 * static_cast<double>(k - 70)) < 1e-9);
    }
  }
}

TEST_CASE("a robot's teammate source switches at run time, and a dead teammate is not sensed") {
  Sensors sensors(rate(10.0), std::vector{setup(1, {}, 0), setup(2, {}, 0), setup(3, {}, 1)});
  WorldState w = scene({10.0, 0.0}, {500.0, 0.0});
  sensors.update(w);
  Perception p;
  REQUIRE(sensors.sense(w, 1, p));
  REQUIRE(p.teammates.size() == 1);  // reported: its unit (robot 2) at any distance
  CHECK(p.teammates[0].id == 2);

  REQUIRE(sensors.set_teammate_source(1, TeammateSource::sensed));
  CHECK_FALSE(sensors.set_teammate_source(9, TeammateSource::sensed));
  CHECK(sensors.config_of(1)->teammate_source == TeammateSource::sensed);
  REQUIRE(sensors.sense(w, 1, p));
  REQUIRE(p.teammates.size() == 1);  // sensed: robot 3 (another unit) in range, not robot 2 at 500 m
  CHECK(p.teammates[0].id == 3);

  w.robots[2].alive = false;
  sensors.update(w);
  REQUIRE(sensors.sense(w, 1, p));
  CHECK(p.teammates.empty());
}
