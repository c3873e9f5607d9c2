// A run's pace: mission time kept to the wall clock times a factor, as fast as it
// goes, paused, single-stepped and resumed; the wall clock is passed in by hand.

#include "cohort/mlab/run/run_pacer.hpp"

#include <catch2/catch.hpp>

using cohort::mlab::RunPacer;
using namespace std::chrono_literals;

namespace {

const RunPacer::Clock::time_point t0{};

}  // namespace

TEST_CASE("a run at factor 0 never waits, unless paused") {
  RunPacer p(0.0);
  CHECK(p.wait_before_tick(0.0, t0) == RunPacer::Clock::duration::zero());
  CHECK(p.wait_before_tick(100.0, t0) == RunPacer::Clock::duration::zero());
  p.pause();
  CHECK(p.wait_before_tick(100.0, t0) == RunPacer::Clock::duration::max());
}

TEST_CASE("a paced run's tick from mission time t waits until the wall clock reaches t over the factor") {
  RunPacer p(2.0);  // two mission seconds a wall second
  CHECK(p.wait_before_tick(10.0, t0) == RunPacer::Clock::duration::zero());  // the clock is matched here
  p.ticked();
  CHECK(p.wait_before_tick(11.0, t0) == 500ms);
  CHECK(p.wait_before_tick(11.0, t0 + 200ms) == 300ms);
  CHECK(p.wait_before_tick(11.0, t0 + 600ms) == RunPacer::Clock::duration::zero());
}

TEST_CASE("a paced run that falls far behind is kept to the wall clock from where it is, without a burst") {
  RunPacer p(1.0);
  p.wait_before_tick(0.0, t0);
  CHECK(p.wait_before_tick(1.0, t0 + 5s) == RunPacer::Clock::duration::zero());
  CHECK(p.wait_before_tick(2.0, t0 + 5s) == 1s);
}

TEST_CASE("single steps go one tick each while paused, and resume matches the wall clock again") {
  RunPacer p(1.0);
  p.wait_before_tick(0.0, t0);
  p.step();  // from a run going on: one more tick, then paused
  CHECK(p.paused());
  CHECK(p.wait_before_tick(0.1, t0 + 10s) == RunPacer::Clock::duration::zero());
  p.ticked();
  CHECK(p.wait_before_tick(0.2, t0 + 10s) == RunPacer::Clock::duration::max());
  p.step();
  CHECK(p.wait_before_tick(0.2, t0 + 20s) == RunPacer::Clock::duration::zero());
  p.ticked();
  CHECK(p.wait_before_tick(0.3, t0 + 20s) == RunPacer::Clock::duration::max());
  p.resume();
  CHECK_FALSE(p.paused());
  CHECK(p.wait_before_tick(0.3, t0 + 30s) == RunPacer::Clock::duration::zero());
  p.ticked();
  CHECK(p.wait_before_tick(0.4, t0 + 30s) == 100ms);
}
