#pragma once
// CDL written back as text, for --dump-ast and --dot: a value, a call with its
// arguments, a condition (nested and/or in parentheses).

#include "cohort/cdl/ast.hpp"

#include <string>

namespace cohort::cdl {

std::string value_text(const Value& v);
std::string call_text(const Call& c);
std::string condition_text(const Condition& c);

}  // namespace cohort::cdl
