// FSAs (temporal sequencing): the states and transitions of an fsa, checked, become the
// CNL fsa procedure (or a fixed state) with a command selected by state; conditions
// become the fsa's triggers, or bools of this cycle combined with and, or and not.

#include "elaborator.hpp"

#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/support/quote.hpp"

namespace cohort::cdl::elaboration {

// FSAs -----------------------------------------------------------------------------
std::string Elaborator::fsa(const Expression& e, const Scope& scope) {
  const std::size_t errors_before = d_.error_count();
  const bool outermost = !fsa_claimed_;
  fsa_claimed_ = true;
  std::map<std::string, std::size_t> index;
  const StateDecl* start = fsa_states(e, index);
  if (d_.error_count() > errors_before) return {};

  std::vector<std::string> commands;
  for (const auto& s : e.states) {
    Compiled c = expression(*s.behavior, scope, Src{"1", Type::number});
    if (abandoned_) return {};
    // A failed state was reported; the others and the transitions are still
    // checked, so one run reports them all.
    commands.push_back(!c.ok ? std::string("{}") : c.command.empty() ? finish(c.parts) : c.command);
  }
  const Transitions transitions = fsa_transitions(e, scope);
  if (d_.error_count() > errors_before) return {};
  std::vector<std::string> names;
  for (const auto& s : e.states) names.push_back("{" + support::double_quoted(s.name) + "}");
  // The agent's own fsa is the robot's public state; nested ones are numbered.
  const std::string machine = outermost ? std::string("state") : fresh("fsa");
  if (transitions.triggers.empty()) {
    nodes_.push_back({machine, "fixed_state",
                      {{"index", std::to_string(index[start->name])},
                       {"name", "{" + support::double_quoted(start->name) + "}"}},
                      false});
  } else {
    nodes_.push_back({machine, "fsa",
                      {{"states", join(names)},
                       {"from", join(transitions.from)},
                       {"to", join(transitions.to)},
                       {"triggers", join(transitions.triggers)},
                       {"start", "{" + support::double_quoted(start->name) + "}"}},
                      false});
  }
  if (outermost) state_node_ = machine;
  const std::string select = fresh("select");
  nodes_.push_back({select, "select_command", {{"state", machine}, {"commands", join(commands)}}, false});
  return select;
}

// The states of `e` by name in `index`, and its start state; reports states defined
// twice, a second or no start state, transitions to or from unknown states, and
// states never entered (a warning). Null when the fsa has no start state.
const StateDecl* Elaborator::fsa_states(const Expression& e, std::map<std::string, std::size_t>& index) {
  const StateDecl* start = nullptr;
  for (std::size_t i = 0; i < e.states.size(); ++i) {
    const auto& s = e.states[i];
    const auto [it, fresh_state] = index.emplace(s.name, i);
    if (!fresh_state) {
      report(kinds::state_defined_twice, s.where, "state '" + s.name + "' is defined twice in this fsa");
      report(kinds::first_defined_here, e.states[it->second].where, "first defined here");
    }
    if (s.name == "any")
      report(kinds::state_named_any, s.where, "'any' names every state in a transition; call the state something else");
    if (s.is_start) {
      if (start != nullptr) {
        report(kinds::second_start_state, s.where,
               "a second start state ('" + s.name + "'); the fsa starts in '" + start->name + "'");
        report(kinds::the_start_state, start->where, "the start state");
      }
      start = &s;
    }
  }
  if (e.states.empty()) {
    report(kinds::fsa_without_states, e.where, "this fsa has no states");
    return nullptr;
  }
  if (start == nullptr)
    report(kinds::fsa_without_start, e.where, "this fsa has no start state (start state NAME = ...;)");
  std::vector<bool> reached(e.states.size(), false);
  if (start != nullptr) reached[index[start->name]] = true;
  for (const auto& t : e.transitions) {
    if (t.from != "any" && index.count(t.from) == 0)
      report(kinds::unknown_state, t.from_where, "unknown state '" + t.from + "'");
    if (index.count(t.to) == 0)
      report(kinds::unknown_state, t.to_where, "unknown state '" + t.to + "'");
    else reached[index[t.to]] = true;
  }
  for (std::size_t i = 0; i < e.states.size(); ++i)
    if (!reached[i])
      report(kinds::state_never_entered, e.states[i].where,
             "state '" + e.states[i].name + "' is never entered: no transition goes to it");
  return start;
}

// The transitions in the order written, then each `any` for every other state.
Elaborator::Transitions Elaborator::fsa_transitions(const Expression& e, const Scope& scope) {
  Transitions out;
  auto add = [&](const std::string& f, const TransitionDecl& t, const std::string& trigger) {
    out.from.push_back("{" + support::double_quoted(f) + "}");
    out.to.push_back("{" + support::double_quoted(t.to) + "}");
    out.triggers.push_back(trigger);
  };
  std::vector<std::vector<std::string>> any_triggers(e.transitions.size());
  for (std::size_t k = 0; k < e.transitions.size(); ++k) {
    const auto& t = e.transitions[k];
    auto ts = triggers(t.condition, scope);
    if (t.from == "any") any_triggers[k] = std::move(ts);
    else
      for (const auto& trig : ts) add(t.from, t, trig);
  }
  for (std::size_t k = 0; k < e.transitions.size(); ++k) {
    const auto& t = e.transitions[k];
    if (t.from != "any") continue;
    for (const auto& s : e.states)
      if (s.name != t.to)
        for (const auto& trig : any_triggers[k]) add(s.name, t, trig);
  }
  return out;
}

// Conditions -----------------------------------------------------------------------
// A condition as the fsa's triggers: `or` gives one transition per operand; a
// trigger the fsa evaluates itself (a timeout, a mission step, at goal) is used
// as it is, and `not` of it negates it; `and` combines triggers that are bools of
// this cycle (when_trigger).
std::vector<std::string> Elaborator::triggers(const Condition& c, const Scope& scope) {
  switch (c.kind) {
    case Condition::Kind::disjunction: {
      std::vector<std::string> out;
      for (const auto& o : c.operands)
        for (auto& t : triggers(o, scope)) out.push_back(std::move(t));
      return out;
    }
    case Condition::Kind::negation: {
      const auto inner = triggers(c.operands[0], scope);
      if (inner.size() != 1) {
        report(kinds::not_of_or, c.where, "'not' of an 'or' of triggers: write it as separate conditions");
        return {};
      }
      const std::string n = fresh("not");
      nodes_.push_back({n, "not_trigger", {{"trigger", inner[0]}}, false});
      return {n};
    }
    case Condition::Kind::call: {
      const Primitive* prim = trigger_primitive(c.call);
      if (prim == nullptr) return {};
      const auto parts = trigger_parts(c.call, *prim, scope);
      if (!parts.trigger.empty()) return {parts.trigger};
      const std::string n = fresh("when");
      nodes_.push_back({n, "when_trigger", {{"condition", parts.boolean}}, false});
      return {n};
    }
    case Condition::Kind::conjunction: {
      const std::string b = boolean(c, scope);
      if (b.empty()) return {};
      const std::string n = fresh("when");
      nodes_.push_back({n, "when_trigger", {{"condition", b}}, false});
      return {n};
    }
  }
  return {};
}

// A condition as a bool of this cycle ("" after an error).
std::string Elaborator::boolean(const Condition& c, const Scope& scope) {
  switch (c.kind) {
    case Condition::Kind::call: {
      const Primitive* prim = trigger_primitive(c.call);
      if (prim == nullptr) return {};
      const auto parts = trigger_parts(c.call, *prim, scope);
      if (parts.boolean.empty()) {
        report(kinds::and_of_fsa_trigger, c.call.where,
               "'" + c.call.name + "' is evaluated by the fsa itself (it knows when the state began) and " +
                   "cannot be combined with 'and'; give it a transition of its own");
      }
      return parts.boolean;
    }
    case Condition::Kind::negation: {
      const std::string inner = boolean(c.operands[0], scope);
      if (inner.empty()) return {};
      const std::string n = fresh("not");
      nodes_.push_back({n, "negate", {{"a", inner}}, false});
      return n;
    }
    case Condition::Kind::conjunction:
    case Condition::Kind::disjunction: {
      std::string acc = boolean(c.operands[0], scope);
      for (std::size_t k = 1; k < c.operands.size(); ++k) {
        const std::string next = boolean(c.operands[k], scope);
        if (acc.empty() || next.empty()) return {};
        const bool both = c.kind == Condition::Kind::conjunction;
        const std::string n = fresh(both ? "and" : "or");
        nodes_.push_back({n, both ? "both" : "either", {{"a", acc}, {"b", next}}, false});
        acc = n;
      }
      return acc;
    }
  }
  return {};
}

const Primitive* Elaborator::trigger_primitive(const Call& c) {
  const Primitive* prim = primitive(c.name);
  if (prim != nullptr && prim->is_trigger) return prim;
  if (prim != nullptr || definition(c.name) != nullptr)
    report(kinds::behavior_as_trigger, c.where, "'" + c.name + "' is a behavior, not a trigger");
  else
    report(kinds::unknown_trigger, c.where, "unknown trigger '" + c.name + "' (architecture '" + arch_->name + "')");
  return nullptr;
}

Elaborator::TriggerParts Elaborator::trigger_parts(const Call& c, const Primitive& prim, const Scope& scope) {
  needs(c, prim);
  const auto args = arguments(c, prim.params, scope, "trigger");
  TriggerParts out;
  for (const auto& part : prim.parts) {
    NodeText n{fresh(prim.name), part.procedure, {}, false};
    for (const auto& in : part.inputs) n.inputs.emplace_back(in.name, part_input(in, &args, Src{"1", Type::number}, c.where));
    if (part.channel == "trigger") out.trigger = n.name;
    if (part.channel == "bool") out.boolean = n.name;
    nodes_.push_back(std::move(n));
  }
  return out;
}

}  // namespace cohort::cdl::elaboration
