#include "cohort/cdl/compiler.hpp"

#include <cstdio>
#include <string>

namespace cohort::cdl {
namespace {

std::string at(const Program& p, const Where& w) {
  return p.files[static_cast<std::size_t>(w.file)] + ":" + std::to_string(w.line) + ":" + std::to_string(w.column);
}

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

std::string value(const Value& v) {
  switch (v.kind) {
    case Value::Kind::number: return number(v.number);
    case Value::Kind::boolean: return v.number != 0 ? "true" : "false";
    case Value::Kind::label: return "\"" + v.text + "\"";
    case Value::Kind::point: return "(" + number(v.number) + ", " + number(v.y) + ")";
    case Value::Kind::word: return v.text;
    case Value::Kind::push_up: return "^" + v.text + (v.push_default ? " = " + value(*v.push_default) : "");
    case Value::Kind::mission: return "mission." + v.text;
  }
  return "?";
}

std::string call(const Call& c) {
  std::string out = c.name + "(";
  for (std::size_t k = 0; k < c.arguments.size(); ++k) {
    if (k > 0) out += ", ";
    if (!c.arguments[k].name.empty()) out += c.arguments[k].name + ": ";
    out += value(c.arguments[k].value);
  }
  return out + ")";
}

std::string condition(const Condition& c) {
  switch (c.kind) {
    case Condition::Kind::call: return call(c.call);
    case Condition::Kind::negation: return "not " + condition(c.operands[0]);
    case Condition::Kind::conjunction:
    case Condition::Kind::disjunction: {
      std::string out = "(";
      for (std::size_t k = 0; k < c.operands.size(); ++k) {
        if (k > 0) out += c.kind == Condition::Kind::conjunction ? " and " : " or ";
        out += condition(c.operands[k]);
      }
      return out + ")";
    }
  }
  return "?";
}

void expression(const Program& p, const Expression& e, const std::string& indent, std::string& out) {
  switch (e.kind) {
    case Expression::Kind::call: out += indent + at(p, e.where) + " " + call(e.call) + "\n"; return;
    case Expression::Kind::coop:
    case Expression::Kind::compete:
      out += indent + at(p, e.where) + (e.kind == Expression::Kind::coop ? " coop\n" : " compete\n");
      for (const auto& m : e.members)
        out += indent + "  " + at(p, m.where) + " " + call(m.call) + (m.has_gain ? " gain " + value(m.gain) : "") + "\n";
      return;
    case Expression::Kind::fsa:
      out += indent + at(p, e.where) + " fsa\n";
      for (const auto& s : e.states) {
        out += indent + "  " + at(p, s.where) + (s.is_start ? " start state " : " state ") + s.name + "\n";
        if (s.behavior) expression(p, *s.behavior, indent + "    ", out);
      }
      for (const auto& t : e.transitions)
        out += indent + "  " + at(p, t.where) + " " + t.from + " -> " + t.to + " when " + condition(t.condition) + "\n";
      return;
  }
}

}  // namespace

std::string dump_ast(const Program& p) {
  std::string out;
  for (std::size_t i = 0; i < p.files.size(); ++i) out += "file " + std::to_string(i) + " " + p.files[i] + "\n";
  for (const auto& a : p.architectures) {
    out += at(p, a.where) + " architecture " + a.name + ": " + std::to_string(a.primitives.size()) + " behaviors and triggers, " +
           std::to_string(a.sensors.size()) + " sensors\n";
  }
  for (const auto& r : p.robots) out += at(p, r.where) + " robot " + r.name + " (" + r.drive + ")\n";
  for (const auto& d : p.definitions) {
    out += at(p, d.where) + (d.is_agent ? " agent " : " assemblage ") + d.name + "(";
    for (std::size_t k = 0; k < d.params.size(); ++k) {
      const auto& q = d.params[k];
      out += (k > 0 ? ", " : "") + q.name + ": " + q.type_name + (q.has_default ? " = " + value(q.default_value) : "");
    }
    out += ")\n";
    expression(p, d.body, "  ", out);
  }
  for (const auto& s : p.societies) {
    out += at(p, s.where) + " society " + s.name + " =";
    for (const auto& part : s.parts) out += " " + std::to_string(part.count) + " * " + part.agent;
    out += "\n";
  }
  for (const auto& b : p.bindings) out += at(p, b.where) + " bind " + b.agent + " to " + b.architecture + " on " + b.robot + "\n";
  return out;
}

}  // namespace cohort::cdl
