#include "cohort/hw/nomad/describe.hpp"

#include "cohort/hw/nomad/units.hpp"

#include <cstdio>

namespace cohort::hw::nomad {

std::string describe_state(const State& s) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "  position     x %d, y %d (1/10 in) = %.3f m, %.3f m\n", s.x_tenth_in, s.y_tenth_in,
                tenth_in_to_m(s.x_tenth_in), tenth_in_to_m(s.y_tenth_in));
  out += line;
  std::snprintf(line, sizeof line, "  angles       steering %d, turret %d (1/10 deg) = %.1f deg, %.1f deg\n",
                s.steer_tenth_deg, s.turret_tenth_deg, s.steer_tenth_deg / 10.0, s.turret_tenth_deg / 10.0);
  out += line;
  std::snprintf(line, sizeof line,
                "  velocities   translation %d (1/10 in/s) = %.3f m/s; steering %d, turret %d (1/10 deg/s)\n",
                s.translation_tenth_in_s, tenth_in_to_m(s.translation_tenth_in_s), s.steer_tenth_deg_s,
                s.turret_tenth_deg_s);
  out += line;
  std::snprintf(line, sizeof line, "  compass      %d (1/10 deg) = %.1f deg\n", s.compass_tenth_deg,
                s.compass_tenth_deg / 10.0);
  out += line;
  out += "  sonars (in) ";
  for (const auto v : s.sonar_in) {
    std::snprintf(line, sizeof line, " %d", v);
    out += line;
  }
  out += "\n  bumpers     ";
  bool any = false;
  for (std::size_t i = 0; i < 8 * kBumperBytes; ++i)
    if (s.bumper(i)) {
      std::snprintf(line, sizeof line, " %zu", i);
      out += line;
      any = true;
    }
  if (!any) out += " none";
  out += "\n  motors      ";
  if ((s.motor_status & kMotorTranslation) != 0) out += " translation";
  if ((s.motor_status & kMotorSteering) != 0) out += " steering";
  if ((s.motor_status & kMotorTurret) != 0) out += " turret";
  if ((s.motor_status & (kMotorTranslation | kMotorSteering | kMotorTurret)) == 0) out += " off";
  std::snprintf(line, sizeof line, "\n  clock        %u ms\n  voltage      CPU %.1f V, motors %.1f V\n", s.clock_ms,
                s.voltage_tenth_v[0] / 10.0, s.voltage_tenth_v[1] / 10.0);
  out += line;
  return out;
}

}  // namespace cohort::hw::nomad
