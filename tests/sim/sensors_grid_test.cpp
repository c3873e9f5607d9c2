#include "cohort/runtime/rng.hpp"
#include "cohort/sim/sensors/spatial_grid.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

using cohort::runtime::Rng;
using cohort::sim::SpatialGrid;
using cohort::sim::SpatialGridConfig;
using cohort::sim::Vec2;

namespace {

double segment_distance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 == 0.0 ? 0.0 : std::clamp((p - a).dot(d) / l2, 0.0, 1.0);
  return (a + t * d - p).norm();
}

// True when the entry comes within `r` of `c` (edge distance for circles).
bool within(const SpatialGrid::Entry& e, const Vec2& c, double r) {
  if (e.segment) return segment_distance(e.a_m, e.b_m, c) <= r;
  return (e.a_m - c).norm() - e.radius_m <= r;
}

struct Scene {
  std::vector<Vec2> points;
  std::vector<double> radii;
  std::vector<std::pair<Vec2, Vec2>> segments;
};

Scene random_scene(std::uint64_t seed, std::size_t points, std::size_t segments, double size_m) {
  Rng rng(seed);
  Scene s;
  for (std::size_t i = 0; i < points; ++i) {
    s.points.emplace_back(rng.uniform(-size_m, size_m), rng.uniform(-size_m, size_m));
    s.radii.push_back(rng.uniform() < 0.5 ? 0.0 : rng.uniform(0.0, 15.0));
  }
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2 a(rng.uniform(-size_m, size_m), rng.uniform(-size_m, size_m));
    // Short and long walls, some axis-aligned (on cell borders when they fall there).
    const double kind = rng.uniform();
    Vec2 b;
    if (kind < 0.25)
      b = a + Vec2(rng.uniform(-size_m, size_m), 0.0);
    else if (kind < 0.5)
      b = a + Vec2(0.0, rng.uniform(-size_m, size_m));
    else
      b = Vec2(rng.uniform(-size_m, size_m), rng.uniform(-size_m, size_m));
    s.segments.emplace_back(a, b);
  }
  return s;
}

void fill(SpatialGrid& grid, const Scene& s) {
  grid.clear();
  for (std::size_t i = 0; i < s.points.size(); ++i) grid.add_point(static_cast<std::int32_t>(i), s.points[i], s.radii[i]);
  for (std::size_t i = 0; i < s.segments.size(); ++i)
    grid.add_segment(static_cast<std::int32_t>(1000000 + i), s.segments[i].first, s.segments[i].second);
  grid.build();
}

}  // namespace

TEST_CASE("spatial grid finds the same entries as brute force on random scenes") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Scene scene = random_scene(seed, 600, 40, 300.0);
    SpatialGridConfig config;
    config.cell_size_m = seed % 2 == 0 ? 20.0 : 55.0;
    SpatialGrid grid(config);
    fill(grid, scene);
    REQUIRE(grid.size() == 640);

    Rng rng(seed * 77);
    std::vector<SpatialGrid::Entry> out;
    for (int q = 0; q < 300; ++q) {
      // Centres inside and beyond the scene; radii from 0 to a few cells.
      const Vec2 c(rng.uniform(-400.0, 400.0), rng.uniform(-400.0, 400.0));
      const double r = q % 10 == 0 ? 0.0 : rng.uniform(0.0, 120.0);
      grid.query(c, r, out);

      std::set<std::uint32_t> unique;
      for (const auto& e : out) unique.insert(e.index);
      REQUIRE(unique.size() == out.size());  // each entry once

      std::set<std::uint32_t> exact, brute;
      for (const auto& e : out) {
        REQUIRE(e.id == grid.entry(e.index).id);
        if (within(e, c, r)) exact.insert(e.index);
      }
      for (std::uint32_t i = 0; i < grid.size(); ++i)
        if (within(grid.entry(i), c, r)) brute.insert(i);
      REQUIRE(exact == brute);
    }
  }
}

TEST_CASE("spatial grid lists candidates by cell row by row, then in insertion order") {
  SpatialGridConfig config;
  config.cell_size_m = 10.0;
  SpatialGrid grid(config);
  // Corners (0,0) and (30,30) fix the grid: 4 x 4 cells of 10 m.
  grid.add_point(0, {30.0, 30.0});
  grid.add_point(1, {0.0, 0.0});
  grid.add_point(2, {15.0, 15.0});  // cell (1,1)
  grid.add_point(3, {5.0, 15.0});   // cell (0,1)
  grid.add_point(4, {15.0, 5.0});   // cell (1,0)
  grid.add_point(5, {12.0, 12.0});  // cell (1,1), after 2
  grid.add_point(6, {5.0, 5.0});    // cell (0,0), after 1
  grid.build();
  REQUIRE(grid.columns() == 4);
  REQUIRE(grid.rows() == 4);
  CHECK(grid.cell_of({15.0, 5.0}) == 1);
  CHECK(grid.cell_of({5.0, 15.0}) == 4);

  std::vector<SpatialGrid::Entry> out;
  grid.query({10.0, 10.0}, 9.0, out);
  std::vector<std::int32_t> ids;
  for (const auto& e : out) ids.push_back(e.id);
  // Row 0: cell (0,0) holds 1 then 6, cell (1,0) holds 4; row 1: cell (0,1) 3, cell (1,1) 2 then 5.
  CHECK(ids == std::vector<std::int32_t>{1, 6, 4, 3, 2, 5});

  // A second grid built from the same entries lists the same, in the same order.
  SpatialGrid again(config);
  for (std::uint32_t i = 0; i < grid.size(); ++i) again.add_point(grid.entry(i).id, grid.entry(i).a_m);
  again.build();
  std::vector<SpatialGrid::Entry> out2;
  again.query({10.0, 10.0}, 9.0, out2);
  REQUIRE(out2.size() == out.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    CHECK(out2[k].id == out[k].id);
    CHECK(out2[k].index == out[k].index);
  }
}

TEST_CASE("spatial grid order holds on random scenes: cells in scan order, insertion order within a cell") {
  const Scene scene = random_scene(42, 2000, 0, 500.0);
  SpatialGrid grid;
  fill(grid, scene);
  Rng rng(9);
  std::vector<SpatialGrid::Entry> out;
  for (int q = 0; q < 200; ++q) {
    grid.query({rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0)}, rng.uniform(0.0, 150.0), out);
    for (std::size_t k = 1; k < out.size(); ++k) {
      const auto ca = grid.cell_of(out[k - 1].a_m), cb = grid.cell_of(out[k].a_m);
      REQUIRE(ca <= cb);
      if (ca == cb) REQUIRE(out[k - 1].index < out[k].index);
    }
  }
}

TEST_CASE("spatial grid indexes a wall in every cell it crosses and reports it once") {
  SpatialGridConfig config;
  config.cell_size_m = 10.0;
  SpatialGrid grid(config);
  grid.add_point(0, {0.0, 0.0});
  grid.add_point(1, {100.0, 100.0});
  grid.add_segment(7, {0.0, 0.0}, {100.0, 100.0});  // the diagonal, through 10 x 10 cells
  grid.add_segment(8, {0.0, 50.0}, {100.0, 50.0});  // along a cell border
  grid.build();
  REQUIRE(grid.columns() == 11);

  std::vector<SpatialGrid::Entry> out;
  auto count = [&](std::int32_t id) {
    int n = 0;
    for (const auto& e : out) n += e.id == id ? 1 : 0;
    return n;
  };
  // Anywhere along the diagonal, far from both ends, a small query finds it.
  for (double t = 5.0; t < 100.0; t += 7.5) {
    grid.query({t, t}, 0.5, out);
    CHECK(count(7) == 1);
  }
  // The border wall is found from both rows it touches.
  grid.query({33.0, 49.0}, 0.5, out);
  CHECK(count(8) == 1);
  grid.query({33.0, 51.0}, 0.5, out);
  CHECK(count(8) == 1);
  // A query spanning many cells of both walls lists each once.
  grid.query({50.0, 50.0}, 35.0, out);
  CHECK(count(7) == 1);
  CHECK(count(8) == 1);
  // Far from both: neither (cells 2 cells away from any wall).
  grid.query({85.0, 25.0}, 4.0, out);
  CHECK(count(7) == 0);
  CHECK(count(8) == 0);
}

TEST_CASE("spatial grid widens queries by the largest circle so big obstacles are found by their edge") {
  SpatialGridConfig config;
  config.cell_size_m = 10.0;
  SpatialGrid grid(config);
  grid.add_point(0, {0.0, 0.0});
  grid.add_point(1, {100.0, 0.0}, 40.0);  // edge at x = 60
  grid.build();
  std::vector<SpatialGrid::Entry> out;
  grid.query({55.0, 0.0}, 5.0, out);  // reaches x = 60 exactly
  CHECK(std::count_if(out.begin(), out.end(), [](const SpatialGrid::Entry& e) { return e.id == 1; }) == 1);
}

TEST_CASE("spatial grid doubles its cells to honour max_cells and stays exact") {
  SpatialGridConfig config;
  config.cell_size_m = 1.0;
  config.max_cells = 100;
  SpatialGrid grid(config);
  const Scene scene = random_scene(5, 300, 10, 1000.0);
  fill(grid, scene);
  CHECK(grid.columns() * grid.rows() <= 100);
  CHECK(grid.cell_size_m() >= 200.0);
  std::vector<SpatialGrid::Entry> out;
  grid.query({0.0, 0.0}, 300.0, out);
  std::size_t exact = 0, brute = 0;
  for (const auto& e : out) exact += within(e, {0.0, 0.0}, 300.0) ? 1 : 0;
  for (std::uint32_t i = 0; i < grid.size(); ++i) brute += within(grid.entry(i), {0.0, 0.0}, 300.0) ? 1 : 0;
  CHECK(exact == brute);
}

TEST_CASE("spatial grid refuses non-finite entries and answers bad queries with nothing") {
  SpatialGrid grid;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_FALSE(grid.add_point(0, {nan, 0.0}));
  CHECK_FALSE(grid.add_point(0, {0.0, 0.0}, -1.0));
  CHECK_FALSE(grid.add_point(0, {0.0, 0.0}, inf));
  CHECK_FALSE(grid.add_segment(0, {0.0, 0.0}, {inf, 0.0}));
  CHECK(grid.add_point(1, {0.0, 0.0}));
  std::vector<SpatialGrid::Entry> out(3);
  grid.query({0.0, 0.0}, 1.0, out);
  CHECK(out.empty());  // not built yet
  grid.build();
  grid.query({0.0, 0.0}, 1.0, out);
  CHECK(out.size() == 1);
  grid.query({nan, 0.0}, 1.0, out);
  CHECK(out.empty());
  grid.query({0.0, 0.0}, -1.0, out);
  CHECK(out.empty());
  grid.query({0.0, 0.0}, inf, out);
  CHECK(out.empty());
  grid.clear();
  grid.build();
  grid.query({0.0, 0.0}, 1.0, out);
  CHECK(out.empty());
}

TEST_CASE("spatial grid configuration is validated with the parameter and its value") {
  std::string error;
  SpatialGridConfig c;
  CHECK(validate(c, &error));
  c.cell_size_m = 0.0;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "spatial_grid.cell_size_m = 0: must be > 0");
  c.cell_size_m = 1.0;
  c.max_cells = 0;
  CHECK_FALSE(validate(c, &error));
  CHECK(error == "spatial_grid.max_cells = 0: must be in [1, 2.14748e+09]");
}
