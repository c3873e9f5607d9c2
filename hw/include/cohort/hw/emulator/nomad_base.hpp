#pragma once
/// An emulated Nomad 150 base: what its controller does with each command, and how the
/// synchro-drive moves between them. Translation, steering and turret are three axes,
/// each in velocity, position, hold or limp mode, limited in speed and acceleration;
/// the wheels steer together, so the robot drives along its steering angle and the
/// chassis never turns. Sixteen sonars on the turret fire in their order and range
/// the overlay's walls, obstacles and the other robots within their cone; eight
/// bumpers around the chassis close on contact; the compass reads the world heading.
/// conf_tm stops it when commands stop. What a real base refuses is NAKed: a
/// malformed payload, hardware an N150 lacks (infrared, laser, speech, segments, a
/// sensor mask other than its own), limits out of range, a baud it cannot take.
/// Odometry starts at zero where the base is switched on, as on the real base; the
/// emulator alone knows where that is in the world.

#include "cohort/hw/emulator/world_geometry.hpp"
#include "cohort/hw/nomad/packet.hpp"
#include "cohort/hw/nomad/request.hpp"
#include "cohort/hw/nomad/state.hpp"
#include "cohort/runtime/geometry.hpp"

#include <array>
#include <cstdint>
#include <optional>

namespace cohort::hw::emulator {

using runtime::Pose2;

struct NomadBaseConfig {
  Pose2 start;                      ///< World pose at power-up (odometry zero).
  double radius_m = 0.2286;         ///< The N150's body: 18 inches across.
  /// Sonar transducers sit on the turret's rim, this far from the centre.
  double sonar_ring_radius_m = 0.2286;
  /// Half the sonar beam's opening: an echo comes from anywhere within it.
  double sonar_half_cone_rad = runtime::deg_to_rad(12.5);
  int sonar_rays = 7;               ///< Rays cast across the cone (>= 1).
  int sonar_min_in = 6;             ///< Closer echoes read this (the transducer's blanking).
  /// No echo within 255 inches (6.48 m) reads 255.
  /// Top speeds, 1/10 in/s and 1/10 deg/s (about 0.61 m/s, 45 deg/s).
  std::int32_t max_translation_tenth_in_s = 240;
  std::int32_t max_steer_tenth_deg_s = 450;
  std::int32_t max_turret_tenth_deg_s = 450;
  /// The largest accelerations ac takes, and those the base starts with.
  std::int32_t max_translation_tenth_in_s2 = 1000;
  std::int32_t max_rotation_tenth_deg_s2 = 2000;
  std::int32_t translation_tenth_in_s2 = 300;
  std::int32_t rotation_tenth_deg_s2 = 900;
  std::array<std::uint8_t, 2> voltage_tenth_v{130, 125};
};

struct NomadBaseStats {
  std::uint64_t requests = 0;       ///< Commands taken (NAKed ones included).
  std::uint64_t naks = 0;
  std::uint64_t timeout_stops = 0;  ///< Times conf_tm's timeout stopped the base.
  std::uint64_t blocked_steps = 0;  ///< Steps a wall or an obstacle held the base back.
};

class NomadBase {
 public:
  explicit NomadBase(const NomadBaseConfig& config);

  /// Answers `request`, taken at base time `time_s`: `reply` is a packet of its type
  /// with the State, or a NAK. False when the answer is held back until the base
  /// stops (ws): step() gives it then.
  bool handle(const nomad::Request& request, double time_s, nomad::Packet* reply);
  /// The NAK a packet that is no request gets (an unknown type, a malformed payload).
  void refuse(std::uint8_t type, nomad::Packet* reply);
  /// Moves the base on to `time_s` (> the last), seeing `view` (its own id is self).
  /// True, with `reply` filled, when a held-back ws is answered.
  bool step(double time_s, const SceneView& view, nomad::Packet* reply);

  /// The State as the base reports it now.
  nomad::State state() const;
  /// Where the base really is, world frame (its heading: the wheels' direction).
  Pose2 pose() const { return pose_; }
  /// The turret's world direction (the sonars' and a camera's reference).
  double turret_heading_rad() const { return turret_rad_; }
  const NomadBaseConfig& config() const { return config_; }
  const NomadBaseStats& stats() const { return stats_; }
  /// Base time at which conf_tm last stopped it; negative before any.
  double last_timeout_stop_s() const { return last_timeout_stop_s_; }
  /// Base time of the last command taken; negative before any.
  double last_command_s() const { return last_command_s_; }
  /// The baud rate conf_ser set (38400 at power-up).
  std::int32_t baud() const { return baud_; }
  /// Seconds of conf_tm (0: none).
  int command_timeout_s() const { return command_timeout_s_; }

 private:
  enum class Mode : std::uint8_t { velocity, position, hold, limp };
  struct Axis {
    Mode mode = Mode::hold;
    double velocity = 0.0;   // units/s (1/10 in or 1/10 deg)
    double target = 0.0;     // velocity mode: the velocity; position mode: what is left to go
    double accel = 0.0;      // units/s^2
    double speed = 0.0;      // position moves' speed limit
    double max_speed = 0.0;
    void step(double dt);
    bool still() const { return std::abs(velocity) < 1e-6 && (mode != Mode::position || std::abs(target) < 0.5); }
  };
  void answer(std::uint8_t type, nomad::Packet* reply) const;
  void nak(std::uint8_t type, nomad::Packet* reply);
  bool apply(const nomad::Request& r, double time_s);
  void fire_sonars(double time_s, const SceneView& view);
  void close_bumpers(const SceneView& view);
  bool axes_still(const nomad::Request& ws) const;

  NomadBaseConfig config_;
  std::array<Axis, 3> axes_;  // translation, steering, turret
  Pose2 pose_;                // world
  double turret_rad_ = 0.0;   // world
  double odo_x_ = 0.0, odo_y_ = 0.0;  // 1/10 in, odometry frame
  double odo_steer_ = 0.0, odo_turret_ = 0.0;  // 1/10 deg
  double time_s_ = 0.0;
  double last_command_s_ = -1.0;
  double last_timeout_stop_s_ = -1.0;
  int command_timeout_s_ = 0;
  bool compass_on_ = true;
  std::int32_t baud_ = 38400;
  // Sonars: each fires in its turn, rate_4ms * 4 ms apart.
  std::array<std::uint8_t, nomad::kSonarCount> sonar_in_{};
  std::array<std::uint8_t, nomad::kSonarCount> order_{};
  std::size_t order_size_ = nomad::kSonarCount;
  std::size_t next_in_order_ = 0;
  double sonar_period_s_ = 0.016;
  double next_fire_s_ = 0.0;
  std::array<std::uint8_t, nomad::kBumperBytes> bumpers_{};
  // A ws answered when its axes are still, or at its deadline.
  std::optional<nomad::Request> waiting_;
  double waiting_until_s_ = 0.0;
  NomadBaseStats stats_;
};

}  // namespace cohort::hw::emulator
