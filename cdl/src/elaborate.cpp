// Checks a CDL program and elaborates each binding (an agent on an architecture and
// a robot type) into a CNL network: assemblages are instantiated in place,
// parameters flow down from their callers (or bubble up to the agent as the robot's
// parameter keys), coop blocks become the architecture's coordination, FSAs become
// the CNL fsa procedure with a command selected by state.

#include "cohort/cdl/compiler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace cohort::cdl {
namespace {

// A value as a CNL source: a node or parameter name, a {constant} or a number.
struct Src {
  std::string cnl;
  Type type = Type::unknown;
};

// What a behavior contributes to its architecture's coordination.
struct Contribution {
  std::string channel;  // vector, steer, speed, action
  std::string node;
  Src gain;
  std::string behavior;  // the behavior's name in the configuration, for the status
};

// What an expression compiles to: contributions to coordinate, or (an FSA) a
// finished Command node.
struct Compiled {
  std::vector<Contribution> parts;
  std::string command;  // non-empty: a Command node
  bool ok = true;
};

// A parameter that bubbles up from inner components (pushed with ^).
struct OpenParam {
  Type type = Type::unknown;
  bool has_default = false;
  Value default_value;
  Where where;
};

struct Scope {
  std::map<std::string, Src> params;
  const Definition* definition = nullptr;  // nullptr: an architecture's sensor
};

struct NodeText {
  std::string name;
  std::string procedure;
  std::vector<std::pair<std::string, std::string>> inputs;
  bool is_public = false;
};

struct Key {
  double value = 0.0;
  Where where;
};

// A second name for a key (an agent parameter whose default names another).
struct Alias {
  std::string key;
  Where where;
};

// What a part's `@turn_steer` input holds until finish() makes the turn arbiter.
const char* const kTurnSteerPending = "<turn_steer>";

const char* kMissionCommands[] = {"none", "start", "moveto", "sweepto", "follow", "occupy", "telop", "stop", "quit"};

std::string number_text(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string cpp_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out + "\"";
}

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

class Elaborator {
 public:
  Elaborator(const Program& program, runtime::Diagnostics& diagnostics) : p_(program), d_(diagnostics) {}

  bool run(const std::string& robot_override, std::vector<CompiledRobot>& out) {
    const std::size_t errors_before = d_.error_count();
    index();
    std::map<std::string, int> bindings_per_agent;
    for (const auto& b : p_.bindings) ++bindings_per_agent[b.agent];
    for (const auto& b : p_.bindings) {
      CompiledRobot r;
      if (!bind(b, robot_override, bindings_per_agent[b.agent] > 1, r)) continue;
      // Each network is a file (--out-dir) and an executable: two of one name overwrite each other.
      for (const auto& earlier : out)
        if (earlier.network == r.network) {
          error(b.where, "this binding makes network '" + r.network + "', as an earlier one does (agent '" + earlier.agent +
                             "' on robot '" + earlier.robot + "'): bind each agent once per robot type, and give agents names "
                             "that differ in more than case and '_'");
          break;
        }
      out.push_back(std::move(r));
    }
    for (const auto& s : p_.societies)
      for (const auto& part : s.parts) {
        const Definition* d = definition(part.agent);
        if (d == nullptr || !d->is_agent)
          error(part.where, "society '" + s.name + "' counts '" + part.agent + "', which is not an agent");
      }
    definitions_unused();
    return d_.error_count() == errors_before;
  }

 private:
  // Diagnostics -----------------------------------------------------------------
  runtime::SourceLocation at(const Where& w) const {
    return {p_.files[static_cast<std::size_t>(w.file)], w.line, w.column};
  }
  void error(const Where& w, std::string message) { d_.error(at(w), std::move(message)); }
  void note(const Where& w, std::string message) { d_.note(at(w), std::move(message)); }

  // Names -------------------------------------------------------------------------
  void index() {
    auto first = [&](auto& map, const std::string& name, const Where& w, const char* what, auto* item) {
      const auto [it, fresh] = map.emplace(name, item);
      if (!fresh) {
        error(w, std::string(what) + " '" + name + "' is defined twice");
        note(it->second->where, "first defined here");
      }
    };
    for (const auto& a : p_.architectures) first(architectures_, a.name, a.where, "architecture", &a);
    for (const auto& r : p_.robots) {
      first(robots_, r.name, r.where, "robot type", &r);
      if (r.drive.empty())
        error(r.where, "robot '" + r.name + "' has no drive (drive holonomic;, synchro or ackermann)");
      else if (r.drive != "holonomic" && r.drive != "synchro" && r.drive != "ackermann")
        error(r.drive_where, "unknown drive '" + r.drive + "' for robot '" + r.name + "': holonomic, synchro or ackermann");
    }
    for (const auto& d : p_.definitions) first(definitions_, d.name, d.where, "definition", &d);
    for (const auto& a : p_.architectures) {
      std::map<std::string, const Primitive*> seen;
      for (const auto& prim : a.primitives) {
        const auto [it, fresh] = seen.emplace(prim.name, &prim);
        if (!fresh) {
          error(prim.where, "architecture '" + a.name + "' defines '" + prim.name + "' twice");
          note(it->second->where, "first defined here");
        }
        // A behavior's parts go to the coordination by channel, a trigger's to the fsa:
        // a part of another channel would be dropped (or wired to nothing).
        for (const auto& part : prim.parts) {
          const std::string& c = part.channel;
          const bool known = prim.is_trigger ? (c == "trigger" || c == "bool")
                                             : (c == "vector" || c == "steer" || c == "speed" || c == "action");
          if (!known)
            error(part.where, "unknown channel '" + c + "' for " + (prim.is_trigger ? "trigger '" : "behavior '") + prim.name +
                                  (prim.is_trigger ? "': trigger or bool" : "': vector, steer, speed or action"));
        }
      }
    }
  }

  const Primitive* primitive(const std::string& name) const {
    for (const auto& prim : arch_->primitives)
      if (prim.name == name) return &prim;
    return nullptr;
  }
  const Definition* definition(const std::string& name) const {
    const auto it = definitions_.find(name);
    return it == definitions_.end() ? nullptr : it->second;
  }

  void definitions_unused() {
    for (const auto& d : p_.definitions) {
      if (d.where.file != p_.main_file || used_.count(d.name) != 0) continue;
      if (d.is_agent && p_.bindings.empty()) continue;  // a file of agents bound elsewhere
      if (!d.is_agent) continue;
      d_.warning(at(d.where), "agent '" + d.name + "' is never bound to a robot (bind " + d.name + " to aura on holonomic;)");
    }
  }

  // A binding ---------------------------------------------------------------------
  bool bind(const Binding& b, const std::string& robot_override, bool several, CompiledRobot& out) {
    const std::size_t errors_before = d_.error_count();
    const Definition* agent = definition(b.agent);
    if (agent == nullptr) {
      error(b.where, "unknown agent '" + b.agent + "'");
      return false;
    }
    if (!agent->is_agent) {
      error(b.where, "'" + b.agent + "' is an assemblage; only an agent is bound to a robot");
      note(agent->where, "defined here");
      return false;
    }
    used_.insert(agent->name);
    const auto a = architectures_.find(b.architecture);
    if (a == architectures_.end()) {
      error(b.architecture_where, "unknown architecture '" + b.architecture + "' (Cohort's are aura and ugv)");
      return false;
    }
    const std::string robot_name = robot_override.empty() ? b.robot : robot_override;
    const auto r = robots_.find(robot_name);
    if (r == robots_.end()) {
      std::string known;
      for (const auto& [name, type] : robots_) known += (known.empty() ? "" : ", ") + name;
      error(b.robot_where, "unknown robot type '" + robot_name + "' (known: " + known + ")");
      return false;
    }
    arch_ = a->second;
    robot_ = r->second;
    binding_ = &b;
    if (std::find(robot_->architectures.begin(), robot_->architectures.end(), arch_->name) == robot_->architectures.end()) {
      error(b.architecture_where, "robot '" + robot_->name + "' does not run architecture '" + arch_->name + "'");
      note(robot_->where, "robot '" + robot_->name + "' is defined here");
      return false;
    }
    nodes_.clear();
    shared_.clear();
    keys_.clear();
    aliases_.clear();
    open_memo_.clear();
    counter_ = 0;
    missing_keys_.clear();
    abandoned_ = false;
    state_node_.clear();
    uses_fsa_ = false;
    fsa_claimed_ = false;

    // The agent's parameters, and every parameter that bubbles up to it, are the
    // robot's parameter keys (numbers) or constants (other types, from their defaults).
    Scope scope;
    scope.definition = agent;
    std::vector<const ParamDecl*> aliases;
    for (const auto& param : agent->params) {
      if (!param.has_default) {
        error(param.where, "parameter '" + param.name + "' of agent '" + agent->name +
                               "' has no default: an agent's parameters are its robot's settings");
        continue;
      }
      if (param.default_value.kind == Value::Kind::word) {
        aliases.push_back(&param);
        continue;
      }
      scope.params[param.name] = agent_value(param.name, param.type, param.default_value, param.where);
    }
    for (const auto& [name, open] : open_params(*agent)) {
      if (scope.params.count(name) != 0) continue;
      if (!open.has_default) {
        error(open.where, "parameter '" + name + "' reaches agent '" + agent->name + "' without a value or a default");
        continue;
      }
      scope.params[name] = agent_value(name, open.type, open.default_value, open.where);
    }
    agent_aliases(*agent, aliases, scope);
    if (d_.error_count() > errors_before) return false;

    Compiled body = expression(agent->body, scope, Src{"1", Type::number}, true);
    if (!body.ok || d_.error_count() > errors_before) return false;
    const std::string command = body.command.empty() ? finish(body.parts) : body.command;
    // The two public nodes every robot has: its command and (with an fsa) its state.
    nodes_.push_back({"command", "pass_command", {{"command", command}}, true});
    if (!state_node_.empty())
      for (auto& n : nodes_)
        if (n.name == state_node_) n.is_public = true;
    // A robot's parameter key and a node of the network share CNL's one namespace.
    auto clash = [&](const std::string& key, const Where& where) {
      for (const auto& n : nodes_)
        if (n.name == key) {
          error(where, "parameter '" + key + "' has the name of a node cdlc makes in the network ('command', 'state', "
                       "s_..., nN_...): call it something else");
          break;
        }
    };
    for (const auto& [key, k] : keys_) clash(key, k.where);
    for (const auto& [alias, other] : aliases_) clash(alias, other.where);
    if (d_.error_count() > errors_before) return false;

    out.agent = agent->name;
    out.architecture = arch_->name;
    out.robot = robot_->name;
    out.network = snake(agent->name) + (several ? "_" + robot_->name : "");
    out.cnl = render(out);
    return d_.error_count() == errors_before;
  }

  // A number at the agent level becomes a key; a robot setting overrides its default.
  Src agent_value(const std::string& name, Type type, const Value& v, const Where& where) {
    if (type == Type::number && v.kind == Value::Kind::number) {
      double value = v.number;
      for (const auto& s : robot_->settings)
        if (s.key == name) value = s.value;
      keys_.emplace(name, Key{value, where});
      return {name, Type::number};
    }
    Scope empty;
    return literal(v, type, empty, name, nullptr);
  }

  // Agent parameters whose default names another of its parameters: `name: number =
  // other` makes `name` a second key for `other`'s value (CNL's alias; the original's
  // robots answered to two names for some settings). A parameter of another type takes
  // the other's value. An alias of an alias is an alias of the key at the end of the
  // chain, so they may come in any order; a chain that comes back on itself has no key.
  void agent_aliases(const Definition& agent, const std::vector<const ParamDecl*>& aliases, Scope& scope) {
    std::vector<const ParamDecl*> pending = aliases;
    while (!pending.empty()) {
      std::vector<const ParamDecl*> waiting;
      for (const ParamDecl* param : pending) {
        const bool target_pending = std::any_of(pending.begin(), pending.end(), [&](const ParamDecl* other) {
          return other->name == param->default_value.text;
        });
        if (target_pending) {
          waiting.push_back(param);
          continue;
        }
        const Src target = literal(param->default_value, param->type, scope, param->name, nullptr);
        scope.params[param->name] = target;
        if (target.type == Type::number && keys_.count(target.cnl) != 0)
          aliases_.emplace(param->name, Alias{target.cnl, param->where});
      }
      if (waiting.size() == pending.size()) {
        for (const ParamDecl* param : waiting)
          error(param->default_value.where, "parameter '" + param->name + "' of agent '" + agent.name + "' aliases '" +
                                                param->default_value.text +
                                                "' in a chain of aliases that never reaches a value: give one of them a number");
        return;
      }
      pending = std::move(waiting);
    }
  }

  std::string fresh(const std::string& what) { return "n" + std::to_string(++counter_) + "_" + what; }

  // Parameters that bubble up --------------------------------------------------------
  // The open parameters of `d`: pushed up with ^ by its calls, or open in an
  // assemblage it calls without setting them, and not declared by `d` itself.
  const std::map<std::string, OpenParam>& open_params(const Definition& d) {
    const auto memo = open_memo_.find(&d);
    if (memo != open_memo_.end()) return memo->second;
    auto& open = open_memo_[&d];
    if (std::find(open_stack_.begin(), open_stack_.end(), &d) != open_stack_.end()) return open;  // reported by expression()
    // The agent and kMaxAssemblageDepth assemblages: deeper is reported by assemblage_call(),
    // which abandons the binding before any call could see the open parameters cut off here.
    if (open_stack_.size() > kMaxAssemblageDepth) return open;
    open_stack_.push_back(&d);
    auto add = [&](const std::string& name, const OpenParam& param) {
      for (const auto& declared : d.params)
        if (declared.name == name) return;
      const auto [it, fresh] = open.emplace(name, param);
      if (!fresh && it->second.type != param.type && param.type != Type::unknown) {
        error(param.where, "parameter '" + name + "' is pushed up as " + std::string(to_string(param.type)) + " here but as " +
                               to_string(it->second.type) + " elsewhere");
        note(it->second.where, "pushed up here first");
      }
    };
    std::function<void(const Call&)> call = [&](const Call& c) {
      const std::vector<ParamDecl>* params = nullptr;
      const Definition* inner = definition(c.name);
      if (const Primitive* prim = primitive(c.name)) params = &prim->params;
      else if (inner != nullptr && !inner->is_agent) params = &inner->params;
      if (params == nullptr) return;  // unknown: reported when compiled
      std::set<std::string> set_here;
      for (std::size_t k = 0; k < c.arguments.size(); ++k) {
        const Argument& a = c.arguments[k];
        const std::string pname = !a.name.empty() ? a.name : (k < params->size() ? (*params)[k].name : "");
        set_here.insert(pname);
        if (a.value.kind != Value::Kind::push_up) continue;
        const ParamDecl* target = nullptr;
        for (const auto& q : *params)
          if (q.name == pname) target = &q;
        OpenParam op;
        op.where = a.value.where;
        if (target != nullptr) {
          op.type = target->type;
          op.has_default = target->has_default;
          op.default_value = target->default_value;
        } else if (inner != nullptr) {
          const auto& inner_open = open_params(*inner);
          const auto it = inner_open.find(pname);
          if (it != inner_open.end()) op = it->second, op.where = a.value.where;
        }
        if (a.value.push_default) {
          op.has_default = true;
          op.default_value = *a.value.push_default;
        }
        add(a.value.text.empty() ? pname : a.value.text, op);
      }
      if (inner != nullptr && !inner->is_agent) {
        for (const auto& [name, op] : open_params(*inner))
          if (set_here.count(name) == 0) add(name, op);
      }
    };
    std::function<void(const Condition&)> condition = [&](const Condition& c) {
      if (c.kind == Condition::Kind::call) call(c.call);
      for (const auto& o : c.operands) condition(o);
    };
    std::function<void(const Expression&)> walk = [&](const Expression& e) {
      if (e.kind == Expression::Kind::call) call(e.call);
      for (const auto& m : e.members) {
        call(m.call);
        if (m.has_gain && m.gain.kind == Value::Kind::push_up && !m.gain.text.empty()) {
          OpenParam op;
          op.type = Type::number;
          op.has_default = true;
          op.default_value.kind = Value::Kind::number;
          op.default_value.number = 1.0;
          if (m.gain.push_default) op.default_value = *m.gain.push_default;
          op.where = m.gain.where;
          add(m.gain.text, op);
        }
      }
      for (const auto& s : e.states)
        if (s.behavior) walk(*s.behavior);
      for (const auto& t : e.transitions) condition(t.condition);
    };
    walk(d.body);
    open_stack_.pop_back();
    return open;
  }

  // Values -----------------------------------------------------------------------------
  // A written value for a parameter of type `type` (named `param`, whose declared
  // default is `param_default`, for the mission's fields), in `scope`.
  Src literal(const Value& v, Type type, const Scope& scope, const std::string& param, const Value* param_default) {
    auto mismatch = [&](const char* what) {
      error(v.where, "'" + param + "' takes " + std::string(article(type)) + " but this is " + what);
      return Src{"{}", Type::unknown};
    };
    switch (v.kind) {
      case Value::Kind::number:
        if (type != Type::number) return mismatch("a number");
        return {number_text(v.number), Type::number};
      case Value::Kind::boolean:
        if (type != Type::boolean) return mismatch("true or false");
        return {v.number != 0 ? "{true}" : "{false}", Type::boolean};
      case Value::Kind::label:
        if (type != Type::label) return mismatch("a label");
        return {"{" + cpp_string(v.text) + "}", Type::label};
      case Value::Kind::point:
        if (type != Type::point) return mismatch("a point");
        return {"{" + number_text(v.number) + ", " + number_text(v.y) + "}", Type::point};
      case Value::Kind::word: {
        const auto it = scope.params.find(v.text);
        if (it != scope.params.end()) {
          if (it->second.type != type && it->second.type != Type::unknown) {
            error(v.where, "'" + param + "' takes " + std::string(article(type)) + " but '" + v.text + "' is " +
                               article(it->second.type));
          }
          return it->second;
        }
        if (type == Type::command) {
          for (const char* c : kMissionCommands)
            if (v.text == c) return {"{cohort::runtime::MissionCommand::" + v.text + "}", Type::command};
          error(v.where, "unknown mission command '" + v.text +
                             "' (start, moveto, sweepto, follow, occupy, telop, stop, quit)");
          return {"{}", Type::unknown};
        }
        error(v.where, "unknown name '" + v.text + "': not a parameter of " +
                           (scope.definition ? "'" + scope.definition->name + "'" : std::string("this definition")));
        return {"{}", Type::unknown};
      }
      case Value::Kind::push_up: {
        const std::string name = v.text.empty() ? param : v.text;
        const auto it = scope.params.find(name);
        if (it == scope.params.end()) {
          error(v.where, "'^" + name + "' has nowhere to go: no enclosing definition takes '" + name + "'");
          return {"{}", Type::unknown};
        }
        return it->second;
      }
      case Value::Kind::mission:
        return mission(v, type, param, param_default);
    }
    return {"{}", Type::unknown};
  }

  static const char* article(Type t) {
    switch (t) {
      case Type::number: return "a number";
      case Type::boolean: return "a bool";
      case Type::point: return "a point";
      case Type::label: return "a label";
      case Type::command: return "a mission command";
      case Type::unknown: return "a value";
    }
    return "a value";
  }

  Src mission(const Value& v, Type type, const std::string& param, const Value* param_default) {
    const std::string step = shared("mission", v.where);
    if (v.text == "goal") {
      if (type != Type::point) error(v.where, "'" + param + "' takes " + std::string(article(type)) + " but mission.goal is a point");
      // Without a goal the goal is where the robot is, so moving to it is standing still.
      return {shared_node("mission_goal", "mission_goal", {{"step", step}, {"otherwise_m", shared("own_position", v.where)}}),
              Type::point};
    }
    if (v.text == "success_radius") {
      if (type != Type::number)
        error(v.where, "'" + param + "' takes " + std::string(article(type)) + " but mission.success_radius is a number");
      const std::string fallback =
          param_default != nullptr && param_default->kind == Value::Kind::number ? number_text(param_default->number) : "0";
      return {shared_node("mission_radius_" + std::to_string(shared_.size()), "mission_success_radius",
                          {{"step", step}, {"default_m", fallback}}),
              Type::number};
    }
    if (v.text == "speed") {
      if (type != Type::number) error(v.where, "'" + param + "' takes " + std::string(article(type)) + " but mission.speed is a number");
      return {speed_node(v.where), Type::number};
    }
    error(v.where, "unknown field 'mission." + v.text + "' (goal, success_radius or speed)");
    return {"{}", Type::unknown};
  }

  // Shared nodes --------------------------------------------------------------------
  std::string shared_node(const std::string& key, const std::string& procedure,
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
  std::string shared(const std::string& name, const Where& where) {
    // Under ugv, `@turn_steer` in a behavior's part is this cycle's front-wheel angle
    // from the turn arbiter its coop block votes to (obstacle_speed reads it); finish()
    // makes that node and fills it in (a sensor cannot read it).
    if (name == "turn_steer" && arch_->name == "ugv") return kTurnSteerPending;
    const auto it = shared_.find(name);
    if (it != shared_.end()) return it->second;
    for (const auto& s : arch_->sensors) {
      if (s.name != name) continue;
      if (std::find(sensor_stack_.begin(), sensor_stack_.end(), name) != sensor_stack_.end()) {
        error(s.where, "sensor '" + name + "' reads itself");
        return "s_" + name;
      }
      sensor_stack_.push_back(name);
      std::vector<std::pair<std::string, std::string>> inputs;
      for (const auto& in : s.part.inputs) inputs.emplace_back(in.name, part_input(in, nullptr, Src{"1", Type::number}, s.where));
      sensor_stack_.pop_back();
      return shared_node(name, s.part.procedure, std::move(inputs));
    }
    (void)where;
    return shared_node(name, name, {});
  }

  std::string speed_node(const Where& where) {
    return shared_node("speed", "mission_speed",
                       {{"step", shared("mission", where)},
                        {"base_speed_mps", arch_key("base_velocity", where)},
                        {"max_speed_mps", arch_key("max_velocity", where)}});
  }

  // An architecture parameter used by a sensor or the coordination: a robot key.
  std::string arch_key(const std::string& key, const Where& where) {
    if (keys_.count(key) != 0) return key;
    for (const auto& ap : arch_->params) {
      if (ap.key != key) continue;
      double value = ap.value;
      for (const auto& s : robot_->settings)
        if (s.key == key) value = s.value;
      keys_.emplace(key, Key{value, ap.where});
      return key;
    }
    if (missing_keys_.insert(key).second) error(where, "architecture '" + arch_->name + "' has no parameter '" + key + "'");
    return key;
  }

  // One input of a CNL part: the primitive's argument, a sensor, the gain or a constant.
  std::string part_input(const ImplementationPart::Input& in, const std::map<std::string, Src>* args, const Src& gain,
                         const Where& where) {
    switch (in.kind) {
      case ImplementationPart::Input::Kind::sensor: return shared(in.text, where);
      case ImplementationPart::Input::Kind::gain: return gain.cnl;
      case ImplementationPart::Input::Kind::constant: return in.text.find_first_not_of("0123456789.-+eE") == std::string::npos ? in.text : "{" + in.text + "}";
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
  Src product(const Src& a, const Src& b) {
    auto is_number = [](const Src& s, double* v) {
      if (s.cnl.empty() || s.cnl[0] == '{') return false;
      char* end = nullptr;
      *v = std::strtod(s.cnl.c_str(), &end);
      return end != nullptr && *end == '\0';
    };
    double x = 0, y = 0;
    const bool ka = is_number(a, &x), kb = is_number(b, &y);
    if (ka && x == 1) return b;
    if (kb && y == 1) return a;
    // Folded only while finite: "inf" would be read as a node's name.
    if (ka && kb && std::isfinite(x * y)) return {number_text(x * y), Type::number};
    const std::string name = fresh("gain");
    nodes_.push_back({name, "product", {{"a", a.cnl}, {"b", b.cnl}}, false});
    return {name, Type::number};
  }

  // Calls ------------------------------------------------------------------------------
  // The arguments of `c` against `params`, evaluated in `scope`; missing ones take
  // their defaults. Reports unknown, repeated and missing arguments.
  std::map<std::string, Src> arguments(const Call& c, const std::vector<ParamDecl>& params, const Scope& scope,
                                       const std::string& what) {
    std::map<std::string, Src> values;
    std::set<std::string> given;
    for (std::size_t k = 0; k < c.arguments.size(); ++k) {
      const Argument& a = c.arguments[k];
      const ParamDecl* target = nullptr;
      if (a.name.empty()) {
        if (k < params.size()) target = &params[k];
        else {
          error(a.where, what + " '" + c.name + "' takes " + std::to_string(params.size()) + " argument" +
                             (params.size() == 1 ? "" : "s") + "; this is argument " + std::to_string(k + 1));
          continue;
        }
      } else {
        for (const auto& q : params)
          if (q.name == a.name) target = &q;
        if (target == nullptr) {
          std::string list;
          for (const auto& q : params) list += (list.empty() ? "" : ", ") + q.name;
          error(a.where, what + " '" + c.name + "' has no parameter '" + a.name + "'" +
                             (list.empty() ? " (it takes none)" : "; its parameters are " + list));
          continue;
        }
      }
      if (!given.insert(target->name).second) {
        error(a.where, "parameter '" + target->name + "' of '" + c.name + "' is given twice");
        continue;
      }
      Value v = a.value;
      if (v.kind == Value::Kind::push_up && v.text.empty()) v.text = target->name;
      values[target->name] = literal(v, target->type, scope, target->name, target->has_default ? &target->default_value : nullptr);
    }
    for (const auto& q : params) {
      if (given.count(q.name) != 0) continue;
      if (!q.has_default) {
        error(c.where, what + " '" + c.name + "' needs parameter '" + q.name + "' (" + to_string(q.type) + ")");
        values[q.name] = Src{"{}", Type::unknown};  // reported: no second error where it is used
        continue;
      }
      Scope none;
      values[q.name] = literal(q.default_value, q.type, none, q.name, &q.default_value);
    }
    return values;
  }

  Compiled primitive_call(const Call& c, const Primitive& prim, const Scope& scope, const Src& gain) {
    Compiled out;
    if (prim.is_trigger) {
      error(c.where, "'" + c.name + "' is a trigger: it goes in a transition's condition (A -> B when " + c.name + "(...);)");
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

  void needs(const Call& c, const Primitive& prim) {
    for (std::size_t k = 0; k < prim.needs.size(); ++k) {
      if (std::find(robot_->has.begin(), robot_->has.end(), prim.needs[k]) != robot_->has.end()) continue;
      error(c.where, "'" + prim.name + "' needs " + prim.needs[k] + ", which robot '" + robot_->name + "' does not have");
      note(robot_->where, "robot '" + robot_->name + "' is defined here");
    }
  }

  Compiled assemblage_call(const Call& c, const Definition& def, const Scope& caller, const Src& gain) {
    Compiled out;
    if (def.is_agent) {
      error(c.where, "'" + c.name + "' is an agent; an agent is a whole robot's behavior, bound with 'bind', not called");
      out.ok = false;
      return out;
    }
    if (stack_.size() >= kMaxAssemblageDepth) {
      error(c.where, "assemblages nested more than " + std::to_string(kMaxAssemblageDepth) + " deep (at '" + def.name + "')");
      abandoned_ = true;
      out.ok = false;
      return out;
    }
    if (std::find(stack_.begin(), stack_.end(), &def) != stack_.end()) {
      std::string path;
      for (const auto* d : stack_) path += d->name + " -> ";
      error(c.where, "assemblage '" + def.name + "' uses itself: " + path + def.name);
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
    out = expression(def.body, scope, gain, false);
    stack_.pop_back();
    return out;
  }

  Compiled call(const Call& c, const Scope& scope, const Src& gain) {
    // After a cycle, assemblages nested too deep or too many nodes, the binding is
    // abandoned: what follows would only repeat the error (or follow from it).
    // Assemblages called many times over multiply: 2 calls a level, 30 levels, 2^30 nodes.
    if (!abandoned_ && nodes_.size() > kMaxNodes) {
      error(binding_->where, "agent '" + binding_->agent + "' makes more than " + std::to_string(kMaxNodes) +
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
    error(c.where, "unknown behavior '" + c.name + "': architecture '" + arch_->name +
                       "' has no behavior of that name, and no assemblage is called so");
    Compiled out;
    out.ok = false;
    return out;
  }

  // Expressions ------------------------------------------------------------------------
  Compiled expression(const Expression& e, const Scope& scope, const Src& gain, bool whole_robot) {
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
            error(m.where, "'" + m.call.name + "' is an fsa: it sequences whole behaviors and cannot be a member of coop");
            out.ok = false;
          }
          out.ok = out.ok && part.ok;
          for (auto& c : part.parts) out.parts.push_back(std::move(c));
        }
        return out;
      }
      case Expression::Kind::compete: return compete(e, scope, gain);
      case Expression::Kind::fsa: {
        (void)whole_robot;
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
  Compiled compete(const Expression& e, const Scope& scope, const Src& gain) {
    Compiled out;
    if (arch_->name != "aura") {
      error(e.where, "compete selects one vector and is AuRA's; under " + arch_->name +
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

  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
    return out;
  }

  // The behaviors of `parts` and their gains, for the command to report (a UGV
  // behavior's steer and speed votes are one behavior); "" when there is none.
  std::string behaviors_node(const std::vector<Contribution>& parts) {
    std::vector<std::string> names, gains;
    const Contribution* previous = nullptr;
    for (const auto& c : parts) {
      if (c.channel == "action" || c.behavior.empty()) continue;
      const bool same = previous != nullptr && previous->behavior == c.behavior && previous->gain.cnl == c.gain.cnl &&
                        previous->channel != c.channel;
      previous = &c;
      if (same) continue;
      names.push_back("{\"" + c.behavior + "\"}");
      gains.push_back(c.gain.cnl);
    }
    if (names.empty()) return "";
    const std::string node = fresh("behaviors");
    nodes_.push_back({node, "active_behaviors", {{"names", join(names)}, {"gains", join(gains)}}, false});
    return node;
  }

  // Contributions into one Command node: the architecture's coordination.
  std::string finish(const std::vector<Contribution>& parts) {
    std::vector<std::string> vectors, gains, steer, speed, actions;
    for (const auto& c : parts) {
      if (c.channel == "vector") {
        vectors.push_back(c.node);
        gains.push_back(c.gain.cnl);
      } else if (c.channel == "steer") {
        steer.push_back(c.node);
      } else if (c.channel == "speed") {
        speed.push_back(c.node);
      } else if (c.channel == "action") {
        actions.push_back(c.node);
      }
    }
    const Where where = binding_->where;
    std::string command;
    if (arch_->name == "ugv") {
      const std::string turn = fresh("turn");
      std::vector<std::pair<std::string, std::string>> turn_inputs{{"arcs", shared("steering_arcs", where)}};
      if (!steer.empty()) turn_inputs.emplace_back("votes", join(steer));
      nodes_.push_back({turn, steer.empty() ? "no_turn" : "turn_arbiter", std::move(turn_inputs), false});
      std::vector<std::string*> reading_turn;
      for (const auto& c : parts)
        for (auto& n : nodes_)
          if (n.name == c.node)
            for (auto& input : n.inputs)
              if (input.second == kTurnSteerPending) reading_turn.push_back(&input.second);
      if (!reading_turn.empty()) {
        const std::string turn_steer = fresh("steer");
        for (auto* source : reading_turn) *source = turn_steer;
        nodes_.push_back({turn_steer, "turn_steer", {{"turn", turn}}, false});
      }
      const std::string pace = fresh("speed");
      if (speed.empty()) nodes_.push_back({pace, "no_speed", {}, false});
      else nodes_.push_back({pace, "speed_arbiter", {{"votes", join(speed)}}, false});
      command = fresh("command");
      std::vector<std::pair<std::string, std::string>> inputs{{"turn", turn}, {"speed", pace}};
      if (const std::string behaviors = behaviors_node(parts); !behaviors.empty()) inputs.emplace_back("behaviors", behaviors);
      nodes_.push_back({command, "steer_speed_command", std::move(inputs), false});
    } else {
      std::string velocity = "{0, 0}";
      if (!vectors.empty()) {
        velocity = fresh("sum");
        nodes_.push_back({velocity, "cooperative_sum",
                          {{"vectors", join(vectors)},
                           {"gains", join(gains)},
                           {"base_speed_mps", speed_node(where)},
                           {"max_speed_mps", arch_key("max_velocity", where)}},
                          false});
      }
      command = fresh("command");
      std::vector<std::pair<std::string, std::string>> inputs{{"velocity", velocity}};
      if (const std::string behaviors = behaviors_node(parts); !behaviors.empty()) inputs.emplace_back("behaviors", behaviors);
      nodes_.push_back({command, "velocity_command", std::move(inputs), false});
    }
    if (!actions.empty()) {
      const std::string action = fresh("action");
      nodes_.push_back({action, "first_action", {{"actions", join(actions)}}, false});
      const std::string with = fresh("command");
      nodes_.push_back({with, "with_action", {{"command", command}, {"action", action}}, false});
      command = with;
    }
    return command;
  }

  // Conditions -----------------------------------------------------------------------
  // A condition as the fsa's triggers: `or` gives one transition per operand; a
  // trigger the fsa evaluates itself (a timeout, a mission step, at goal) is used
  // as it is, and `not` of it negates it; `and` combines triggers that are bools of
  // this cycle (when_trigger).
  std::vector<std::string> triggers(const Condition& c, const Scope& scope) {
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
          error(c.where, "'not' of an 'or' of triggers: write it as separate conditions");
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
  std::string boolean(const Condition& c, const Scope& scope) {
    switch (c.kind) {
      case Condition::Kind::call: {
        const Primitive* prim = trigger_primitive(c.call);
        if (prim == nullptr) return {};
        const auto parts = trigger_parts(c.call, *prim, scope);
        if (parts.boolean.empty()) {
          error(c.call.where, "'" + c.call.name + "' is evaluated by the fsa itself (it knows when the state began) and " +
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

  const Primitive* trigger_primitive(const Call& c) {
    const Primitive* prim = primitive(c.name);
    if (prim != nullptr && prim->is_trigger) return prim;
    if (prim != nullptr || definition(c.name) != nullptr)
      error(c.where, "'" + c.name + "' is a behavior, not a trigger");
    else
      error(c.where, "unknown trigger '" + c.name + "' (architecture '" + arch_->name + "')");
    return nullptr;
  }

  struct TriggerParts {
    std::string trigger;  // a node of type Trigger, evaluated by the fsa
    std::string boolean;  // a node of type bool
  };

  TriggerParts trigger_parts(const Call& c, const Primitive& prim, const Scope& scope) {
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

  // FSAs -----------------------------------------------------------------------------
  std::string fsa(const Expression& e, const Scope& scope) {
    const std::size_t errors_before = d_.error_count();
    const bool outermost = !fsa_claimed_;
    fsa_claimed_ = true;
    std::map<std::string, std::size_t> index;
    const StateDecl* start = nullptr;
    for (std::size_t i = 0; i < e.states.size(); ++i) {
      const auto& s = e.states[i];
      const auto [it, fresh_state] = index.emplace(s.name, i);
      if (!fresh_state) {
        error(s.where, "state '" + s.name + "' is defined twice in this fsa");
        note(e.states[it->second].where, "first defined here");
      }
      if (s.name == "any") error(s.where, "'any' names every state in a transition; call the state something else");
      if (s.is_start) {
        if (start != nullptr) {
          error(s.where, "a second start state ('" + s.name + "'); the fsa starts in '" + start->name + "'");
          note(start->where, "the start state");
        }
        start = &s;
      }
    }
    if (e.states.empty()) {
      error(e.where, "this fsa has no states");
      return {};
    }
    if (start == nullptr) error(e.where, "this fsa has no start state (start state NAME = ...;)");
    std::vector<bool> reached(e.states.size(), false);
    if (start != nullptr) reached[index[start->name]] = true;
    for (const auto& t : e.transitions) {
      if (t.from != "any" && index.count(t.from) == 0) error(t.from_where, "unknown state '" + t.from + "'");
      if (index.count(t.to) == 0) error(t.to_where, "unknown state '" + t.to + "'");
      else reached[index[t.to]] = true;
    }
    for (std::size_t i = 0; i < e.states.size(); ++i)
      if (!reached[i]) d_.warning(at(e.states[i].where), "state '" + e.states[i].name + "' is never entered: no transition goes to it");
    if (d_.error_count() > errors_before) return {};

    uses_fsa_ = true;
    std::vector<std::string> commands;
    for (const auto& s : e.states) {
      Compiled c = expression(*s.behavior, scope, Src{"1", Type::number}, false);
      if (abandoned_) return {};
      // A failed state was reported; the others and the transitions are still
      // checked, so one run reports them all.
      commands.push_back(!c.ok ? std::string("{}") : c.command.empty() ? finish(c.parts) : c.command);
    }
    // Transitions in the order written, then each `any` for every other state.
    std::vector<std::string> from, to, transitions;
    auto add = [&](const std::string& f, const TransitionDecl& t, const std::string& trigger) {
      from.push_back("{" + cpp_string(f) + "}");
      to.push_back("{" + cpp_string(t.to) + "}");
      transitions.push_back(trigger);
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
    if (d_.error_count() > errors_before) return {};
    std::vector<std::string> names;
    for (const auto& s : e.states) names.push_back("{" + cpp_string(s.name) + "}");
    // The agent's own fsa is the robot's public state; nested ones are numbered.
    const std::string machine = outermost ? std::string("state") : fresh("fsa");
    if (transitions.empty()) {
      nodes_.push_back({machine, "fixed_state", {{"index", std::to_string(index[start->name])}, {"name", "{" + cpp_string(start->name) + "}"}}, false});
    } else {
      nodes_.push_back({machine, "fsa",
                        {{"states", join(names)}, {"from", join(from)}, {"to", join(to)}, {"triggers", join(transitions)},
                         {"start", "{" + cpp_string(start->name) + "}"}},
                        false});
    }
    if (outermost) state_node_ = machine;
    const std::string select = fresh("select");
    nodes_.push_back({select, "select_command", {{"state", machine}, {"commands", join(commands)}}, false});
    return select;
  }

  // Output -----------------------------------------------------------------------------
  std::string render(const CompiledRobot& r) const {
    std::string out = "-- Agent " + r.agent + " on robot " + r.robot + " under " + r.architecture + ": generated from " +
                      p_.files[static_cast<std::size_t>(p_.main_file)] + " by cdlc " + kVersion +
                      ". Do not edit: edit the .cdl file.\n";
    for (const auto& f : arch_->cnl_files) out += "use \"" + f + "\";\n";
    out += "\nnetwork " + r.network + ";\n\n";
    for (const auto& [key, k] : keys_) out += "param number " + key + " = " + number_text(k.value) + ";\n";
    for (const auto& [alias, a] : aliases_) out += "param number " + alias + " = " + a.key + ";\n";
    out += "\n";
    for (const auto& n : nodes_) {
      out += std::string(n.is_public ? "public " : "") + "node " + n.name + " is " + n.procedure;
      if (n.inputs.empty()) {
        out += ";\n";
        continue;
      }
      out += " with\n";
      for (const auto& [input, source] : n.inputs) out += "  " + input + " = " + source + ";\n";
      out += "nend\n";
    }
    return out;
  }

  const Program& p_;
  runtime::Diagnostics& d_;
  std::map<std::string, const Architecture*> architectures_;
  std::map<std::string, const RobotType*> robots_;
  std::map<std::string, const Definition*> definitions_;
  std::set<std::string> used_;

  const Architecture* arch_ = nullptr;
  const RobotType* robot_ = nullptr;
  const Binding* binding_ = nullptr;
  std::vector<NodeText> nodes_;
  std::map<std::string, std::string> shared_;
  std::map<std::string, Key> keys_;
  std::map<std::string, Alias> aliases_;
  std::map<const Definition*, std::map<std::string, OpenParam>> open_memo_;
  std::vector<const Definition*> open_stack_;
  std::vector<const Definition*> stack_;
  std::vector<std::string> sensor_stack_;
  std::string state_node_;
  bool uses_fsa_ = false;
  bool fsa_claimed_ = false;
  int counter_ = 0;
  std::set<std::string> missing_keys_;
  bool abandoned_ = false;  ///< the binding met an error after which cdlc stops elaborating it
  static constexpr std::size_t kMaxAssemblageDepth = 256;
  static constexpr std::size_t kMaxNodes = 20000;  // one robot's controller; the formation robot has 34
};

}  // namespace

bool elaborate(const Program& program, const std::string& robot_override, std::vector<CompiledRobot>& robots,
               runtime::Diagnostics& diagnostics) {
  Elaborator e(program, diagnostics);
  return e.run(robot_override, robots);
}

}  // namespace cohort::cdl
