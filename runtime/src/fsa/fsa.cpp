#include "cohort/runtime/fsa/fsa.hpp"

namespace cohort::runtime {

std::optional<Fsa> Fsa::build(FsaSpec spec, std::string* error) {
  auto refuse = [&](std::string message) -> std::optional<Fsa> {
    if (error) *error = "fsa: " + std::move(message);
    return std::nullopt;
  };
  if (spec.states.empty()) return refuse("no states");
  for (std::size_t i = 0; i < spec.states.size(); ++i) {
    const auto& s = spec.states[i];
    if (s.name.empty()) return refuse("state " + std::to_string(i) + " has no name");
    for (std::size_t j = 0; j < i; ++j)
      if (spec.states[j].name == s.name) return refuse("state '" + std::string(s.name.view()) + "' is defined twice");
  }
  if (spec.start >= spec.states.size())
    return refuse("start state " + std::to_string(spec.start) + " is not one of the " +
                  std::to_string(spec.states.size()) + " states");
  for (std::size_t i = 0; i < spec.transitions.size(); ++i) {
    const auto& t = spec.transitions[i];
    const std::string which = "transition " + std::to_string(i);
    if (t.from >= spec.states.size() || t.to >= spec.states.size())
      return refuse(which + " joins a state that does not exist (" + std::to_string(t.from) + " -> " +
                    std::to_string(t.to) + ")");
    std::string why;
    if (!validate(t.trigger, &why))
      return refuse(which + " (" + std::string(spec.states[t.from].name.view()) + " -> " +
                    std::string(spec.states[t.to].name.view()) + "): " + why);
  }
  return Fsa(std::move(spec));
}

Fsa::Fsa(FsaSpec spec) : spec_(std::move(spec)) {
  const std::size_t n = spec_.states.size();
  first_.assign(n, 0);
  count_.assign(n, 0);
  for (const auto& t : spec_.transitions) ++count_[t.from];
  for (std::size_t s = 1; s < n; ++s) first_[s] = first_[s - 1] + count_[s - 1];
  by_state_.assign(spec_.transitions.size(), 0);
  std::vector<std::size_t> filled(n, 0);
  for (std::size_t i = 0; i < spec_.transitions.size(); ++i) {
    const std::size_t s = spec_.transitions[i].from;
    by_state_[first_[s] + filled[s]++] = i;
  }
  current_ = spec_.start;
}

void Fsa::enter(std::size_t state, const Perception& p) {
  current_ = state;
  context_.state_entered_s = p.time_s;
  context_.step_index_at_entry = p.mission.step_index;
  const auto& s = spec_.states[state];
  if (s.on_entry) s.on_entry(s.entry_context);
}

std::size_t Fsa::step(const Perception& p) {
  if (!started_) {
    started_ = true;
    transitions_taken_ = 0;
    enter(spec_.start, p);
    return current_;
  }
  for (std::size_t k = 0; k < count_[current_]; ++k) {
    const auto& t = spec_.transitions[by_state_[first_[current_] + k]];
    if (evaluate(t.trigger, p, context_)) {
      ++transitions_taken_;
      enter(t.to, p);
      break;
    }
  }
  return current_;
}

}  // namespace cohort::runtime
