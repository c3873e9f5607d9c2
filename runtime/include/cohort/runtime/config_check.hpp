#pragma once
/// Validation messages in one format for every configuration in Cohort: checks one
/// parameter at a time and keeps the first failure as
/// "<owner>.<name> = <value>: must be ...". Used by the validate() functions; set-up
/// code only, never the control loop.

#include "cohort/support/format_number.hpp"

#include <cmath>
#include <string>
#include <string_view>

namespace cohort::runtime {

class ConfigCheck {
 public:
  ConfigCheck(std::string_view owner, std::string* error) : owner_(owner), error_(error) {}

  bool ok() const { return ok_; }

  void positive(std::string_view name, double v) {
    if (ok_ && !(v > 0.0 && std::isfinite(v))) fail(name, v, "must be > 0");
  }
  void non_negative(std::string_view name, double v) {
    if (ok_ && !(v >= 0.0 && std::isfinite(v))) fail(name, v, "must be >= 0");
  }
  void finite(std::string_view name, double v) {
    if (ok_ && !std::isfinite(v)) fail(name, v, "must be finite");
  }
  void at_least(std::string_view name, double v, double lo) {
    if (ok_ && !(v >= lo && std::isfinite(v))) fail(name, v, "must be >= " + number(lo));
  }
  /// Closed range [lo, hi].
  void in_range(std::string_view name, double v, double lo, double hi) {
    if (ok_ && !(v >= lo && v <= hi)) fail(name, v, "must be in [" + number(lo) + ", " + number(hi) + "]");
  }
  /// Half-open range (lo, hi].
  void in_open_closed(std::string_view name, double v, double lo, double hi) {
    if (ok_ && !(v > lo && v <= hi)) fail(name, v, "must be in (" + number(lo) + ", " + number(hi) + "]");
  }
  /// Open range (lo, hi).
  void in_open(std::string_view name, double v, double lo, double hi) {
    if (ok_ && !(v > lo && v < hi)) fail(name, v, "must be in (" + number(lo) + ", " + number(hi) + ")");
  }
  /// `name` must exceed `other` (e.g. a controlled zone must be larger than the dead zone).
  void greater(std::string_view name, double v, std::string_view other_name, double other) {
    if (ok_ && !(v > other && std::isfinite(v)))
      fail(name, v, "must be larger than " + std::string(other_name) + " (" + number(other) + ")");
  }
  /// `name` must be at least `other` (e.g. a maximum radius against the minimum).
  void not_below(std::string_view name, double v, std::string_view other_name, double other) {
    if (ok_ && !(v >= other && std::isfinite(v)))
      fail(name, v, "must be >= " + std::string(other_name) + " (" + number(other) + ")");
  }
  /// A failure that is not one parameter's range.
  void fail(std::string_view name, double v, const std::string& why) {
    if (!ok_) return;
    ok_ = false;
    if (error_) *error_ = std::string(owner_) + "." + std::string(name) + " = " + number(v) + ": " + why;
  }

  /// Formats a number as the messages do (shortest of %g style, 6 significant digits).
  static std::string number(double v) { return support::rounded_number(v); }

 private:
  std::string_view owner_;
  std::string* error_;
  bool ok_ = true;
};

}  // namespace cohort::runtime
