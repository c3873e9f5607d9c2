// --fault latency=T[,jitter=J]: the delays one robot's messages get, in ticks.
#include "cohort/sim/server/latency_line.hpp"

#include <catch2/catch.hpp>

using cohort::runtime::Command;
using cohort::sim::LatencyLine;

namespace {

Command moving(double vx) {
  Command c;
  c.velocity_mps = {vx, 0.0};
  return c;
}

}  // namespace

TEST_CASE("without jitter every message is the latency late, in whole ticks") {
  LatencyLine line(0.5, 0.0, 0.1, 7);
  CHECK(line.max_ticks() == 5);
  for (int i = 0; i < 20; ++i) CHECK(line.draw_ticks() == 5);
  LatencyLine none(0.0, 0.0, 0.1, 7);
  CHECK(none.draw_ticks() == 0);
}

TEST_CASE("with jitter the delays spread over latency +- jitter, never below 0, the same for the same seed") {
  LatencyLine a(0.3, 0.5, 0.1, 11), b(0.3, 0.5, 0.1, 11);
  CHECK(a.max_ticks() == 8);
  bool zero = false, most = false;
  for (int i = 0; i < 500; ++i) {
    const auto d = a.draw_ticks();
    CHECK(d == b.draw_ticks());
    CHECK(d <= 8);
    zero = zero || d == 0;
    most = most || d == 8;
  }
  CHECK(zero);  // 0.3 - 0.5 < 0: clipped to no delay
  CHECK(most);
}

TEST_CASE("a held command reaches the vehicle at its due tick, the last one due winning") {
  LatencyLine line(0.2, 0.0, 0.1, 1);
  Command out;
  line.hold_command(10, moving(1.0));
  line.hold_command(11, moving(2.0));
  CHECK_FALSE(line.due_command(11, &out));
  REQUIRE(line.due_command(12, &out));
  CHECK(out.velocity_mps.x() == 1.0);
  CHECK_FALSE(line.due_command(12, &out));
  // Both of the next two are due by tick 20: the vehicle acts on the later answer.
  line.hold_command(13, moving(3.0));
  line.hold_command(14, moving(4.0));
  REQUIRE(line.due_command(20, &out));
  CHECK(out.velocity_mps.x() == 4.0);
  line.hold_command(30, moving(5.0));
  line.clear();
  CHECK_FALSE(line.due_command(100, &out));
}
