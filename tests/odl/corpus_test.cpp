// Every overlay of the original MissionLab corpus loads unmodified, with what it holds.

#include "corpus.hpp"

#include "cohort/odl/parser.hpp"
#include "cohort/support/diagnostic.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using cohort::support::Diagnostics;
using cohort::odl::load_overlay;
using cohort::odl::Measure;
using cohort::odl::MeasureKind;
using cohort::odl::Mobility;
using cohort::odl::Overlay;
using cohort::odl::Vec2;

namespace {

using K = MeasureKind;

const std::vector<MeasureKind> kAllKinds{K::pp,   K::obstacle, K::boundary, K::aa,        K::bp,     K::obj,  K::atk,
                                         K::axis, K::gap,      K::pl,       K::ldlc,      K::sp,     K::attractor,
                                         K::basket, K::object, K::wall,     K::room,      K::door,   K::hallway};

struct Expected {
  std::map<MeasureKind, std::size_t> counts;  // Kinds not listed: none.
  std::size_t fixed = 0, movable = 0, container = 0;  // OBJECTs by mobility.
};

// Counted by hand from the files (kind of each statement, comments left out).
const std::map<std::string, Expected>& corpus_expectations() {
  static const std::map<std::string, Expected> table{
      {"mlab-2.0_demos/box.ovl", {{{K::pp, 1}, {K::obstacle, 39}, {K::aa, 1}, {K::bp, 1}}}},
      {"mlab-2.0_demos/democ-photo.ovl", {{{K::pp, 1}, {K::boundary, 3}, {K::aa, 1}, {K::bp, 4}, {K::obj, 1}}}},
      {"mlab-2.0_demos/democ.ovl", {{{K::pp, 1}, {K::boundary, 3}, {K::aa, 1}, {K::bp, 4}, {K::obj, 1}}}},
      {"mlab-2.0_demos/drv.ovl", {{{K::pp, 6}, {K::boundary, 1}, {K::gap, 1}}}},
      {"mlab-2.0_demos/example3.ovl",
       {{{K::pp, 3}, {K::boundary, 2}, {K::aa, 1}, {K::obj, 1}, {K::atk, 2}, {K::axis, 1}, {K::gap, 1}, {K::pl, 1},
         {K::ldlc, 1}}}},
      {"mlab-2.0_demos/example_formation.ovl", {{{K::pp, 4}}}},
      {"mlab-2.0_demos/example_turn.ovl", {{{K::pp, 3}}}},
      {"mlab-2.0_demos/peaceful.ovl", {{{K::pp, 3}, {K::boundary, 3}, {K::gap, 2}, {K::sp, 1}}}},
      {"mlab-2.0_demos/robot-lab1.ovl", {{{K::pp, 7}, {K::boundary, 1}, {K::gap, 1}}}},
      {"mlab-2.0_demos/robot-lab2.ovl", {{{K::pp, 4}, {K::boundary, 3}, {K::gap, 2}}}},
      {"mlab-2.0_demos/squeeze.ovl", {{{K::pp, 1}, {K::obstacle, 24}, {K::aa, 1}, {K::bp, 1}}}},
      {"mlab-2.0_demos/tech-demo.ovl",
       {{{K::pp, 4}, {K::obstacle, 34}, {K::boundary, 2}, {K::aa, 1}, {K::bp, 4}, {K::axis, 1}}}},
      {"mlab-2.0_demos/urban_street1.ovl", {{{K::pp, 14}, {K::boundary, 185}}}},
      {"mlab-2.0_demos/urban_street1_zoom.ovl", {{{K::pp, 14}, {K::boundary, 185}}}},
      {"usability_demos-1997/Task0/Empty.ovl", {{{K::pp, 1}}}},
      {"usability_demos-1997/Task0/World_A.ovl", {{{K::pp, 1}, {K::object, 16}}, 10, 6, 0}},
      {"usability_demos-1997/Task0/World_B.ovl", {{{K::pp, 1}, {K::object, 19}}, 12, 7, 0}},
      {"usability_demos-1997/Task1/Empty.ovl", {{{K::pp, 1}}}},
      {"usability_demos-1997/Task1/World_A.ovl", {{{K::pp, 2}, {K::aa, 1}, {K::object, 13}}, 12, 1, 0}},
      {"usability_demos-1997/Task1/World_B.ovl", {{{K::pp, 2}, {K::aa, 1}, {K::object, 14}}, 13, 1, 0}},
      {"usability_demos-1997/Task2/Empty.ovl", {{{K::pp, 1}}}},
      {"usability_demos-1997/Task2/World_A.ovl", {{{K::pp, 2}, {K::aa, 1}, {K::object, 17}}, 11, 5, 1}},
      {"usability_demos-1997/Task2/World_B.ovl", {{{K::pp, 2}, {K::aa, 1}, {K::object, 20}}, 13, 6, 1}},
      {"usability_demos-1997/Task3/Empty.ovl", {{{K::pp, 1}}}},
      {"usability_demos-1997/Task3/World_A.ovl", {{{K::pp, 2}, {K::aa, 1}, {K::object, 14}}, 13, 1, 0}},
      {"usability_demos-1997/Task3/World_B.ovl", {{{K::pp, 2}, {K::aa, 1}, {K::object, 14}}, 13, 1, 0}},
      {"usability_demos-1997/Task4/Empty.ovl", {{{K::pp, 1}}}},
      {"usability_demos-1997/Task4/World_A.ovl", {{{K::pp, 1}, {K::aa, 1}, {K::object, 19}}, 15, 4, 0}},
      {"usability_demos-1997/Task4/World_B.ovl", {{{K::pp, 1}, {K::aa, 1}, {K::object, 15}}, 13, 2, 0}},
      {"usability_demos-1997/Task5/Empty.ovl", {{{K::pp, 1}}}},
      {"usability_demos-1997/Task5/World_A.ovl", {{{K::pp, 1}, {K::aa, 1}, {K::object, 13}}, 13, 0, 0}},
      {"usability_demos-1997/Task5/World_B.ovl", {{{K::pp, 1}, {K::aa, 1}, {K::object, 14}}, 14, 0, 0}},
  };
  return table;
}

// Every .ovl under the corpus (mlab-2.0_demos and usability_demos-1997/Task*/), relative to it.
std::vector<std::string> corpus_overlays(const fs::path& root) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".ovl") continue;
    found.push_back(entry.path().lexically_relative(root).generic_string());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// Loads a corpus overlay and requires that it has no diagnostic at all.
Overlay load_clean(const fs::path& path) {
  Diagnostics diags;
  Overlay overlay;
  const bool ok = load_overlay(path.string(), &overlay, diags);
  INFO(diags.render());
  REQUIRE(ok);
  REQUIRE(diags.all().empty());
  return overlay;
}

const Measure& require(const Overlay& overlay, MeasureKind kind, const std::string& name) {
  const Measure* m = overlay.find(kind, name);
  INFO(name);
  REQUIRE(m != nullptr);
  return *m;
}

void check_point(const Vec2& p, double x, double y) {
  CHECK(p.x() == x);
  CHECK(p.y() == y);
}

}  // namespace

TEST_CASE("every corpus overlay loads with no diagnostics and the statement counts counted by hand") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const auto files = corpus_overlays(*corpus);
  const auto& table = corpus_expectations();
  // The table covers exactly the files there are: a new corpus file needs its counts.
  std::vector<std::string> listed;
  for (const auto& [path, expected] : table) listed.push_back(path);
  CHECK(files == listed);
  REQUIRE(files.size() == 32);

  for (const auto& file : files) {
    INFO(file);
    const Overlay overlay = load_clean(*corpus / file);
    const auto it = table.find(file);
    REQUIRE(it != table.end());
    const Expected& expected = it->second;
    std::size_t total = 0;
    for (const MeasureKind kind : kAllKinds) {
      const auto e = expected.counts.find(kind);
      const std::size_t want = e == expected.counts.end() ? 0 : e->second;
      INFO(std::string(cohort::odl::keyword(kind)));
      CHECK(overlay.count(kind) == want);
      total += want;
    }
    CHECK(overlay.measures.size() == total);
    std::size_t fixed = 0, movable = 0, container = 0;
    for (const auto& m : overlay.measures) {
      if (m.kind != K::object) continue;
      fixed += m.mobility == Mobility::fixed ? 1 : 0;
      movable += m.mobility == Mobility::movable ? 1 : 0;
      container += m.mobility == Mobility::container ? 1 : 0;
    }
    CHECK(fixed == expected.fixed);
    CHECK(movable == expected.movable);
    CHECK(container == expected.container);
  }
}

TEST_CASE("example_formation.ovl holds PP Charlie at (50, 400) in a 1000 x 675 area with origin (30, -200)") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Overlay o = load_clean(*corpus / "mlab-2.0_demos/example_formation.ovl");
  CHECK(o.scenario == "Formation Demo");
  CHECK(o.site == "Simulation");
  REQUIRE(o.mission_area);
  check_point(*o.mission_area, 1000, 675);
  REQUIRE(o.origin);
  check_point(*o.origin, 30, -200);
  CHECK(o.maps.empty());
  const Measure& charlie = require(o, K::pp, "Charlie");
  REQUIRE(charlie.points.size() == 1);
  check_point(charlie.points[0], 50, 400);
  CHECK_FALSE(charlie.size);
  CHECK_FALSE(charlie.hidden);
  CHECK(charlie.line == 26);
  CHECK(charlie.column == 1);
  // Missions write PP-CHARLIE: names match whatever their case.
  CHECK(o.find(K::pp, "CHARLIE") == &charlie);
  check_point(require(o, K::pp, "Delta").points[0], 800, 400);
  check_point(require(o, K::pp, "Delta1").points[0], 400, 400);
  check_point(require(o, K::pp, "Echo").points[0], 400, 600);
  CHECK(o.find(K::bp, "Charlie") == nullptr);
}

TEST_CASE("tech-demo.ovl's obstacles form a wall of radius-8 circles and its hidden passage points keep their radius") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Overlay o = load_clean(*corpus / "mlab-2.0_demos/tech-demo.ovl");
  CHECK(o.scenario == "GT/UTA Tech Demo");
  REQUIRE(o.origin);
  check_point(*o.origin, 60, 40);
  CHECK_FALSE(o.mission_area);
  std::vector<const Measure*> obstacles;
  for (const auto& m : o.measures)
    if (m.kind == K::obstacle) obstacles.push_back(&m);
  REQUIRE(obstacles.size() == 34);
  check_point(obstacles.front()->points[0], 550, 400);
  check_point(obstacles[9]->points[0], 640, 400);
  check_point(obstacles[10]->points[0], 640, 390);
  check_point(obstacles[29]->points[0], 640, 200);
  check_point(obstacles.back()->points[0], 600, 200);
  int on_x640 = 0;
  for (const Measure* m : obstacles) {
    CHECK(m->name.empty());
    REQUIRE(m->points.size() == 1);
    REQUIRE(m->size);
    CHECK(*m->size == 8);
    on_x640 += m->points[0].x() == 640 ? 1 : 0;
  }
  CHECK(on_x640 == 21);
  CHECK(obstacles.front()->line == 34);

  const Measure& zero = require(o, K::pp, "0");  // Written "0*": hidden.
  CHECK(zero.hidden);
  check_point(zero.points[0], 40, 300);
  REQUIRE(zero.size);
  CHECK(*zero.size == 4);
  const Measure& obs = require(o, K::bp, "UTA-Obs");
  check_point(obs.points[0], 450, 300);
  CHECK(*obs.size == 4);
  const Measure& axis = require(o, K::axis, "axis");
  CHECK(axis.hidden);
  REQUIRE(axis.points.size() == 2);
  check_point(axis.points[0], 80, 300);
  check_point(axis.points[1], 900, 300);
  CHECK_FALSE(axis.size);  // Four numbers: two points, no width.
  const Measure& aa = require(o, K::aa, "AA1");  // Over four lines.
  REQUIRE(aa.points.size() == 4);
  check_point(aa.points[0], 0, 200);
  check_point(aa.points[3], 0, 160);
  const Measure& top = require(o, K::boundary, "Top");
  REQUIRE(top.points.size() == 2);
  check_point(top.points[1], 900, 490);
}

TEST_CASE("robot-lab2.ovl's boundaries are closed rooms and its gaps are doors 1.5 wide") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Overlay o = load_clean(*corpus / "mlab-2.0_demos/robot-lab2.ovl");
  REQUIRE(o.mission_area);
  check_point(*o.mission_area, 14, 19);
  check_point(*o.origin, 0.25, 0.5);
  CHECK(o.site == "Robot Lab and Copy Room");
  const Measure& lab = require(o, K::boundary, "Robot Lab");
  REQUIRE(lab.points.size() == 7);
  check_point(lab.points[0], 1.7, 2.7);
  check_point(lab.points[3], 0, 8.8);
  check_point(lab.points[6], 1.7, 2.7);
  CHECK_FALSE(lab.hidden);
  const Measure& copy = require(o, K::boundary, "Copy Room");
  REQUIRE(copy.points.size() == 5);
  check_point(copy.points[2], 10.7, 12.6);
  const Measure& hall = require(o, K::boundary, "Hallway");  // Written "Hallway*".
  CHECK(hall.hidden);
  REQUIRE(hall.points.size() == 7);
  check_point(hall.points[4], 12.5, 12.6);
  const Measure& door1 = require(o, K::gap, "Door1");
  REQUIRE(door1.points.size() == 2);
  check_point(door1.points[0], 10.6, 6.9);
  check_point(door1.points[1], 10.8, 6.9);
  REQUIRE(door1.size);
  CHECK(*door1.size == 1.5);
  const Measure& door2 = require(o, K::gap, "Door2");
  check_point(door2.points[1], 10.8, 10.2);
  CHECK(*door2.size == 1.5);
  const Measure& start = require(o, K::pp, "StartPlace");
  CHECK(start.hidden);
  check_point(start.points[0], 3.4, 4.54);
  CHECK(*start.size == 0.5);
}

TEST_CASE("a usability World_A's objects keep their mobility and colour, quoted or bare") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Overlay o = load_clean(*corpus / "usability_demos-1997/Task2/World_A.ovl");
  CHECK(o.scenario.empty());
  CHECK(o.site.empty());
  check_point(*o.mission_area, 21, 15);
  check_point(*o.origin, 0.1, 0.1);
  std::vector<const Measure*> objects;
  for (const auto& m : o.measures)
    if (m.kind == K::object) objects.push_back(&m);
  REQUIRE(objects.size() == 17);
  const Measure& tree = *objects[0];  // Object 8.0 7.0 0.8 Fixed "DarkSeaGreen"
  check_point(tree.points[0], 8, 7);
  CHECK(*tree.size == 0.8);
  CHECK(tree.mobility == Mobility::fixed);
  CHECK(tree.colour == "DarkSeaGreen");
  const Measure& rock = *objects[6];  // Object 11.0 10.0 0.4 Fixed Black
  check_point(rock.points[0], 11, 10);
  CHECK(*rock.size == 0.4);
  CHECK(rock.colour == "Black");
  const Measure& mine = *objects[10];  // Object 1.0 8.0 0.5 Movable orange
  check_point(mine.points[0], 1, 8);
  CHECK(mine.mobility == Mobility::movable);
  CHECK(mine.colour == "orange");
  const Measure& bin = *objects.back();  // Object 8.0 1.0 0.51 Container green (trailing blank)
  check_point(bin.points[0], 8, 1);
  CHECK(*bin.size == 0.51);
  CHECK(bin.mobility == Mobility::container);
  CHECK(bin.colour == "green");
  const Measure& eod = require(o, K::pp, "EOD Area");
  check_point(eod.points[0], 8, 1);
  CHECK(*eod.size == 0.5);
  const Measure& home = require(o, K::aa, "Home");
  REQUIRE(home.points.size() == 4);
  check_point(home.points[2], 2, 2);
}

TEST_CASE("example3.ovl reads widths, a radius on a one-point OBJ, and an LDLC with a trailing comment") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Overlay o = load_clean(*corpus / "mlab-2.0_demos/example3.ovl");
  check_point(*o.origin, 30, 0);
  const Measure& delta = require(o, K::gap, "Delta");
  check_point(delta.points[0], 150, 300);
  check_point(delta.points[1], 200, 300);
  CHECK(*delta.size == 100);
  const Measure& golf = require(o, K::axis, "Golf");
  REQUIRE(golf.points.size() == 2);
  CHECK(*golf.size == 150);
  const Measure& tango = require(o, K::obj, "Tango");
  REQUIRE(tango.points.size() == 1);
  check_point(tango.points[0], 825, 300);
  CHECK(*tango.size == 200);
  const Measure& bp1 = require(o, K::atk, "BP1");
  check_point(bp1.points[0], 600, 400);
  CHECK_FALSE(bp1.size);
  const Measure& echo = require(o, K::ldlc, "Echo");
  REQUIRE(echo.points.size() == 2);
  check_point(echo.points[1], 175, 30);
  const Measure& gamma = require(o, K::pl, "Gamma");
  check_point(gamma.points[0], 520, 520);
  const Measure& aa = require(o, K::aa, "AA1");
  REQUIRE(aa.points.size() == 4);
  check_point(aa.points[2], 150, 180);
}

TEST_CASE("democ-photo.ovl names its map and lists an eight-point area over eight lines") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Overlay o = load_clean(*corpus / "mlab-2.0_demos/democ-photo.ovl");
  REQUIRE(o.maps.size() == 1);
  CHECK(o.maps[0] == "democ-map.mapinfo");
  check_point(*o.mission_area, 1773, 1884);
  const Measure& alpha = require(o, K::aa, "Alpha-1");
  REQUIRE(alpha.points.size() == 8);
  check_point(alpha.points[0], 480, 70);
  check_point(alpha.points[7], 490, 45);
  const Measure& recon = require(o, K::obj, "Recon");
  REQUIRE(recon.points.size() == 8);  // Sixteen numbers: no radius.
  CHECK_FALSE(recon.size);
  const Measure& left = require(o, K::boundary, "Left");
  CHECK(left.hidden);
  check_point(left.points[1], 0, 750);
}

TEST_CASE("urban_street1.ovl keeps unnamed boundaries and a negative origin written before a comment") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Overlay o = load_clean(*corpus / "mlab-2.0_demos/urban_street1.ovl");
  check_point(*o.origin, -185, -170);
  std::size_t unnamed = 0;
  for (const auto& m : o.measures) unnamed += (m.kind == K::boundary && m.name.empty()) ? 1 : 0;
  CHECK(unnamed == 176);
  const Measure& capitol = require(o, K::boundary, "State Capitol");
  check_point(capitol.points[0], 700, 445);
  check_point(capitol.points[1], 745, 445);
  check_point(require(o, K::pp, "P7b").points[0], 655, 405);
}

TEST_CASE("drv.ovl reads a point separated by a tab and coordinates far outside the area") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const Overlay o = load_clean(*corpus / "mlab-2.0_demos/drv.ovl");
  const Measure& west = require(o, K::pp, "west");
  check_point(west.points[0], -100, 1.84);
  CHECK(*west.size == 0.2);
  check_point(require(o, K::pp, "south").points[0], 3.4, -100);
  const Measure& marc = require(o, K::boundary, "MARC 362");
  CHECK(marc.points.size() == 7);
}
