#pragma once
/// `mlab advise --apply OUT`: the mission script with the advice written in, as mlab
/// carries it out, and the rest of the script as it was (docs/advise.md):
/// - a FORMATION clause where an advised leg's formation differs from what the command
///   has now (its clause's name replaced, or a clause added after its point), and on
///   the later commands that would otherwise inherit the advised formation instead of
///   their own;
/// - the spacing and zones as NEW-ROBOT parameters (formation_spacing and the
///   architecture's zone keys, leg.hpp): a robot's parameters hold for the whole run, so
///   each kind gets those of its tightest leg (the smallest advised spacing). Robots of
///   the built-in ROBOT get a NEW-ROBOT of their own (advised-robot, the default
///   robot's executable) that the UNIT lines name instead;
/// - a comment line before each advised step that says what was advised and by which
///   rule; a reference other than unit-center is said there, not carried out (mlab's
///   units keep unit-center stations);
/// - OVERLAY made absolute when OUT is in another folder than the script.

#include "cohort/mlab/advise/advice.hpp"
#include "cohort/mlab/cmdl/script.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cohort::mlab::advise {

/// What apply_advice rewrites, and with what.
struct ApplyInput {
  std::string_view text;         ///< The script as read.
  const cmdl::Script* script;    ///< Parsed from `text`.
  const Plan* plan;              ///< Made from `script`.
  const RuleBase* rules;
  const std::vector<LegAdvice>* advice;
  std::string out_path;          ///< Where the result goes (for OVERLAY's path).
};

/// The advised script. Preconditions: the pointers are valid and `advice` was made
/// from `plan`'s legs.
std::string apply_advice(const ApplyInput& in);

}  // namespace cohort::mlab::advise
