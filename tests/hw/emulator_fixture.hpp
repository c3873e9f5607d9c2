#pragma once
// An emulator serving from a thread of its own for the length of a test, and helpers
// that wait for something to happen with a generous deadline (a hang guard, never a
// timing assertion).

#include "cohort/hw/emulator/emulator.hpp"
#include "cohort/odl/scene.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace cohort::hw::test {

class RunningEmulator {
 public:
  explicit RunningEmulator(emulator::EmulatorConfig config) {
    std::string error;
    emulator_ = emulator::Emulator::create(std::move(config), &error);
    error_ = error;
    if (emulator_) thread_ = std::thread([this] { emulator_->run(stop_); });
  }
  ~RunningEmulator() {
    stop_.store(true);
    if (thread_.joinable()) thread_.join();
  }
  RunningEmulator(const RunningEmulator&) = delete;
  RunningEmulator& operator=(const RunningEmulator&) = delete;

  bool ok() const { return emulator_ != nullptr; }
  const std::string& error() const { return error_; }
  emulator::Emulator& operator*() { return *emulator_; }
  emulator::Emulator* operator->() { return emulator_.get(); }

 private:
  std::unique_ptr<emulator::Emulator> emulator_;
  std::string error_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Calls `done` until it is true or `guard_s` pass (then false).
inline bool eventually(const std::function<bool()>& done, double guard_s = 20.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(guard_s);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

// A square room, `half_m` from its centre at the origin to each wall.
inline odl::OverlayScene square_room(double half_m) {
  odl::OverlayScene scene;
  scene.area_min_m = {-half_m, -half_m};
  scene.area_max_m = {half_m, half_m};
  const runtime::Vec2 c[4] = {{-half_m, -half_m}, {half_m, -half_m}, {half_m, half_m}, {-half_m, half_m}};
  for (int i = 0; i < 4; ++i) scene.walls.push_back({c[i], c[(i + 1) % 4]});
  return scene;
}

}  // namespace cohort::hw::test
