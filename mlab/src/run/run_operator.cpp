#include "cohort/mlab/run/run_operator.hpp"

namespace cohort::mlab {

OperatorContext operator_context(const Plan& plan, const RunOperator& op) {
  OperatorContext c;
  c.plan = &plan;
  c.personality = op.personality ? &*op.personality : nullptr;
  c.parameter_keys = op.parameter_keys;
  c.robot_traits = op.robot_traits;
  return c;
}

RunLoopOptions loop_options(double max_time_s, bool quiet, const RunOperator& op, const OperatorContext& context) {
  RunLoopOptions o;
  o.max_time_s = max_time_s;
  o.quiet = quiet;
  o.operators = op.inputs;
  o.operator_context = &context;
  o.pacing = op.pacing;
  return o;
}

}  // namespace cohort::mlab
