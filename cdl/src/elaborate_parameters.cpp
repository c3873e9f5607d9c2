// Values and parameters: what a written value becomes in CNL, the arguments of a call
// against its parameters, the agent's parameters as the robot's keys, and the
// parameters that bubble up from inner components (pushed with ^).

#include "elaborator.hpp"

#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/mission/mission_command.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/quote.hpp"

#include <algorithm>

namespace cohort::cdl::elaboration {
namespace {

const char* article(Type t) {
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

}  // namespace

// A number at the agent level becomes a key; a robot setting overrides its default.
Src Elaborator::agent_value(const std::string& name, Type type, const Value& v, const Where& where) {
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
void Elaborator::agent_aliases(const Definition& agent, const std::vector<const ParamDecl*>& aliases, Scope& scope) {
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
        report(kinds::alias_never_reaches_value, param->default_value.where,
               "parameter '" + param->name + "' of agent '" + agent.name + "' aliases '" + param->default_value.text +
                   "' in a chain of aliases that never reaches a value: give one of them a number");
      return;
    }
    pending = std::move(waiting);
  }
}

// Parameters that bubble up --------------------------------------------------------
// The open parameters of `d`: pushed up with ^ by its calls, or open in an
// assemblage it calls without setting them, and not declared by `d` itself.
const OpenParams& Elaborator::open_params(const Definition& d) {
  const auto memo = open_memo_.find(&d);
  if (memo != open_memo_.end()) return memo->second;
  auto& open = open_memo_[&d];
  if (std::find(open_stack_.begin(), open_stack_.end(), &d) != open_stack_.end()) return open;  // reported by expression()
  // The agent and kMaxAssemblageDepth assemblages: deeper is reported by assemblage_call(),
  // which abandons the binding before any call could see the open parameters cut off here.
  if (open_stack_.size() > kMaxAssemblageDepth) return open;
  open_stack_.push_back(&d);
  open_in_expression(d, open, d.body);
  open_stack_.pop_back();
  return open;
}

// `name` open in `d`, unless `d` declares it; a second push of another type is an error.
void Elaborator::add_open(const Definition& d, OpenParams& open, const std::string& name, const OpenParam& param) {
  for (const auto& declared : d.params)
    if (declared.name == name) return;
  const auto [it, fresh] = open.emplace(name, param);
  if (!fresh && it->second.type != param.type && param.type != Type::unknown) {
    report(kinds::push_up_type_conflict, param.where,
           "parameter '" + name + "' is pushed up as " + std::string(to_string(param.type)) + " here but as " +
               to_string(it->second.type) + " elsewhere");
    report(kinds::pushed_up_here_first, it->second.where, "pushed up here first");
  }
}

// What a call in `d` leaves open: its arguments pushed up, and the open parameters of
// the assemblage it calls that it does not set.
void Elaborator::open_in_call(const Definition& d, OpenParams& open, const Call& c) {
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
    add_open(d, open, a.value.text.empty() ? pname : a.value.text, op);
  }
  if (inner != nullptr && !inner->is_agent) {
    for (const auto& [name, op] : open_params(*inner))
      if (set_here.count(name) == 0) add_open(d, open, name, op);
  }
}

void Elaborator::open_in_condition(const Definition& d, OpenParams& open, const Condition& c) {
  if (c.kind == Condition::Kind::call) open_in_call(d, open, c.call);
  for (const auto& o : c.operands) open_in_condition(d, open, o);
}

void Elaborator::open_in_expression(const Definition& d, OpenParams& open, const Expression& e) {
  if (e.kind == Expression::Kind::call) open_in_call(d, open, e.call);
  for (const auto& m : e.members) {
    open_in_call(d, open, m.call);
    if (m.has_gain && m.gain.kind == Value::Kind::push_up && !m.gain.text.empty()) {
      OpenParam op;
      op.type = Type::number;
      op.has_default = true;
      op.default_value.kind = Value::Kind::number;
      op.default_value.number = 1.0;
      if (m.gain.push_default) op.default_value = *m.gain.push_default;
      op.where = m.gain.where;
      add_open(d, open, m.gain.text, op);
    }
  }
  for (const auto& s : e.states)
    if (s.behavior) open_in_expression(d, open, *s.behavior);
  for (const auto& t : e.transitions) open_in_condition(d, open, t.condition);
}

// Values -----------------------------------------------------------------------------
// A written value for a parameter of type `type` (named `param`, whose declared
// default is `param_default`, for the mission's fields), in `scope`.
Src Elaborator::literal(const Value& v, Type type, const Scope& scope, const std::string& param,
                        const Value* param_default) {
  auto mismatch = [&](const char* what) {
    report(kinds::value_type_mismatch, v.where,
           "'" + param + "' takes " + std::string(article(type)) + " but this is " + what);
    return Src{"{}", Type::unknown};
  };
  switch (v.kind) {
    case Value::Kind::number:
      if (type != Type::number) return mismatch("a number");
      return {support::exact_number(v.number), Type::number};
    case Value::Kind::boolean:
      if (type != Type::boolean) return mismatch("true or false");
      return {v.number != 0 ? "{true}" : "{false}", Type::boolean};
    case Value::Kind::label:
      if (type != Type::label) return mismatch("a label");
      return {"{" + support::double_quoted(v.text) + "}", Type::label};
    case Value::Kind::point:
      if (type != Type::point) return mismatch("a point");
      return {"{" + support::exact_number(v.number) + ", " + support::exact_number(v.y) + "}", Type::point};
    case Value::Kind::word: {
      const auto it = scope.params.find(v.text);
      if (it != scope.params.end()) {
        if (it->second.type != type && it->second.type != Type::unknown) {
          report(kinds::parameter_type_mismatch, v.where,
                 "'" + param + "' takes " + std::string(article(type)) + " but '" + v.text + "' is " +
                     article(it->second.type));
        }
        return it->second;
      }
      if (type == Type::command) {
        if (const auto command = mission::command_by_name(v.text))
          return {"{cohort::runtime::MissionCommand::" + std::string(mission::semantics(*command).name) + "}",
                  Type::command};
        report(kinds::unknown_mission_command, v.where,
               "unknown mission command '" + v.text + "' (" + mission::name_list() + ")");
        return {"{}", Type::unknown};
      }
      report(kinds::unknown_name, v.where,
             "unknown name '" + v.text + "': not a parameter of " +
                 (scope.definition ? "'" + scope.definition->name + "'" : std::string("this definition")));
      return {"{}", Type::unknown};
    }
    case Value::Kind::push_up: {
      const std::string name = v.text.empty() ? param : v.text;
      const auto it = scope.params.find(name);
      if (it == scope.params.end()) {
        report(kinds::push_up_nowhere, v.where,
               "'^" + name + "' has nowhere to go: no enclosing definition takes '" + name + "'");
        return {"{}", Type::unknown};
      }
      return it->second;
    }
    case Value::Kind::mission:
      return mission(v, type, param, param_default);
  }
  return {"{}", Type::unknown};
}

Src Elaborator::mission(const Value& v, Type type, const std::string& param, const Value* param_default) {
  const std::string step = shared("mission", v.where);
  if (v.text == "goal") {
    if (type != Type::point)
      report(kinds::mission_goal_type, v.where,
             "'" + param + "' takes " + std::string(article(type)) + " but mission.goal is a point");
    // Without a goal the goal is where the robot is, so moving to it is standing still.
    return {shared_node("mission_goal", "mission_goal", {{"step", step}, {"otherwise_m", shared("own_position", v.where)}}),
            Type::point};
  }
  if (v.text == "success_radius") {
    if (type != Type::number)
      report(kinds::mission_radius_type, v.where,
             "'" + param + "' takes " + std::string(article(type)) + " but mission.success_radius is a number");
    const std::string fallback = param_default != nullptr && param_default->kind == Value::Kind::number
                                     ? support::exact_number(param_default->number)
                                     : "0";
    return {shared_node("mission_radius_" + std::to_string(shared_.size()), "mission_success_radius",
                        {{"step", step}, {"default_m", fallback}}),
            Type::number};
  }
  if (v.text == "speed") {
    if (type != Type::number)
      report(kinds::mission_speed_type, v.where,
             "'" + param + "' takes " + std::string(article(type)) + " but mission.speed is a number");
    return {speed_node(v.where), Type::number};
  }
  report(kinds::unknown_mission_field, v.where,
         "unknown field 'mission." + v.text + "' (goal, success_radius or speed)");
  return {"{}", Type::unknown};
}

// Arguments --------------------------------------------------------------------------
// The arguments of `c` against `params`, evaluated in `scope`; missing ones take
// their defaults. Reports unknown, repeated and missing arguments.
std::map<std::string, Src> Elaborator::arguments(const Call& c, const std::vector<ParamDecl>& params,
                                                 const Scope& scope, const std::string& what) {
  std::map<std::string, Src> values;
  std::set<std::string> given;
  for (std::size_t k = 0; k < c.arguments.size(); ++k) {
    const Argument& a = c.arguments[k];
    const ParamDecl* target = nullptr;
    if (a.name.empty()) {
      if (k < params.size()) target = &params[k];
      else {
        report(kinds::too_many_arguments, a.where,
               what + " '" + c.name + "' takes " + std::to_string(params.size()) + " argument" +
                   (params.size() == 1 ? "" : "s") + "; this is argument " + std::to_string(k + 1));
        continue;
      }
    } else {
      for (const auto& q : params)
        if (q.name == a.name) target = &q;
      if (target == nullptr) {
        std::string list;
        for (const auto& q : params) list += (list.empty() ? "" : ", ") + q.name;
        report(list.empty() ? kinds::unknown_argument_none : kinds::unknown_argument, a.where,
               what + " '" + c.name + "' has no parameter '" + a.name + "'" +
                   (list.empty() ? " (it takes none)" : "; its parameters are " + list));
        continue;
      }
    }
    if (!given.insert(target->name).second) {
      report(kinds::argument_given_twice, a.where,
             "parameter '" + target->name + "' of '" + c.name + "' is given twice");
      continue;
    }
    Value v = a.value;
    if (v.kind == Value::Kind::push_up && v.text.empty()) v.text = target->name;
    values[target->name] =
        literal(v, target->type, scope, target->name, target->has_default ? &target->default_value : nullptr);
  }
  for (const auto& q : params) {
    if (given.count(q.name) != 0) continue;
    if (!q.has_default) {
      report(kinds::missing_argument, c.where,
             what + " '" + c.name + "' needs parameter '" + q.name + "' (" + to_string(q.type) + ")");
      values[q.name] = Src{"{}", Type::unknown};  // reported: no second error where it is used
      continue;
    }
    Scope none;
    values[q.name] = literal(q.default_value, q.type, none, q.name, &q.default_value);
  }
  return values;
}

}  // namespace cohort::cdl::elaboration
