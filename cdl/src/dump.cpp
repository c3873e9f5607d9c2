#include "cohort/cdl/compiler.hpp"

#include "source_text.hpp"

#include <string>

namespace cohort::cdl {
namespace {

std::string at(const Program& p, const Where& w) {
  return p.files[static_cast<std::size_t>(w.file)] + ":" + std::to_string(w.line) + ":" + std::to_string(w.column);
}

void expression(const Program& p, const Expression& e, const std::string& indent, std::string& out) {
  switch (e.kind) {
    case Expression::Kind::call: out += indent + at(p, e.where) + " " + call_text(e.call) + "\n"; return;
    case Expression::Kind::coop:
    case Expression::Kind::compete:
      out += indent + at(p, e.where) + (e.kind == Expression::Kind::coop ? " coop\n" : " compete\n");
      for (const auto& m : e.members)
        out += indent + "  " + at(p, m.where) + " " + call_text(m.call) + (m.has_gain ? " gain " + value_text(m.gain) : "") + "\n";
      return;
    case Expression::Kind::fsa:
      out += indent + at(p, e.where) + " fsa\n";
      for (const auto& s : e.states) {
        out += indent + "  " + at(p, s.where) + (s.is_start ? " start state " : " state ") + s.name + "\n";
        if (s.behavior) expression(p, *s.behavior, indent + "    ", out);
      }
      for (const auto& t : e.transitions)
        out += indent + "  " + at(p, t.where) + " " + t.from + " -> " + t.to + " when " + condition_text(t.condition) + "\n";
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
      out += (k > 0 ? ", " : "") + q.name + ": " + q.type_name + (q.has_default ? " = " + value_text(q.default_value) : "");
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
