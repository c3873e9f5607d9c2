// The Cognachrome vision board: its frame format both ways, blobs made into what the
// robot sees (bearing from the column, range from the size), and the emulated board
// over a real pty, seeing the overlay's coloured objects and the other robots' tape.
#include "emulator_fixture.hpp"

#include "cohort/hw/cognachrome/calibration.hpp"
#include "cohort/hw/cognachrome/frame.hpp"
#include "cohort/hw/cognachrome/vision_board.hpp"
#include "cohort/hw/nomad/nomad_body.hpp"

#include <catch2/catch.hpp>

using namespace cohort;
using namespace cohort::hw;
using namespace cohort::hw::cognachrome;
using cohort::hw::test::eventually;
using cohort::hw::test::RunningEmulator;

namespace {

std::vector<Frame> decode_all(FrameDecoder& d, const std::vector<std::uint8_t>& bytes) {
  std::vector<Frame> frames;
  for (const auto b : bytes)
    if (d.push(b)) frames.push_back(d.frame());
  return frames;
}

}  // namespace

TEST_CASE("a frame is 0xFF and a 7-byte record a blob: channel, column, row, size, high byte first") {
  Frame f;
  f.blobs[0] = {'a', 100, 50, 20};
  f.blobs[1] = {'c', 249, 199, 223};
  f.count = 2;
  CHECK(encode_frame(f) == std::vector<std::uint8_t>{0xFF, 'a', 0, 100, 0, 50, 0, 20, 'c', 0, 249, 0, 199, 0, 223});
  Frame empty;
  CHECK(encode_frame(empty) == std::vector<std::uint8_t>{0xFF});
}

TEST_CASE("frames decode where the next begins, and bad ones are dropped and counted") {
  FrameDecoder d;
  std::vector<std::uint8_t> line{0x10, 0x20};  // stray bytes before any frame
  Frame f;
  f.blobs[0] = {'b', 10, 20, 30};
  f.count = 1;
  for (int i = 0; i < 2; ++i) {
    const auto bytes = encode_frame(f);
    line.insert(line.end(), bytes.begin(), bytes.end());
  }
  line.push_back(0xFF);  // begins the third, which ends the second
  const auto frames = decode_all(d, line);
  REQUIRE(frames.size() == 2);
  CHECK(frames[1].count == 1);
  CHECK(frames[1].blobs[0].channel == 'b');
  CHECK(frames[1].blobs[0].column == 10);
  CHECK(frames[1].blobs[0].row == 20);
  CHECK(frames[1].blobs[0].size == 30);
  CHECK(d.stats().stray_bytes == 2);
  // A record cut short, a channel that is none, a column past the image.
  FrameDecoder bad;
  CHECK(decode_all(bad, {0xFF, 'a', 0, 1, 0, 1, 0xFF, 'x', 0, 1, 0, 1, 0, 1, 0xFF, 'a', 1, 0, 0, 1, 0, 1, 0xFF}).empty());
  CHECK(bad.stats().bad_frames == 3);
  CHECK(bad.stats().frames == 0);
}

TEST_CASE("a blob's column gives its bearing through the field of view and its size its range") {
  VisionCalibration c;
  c.channels[0].size_at_1m = 80.0;
  c.channels[1].robot_id = 4;
  runtime::Perception p;
  Frame f;
  f.blobs[0] = {'a', 124, 100, 40};  // at the image's centre, 80 / 40 = 2 m
  f.blobs[1] = {'a', 0, 100, 20};    // at its left edge: 30 degrees left, 4 m
  f.blobs[2] = {'b', 124, 100, 44};  // robot 4's tape, straight ahead
  f.blobs[3] = {'b', 10, 100, 10};   // a smaller blob of it: not robot 4 again
  f.count = 4;
  add_blobs(f, c, runtime::kPi / 2, 0.1, p);  // the camera looks north
  REQUIRE(p.objects.size() == 2);
  CHECK(p.objects[0].colour == runtime::Label("red"));
  CHECK(p.objects[0].offset_m.x() == Approx(0.0).margin(0.02));
  CHECK(p.objects[0].offset_m.y() == Approx(2.0).margin(0.01));
  CHECK(runtime::direction_of(p.objects[1].offset_m) == Approx(runtime::kPi / 2 + runtime::deg_to_rad(30.0)).margin(0.01));
  CHECK(p.objects[1].offset_m.norm() == Approx(4.0));
  REQUIRE(p.teammates.size() == 1);
  CHECK(p.teammates[0].id == 4);
  CHECK(p.teammates[0].offset_m.norm() == Approx(blob_size_at_1m(kNomad150Diameter_m, c.fov_rad) / 44.0));
  CHECK(p.teammates[0].age_s == 0.1);
}

TEST_CASE("the emulated board sees a coloured object where it stands, and not behind an obstacle") {
  emulator::EmulatorConfig c;
  c.scene = cohort::hw::test::square_room(20.0);
  odl::WorldObject can;
  can.id = 0;
  can.kind = "can";
  can.colour = "red";
  can.position_m = {3.0, 1.0};  // 3 m ahead of the base, 1 m to its left
  can.radius_m = 0.1;
  c.scene.objects.push_back(can);
  emulator::EmulatedRobotConfig r;
  r.vision = true;
  c.robots.push_back(r);
  RunningEmulator emu(c);
  REQUIRE(emu.ok());
  VisionBoardConfig config;
  config.device = emu->path(0, emulator::Line::vision);
  std::string error;
  auto board = VisionBoard::open(config, &error);
  REQUIRE(board);
  const Frame* frame = nullptr;
  REQUIRE(eventually([&] {
    board->poll();
    frame = board->latest(nullptr);
    return frame != nullptr && frame->count == 1;
  }));
  VisionCalibration calibration;
  calibration.channels[0].size_at_1m = blob_size_at_1m(0.2, calibration.fov_rad);
  runtime::Perception p;
  add_blobs(*frame, calibration, 0.0, 0.0, p);
  REQUIRE(p.objects.size() == 1);
  // The size is whole pixels: the range within a size's step.
  CHECK(runtime::direction_of(p.objects[0].offset_m) == Approx(std::atan2(1.0, 3.0)).margin(0.01));
  CHECK(p.objects[0].offset_m.norm() == Approx(std::sqrt(10.0)).epsilon(0.1));
  CHECK(emu->snapshot(0).frames > 0);

  // A boulder between them: the can is hidden.
  emulator::EmulatorConfig hidden = c;
  hidden.scene.obstacles.push_back({{1.5, 0.5}, 0.3});
  RunningEmulator emu2(hidden);
  REQUIRE(emu2.ok());
  config.device = emu2->path(0, emulator::Line::vision);
  auto board2 = VisionBoard::open(config, &error);
  REQUIRE(board2);
  REQUIRE(eventually([&] {
    board2->poll();
    frame = board2->latest(nullptr);
    return frame != nullptr;
  }));
  CHECK(frame->count == 0);
}

TEST_CASE("a Nomad body with a vision board sees a teammate's tape as that teammate") {
  emulator::EmulatorConfig c;
  c.scene = cohort::hw::test::square_room(20.0);
  emulator::EmulatedRobotConfig leader;
  leader.base.start.position_m = {4.0, 0.0};
  leader.tape = "orange";
  emulator::EmulatedRobotConfig follower;
  follower.vision = true;
  c.robots = {leader, follower};
  c.camera.channel_colours[0] = "orange";
  RunningEmulator emu(c);
  REQUIRE(emu.ok());
  nomad::NomadBodyConfig config;
  config.device = emu->path(1);
  config.has_vision = true;
  config.vision.device = emu->path(1, emulator::Line::vision);
  config.calibration.channels[0].colour = "orange";
  config.calibration.channels[0].robot_id = 7;
  std::string error;
  auto body = nomad::NomadBody::connect(config, &error);
  INFO(error);
  REQUIRE(body);
  runtime::Perception p;
  REQUIRE(eventually([&] {
    p = runtime::Perception{};
    return body->sense(0.0, p) && !p.teammates.empty();
  }));
  CHECK(p.teammates[0].id == 7);
  CHECK(p.teammates[0].offset_m.x() == Approx(4.0).epsilon(0.1));
  CHECK(p.teammates[0].offset_m.y() == Approx(0.0).margin(0.05));
  CHECK(p.objects.empty());
  CHECK(body->vision()->stats().decoder.frames > 0);
  CHECK(body->vision()->stats().decoder.bad_frames == 0);
}
