#include "cohort/hw/nomad/state.hpp"

namespace cohort::hw::nomad {

bool decode_state(std::span<const std::uint8_t> payload, State* out) {
  if (payload.size() != kStateBytes) return false;
  PayloadReader r(payload);
  State s;
  for (auto& sonar : s.sonar_in) sonar = r.u8();
  for (auto& bumper : s.bumpers) bumper = r.u8();
  s.x_tenth_in = r.s16();
  s.y_tenth_in = r.s16();
  s.steer_tenth_deg = r.s16();
  s.turret_tenth_deg = r.s16();
  s.translation_tenth_in_s = r.s16();
  s.steer_tenth_deg_s = r.s16();
  s.turret_tenth_deg_s = r.s16();
  s.compass_tenth_deg = r.s16();
  s.motor_status = r.u8();
  s.clock_ms = r.u32();
  for (auto& v : s.voltage_tenth_v) v = r.u8();
  if (!r.done()) return false;
  *out = s;
  return true;
}

void encode_state(const State& s, PayloadWriter& w) {
  w.bytes(s.sonar_in);
  w.bytes(s.bumpers);
  w.s16(s.x_tenth_in);
  w.s16(s.y_tenth_in);
  w.s16(s.steer_tenth_deg);
  w.s16(s.turret_tenth_deg);
  w.s16(s.translation_tenth_in_s);
  w.s16(s.steer_tenth_deg_s);
  w.s16(s.turret_tenth_deg_s);
  w.s16(s.compass_tenth_deg);
  w.u8(s.motor_status);
  w.u32(s.clock_ms);
  w.bytes(s.voltage_tenth_v);
}

}  // namespace cohort::hw::nomad
