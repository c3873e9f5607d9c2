#pragma once
/// The FSA executor (temporal sequencing): states are assemblages, transitions are
/// perceptual triggers evaluated each cycle, states may have entry actions.

#include "cohort/runtime/fsa/trigger.hpp"
#include "cohort/runtime/label.hpp"
#include "cohort/runtime/perception.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cohort::runtime {

/// A state: a name and the assemblage that runs while it is current (an index the
/// controller gives meaning to), plus an optional entry action.
struct FsaState {
  Label name;
  int assemblage = 0;
  void (*on_entry)(void* context) = nullptr;
  void* entry_context = nullptr;
};

/// From `from` to `to` when `trigger` fires. A state's transitions are tried in the
/// order they were declared; the first that fires is taken.
struct FsaTransition {
  std::size_t from = 0;
  std::size_t to = 0;
  Trigger trigger;
};

struct FsaSpec {
  std::vector<FsaState> states;
  std::vector<FsaTransition> transitions;
  std::size_t start = 0;
};

class Fsa {
 public:
  /// Checks the spec (at least one state, unique non-empty names, start and every
  /// transition's ends in range, every trigger valid) and builds the executor.
  /// On failure returns nullopt with a message naming the state or transition.
  static std::optional<Fsa> build(FsaSpec spec, std::string* error);

  /// One cycle: on the first cycle enters the start state (running its entry action);
  /// then takes at most one transition, the first of the current state's that fires,
  /// and runs the new state's entry action. Returns the current state. Never
  /// allocates or throws.
  std::size_t step(const Perception& perception);

  /// Goes back to the start state; it is entered again on the next step.
  void reset() { started_ = false; }

  std::size_t state() const { return current_; }
  const FsaState& current() const { return spec_.states[current_]; }
  const FsaSpec& spec() const { return spec_; }
  /// Perception time when the current state was entered.
  double state_entered_s() const { return context_.state_entered_s; }
  std::size_t transitions_taken() const { return transitions_taken_; }

 private:
  explicit Fsa(FsaSpec spec);
  void enter(std::size_t state, const Perception& perception);

  FsaSpec spec_;
  // For each state, the range of its transitions in `by_state_` (declaration order).
  std::vector<std::size_t> first_, count_, by_state_;
  std::size_t current_ = 0;
  bool started_ = false;
  TriggerContext context_;
  std::size_t transitions_taken_ = 0;
};

}  // namespace cohort::runtime
