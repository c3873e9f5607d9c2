#pragma once
/// The Formation Expert's advice: a rule base (rule_base.hpp) applied to a mission's
/// legs (leg.hpp). For each leg and each field (formation, reference, spacing_m,
/// dead_zone_m, controlled_zone_m) the rules are tried in file order, and the field
/// comes from the first rule whose condition holds and that recommends it; a field no
/// such rule gives is left as the mission has it.

#include "cohort/mlab/advise/leg.hpp"
#include "cohort/mlab/advise/rule_base.hpp"

#include <string>
#include <vector>

namespace cohort::support {
class Diagnostics;
}

namespace cohort::mlab::advise {

/// One field's advice on a leg.
struct FieldAdvice {
  int rule = -1;  ///< Index into RuleBase::rules; -1: no rule gives the field.
  runtime::FormationShape shape = runtime::FormationShape::none;                     ///< Field::formation.
  runtime::FormationReference reference = runtime::FormationReference::unit_center;  ///< Field::reference.
  double value = 0.0;  ///< The numeric fields.
  /// A rule gives the field.
  bool given() const { return rule >= 0; }
};

/// Every field's advice on one leg.
struct LegAdvice {
  Leg leg;
  FieldAdvice fields[kFieldCount];  ///< By Field.
  /// The advice on field `f`.
  const FieldAdvice& operator[](Field f) const { return fields[static_cast<int>(f)]; }
};

/// The advice on every leg, in order. A value out of its range (a spacing not above 0,
/// a dead zone below 0, a controlled zone not beyond the dead zone, anything not
/// finite) is a bad_value error at the rule's recommendation, naming the step; false
/// then. `*out` holds every leg's advice either way.
bool advise_legs(const Plan& plan, const RuleBase& rules, const std::vector<Leg>& legs, std::vector<LegAdvice>* out,
                 support::Diagnostics& diags);

/// "step 2 (scouts MOVETO PP-Saddle)": how messages and the report name a leg.
std::string describe_leg(const Plan& plan, const Leg& leg);

}  // namespace cohort::mlab::advise
