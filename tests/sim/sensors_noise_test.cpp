// Seeded noise: its distribution, and perceptions that repeat bit for bit.

#include "cohort/runtime/rng.hpp"
#include "cohort/sim/sensors/gaussian.hpp"
#include "sensors_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace sensors_test;
using cohort::runtime::Rng;

namespace {

struct Moments {
  double n = 0, sum = 0, sum2 = 0;
  void add(double v) {
    n += 1;
    sum += v;
    sum2 += v * v;
  }
  double mean() const { return sum / n; }
  double sigma() const { return std::sqrt(sum2 / n - mean() * mean()); }
};

}  // namespace

TEST_CASE("Box-Muller pairs are independent standard normals") {
  Rng rng(11);
  Moments x, y;
  double cross = 0.0;
  int within_one = 0, within_two = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Vec2 z = cohort::sim::standard_normal_pair(rng);
    REQUIRE(std::isfinite(z.x()));
    REQUIRE(std::isfinite(z.y()));
    x.add(z.x());
    y.add(z.y());
    cross += z.x() * z.y();
    within_one += std::abs(z.x()) < 1.0 ? 1 : 0;
    within_two += std::abs(z.y()) < 2.0 ? 1 : 0;
  }
  CHECK(std::abs(x.mean()) < 0.01);
  CHECK(std::abs(y.mean()) < 0.01);
  CHECK(x.sigma() == Approx(1.0).margin(0.01));
  CHECK(y.sigma() == Approx(1.0).margin(0.01));
  CHECK(std::abs(cross / n) < 0.01);
  CHECK(within_one / double(n) == Approx(0.6827).margin(0.005));
  CHECK(within_two / double(n) == Approx(0.9545).margin(0.003));

  Rng a(3), b(3);
  CHECK(cohort::sim::standard_normal(a) == cohort::sim::standard_normal_pair(b).x());
}

TEST_CASE("position noise has the configured sigma on every kind of reading, and the pose its own") {
  SensorConfig c;
  c.position_noise_m = 0.5;
  c.localization_noise_m = 0.25;
  c.localization_heading_noise_rad = 0.0625;
  c.seed = 99;
  Sensors sensors(rate(10.0), std::vector{setup(1, c), setup(2)});
  Moments obstacle_x, obstacle_y, wall_y, mate_x, object_x, object_y, pose_x, pose_y, heading;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    WorldState w;
    w.tick = static_cast<std::uint64_t>(k);
    w.time_s = 0.1 * k;
    w.robots = {robot(1, {0.0, 0.0}, 0.5), robot(2, {8.0, 0.0})};
    w.obstacles = {{{0.0, 10.0}, 1.0}};
    w.walls = {{{-20.0, -20.0}, {20.0, -20.0}}};
    w.objects = {object(4, "can", "red", {-10.0, 0.0}, 0.2)};
    sensors.update(w);
    Perception p;
    REQUIRE(sensors.sense(w, 1, p));
    REQUIRE(p.obstacles.size() == 2);
    REQUIRE(p.teammates.size() == 1);
    REQUIRE(p.objects.size() == 1);
    const Vec2 own = p.pose.position_m;
    pose_x.add(own.x());
    pose_y.add(own.y());
    heading.add(p.pose.heading_rad - 0.5);
    // Obstacles and objects are measured from the true position; teammates from the
    // perceived one (pose + offset is the reported position).
    obstacle_x.add(p.obstacles[0].offset_m.x());
    obstacle_y.add(p.obstacles[0].offset_m.y() - 10.0);
    wall_y.add(p.obstacles[1].offset_m.y() + 20.0);
    mate_x.add(own.x() + p.teammates[0].offset_m.x() - 8.0);
    object_x.add(p.objects[0].offset_m.x() + 10.0);
    object_y.add(p.objects[0].offset_m.y());
  }
  for (const Moments* m : {&obstacle_x, &obstacle_y, &wall_y, &mate_x, &object_x, &object_y}) {
    CHECK(std::abs(m->mean()) < 0.02);
    CHECK(m->sigma() == Approx(0.5).margin(0.015));
  }
  CHECK(std::abs(pose_x.mean()) < 0.01);
  CHECK(pose_x.sigma() == Approx(0.25).margin(0.0075));
  CHECK(pose_y.sigma() == Approx(0.25).margin(0.0075));
  CHECK(std::abs(heading.mean()) < 0.002);
  CHECK(heading.sigma() == Approx(0.0625).margin(0.002));
}

namespace {

// A busy scene: 40 robots moving on circles, obstacles, walls, objects.
WorldState busy_state(int k) {
  WorldState w;
  w.tick = static_cast<std::uint64_t>(k);
  w.time_s = 0.1 * k;
  Rng layout(5);
  for (int i = 0; i < 40; ++i) {
    const Vec2 centre(layout.uniform(0.0, 200.0), layout.uniform(0.0, 200.0));
    const double phase = layout.uniform(0.0, 6.28);
    const double a = phase + 0.05 * k;
    w.robots.push_back(robot(100 + i, centre + 10.0 * cohort::runtime::unit_vector(a), a + 1.57, 0.5));
  }
  w.robots[7].alive = false;
  for (int i = 0; i < 60; ++i)
    w.obstacles.push_back({{layout.uniform(0.0, 200.0), layout.uniform(0.0, 200.0)}, layout.uniform(1.0, 5.0)});
  w.walls = {{{0, 0}, {200, 0}}, {{200, 0}, {200, 200}}, {{200, 200}, {0, 200}}, {{0, 200}, {0, 0}}, {{50, 50}, {120, 90}}};
  for (int i = 0; i < 20; ++i)
    w.objects.push_back(object(i, i % 2 ? "can" : "basket", "red", {layout.uniform(0.0, 200.0), layout.uniform(0.0, 200.0)}, 0.3));
  return w;
}

std::vector<RobotSensorSetup> busy_setup(std::uint64_t seed) {
  std::vector<RobotSensorSetup> robots;
  for (int i = 0; i < 40; ++i) {
    SensorConfig c;
    c.obstacle_range_m = 30.0;
    c.teammate_range_m = i % 3 == 0 ? 0.0 : 40.0;
    c.object_range_m = 50.0;
    c.position_noise_m = 0.3;
    c.localization_noise_m = 0.1;
    c.localization_heading_noise_rad = 0.01;
    c.teammate_delay_s = 0.5;
    c.teammate_drop_rate = 0.3;
    c.teammate_max_age_s = 2.0;
    c.seed = seed;
    robots.push_back(setup(100 + i, c, i % 4 == 0 ? 1 : -1));
  }
  return robots;
}

}  // namespace

TEST_CASE("the same seed gives the same perceptions bit for bit, in any sensing order, any number of times") {
  Sensors forward(rate(10.0), busy_setup(1234));
  Sensors backward(rate(10.0), busy_setup(1234));
  Sensors other_seed(rate(10.0), busy_setup(1235));
  REQUIRE(forward.valid());
  std::vector<Perception> a(40), b(40), c(40);
  int differing = 0, teammates_seen = 0;
  for (int k = 0; k < 60; ++k) {
    const WorldState w = busy_state(k);
    forward.update(w);
    backward.update(w);
    other_seed.update(w);
    for (int i = 0; i < 40; ++i) REQUIRE(forward.sense(w, 100 + i, a[static_cast<std::size_t>(i)]));
    for (int i = 39; i >= 0; --i) {
      // Sensing twice changes nothing.
      REQUIRE(backward.sense(w, 100 + i, b[static_cast<std::size_t>(i)]));
      REQUIRE(backward.sense(w, 100 + i, b[static_cast<std::size_t>(i)]));
    }
    for (int i = 0; i < 40; ++i) REQUIRE(other_seed.sense(w, 100 + i, c[static_cast<std::size_t>(i)]));
    for (std::size_t i = 0; i < 40; ++i) {
      REQUIRE(same_perception(a[i], b[i]));
      differing += same_perception(a[i], c[i]) ? 0 : 1;
      teammates_seen += static_cast<int>(a[i].teammates.size());
    }
  }
  CHECK(teammates_seen > 1000);  // the scene exercises the reports
  CHECK(differing > 2000);       // another seed: other noise nearly everywhere
}

TEST_CASE("a separate scratch per thread gives the same perception as the sensors' own") {
  Sensors sensors(rate(10.0), busy_setup(8));
  cohort::sim::SenseScratch scratch;
  for (int k = 0; k < 10; ++k) {
    const WorldState w = busy_state(k);
    sensors.update(w);
    for (int i = 0; i < 40; ++i) {
      Perception own, separate;
      REQUIRE(sensors.sense(w, 100 + i, own));
      REQUIRE(static_cast<const Sensors&>(sensors).sense(w, 100 + i, separate, scratch));
      REQUIRE(same_perception(own, separate));
    }
  }
}
