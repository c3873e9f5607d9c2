// Behaviors: calls of the architecture's behaviors and of assemblages (instantiated in
// place), coop and compete blocks, gains, and the nodes a network shares (sensors,
// the mission step, the architecture's parameters as robot keys).

#include "elaborator.hpp"

#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/parse_number.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::cdl::elaboration {

// Shared nodes --------------------------------------------------------------------
std::string Elaborator::shared_node(const std::string& key, const std::string& procedure,
                                    std::vector<std::pair<std::string, std::string>> inputs) {
  const auto it = shared_.find(key);
  if (it != shared_.end()) return it->second;
  const std::string name = "s_" + key;
  shared_[key] = name;
  nodes_.push_back({name, procedure, std::move(inputs), false});
  return name;
}

// `@name`: the architecture's sensor of that name, else the CNL procedure of that
// name without inputs; one node per network.
std::string Elaborator::shared(const std::string& name, const Where& where) {
  // Under ugv, `@turn_steer` in a behavior's part is this cycle's front-wheel angle
  // from the turn arbiter its coop block votes to (obstacle_speed reads it); finish()
  // makes that node and fills it in (a sensor cannot read it).
  if (name == "turn_steer" && arch_->name == "ugv") return kTurnSteerPending;
  const auto it = shared_.find(name);
  if (it != shared_.end()) return it->second;
  for (const auto& s : arch_->sensors) {
    if (s.name != name) continue;
    if (std::find(sensor_stack_.begin(), sensor_stack_.end(), name) != sensor_stack_.end()) {
      report(kinds::sensor_reads_itself, s.where, "sensor '" + name + "' reads itself");
      return "s_" + name;
    }
    sensor_stack_.push_back(name);
    std::vector<std::pair<std::string, std::string>> inputs;
    for (const auto& in : s.part.inputs)
      inputs.emplace_back(in.name, part_input(in, nullptr, Src{"1", Type::number}, s.where));
    sensor_stack_.pop_back();
    return shared_node(name, s.part.procedure, std::move(inputs));
  }
  (void)where;
  return shared_node(name, name, {});
}

std::string Elaborator::speed_node(const Where& where) {
  return shared_node("speed", "mission_speed",
                     {{"step", shared("mission", where)},
                      {"base_speed_mps", arch_key("base_velocity", where)},
                      {"max_speed_mps", arch_key("max_velocity", where)}});
}

// An architecture parameter used by a sensor or the coordination: a robot key.
std::string Elaborator::arch_key(const std::string& key, const Where& where) {
  if (keys_.count(key) != 0) return key;
  for (const auto& ap : arch_->params) {
    if (ap.key != key) continue;
    double value = ap.value;
    for (const auto& s : robot_->settings)
      if (s.key == key) value = s.value;
    keys_.emplace(key, Key{value, ap.where});
    return key;
  }
  if (missing_keys_.insert(key).second)
    report(kinds::unknown_arch_param, where, "architecture '" + arch_->name + "' has no parameter '" + key + "'");
  return key;
}

// One input of a CNL part: the primitive's argument, a sensor, the gain or a constant.
std::string Elaborator::part_input(const ImplementationPart::Input& in, const std::map<std::string, Src>* args,
                                   const Src& gain, const Where& where) {
  switch (in.kind) {
    case ImplementationPart::Input::Kind::sensor: return shared(in.text, where);
    case ImplementationPart::Input::Kind::gain: return gain.cnl;
    case ImplementationPart::Input::Kind::constant:
      return in.text.find_first_not_of("0123456789.-+eE") == std::string::npos ? in.text : "{" + in.text + "}";
    case ImplementationPart::Input::Kind::param:
      if (args != nullptr) {
        const auto it = args->find(in.text);
        if (it != args->end()) return it->second.cnl;
      }
      return arch_key(in.text, in.where);
  }
  return "{}";
}

// Gains ------------------------------------------------------------------------------
Src Elaborator::product(const Src& a, const Src& b) {
  auto is_number = [](const Src& s, double* v) { return support::parse_finite_number(s.cnl, v); };
  double x = 0, y = 0;
  const bool ka = is_number(a, &x), kb = is_number(b, &y);
  if (ka && x == 1) return b;
  if (kb && y == 1) return a;
  // Folded only while finite: "inf" would be read as a node's name.
  if (ka && kb && std::isfinite(x * y)) return {support::exact_number(x * y), Type::number};
  const std::string name = fresh("gain");
  nodes_.push_back({name, "product", {{"a", a.cnl}, {"b", b.cnl}}, false});
  return {name, Type::number};
}

// Calls ------------------------------------------------------------------------------
Compiled Elaborator::primitive_call(const Call& c, const Primitive& prim, const Scope& scope, const Src& gain) {
  Compiled out;
  if (prim.is_trigger) {
    report(kinds::trigger_as_behavior, c.where,
           "'" + c.name + "' is a trigger: it goes in a transition's condition (A -> B when " + c.name + "(...);)");
    out.ok = false;
    return out;
  }
  needs(c, prim);
  const auto args = arguments(c, prim.params, scope, "behavior");
  for (std::size_t k = 0; k < prim.parts.size(); ++k) {
    const auto& part = prim.parts[k];
    NodeText n{fresh(prim.name + (prim.parts.size() > 1 ? "_" + part.channel : "")), part.procedure, {}, false};
    for (const auto& in : part.inputs) n.inputs.emplace_back(in.name, part_input(in, &args, gain, c.where));
    out.parts.push_back({part.channel, n.name, gain, c.name});
    nodes_.push_back(std::move(n));
  }
  return out;
}

void Elaborator::needs(const Call& c, const Primitive& prim) {
  for (std::size_t k = 0; k < prim.needs.size(); ++k) {
    if (std::find(robot_->has.begin(), robot_->has.end(), prim.needs[k]) != robot_->has.end()) continue;
    report(kinds::missing_capability, c.where,
           "'" + prim.name + "' needs " + prim.needs[k] + ", which robot '" + robot_->name + "' does not have");
    report(kinds::robot_defined_here, robot_->where, "robot '" + robot_->name + "' is defined here");
  }
}

Compiled Elaborator::assemblage_call(const Call& c, const Definition& def, const Scope& caller, const Src& gain) {
  Compiled out;
  if (def.is_agent) {
    report(kinds::agent_called, c.where,
           "'" + c.name + "' is an agent; an agent is a whole robot's behavior, bound with 'bind', not called");
    out.ok = false;
    return out;
  }
  if (stack_.size() >= kMaxAssemblageDepth) {
    report(kinds::assemblages_nested_too_deep, c.where,
           "assemblages nested more than " + std::to_string(kMaxAssemblageDepth) + " deep (at '" + def.name + "')");
    abandoned_ = true;
    out.ok = false;
    return out;
  }
  if (std::find(stack_.begin(), stack_.end(), &def) != stack_.end()) {
    std::string path;
    for (const auto* d : stack_) path += d->name + " -> ";
    report(kinds::assemblage_uses_itself, c.where, "assemblage '" + def.name + "' uses itself: " + path + def.name);
    abandoned_ = true;  // the open parameters of a cycle's assemblages are cut at the cycle
    out.ok = false;
    return out;
  }
  used_.insert(def.name);
  Scope scope;
  scope.definition = &def;
  scope.params = arguments(c, def.params, caller, "assemblage");
  // Open parameters: set here by name, else inherited from the caller (where they
  // are open too), else their defaults.
  for (const auto& [name, open] : open_params(def)) {
    bool set_here = false;
    for (const auto& a : c.arguments) {
      if (a.name != name) continue;
      set_here = true;
      Value v = a.value;
      if (v.kind == Value::Kind::push_up && v.text.empty()) v.text = name;
      scope.params[name] = literal(v, open.type, caller, name, open.has_default ? &open.default_value : nullptr);
    }
    if (set_here) continue;
    const auto inherited = caller.params.find(name);
    if (inherited != caller.params.end()) {
      scope.params[name] = inherited->second;
    } else if (open.has_default) {
      Scope none;
      scope.params[name] = literal(open.default_value, open.type, none, name, &open.default_value);
    } else {
      // Not reached: bind() reports an open parameter without a default at the agent,
      // a caller that declares the parameter has it in scope (a missing argument too,
      // as unknown), and a cycle or too deep a nesting, which cut open_params() short,
      // abandon the binding first. Fail closed rather than make a network without it.
      out.ok = false;
      return out;
    }
  }
  stack_.push_back(&def);
  out = expression(def.body, scope, gain);
  stack_.pop_back();
  return out;
}

Compiled Elaborator::call(const Call& c, const Scope& scope, const Src& gain) {
  // After a cycle, assemblages nested too deep or too many nodes, the binding is
  // abandoned: what follows would only repeat the error (or follow from it).
  // Assemblages called many times over multiply: 2 calls a level, 30 levels, 2^30 nodes.
  if (!abandoned_ && nodes_.size() > kMaxNodes) {
    report(kinds::network_too_big, binding_->where,
           "agent '" + binding_->agent + "' makes more than " + std::to_string(kMaxNodes) +
               " CNL nodes (assemblages calling assemblages many times over)");
    abandoned_ = true;
  }
  if (abandoned_) {
    Compiled out;
    out.ok = false;
    return out;
  }
  if (const Primitive* prim = primitive(c.name)) return primitive_call(c, *prim, scope, gain);
  if (const Definition* def = definition(c.name)) return assemblage_call(c, *def, scope, gain);
  report(kinds::unknown_behavior, c.where,
         "unknown behavior '" + c.name + "': architecture '" + arch_->name +
             "' has no behavior of that name, and no assemblage is called so");
  Compiled out;
  out.ok = false;
  return out;
}

// Expressions ------------------------------------------------------------------------
Compiled Elaborator::expression(const Expression& e, const Scope& scope, const Src& gain) {
  switch (e.kind) {
    case Expression::Kind::call: return call(e.call, scope, gain);
    case Expression::Kind::coop: {
      Compiled out;
      for (const auto& m : e.members) {
        Src g = gain;
        if (m.has_gain) {
          Value v = m.gain;
          const Src member_gain = literal(v, Type::number, scope, "gain", nullptr);
          g = product(gain, member_gain);
        }
        Compiled part = call(m.call, scope, g);
        if (!part.command.empty()) {
          report(kinds::fsa_in_coop, m.where,
                 "'" + m.call.name + "' is an fsa: it sequences whole behaviors and cannot be a member of coop");
          out.ok = false;
        }
        out.ok = out.ok && part.ok;
        for (auto& c : part.parts) out.parts.push_back(std::move(c));
      }
      return out;
    }
    case Expression::Kind::compete: return compete(e, scope, gain);
    case Expression::Kind::fsa: {
      Compiled out;
      out.command = fsa(e, scope);
      out.ok = !out.command.empty();
      return out;
    }
  }
  return {};
}

// Competitive coordination (AuRA): each member's vectors summed by gain, and the
// strongest member wins.
Compiled Elaborator::compete(const Expression& e, const Scope& scope, const Src& gain) {
  Compiled out;
  if (arch_->name != "aura") {
    report(kinds::compete_not_aura, e.where,
           "compete selects one vector and is AuRA's; under " + arch_->name +
               " behaviors vote, so use coop (the arbiters weigh the votes)");
    out.ok = false;
    return out;
  }
  std::vector<std::string> winners;
  for (const auto& m : e.members) {
    Src g{"1", Type::number};
    if (m.has_gain) g = literal(m.gain, Type::number, scope, "gain", nullptr);
    Compiled part = call(m.call, scope, g);
    out.ok = out.ok && part.ok && part.command.empty();
    std::vector<std::string> vectors, gains;
    for (const auto& c : part.parts) {
      if (c.channel == "vector") {
        vectors.push_back(c.node);
        gains.push_back(c.gain.cnl);
      } else {
        out.parts.push_back(c);
      }
    }
    if (vectors.empty()) continue;
    const std::string sum = fresh("member");
    nodes_.push_back({sum, "vector_sum", {{"vectors", join(vectors)}, {"gains", join(gains)}}, false});
    winners.push_back(sum);
  }
  if (!winners.empty()) {
    const std::string winner = fresh("compete");
    nodes_.push_back({winner, "strongest", {{"vectors", join(winners)}}, false});
    out.parts.push_back({"vector", winner, gain, "compete"});
  }
  return out;
}

}  // namespace cohort::cdl::elaboration
