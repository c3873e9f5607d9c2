#include "cohort/runtime/formation/formation_position.hpp"
#include "cohort/runtime/formation/shape.hpp"
#include "cohort/runtime/formation/stations.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <string>

using namespace cohort::runtime;

namespace {

constexpr double s = 50.0;

// The original MissionLab's 4-robot offsets, in its own frame where -x points along
// the heading and y to the left (missionlab-notes.md).
struct Original {
  FormationShape shape;
  std::array<Vec2, 4> offsets;
};
const std::array<Original, 4> kOriginal{{
    {FormationShape::line, {Vec2(0, s / 2), Vec2(0, 3 * s / 2), Vec2(0, -s / 2), Vec2(0, -3 * s / 2)}},
    {FormationShape::column, {Vec2(-3 * s / 2, 0), Vec2(s / 2, 0), Vec2(-s / 2, 0), Vec2(3 * s / 2, 0)}},
    {FormationShape::diamond, {Vec2(-s, 0), Vec2(0, s), Vec2(0, -s), Vec2(s, 0)}},
    {FormationShape::wedge, {Vec2(-s / 2, s / 2), Vec2(s / 2, 3 * s / 2), Vec2(-s / 2, -s / 2), Vec2(s / 2, -3 * s / 2)}},
}};

void check_vec(const Vec2& got, const Vec2& want) {
  CHECK(got.x() == Approx(want.x()).margin(1e-9));
  CHECK(got.y() == Approx(want.y()).margin(1e-9));
}

Perception robot_at(std::int32_t id, Vec2 position) {
  Perception p;
  p.robot_id = id;
  p.pose.position_m = position;
  return p;
}

void see(Perception& p, std::int32_t id, Vec2 world) {
  TeammateReading t;
  t.id = id;
  t.offset_m = world - p.pose.position_m;
  p.teammates.push_back(t);
}

const std::array<std::int32_t, 4> kMembers{10, 11, 12, 13};

}  // namespace

TEST_CASE("four-robot stations are the original MissionLab's") {
  for (const auto& original : kOriginal) {
    INFO(to_string(original.shape));
    for (std::size_t i = 0; i < 4; ++i) {
      INFO("robot " << i);
      // Our frame has +x along the heading: the original's x with its sign flipped.
      const Vec2 want(-original.offsets[i].x(), original.offsets[i].y());
      check_vec(station_offset(original.shape, 4, i, s), want);
    }
  }
}

TEST_CASE("every shape's stations are distinct, centred and spaced for any team size") {
  const std::array shapes{FormationShape::line,    FormationShape::line_left,  FormationShape::line_right,
                          FormationShape::column,  FormationShape::diamond,    FormationShape::wedge,
                          FormationShape::wedge_left, FormationShape::wedge_right, FormationShape::sweep};
  for (auto shape : shapes) {
    for (std::size_t n = 2; n <= 12; ++n) {
      INFO(to_string(shape) << " n=" << n);
      Vec2 sum = Vec2::Zero();
      double closest = 1e9;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = station_offset(shape, n, i, s);
        sum += a;
        for (std::size_t j = i + 1; j < n; ++j) closest = std::min(closest, (a - station_offset(shape, n, j, s)).norm());
      }
      CHECK(sum.norm() == Approx(0.0).margin(1e-9));
      // No two robots share a station; neighbours stand at least the spacing apart.
      CHECK(closest >= s - 1e-9);
    }
  }
}

TEST_CASE("line and column place robots one spacing apart for odd sizes") {
  check_vec(station_offset(FormationShape::line, 3, 0, s), Vec2(0, 0));
  check_vec(station_offset(FormationShape::line, 3, 1, s), Vec2(0, s));
  check_vec(station_offset(FormationShape::line, 3, 2, s), Vec2(0, -s));
  check_vec(station_offset(FormationShape::column, 3, 0, s), Vec2(s, 0));
  check_vec(station_offset(FormationShape::column, 3, 2, s), Vec2(0, 0));
  check_vec(station_offset(FormationShape::column, 3, 1, s), Vec2(-s, 0));
  check_vec(station_offset(FormationShape::line, 2, 0, s), Vec2(0, s / 2));
  check_vec(station_offset(FormationShape::line, 2, 1, s), Vec2(0, -s / 2));
}

TEST_CASE("variants: echelons and turned wedges are the base shape turned 45 degrees, sweep doubles the spacing") {
  const double r = std::sqrt(0.5);
  // Line robot 1 (+3s/2 to the left) trails back-left in an echelon left.
  check_vec(station_offset(FormationShape::line_left, 4, 1, s), Vec2(-1.5 * s * r, 1.5 * s * r));
  check_vec(station_offset(FormationShape::line_right, 4, 1, s), Vec2(1.5 * s * r, 1.5 * s * r));
  const Vec2 w = station_offset(FormationShape::wedge, 4, 0, s);
  check_vec(station_offset(FormationShape::wedge_left, 4, 0, s), rotate(w, kPi / 4));
  check_vec(station_offset(FormationShape::wedge_right, 4, 0, s), rotate(w, -kPi / 4));
  check_vec(station_offset(FormationShape::sweep, 4, 1, s), Vec2(0, 3 * s));
  check_vec(station_offset(FormationShape::none, 4, 1, s), Vec2(0, 0));
}

TEST_CASE("formation names parse as CMDL writes them") {
  CHECK(parse_formation_shape("Diamond") == FormationShape::diamond);
  CHECK(parse_formation_shape("LINE-LEFT") == FormationShape::line_left);
  CHECK(parse_formation_shape("wedge_right") == FormationShape::wedge_right);
  CHECK(parse_formation_shape("No-Formation") == FormationShape::none);
  CHECK(parse_formation_shape("Sweep") == FormationShape::sweep);
  CHECK_FALSE(parse_formation_shape("triangle").has_value());
  CHECK(parse_formation_reference("unit-center") == FormationReference::unit_center);
  CHECK(parse_formation_reference("Leader") == FormationReference::leader);
  CHECK(parse_formation_reference("neighbour") == FormationReference::neighbor);
  CHECK_FALSE(parse_formation_reference("centroid").has_value());
  CHECK(to_string(FormationShape::line_left) == "line_left");
}

TEST_CASE("a formation needs two robots and a positive spacing") {
  std::string error;
  CHECK_FALSE(validate_formation(FormationShape::wedge, 1, s, &error));
  CHECK(error == "formation.wedge: unit size = 1: a formation needs at least 2 robots");
  CHECK_FALSE(validate_formation(FormationShape::line, 4, -3, &error));
  CHECK(error == "formation.spacing_m = -3: must be > 0");
  CHECK(validate_formation(FormationShape::none, 1, s, &error));
  FormationConfig config;
  config.slop_m = 0;
  CHECK_FALSE(validate(config, 4, &error));
  CHECK(error == "formation.slop_m = 0: must be > 0");
}

TEST_CASE("unit-center reference: station is the centre of the unit plus the own offset") {
  for (auto shape : {FormationShape::line, FormationShape::column, FormationShape::diamond, FormationShape::wedge}) {
    INFO(to_string(shape));
    const double heading = deg_to_rad(30);
    // Robots scattered around (100, 200).
    const std::array<Vec2, 4> pos{Vec2(90, 210), Vec2(130, 180), Vec2(95, 190), Vec2(85, 220)};
    Perception p = robot_at(12, pos[2]);
    for (std::size_t j : {0u, 1u, 3u}) see(p, kMembers[j], pos[j]);
    FormationConfig config;
    config.shape = shape;
    const auto f = detect_formation_position(config, kMembers, p, heading);
    REQUIRE(f.has_station);
    CHECK(f.index == 2);
    CHECK(f.members_seen == 4);
    const Vec2 centre = (pos[0] + pos[1] + pos[2] + pos[3]) / 4.0;
    check_vec(f.reference_m, centre);
    check_vec(f.station_m, centre + rotate(station_offset(shape, 4, 2, s), heading));
  }
}

TEST_CASE("unit-center estimate stays unbiased when a member is out of view") {
  // A perfect wedge heading north, robot 13 unseen.
  const Vec2 centre(0, 0);
  const double heading = kPi / 2;
  FormationConfig config;
  Perception p = robot_at(10, centre + rotate(station_offset(FormationShape::wedge, 4, 0, s), heading));
  for (std::size_t j : {1u, 2u}) see(p, kMembers[j], centre + rotate(station_offset(FormationShape::wedge, 4, j, s), heading));
  const auto f = detect_formation_position(config, kMembers, p, heading);
  CHECK(f.members_seen == 3);
  check_vec(f.reference_m, centre);
  check_vec(f.station_m, p.pose.position_m);
  CHECK(in_formation(config, f, p.pose.position_m));
}

TEST_CASE("leader reference: the leader keeps no station, followers hang off it") {
  FormationConfig config;
  config.shape = FormationShape::diamond;
  config.reference = FormationReference::leader;
  const Vec2 leader(500, 500);
  Perception lead = robot_at(10, leader);
  see(lead, 11, Vec2(480, 530));
  CHECK_FALSE(detect_formation_position(config, kMembers, lead, 0.0).has_station);

  Perception follower = robot_at(13, Vec2(400, 480));
  see(follower, 10, leader);
  const auto f = detect_formation_position(config, kMembers, follower, 0.0);
  REQUIRE(f.has_station);
  check_vec(f.reference_m, leader);
  // Diamond: leader at the front (+s, 0), robot 3 at the rear (-s, 0): 2s behind.
  check_vec(f.station_m, leader + Vec2(-2 * s, 0));

  Perception blind = robot_at(13, Vec2(400, 480));
  CHECK_FALSE(detect_formation_position(config, kMembers, blind, 0.0).has_station);
}

TEST_CASE("neighbor reference: each robot keeps station on the one before it") {
  FormationConfig config;
  config.shape = FormationShape::column;
  config.reference = FormationReference::neighbor;
  const double heading = kPi;  // travelling west
  // Column order front to back is 0, 2, 1, 3; robot index 2 references index 1.
  Perception p = robot_at(12, Vec2(0, 0));
  see(p, 11, Vec2(-30, 5));
  const auto f = detect_formation_position(config, kMembers, p, heading);
  REQUIRE(f.has_station);
  check_vec(f.reference_m, Vec2(-30, 5));
  // Index 2 stands s ahead of index 1 (x +s/2 vs -s/2); ahead is west.
  check_vec(f.station_m, Vec2(-30 - s, 5));
  Perception head = robot_at(10, Vec2(0, 0));
  CHECK_FALSE(detect_formation_position(config, kMembers, head, heading).has_station);
}

TEST_CASE("no formation, a lone robot or a non-member keeps no station") {
  FormationConfig config;
  config.shape = FormationShape::none;
  Perception p = robot_at(10, Vec2(1, 2));
  CHECK_FALSE(detect_formation_position(config, kMembers, p, 0.0).has_station);
  config.shape = FormationShape::wedge;
  const std::array<std::int32_t, 1> alone{10};
  CHECK_FALSE(detect_formation_position(config, alone, p, 0.0).has_station);
  Perception stranger = robot_at(99, Vec2(1, 2));
  CHECK_FALSE(detect_formation_position(config, kMembers, stranger, 0.0).has_station);
}

TEST_CASE("in-formation test uses the slop") {
  FormationConfig config;  // slop 10
  FormationPosition f;
  f.has_station = true;
  f.station_m = Vec2(10, 0);
  CHECK(in_formation(config, f, Vec2(0, 0)));
  CHECK_FALSE(in_formation(config, f, Vec2(-0.001, 0)));
}

TEST_CASE("unit members come from the mission step, or are the robots in view by id") {
  Perception p = robot_at(7, Vec2(0, 0));
  see(p, 9, Vec2(1, 0));
  see(p, 3, Vec2(2, 0));
  BoundedList<std::int32_t, kMaxUnitMembers> members;
  collect_unit_members(p, members);
  REQUIRE(members.size() == 3);
  CHECK(members[0] == 3);
  CHECK(members[1] == 7);
  CHECK(members[2] == 9);
  p.mission.unit_members.push_back(9);
  p.mission.unit_members.push_back(7);
  collect_unit_members(p, members);
  REQUIRE(members.size() == 2);
  CHECK(members[0] == 9);
  check_vec(unit_mean_position(std::span<const std::int32_t>(members.begin(), members.size()), p), Vec2(0.5, 0));
}

TEST_CASE("formation heading follows the direction of travel and holds at the goal") {
  FormationHeading h(0.3);
  CHECK(h.update(Vec2(0, 0), Vec2(0, 10)) == Approx(kPi / 2));
  CHECK(h.update(Vec2(5, 5), Vec2(5, 5)) == Approx(kPi / 2));
  CHECK(h.update(Vec2(0, 0), Vec2(-10, 0)) == Approx(kPi));
}
