#pragma once
/// The Formation Expert's advice as `mlab advise` prints it: text for a reader, or JSON
/// for a program (docs/advise.md shows both).

#include "cohort/mlab/advise/advice.hpp"

#include <string>
#include <vector>

namespace cohort::mlab::advise {

/// Per leg: its facts, then each field's advice with the rule that gave it, where the
/// rule stands and its `because`, or "no rule: as the mission has it".
std::string format_advice(const Plan& plan, const RuleBase& rules, const std::vector<LegAdvice>& advice);

/// The same as one JSON object: {"mission", "rules", "legs": [{"step", "unit",
/// "command", "point", "facts": {...}, "advice": {"formation": {"value", "rule",
/// "line", "because"}, ...}}]}; a field no rule gives is null. Numbers in metres and
/// degrees, unrounded.
std::string format_advice_json(const Plan& plan, const RuleBase& rules, const std::vector<LegAdvice>& advice);

/// The CMDL spelling of a formation (Column, Line-Left, No-Formation).
std::string cmdl_formation_name(runtime::FormationShape shape);

/// A reference as the rule language writes it (unit-center, leader, neighbor).
std::string rule_reference_name(runtime::FormationReference reference);

}  // namespace cohort::mlab::advise
