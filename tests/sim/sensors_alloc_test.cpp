// The sensors' hot path does not allocate once warm. This file replaces the global
// operator new of the sim_sensors_tests binary with one that counts, while asked to.

#include "cohort/runtime/rng.hpp"
#include "sensors_test_support.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <new>
#include <vector>

namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;

void* counted_alloc(std::size_t size, std::size_t alignment) {
  if (g_counting) ++g_allocations;
  if (size == 0) size = 1;
  void* p = alignment <= alignof(std::max_align_t) ? std::malloc(size)
                                                    : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return counted_alloc(size, alignof(std::max_align_t)); }
void* operator new[](std::size_t size) { return counted_alloc(size, alignof(std::max_align_t)); }
void* operator new(std::size_t size, std::align_val_t a) { return counted_alloc(size, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return counted_alloc(size, static_cast<std::size_t>(a)); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace sensors_test;

TEST_CASE("update and sense do not allocate once the sensors have seen a few ticks") {
  // 300 robots wandering inside a walled 400 m square, with units, ranges, noise,
  // delays and losses all in use.
  cohort::runtime::Rng layout(3);
  std::vector<Vec2> start;
  std::vector<RobotSensorSetup> robots;
  for (int i = 0; i < 300; ++i) {
    start.emplace_back(layout.uniform(20.0, 380.0), layout.uniform(20.0, 380.0));
    SensorConfig c;
    c.teammate_range_m = 40.0;
    c.position_noise_m = 0.2;
    c.teammate_delay_s = 1.0;
    c.teammate_drop_rate = 0.2;
    c.teammate_max_age_s = 3.0;
    robots.push_back(setup(i, c, i % 5 == 0 ? i % 3 : -1));
  }
  Sensors sensors(rate(10.0), robots);
  REQUIRE(sensors.valid());

  WorldState w;
  for (int i = 0; i < 300; ++i) w.robots.push_back(robot(i, start[static_cast<std::size_t>(i)]));
  for (int i = 0; i < 150; ++i)
    w.obstacles.push_back({{layout.uniform(0.0, 400.0), layout.uniform(0.0, 400.0)}, layout.uniform(1.0, 6.0)});
  w.walls = {{{0, 0}, {400, 0}}, {{400, 0}, {400, 400}}, {{400, 400}, {0, 400}}, {{0, 400}, {0, 0}}};
  for (int i = 0; i < 40; ++i)
    w.objects.push_back(object(i, "can", "red", {layout.uniform(0.0, 400.0), layout.uniform(0.0, 400.0)}, 0.2));

  // The counter sees allocations (so a zero below means something).
  g_allocations = 0;
  g_counting = true;
  { std::vector<int> probe(10); probe[0] = 1; }
  g_counting = false;
  REQUIRE(g_allocations == 1);

  Perception p;
  long allocations = 0;
  std::size_t seen = 0;
  for (int k = 0; k < 60; ++k) {
    w.tick = static_cast<std::uint64_t>(k);
    w.time_s = 0.1 * k;
    for (int i = 0; i < 300; ++i)
      w.robots[static_cast<std::size_t>(i)].pose.position_m =
          start[static_cast<std::size_t>(i)] + 15.0 * cohort::runtime::unit_vector(0.02 * k * (1 + i % 7));
    const bool measure = k >= 40;  // after 4 s of warm-up (the max age is 3 s)
    g_allocations = 0;
    g_counting = measure;
    sensors.update(w);
    for (int i = 0; i < 300; ++i) {
      const bool ok = sensors.sense(w, i, p);
      g_counting = false;
      REQUIRE(ok);
      seen += p.teammates.size() + p.obstacles.size() + p.objects.size();
      g_counting = measure;
    }
    g_counting = false;
    allocations += g_allocations;
  }
  CHECK(allocations == 0);
  CHECK(seen > 10000);
}
