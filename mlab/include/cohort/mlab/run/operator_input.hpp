#pragma once
/// Where a run's operator actions come from: the run loop polls each input once a
/// turn. Three kinds: a script (`--operator FILE`, ScriptedOperator), the LCM channel
/// `mlab send` writes to (LcmOperatorInput), and the web console.

#include "cohort/mlab/operator/operator_action.hpp"
#include "cohort/mlab/operator/operator_script.hpp"
#include "cohort/mlab/run/operator_event.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace cohort::mlab {

/// One source of operator actions.
class OperatorInput {
 public:
  virtual ~OperatorInput() = default;
  /// Appends to `out` the actions given by mission time `mission_time_s`, each once,
  /// in the order given. Called once a turn, with a time that never goes back.
  virtual void poll(double mission_time_s, std::vector<OperatorAction>* out) = 0;
  /// Appends to `out` the requests given by `mission_time_s` that are no action
  /// (their words do not parse), each once, as refused events that say why: the run
  /// logs them like the refusals of its own. An input whose actions always parse
  /// (a checked script) has none.
  virtual void poll_refused(double mission_time_s, std::vector<OperatorEvent>* out) {
    static_cast<void>(mission_time_s);
    static_cast<void>(out);
  }
};

/// A script's lines, each given once mission time reaches its `at`.
class ScriptedOperator final : public OperatorInput {
 public:
  explicit ScriptedOperator(OperatorScript script) : script_(std::move(script)) {}
  void poll(double mission_time_s, std::vector<OperatorAction>* out) override;
  /// Every line has been given.
  bool done() const { return next_ >= script_.lines.size(); }

 private:
  OperatorScript script_;
  std::size_t next_ = 0;
};

}  // namespace cohort::mlab
