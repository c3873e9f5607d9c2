#pragma once
/// The emulator of a team of Nomad 150s in one overlay's scene (what nomad-emulator
/// runs): each base on a pty of its own, answering the protocol as the base would
/// (NomadBase), seeing the walls, obstacles and the other bases, and, where a robot has
/// one, its Cognachrome board on a second pty (CognachromeBoard), seeing the overlay's
/// coloured objects and the other robots' tape. Time is the machine's
/// steady clock; the bases step every `step_s` of it. The fault switches of each line
/// (EmulatedLine) can be thrown while it runs: the controls are safe to call from
/// another thread than the one serving.

#include "cohort/hw/emulator/cognachrome_board.hpp"
#include "cohort/hw/emulator/emulated_line.hpp"
#include "cohort/hw/emulator/nomad_base.hpp"
#include "cohort/hw/nomad/packet.hpp"
#include "cohort/odl/scene.hpp"

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace cohort::hw::emulator {

struct EmulatedRobotConfig {
  NomadBaseConfig base;
  std::string link_path;  ///< Where the base's line keeps a link to its pty; "" none.
  bool vision = false;    ///< A Cognachrome board on the turret, on a line of its own.
  std::string vision_link_path;
  runtime::Label tape;    ///< The colour of the tape round the robot ("" none), for the others' cameras.
};

/// Which of a robot's lines.
enum class Line : std::uint8_t { base, vision };

struct EmulatorConfig {
  odl::OverlayScene scene;
  std::vector<EmulatedRobotConfig> robots;  ///< At least one.
  double step_s = 0.01;                     ///< The bases' time step, s (> 0).
  CognachromeConfig camera;                 ///< Every vision board's.
  std::uint64_t seed = 1;                   ///< The lines' faults draw from it.
  /// After a bad packet the base drains its line until it has been quiet this long, s.
  double drain_quiet_s = 0.02;
};

/// One base as the emulator sees it now.
struct RobotSnapshot {
  double time_s = 0.0;          ///< Emulator time.
  Pose2 pose;                   ///< World.
  nomad::State state;           ///< What a gs would report.
  NomadBaseStats base;
  LineStats line;
  nomad::DecoderStats decoder;  ///< The base's own decoder: the host's bad packets it dropped.
  std::uint64_t drained_bytes = 0;
  double last_command_s = -1.0;
  double last_timeout_stop_s = -1.0;
  bool plugged = false;
  std::string path;
  // The vision board, when the robot has one.
  bool vision_plugged = false;
  std::string vision_path;
  std::uint64_t frames = 0;  ///< Frames the board sent.
  LineStats vision_line;
};

class Emulator {
 public:
  /// Builds the bases and plugs their lines in. Null with `error` for no robots, a
  /// step that is not > 0, or a pty or link that cannot be made.
  static std::unique_ptr<Emulator> create(EmulatorConfig config, std::string* error);
  ~Emulator();
  Emulator(const Emulator&) = delete;
  Emulator& operator=(const Emulator&) = delete;

  /// Serves the lines and steps the bases for up to `timeout_ms`.
  void serve(int timeout_ms);
  /// Serves until `stop` reads true.
  void run(const std::atomic<bool>& stop);

  std::size_t size() const;
  /// The path a driver opens for robot `i`'s base (or vision board): its link, or its
  /// pty; "" unplugged (or no board).
  std::string path(std::size_t i, Line line = Line::base) const;
  /// Sets the faults of robot `i`'s line.
  void set_faults(std::size_t i, const LineFaults& faults, Line line = Line::base);
  /// Pulls robot `i`'s line out (its pty closed, its link gone).
  void unplug(std::size_t i, Line line = Line::base);
  /// Plugs it in again on a new pty; false with `error` when it cannot (or there is no board).
  bool plug(std::size_t i, std::string* error, Line line = Line::base);
  RobotSnapshot snapshot(std::size_t i) const;
  double time_s() const;

 private:
  struct Impl;
  explicit Emulator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cohort::hw::emulator
