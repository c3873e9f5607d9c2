#pragma once
/// The Nomad 150 as a robot's body (body/body.hpp), over its serial line. The State
/// becomes the Perception: the pose from odometry (the start pose's heading may come
/// from the compass), the
/// speed, the sixteen sonars as obstacles where their echoes came from, pressed
/// bumpers as obstacles at the body's edge. A command becomes `vm`: the
/// synchro-drive steers toward the commanded direction and translates along it, the
/// turret kept with the steering (the sonars and a camera look where it goes). At
/// connection the base gets conf_tm (it stops by itself if the host dies), its
/// accelerations and the sonars' firing; the safe state is `st`.
///
/// With a Cognachrome board on the turret (a second line), what its camera sees joins
/// the perception: blobs become objects of their channel's colour, or the teammate a
/// channel's tape marks, at the bearing and range the calibration gives
/// (cognachrome/calibration.hpp). The board is no part of the base's fault: without
/// it the robot sees less, and drives on.
///
/// Units are converted here and in the emulator only (nomad/units.hpp). The base's
/// 16-bit position counters wrap around (every 6553.5 inches); the body follows them
/// across the wrap. The world pose is the odometry's, or, given a start pose, the
/// odometry moved so that where the base was at connection is that pose (the operator
/// says where the robot stands, as in MissionLab).
///
/// A failed command (a bad reply, a timeout) is counted and the last State stands in
/// for one that did not come; no good State for `fault_after_s`, or a line that is
/// gone, is a fault: sense fails (the server then puts the body in its safe state) and
/// faulted() says why. The body reopens a gone line every `reconnect_period_s` and
/// sets the base up again; the fault clears with the first good State.

#include "cohort/body/body.hpp"
#include "cohort/hw/byte_stream.hpp"
#include "cohort/hw/cognachrome/calibration.hpp"
#include "cohort/hw/cognachrome/vision_board.hpp"
#include "cohort/hw/nomad/client.hpp"
#include "cohort/hw/nomad/state.hpp"
#include "cohort/runtime/geometry.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace cohort::hw::nomad {

struct NomadBodyConfig {
  std::string device;                  ///< The base's serial line ("/dev/ttyS0", an emulator's pty).
  std::int32_t baud = 38400;
  ClientConfig client;                 ///< The host timing: 1 s reply timeout.
  std::uint8_t command_timeout_s = 1;  ///< conf_tm at connection, s (1..255).
  double max_speed_mps = 0.6;          ///< Translation never asked faster (the N150: 24 in/s).
  double max_turn_rate_rad_s = runtime::deg_to_rad(45.0);
  /// Steering rate asked per radian of heading error, 1/s.
  double turn_gain_per_s = 2.0;
  std::int32_t translation_accel_tenth_in_s2 = 300;  ///< ac at connection.
  std::int32_t rotation_accel_tenth_deg_s2 = 900;
  std::uint8_t sonar_rate_4ms = 4;     ///< conf_sn's rate: a sonar fires every 16 ms.
  double sonar_ring_radius_m = 0.2286; ///< The transducers' distance from the centre.
  double body_radius_m = 0.2286;       ///< A pressed bumper is an obstacle this far out.
  /// Where the robot stands at connection, world frame: x, y and, when
  /// `start_heading_from_compass` is false, the heading. Without one, the odometry's
  /// frame is the world's.
  bool has_start_pose = false;
  runtime::Pose2 start_pose;
  bool start_heading_from_compass = false;
  double fault_after_s = 1.0;          ///< No good State this long: faulted.
  double reconnect_period_s = 1.0;     ///< A gone line is reopened this often.
  bool has_vision = false;             ///< A Cognachrome board on `vision.device`.
  cognachrome::VisionBoardConfig vision;
  cognachrome::VisionCalibration calibration;
};

struct NomadBodyStats {
  std::uint64_t connects = 0;          ///< Lines opened and the base set up (the first included).
  std::uint64_t states = 0;            ///< Good States taken.
  std::uint64_t failed_commands = 0;   ///< Commands with no good State back (NAK, timeout, drop).
  std::uint64_t stale_senses = 0;      ///< Perceptions made from the last State, a new one having failed.
  std::uint64_t lost_lines = 0;        ///< Times the line went away.
  ClientStats client;                  ///< Summed over every connection.
  DecoderStats decoder;
};

class NomadBody final : public body::Body {
 public:
  /// Opens the line and sets the base up. Null with `error` when the device cannot be
  /// opened or the base does not answer its set-up.
  static std::unique_ptr<NomadBody> connect(const NomadBodyConfig& config, std::string* error);
  ~NomadBody() override;

  std::string_view type() const override { return "nomad150"; }
  bool sense(double time_s, runtime::Perception& out) override;
  void act(double time_s, const runtime::Command& command) override;
  void safe_stop(double time_s) override;
  bool faulted(std::string* why) const override;

  /// The last good State, in the protocol's units.
  const State& last_state() const { return state_; }
  /// The counters so far (the current connection's client included).
  NomadBodyStats stats() const;
  /// The vision board, or null.
  const cognachrome::VisionBoard* vision() const { return vision_.get(); }

 private:
  explicit NomadBody(const NomadBodyConfig& config);
  using Clock = std::chrono::steady_clock;
  bool open_line(std::string* error);
  void close_line();
  bool set_up(std::string* error);
  bool exchange(const Request& request);
  void take(const State& s);
  void set_fault(std::string why);
  void fill(runtime::Perception& out) const;

  NomadBodyConfig config_;
  std::unique_ptr<ByteStream> line_;
  std::unique_ptr<Client> client_;
  std::unique_ptr<cognachrome::VisionBoard> vision_;
  State state_;
  bool have_state_ = false;
  Clock::time_point last_state_at_{};
  Clock::time_point last_open_try_{};
  // Odometry followed across the counters' wrap, 1/10 inch.
  double x_tenth_in_ = 0.0, y_tenth_in_ = 0.0;
  std::int32_t raw_x_ = 0, raw_y_ = 0;
  // World = rotate(odometry, frame_rad_) + frame_offset_m_.
  bool framed_ = false;
  double frame_rad_ = 0.0;
  runtime::Vec2 frame_offset_m_ = runtime::Vec2::Zero();
  NomadBodyStats stats_;
  mutable std::mutex fault_mutex_;
  std::string fault_;  // "" while it can be driven
};

}  // namespace cohort::hw::nomad
