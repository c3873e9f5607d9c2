#pragma once
/// The Brake class (report, section 5.2.2): the brake actuator's LM629, its encoder
/// giving the pedal's position. Increase, decrease, release; positions as a fraction of
/// the pedal's travel (0 released, 1 down). LPEI flags a brake that cannot follow (stuck).

#include "cohort/hw/hummer/controller.hpp"

namespace cohort::hw::hummer {

class Brake final : public Controller {
 public:
  explicit Brake(RegisterBus& bus);
  /// Resets the chip, loads its gains and the stall flag, releases the brake.
  bool initialize();
  /// Moves the pedal to `fraction` (clamped to 0..1).
  bool set_fraction(double fraction);
  /// The commanded position more (less) by `step` (> 0), clamped.
  bool increase(double step) { return set_fraction(commanded_ + step); }
  bool decrease(double step) { return set_fraction(commanded_ - step); }
  bool release() { return set_fraction(0.0); }
  /// The last position commanded, 0..1.
  double commanded_fraction() const { return commanded_; }
  /// The pedal's position from the encoder (RDRP).
  bool read_fraction(double* fraction);
  /// True when the chip flags a position error beyond the stall limit (the brake does
  /// not follow its trajectory: stuck); the status read may fail (then error()).
  bool stalled(bool* stalled);

 private:
  double commanded_ = 0.0;
};

}  // namespace cohort::hw::hummer
