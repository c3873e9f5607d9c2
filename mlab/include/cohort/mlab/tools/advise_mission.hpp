#pragma once
/// `mlab advise MISSION [--rules FILE] [--apply OUT] [--json]`: the Formation Expert
/// (docs/advise.md). Loads the mission as `mlab check` does, measures its legs in the
/// world `mlab run` would make, applies the rule base, prints the advice, and with
/// --apply writes the advised script.

#include <iosfwd>
#include <string>

namespace cohort::mlab::tools {

/// Exit status of `advise_mission`.
inline constexpr int kAdviseOk = 0;          ///< Advice printed (and written).
inline constexpr int kAdviseErrors = 1;      ///< The mission or the rule base has errors, or a rule's value is out of range.
inline constexpr int kAdviseUnreadable = 2;  ///< The mission or the rules cannot be read, or OUT cannot be written.

struct AdviseOptions {
  std::string rules_path;  ///< The rule base (mlab's main gives the shipped one when none is named).
  std::string apply_path;  ///< Write the advised script here; "" none.
  bool json = false;       ///< The advice as JSON (format_advice_json) instead of text.
};

/// Writes the advice to `out` and every diagnostic (the mission's warnings too, then a
/// summary line when there are any) to `err`, as check_mission does. A file that
/// cannot be read: "<path>: error: cannot read '<path>': <reason>" and 2. With
/// `apply_path`, the advised script is written there and a line naming it goes to
/// `out` after the advice ("mlab advise: wrote OUT").
int advise_mission(const std::string& path, std::ostream& out, std::ostream& err, const AdviseOptions& options);

}  // namespace cohort::mlab::tools
