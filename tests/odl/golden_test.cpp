// The golden ODL files: each fail_*.ovl with its exact rendered diagnostics
// (fail_*.expected), each ok_*.ovl with its exact description (ok_*.expected).
// tests/sim/testdata/odl/regenerate.sh rewrites the expectations; review the diff.

#include "cohort/odl/describe.hpp"
#include "cohort/odl/diagnostic_kinds.hpp"
#include "cohort/odl/heightmap.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/read_file.hpp"

#include "golden_files.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using cohort::support::Diagnostics;
using cohort::support::Severity;
using namespace cohort::odl;

using cohort::test::slurp;

namespace {

const fs::path kTestData(COHORT_ODL_TESTDATA_DIR);

// The test files whose names start with `prefix`, sorted.
std::vector<fs::path> files(const std::string& prefix) { return cohort::test::golden_files(kTestData, prefix, ".ovl"); }

fs::path expected_of(const fs::path& ovl) {
  fs::path p = ovl;
  return p.replace_extension(".expected");
}

struct Parsed {
  bool ok = false;
  Overlay overlay;
  Diagnostics diags;
};

// Parses a test file under its bare name, and reads its heightmap beside it, as
// regenerate.sh runs the checker.
Parsed parse_file(const fs::path& path) {
  Parsed p;
  p.ok = parse_overlay(slurp(path), path.filename().string(), &p.overlay, p.diags);
  load_heightmap(&p.overlay, kTestData.string(), p.diags, cohort::support::read_file);
  return p;
}

}  // namespace

TEST_CASE("each fail_*.ovl renders exactly the diagnostics in its .expected file, carets included") {
  const auto fails = files("fail_");
  REQUIRE(fails.size() >= diagnostic_kinds().size() - 1);
  for (const auto& path : fails) {
    INFO(path.filename().string());
    const Parsed p = parse_file(path);
    REQUIRE(fs::exists(expected_of(path)));
    CHECK(p.diags.render() == slurp(expected_of(path)));
    CHECK_FALSE(p.diags.all().empty());
    // The result says whether there were errors; a file of warnings alone is valid.
    CHECK(p.ok == !p.diags.has_errors());
  }
}

TEST_CASE("every ODL diagnostic kind has a failing example, and every example's diagnostic has an ODL kind") {
  for (const auto& kind : diagnostic_kinds()) {
    if (kind.example == DiagnosticExample::special) continue;  // odl_parser_test.cpp
    INFO(std::string(kind.name));
    const fs::path path = kTestData / ("fail_" + std::string(kind.name) + ".ovl");
    REQUIRE(fs::exists(path));
    const Parsed p = parse_file(path);
    const bool shown =
        std::any_of(p.diags.all().begin(), p.diags.all().end(), [&](const auto& d) { return d.kind == kind.id; });
    CHECK(shown);
  }
  for (const auto& path : files("fail_")) {
    const Parsed p = parse_file(path);
    for (const auto& d : p.diags.all()) {
      INFO(path.filename().string() << ": " << d.message);
      CHECK(kind_of(d) != nullptr);
    }
  }
}

TEST_CASE("the ODL catalogue's names are snake_case, each with a summary") {
  for (const auto& k : diagnostic_kinds()) {
    INFO(std::string(k.name));
    CHECK(k.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos);
    CHECK_FALSE(k.summary.empty());
  }
}

TEST_CASE("each ok_*.ovl parses with no diagnostics and describes exactly as its .expected file") {
  const auto oks = files("ok_");
  REQUIRE(oks.size() == 11);
  for (const auto& path : oks) {
    INFO(path.filename().string());
    const Parsed p = parse_file(path);
    INFO(p.diags.render());
    CHECK(p.ok);
    CHECK(p.diags.all().empty());
    REQUIRE(fs::exists(expected_of(path)));
    CHECK(describe(p.overlay) == slurp(expected_of(path)));
  }
}

TEST_CASE("ok_wall.ovl: WALL is an unnamed polyline that may continue over lines") {
  const Parsed p = parse_file(kTestData / "ok_wall.ovl");
  REQUIRE(p.overlay.count(MeasureKind::wall) == 3);
  const Measure& l = p.overlay.measures[1];
  CHECK(l.name.empty());
  REQUIRE(l.points.size() == 4);
  CHECK(l.points[0] == Vec2(0, 5));
  CHECK(l.points[3] == Vec2(10, 8));
  CHECK_FALSE(l.size);
}

TEST_CASE("ok_room.ovl and ok_door.ovl: ROOM is a named polygon, DOOR a named two-point opening") {
  const Parsed rooms = parse_file(kTestData / "ok_room.ovl");
  const Measure* lab = rooms.overlay.find(MeasureKind::room, "robot lab");
  REQUIRE(lab != nullptr);
  REQUIRE(lab->points.size() == 4);
  CHECK(lab->points[2] == Vec2(10.7, 6.1));
  const Measure* closet = rooms.overlay.find(MeasureKind::room, "Closet");
  REQUIRE(closet != nullptr);
  CHECK(closet->hidden);
  CHECK(closet->points.size() == 3);

  const Parsed doors = parse_file(kTestData / "ok_door.ovl");
  const Measure* door = doors.overlay.find(MeasureKind::door, "LabDoor");
  REQUIRE(door != nullptr);
  REQUIRE(door->points.size() == 2);
  CHECK(door->points[0] == Vec2(10, 2));
  CHECK(door->points[1] == Vec2(10, 3));
  CHECK_FALSE(door->size);
  const Measure* back = doors.overlay.find(MeasureKind::door, "Back Door");
  REQUIRE(back != nullptr);
  CHECK(back->hidden);
}

TEST_CASE("ok_hallway.ovl: HALLWAY's last number is its width") {
  const Parsed p = parse_file(kTestData / "ok_hallway.ovl");
  const Measure* main_hall = p.overlay.find(MeasureKind::hallway, "Main");
  REQUIRE(main_hall != nullptr);
  REQUIRE(main_hall->points.size() == 2);
  CHECK(main_hall->points[1] == Vec2(12.5, 1.35));
  CHECK(*main_hall->size == 2.7);
  const Measure* east = p.overlay.find(MeasureKind::hallway, "East Wing");
  REQUIRE(east != nullptr);
  REQUIRE(east->points.size() == 3);
  CHECK(east->points[2] == Vec2(14, 12.6));
  CHECK(*east->size == 1.8);
}

TEST_CASE("ok_attractor.ovl and ok_basket.ovl: a position, a radius and an optional colour") {
  const Parsed a = parse_file(kTestData / "ok_attractor.ovl");
  REQUIRE(a.overlay.count(MeasureKind::attractor) == 3);
  CHECK(a.overlay.measures[0].colour == "red");
  CHECK(a.overlay.measures[1].colour.empty());
  CHECK(a.overlay.measures[2].points[0] == Vec2(1, -2));
  CHECK(*a.overlay.measures[2].size == 0.25);
  CHECK(a.overlay.measures[2].colour == "Light Blue");
  const Parsed b = parse_file(kTestData / "ok_basket.ovl");
  REQUIRE(b.overlay.count(MeasureKind::basket) == 2);
  CHECK(b.overlay.measures[0].points[0] == Vec2(8, 1));
  CHECK(*b.overlay.measures[0].size == 0.5);
  CHECK(b.overlay.measures[0].colour == "green");
  CHECK(b.overlay.measures[1].colour.empty());
}

TEST_CASE("ok_named_wall.ovl: a WALL may have a name before its points, bare or quoted, hidden by '*'") {
  const Parsed p = parse_file(kTestData / "ok_named_wall.ovl");
  REQUIRE(p.overlay.count(MeasureKind::wall) == 4);
  const Measure& quoted = p.overlay.measures[0];
  CHECK(quoted.name == "w1");
  CHECK(quoted.hidden);
  REQUIRE(quoted.points.size() == 3);
  CHECK(quoted.points[1] == Vec2(94, 3));
  const Measure* bare = p.overlay.find(MeasureKind::wall, "W4");
  REQUIRE(bare != nullptr);
  CHECK_FALSE(bare->hidden);
  CHECK(bare->points.size() == 3);
  CHECK(p.overlay.find(MeasureKind::wall, "w2")->points.size() == 3);  // Continued on the next line.
  CHECK(p.overlay.measures[3].name.empty());
  CHECK(p.overlay.measures[3].points.size() == 2);
}

TEST_CASE("ok_centerline_hallway.ovl: HALLWAY name CENTERLINE ... WIDTH w EXTENTS ... is a centre line and a width") {
  const Parsed p = parse_file(kTestData / "ok_centerline_hallway.ovl");
  const Measure* h = p.overlay.find(MeasureKind::hallway, "hallway2");
  REQUIRE(h != nullptr);
  CHECK(h->hidden);
  REQUIRE(h->points.size() == 2);
  CHECK(h->points[1] == Vec2(10, 0));
  CHECK(*h->size == 2);
  REQUIRE(h->extents.size() == 4);
  CHECK(h->extents[2] == Vec2(10, 1));
  const Measure* main_hall = p.overlay.find(MeasureKind::hallway, "Main Hall");
  REQUIRE(main_hall != nullptr);
  CHECK(main_hall->extents.empty());
  CHECK(*main_hall->size == 2.5);
  CHECK(*p.overlay.find(MeasureKind::hallway, "Old")->size == 1.5);
  CHECK(p.overlay.find(MeasureKind::door, "door1")->hidden);
  CHECK(p.overlay.find(MeasureKind::room, "room2")->points.size() == 4);
}

TEST_CASE("ok_heading.ovl and ok_heightmap.ovl: HEADING is kept, HEIGHTMAP's heights are read beside the overlay") {
  const Parsed heading = parse_file(kTestData / "ok_heading.ovl");
  REQUIRE(heading.overlay.heading_deg);
  CHECK(*heading.overlay.heading_deg == 92.5);
  const Parsed p = parse_file(kTestData / "ok_heightmap.ovl");
  REQUIRE(p.overlay.heightmap);
  const Heightmap& h = *p.overlay.heightmap;
  CHECK(h.file == "ok_heightmap.hm");
  CHECK(h.size_m == Vec2(40, 30));
  CHECK(h.size_z_m == 12);
  CHECK(h.scale == 0.5);
  REQUIRE(h.columns == 5);
  REQUIRE(h.rows == 4);
  REQUIRE(h.heights_m.size() == 20);
  CHECK(h.heights_m[0] == 0);
  CHECK(h.heights_m[2 * 5 + 3] == 12);  // 24 x 0.5.
  CHECK(h.heights_m[19] == 3);
}

TEST_CASE("ORIGIN given twice: the last one holds, UTM or x y") {
  const Parsed p = parse_file(kTestData / "fail_repeated_origin.ovl");
  CHECK(p.ok);
  REQUIRE(p.overlay.origin);
  CHECK(*p.overlay.origin == Vec2(0, 0));
  CHECK_FALSE(p.overlay.utm_origin);
  const Parsed utm = parse_file(kTestData / "fail_not_carried_out.ovl");
  CHECK_FALSE(utm.overlay.origin);
  REQUIRE(utm.overlay.utm_origin);
  CHECK(utm.overlay.utm_origin->lat_deg == 33.7756);
  CHECK(utm.overlay.utm_origin->lon_deg == -84.3963);
}

TEST_CASE("parse_heightmap reads a grid of numbers with comments and blank lines, and refuses a ragged one") {
  Heightmap h;
  h.scale = 2.0;
  std::string problem;
  REQUIRE(parse_heightmap("-- two rows\n1 2 3\n\n4 5 6 -- the bottom\n", &h, &problem));
  CHECK(h.rows == 2);
  CHECK(h.columns == 3);
  CHECK(h.heights_m == std::vector<double>{2, 4, 6, 8, 10, 12});
  CHECK_FALSE(parse_heightmap("1 2\n3 x\n", &h, &problem));
  CHECK(problem == "line 2 has 'x', not a number");
  CHECK(h.heights_m.empty());
  CHECK_FALSE(parse_heightmap("1 2 3\n", &h, &problem));
  CHECK(problem == "it holds 1 rows of 3 heights; a grid needs at least 2 x 2");
}
