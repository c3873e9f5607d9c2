#include "source_text.hpp"

#include "cohort/support/format_number.hpp"

namespace cohort::cdl {

std::string value_text(const Value& v) {
  switch (v.kind) {
    case Value::Kind::number: return support::rounded_number(v.number);
    case Value::Kind::boolean: return v.number != 0 ? "true" : "false";
    case Value::Kind::label: return "\"" + v.text + "\"";
    case Value::Kind::point: return "(" + support::rounded_number(v.number) + ", " + support::rounded_number(v.y) + ")";
    case Value::Kind::word: return v.text;
    case Value::Kind::push_up: return "^" + v.text + (v.push_default ? " = " + value_text(*v.push_default) : "");
    case Value::Kind::mission: return "mission." + v.text;
  }
  return "?";
}

std::string call_text(const Call& c) {
  std::string out = c.name + "(";
  for (std::size_t k = 0; k < c.arguments.size(); ++k) {
    if (k > 0) out += ", ";
    if (!c.arguments[k].name.empty()) out += c.arguments[k].name + ": ";
    out += value_text(c.arguments[k].value);
  }
  return out + ")";
}

std::string condition_text(const Condition& c) {
  switch (c.kind) {
    case Condition::Kind::call: return call_text(c.call);
    case Condition::Kind::negation: return "not " + condition_text(c.operands[0]);
    case Condition::Kind::conjunction:
    case Condition::Kind::disjunction: {
      std::string out;
      for (std::size_t k = 0; k < c.operands.size(); ++k) {
        if (k > 0) out += c.kind == Condition::Kind::conjunction ? " and " : " or ";
        const auto inner = c.operands[k].kind;
        const bool group = inner == Condition::Kind::conjunction || inner == Condition::Kind::disjunction;
        out += group ? "(" + condition_text(c.operands[k]) + ")" : condition_text(c.operands[k]);
      }
      return out;
    }
  }
  return "?";
}

}  // namespace cohort::cdl
