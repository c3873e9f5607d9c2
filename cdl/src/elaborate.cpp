// Checks a CDL program and elaborates each binding (an agent on an architecture and
// a robot type) into a CNL network: assemblages are instantiated in place,
// parameters flow down from their callers (or bubble up to the agent as the robot's
// parameter keys), coop blocks become the architecture's coordination, FSAs become
// the CNL fsa procedure with a command selected by state. This file holds the entry
// point, the program's names and each binding; elaborator.hpp lists the other parts.

#include "elaborator.hpp"

#include "cohort/cdl/diagnostic_kinds.hpp"

#include <algorithm>

namespace cohort::cdl {
namespace elaboration {
namespace {

std::string snake(const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c >= 'A' && c <= 'Z') {
      if (i > 0 && name[i - 1] != '_') out.push_back('_');
      out.push_back(static_cast<char>(c - 'A' + 'a'));
    } else {
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

bool Elaborator::run(const std::string& robot_override, std::vector<CompiledRobot>& out) {
  const std::size_t errors_before = d_.error_count();
  index();
  check_personalities();
  std::map<std::string, int> bindings_per_agent;
  for (const auto& b : p_.bindings) ++bindings_per_agent[b.agent];
  for (const auto& b : p_.bindings) {
    CompiledRobot r;
    if (!bind(b, robot_override, bindings_per_agent[b.agent] > 1, r)) continue;
    // Each network is a file (--out-dir) and an executable: two of one name overwrite each other.
    for (const auto& earlier : out)
      if (earlier.network == r.network) {
        report(kinds::network_name_taken, b.where,
               "this binding makes network '" + r.network + "', as an earlier one does (agent '" + earlier.agent +
                   "' on robot '" + earlier.robot +
                   "'): bind each agent once per robot type, and give agents names "
                   "that differ in more than case and '_'");
        break;
      }
    out.push_back(std::move(r));
  }
  for (const auto& s : p_.societies)
    for (const auto& part : s.parts) {
      const Definition* d = definition(part.agent);
      if (d == nullptr || !d->is_agent)
        report(kinds::society_counts_non_agent, part.where,
               "society '" + s.name + "' counts '" + part.agent + "', which is not an agent");
    }
  definitions_unused();
  return d_.error_count() == errors_before;
}

// Diagnostics -----------------------------------------------------------------
support::SourceLocation Elaborator::at(const Where& w) const {
  return {p_.files[static_cast<std::size_t>(w.file)], w.line, w.column};
}

void Elaborator::report(const support::DiagnosticKindId& kind, const Where& w, std::string message) {
  d_.report(kind, at(w), std::move(message));
}

// Names -------------------------------------------------------------------------
void Elaborator::index() {
  auto first = [&](const support::DiagnosticKindId& twice, auto& map, const std::string& name, const Where& w,
                   const char* what, auto* item) {
    const auto [it, fresh] = map.emplace(name, item);
    if (!fresh) {
      report(twice, w, std::string(what) + " '" + name + "' is defined twice");
      report(kinds::first_defined_here, it->second->where, "first defined here");
    }
  };
  for (const auto& a : p_.architectures)
    first(kinds::architecture_defined_twice, architectures_, a.name, a.where, "architecture", &a);
  for (const auto& r : p_.robots) {
    first(kinds::robot_defined_twice, robots_, r.name, r.where, "robot type", &r);
    if (r.drive.empty())
      report(kinds::robot_without_drive, r.where,
             "robot '" + r.name + "' has no drive (drive holonomic;, synchro or ackermann)");
    else if (r.drive != "holonomic" && r.drive != "synchro" && r.drive != "ackermann")
      report(kinds::unknown_drive, r.drive_where,
             "unknown drive '" + r.drive + "' for robot '" + r.name + "': holonomic, synchro or ackermann");
  }
  for (const auto& d : p_.definitions)
    first(kinds::definition_defined_twice, definitions_, d.name, d.where, "definition", &d);
  for (const auto& a : p_.architectures) {
    std::map<std::string, const Primitive*> seen;
    for (const auto& prim : a.primitives) {
      const auto [it, fresh] = seen.emplace(prim.name, &prim);
      if (!fresh) {
        report(kinds::primitive_defined_twice, prim.where,
               "architecture '" + a.name + "' defines '" + prim.name + "' twice");
        report(kinds::first_defined_here, it->second->where, "first defined here");
      }
      // A behavior's parts go to the coordination by channel, a trigger's to the fsa:
      // a part of another channel would be dropped (or wired to nothing).
      for (const auto& part : prim.parts) {
        const std::string& c = part.channel;
        const bool known = prim.is_trigger ? (c == "trigger" || c == "bool")
                                           : (c == "vector" || c == "steer" || c == "speed" || c == "action");
        if (!known)
          report(prim.is_trigger ? kinds::unknown_trigger_channel : kinds::unknown_behavior_channel, part.where,
                 "unknown channel '" + c + "' for " + (prim.is_trigger ? "trigger '" : "behavior '") + prim.name +
                     (prim.is_trigger ? "': trigger or bool" : "': vector, steer, speed or action"));
      }
    }
  }
}

const Primitive* Elaborator::primitive(const std::string& name) const {
  for (const auto& prim : arch_->primitives)
    if (prim.name == name) return &prim;
  return nullptr;
}

const Definition* Elaborator::definition(const std::string& name) const {
  const auto it = definitions_.find(name);
  return it == definitions_.end() ? nullptr : it->second;
}

void Elaborator::definitions_unused() {
  for (const auto& d : p_.definitions) {
    if (d.where.file != p_.main_file || used_.count(d.name) != 0) continue;
    if (d.is_agent && p_.bindings.empty()) continue;  // a file of agents bound elsewhere
    if (!d.is_agent) continue;
    report(kinds::agent_never_bound, d.where,
           "agent '" + d.name + "' is never bound to a robot (bind " + d.name + " to aura on holonomic;)");
  }
}

std::string Elaborator::fresh(const std::string& what) { return "n" + std::to_string(++counter_) + "_" + what; }

// A binding ---------------------------------------------------------------------
bool Elaborator::bind(const Binding& b, const std::string& robot_override, bool several, CompiledRobot& out) {
  const std::size_t errors_before = d_.error_count();
  const Definition* agent = bound_agent(b, robot_override);
  if (agent == nullptr) return false;
  start_binding();
  const Scope scope = agent_scope(*agent);
  if (d_.error_count() > errors_before) return false;

  Compiled body = expression(agent->body, scope, Src{"1", Type::number});
  if (!body.ok || d_.error_count() > errors_before) return false;
  const std::string command = body.command.empty() ? finish(body.parts) : body.command;
  // The two public nodes every robot has: its command and (with an fsa) its state.
  nodes_.push_back({"command", "pass_command", {{"command", command}}, true});
  if (!state_node_.empty())
    for (auto& n : nodes_)
      if (n.name == state_node_) n.is_public = true;
  keys_unlike_nodes();
  traits_cnl_ = personality_cnl(*agent);
  teammates_cnl_ = !b.teammates_given ? ""
                   : b.teammates_sensed ? "teammate_source sensed;\n"
                                        : "teammate_source reported;\n";
  if (d_.error_count() > errors_before) return false;

  out.agent = agent->name;
  out.architecture = arch_->name;
  out.robot = robot_->name;
  out.network = snake(agent->name) + (several ? "_" + robot_->name : "");
  out.cnl = render(out);
  return d_.error_count() == errors_before;
}

// The agent `b` binds, with the architecture and robot type it binds it to (arch_,
// robot_); null after reporting why it cannot be bound.
const Definition* Elaborator::bound_agent(const Binding& b, const std::string& robot_override) {
  const Definition* agent = definition(b.agent);
  if (agent == nullptr) {
    report(kinds::unknown_agent, b.where, "unknown agent '" + b.agent + "'");
    return nullptr;
  }
  if (!agent->is_agent) {
    report(kinds::bound_assemblage, b.where, "'" + b.agent + "' is an assemblage; only an agent is bound to a robot");
    report(kinds::defined_here, agent->where, "defined here");
    return nullptr;
  }
  used_.insert(agent->name);
  const auto a = architectures_.find(b.architecture);
  if (a == architectures_.end()) {
    report(kinds::unknown_architecture, b.architecture_where,
           "unknown architecture '" + b.architecture + "' (Cohort's are aura and ugv)");
    return nullptr;
  }
  const std::string robot_name = robot_override.empty() ? b.robot : robot_override;
  const auto r = robots_.find(robot_name);
  if (r == robots_.end()) {
    std::string known;
    for (const auto& [name, type] : robots_) known += (known.empty() ? "" : ", ") + name;
    report(kinds::unknown_robot, b.robot_where, "unknown robot type '" + robot_name + "' (known: " + known + ")");
    return nullptr;
  }
  arch_ = a->second;
  robot_ = r->second;
  binding_ = &b;
  if (std::find(robot_->architectures.begin(), robot_->architectures.end(), arch_->name) == robot_->architectures.end()) {
    report(kinds::robot_lacks_architecture, b.architecture_where,
           "robot '" + robot_->name + "' does not run architecture '" + arch_->name + "'");
    report(kinds::robot_defined_here, robot_->where, "robot '" + robot_->name + "' is defined here");
    return nullptr;
  }
  return agent;
}

// Each binding makes its network from nothing.
void Elaborator::start_binding() {
  nodes_.clear();
  shared_.clear();
  keys_.clear();
  aliases_.clear();
  open_memo_.clear();
  counter_ = 0;
  missing_keys_.clear();
  abandoned_ = false;
  state_node_.clear();
  fsa_claimed_ = false;
}

// The agent's parameters, and every parameter that bubbles up to it, are the robot's
// parameter keys (numbers) or constants (other types, from their defaults).
Scope Elaborator::agent_scope(const Definition& agent) {
  Scope scope;
  scope.definition = &agent;
  std::vector<const ParamDecl*> aliases;
  for (const auto& param : agent.params) {
    if (!param.has_default) {
      report(kinds::agent_param_without_default, param.where,
             "parameter '" + param.name + "' of agent '" + agent.name +
                 "' has no default: an agent's parameters are its robot's settings");
      continue;
    }
    if (param.default_value.kind == Value::Kind::word) {
      aliases.push_back(&param);
      continue;
    }
    scope.params[param.name] = agent_value(param.name, param.type, param.default_value, param.where);
  }
  for (const auto& [name, open] : open_params(agent)) {
    if (scope.params.count(name) != 0) continue;
    if (!open.has_default) {
      report(kinds::open_param_without_default, open.where,
             "parameter '" + name + "' reaches agent '" + agent.name + "' without a value or a default");
      continue;
    }
    scope.params[name] = agent_value(name, open.type, open.default_value, open.where);
  }
  agent_aliases(agent, aliases, scope);
  return scope;
}

// A robot's parameter key and a node of the network share CNL's one namespace.
void Elaborator::keys_unlike_nodes() {
  auto clash = [&](const std::string& key, const Where& where) {
    for (const auto& n : nodes_)
      if (n.name == key) {
        report(kinds::key_named_like_node, where,
               "parameter '" + key +
                   "' has the name of a node cdlc makes in the network ('command', 'state', "
                   "s_..., nN_...): call it something else");
        break;
      }
  };
  for (const auto& [key, k] : keys_) clash(key, k.where);
  for (const auto& [alias, other] : aliases_) clash(alias, other.where);
}

}  // namespace elaboration

bool elaborate(const Program& program, const std::string& robot_override, std::vector<CompiledRobot>& robots,
               support::Diagnostics& diagnostics) {
  elaboration::Elaborator e(program, diagnostics);
  return e.run(robot_override, robots);
}

}  // namespace cohort::cdl
