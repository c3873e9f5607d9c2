#include "cohort/mlab/run/operator_input.hpp"

namespace cohort::mlab {

void ScriptedOperator::poll(double mission_time_s, std::vector<OperatorAction>* out) {
  for (; next_ < script_.lines.size() && script_.lines[next_].time_s <= mission_time_s; ++next_)
    out->push_back(script_.lines[next_].action);
}

}  // namespace cohort::mlab
