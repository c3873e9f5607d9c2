#pragma once
/// The operator of a run (docs/operator.md), as every kind of run takes it: where
/// the actions come from, the personality the sliders move, and what the robots'
/// keys are when mlab knows them.

#include "cohort/mlab/operator/check_operator.hpp"
#include "cohort/mlab/operator/operator_action.hpp"
#include "cohort/mlab/run/operator_input.hpp"
#include "cohort/mlab/run/run_loop.hpp"
#include "cohort/runtime/params/personality.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cohort::mlab {

struct RunOperator {
  /// Polled each turn, in this order; none for a run without an operator. They must
  /// outlive the run.
  std::vector<OperatorInput*> inputs;
  /// Take actions from `mlab send` too (LcmOperatorInput): on the run's LCM, or in
  /// process on an LCM of the run's own (its lcm_url).
  bool listen = false;
  /// The run's personality file ("" none): the robot processes mlab starts get it as
  /// --personality, and personality actions move its sliders.
  std::string personality_path;
  std::optional<runtime::Personality> personality;  ///< Read from personality_path.
  /// Every parameter key the robots have, when mlab knows them; empty otherwise.
  std::vector<std::string> parameter_keys;
  /// The traits those robots declare in their CDL (with parameter_keys).
  std::vector<std::string> robot_traits;
  /// The run's pacing (pause, resume, step); unset: the run has none.
  std::function<bool(const OperatorAction& action, std::string* why)> pacing;
};

/// True when the run has an operator: a script, a listener or another input. With
/// one, the mission waits for the operator where CMDL says it does (docs/operator.md).
inline bool attached(const RunOperator& op) { return op.listen || !op.inputs.empty(); }

/// What the run's actions are checked against: `plan` (which must outlive it) and
/// the operator's personality and keys (`op` must outlive it too).
OperatorContext operator_context(const Plan& plan, const RunOperator& op);

/// The run loop's options for a run of `max_time_s` with the operator `op` and its
/// `context` (both must outlive the loop).
RunLoopOptions loop_options(double max_time_s, bool quiet, const RunOperator& op, const OperatorContext& context);

}  // namespace cohort::mlab
