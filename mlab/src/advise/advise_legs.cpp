#include "cohort/mlab/advise/advice.hpp"

#include "cohort/mlab/advise/diagnostic_kinds.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/format_number.hpp"

#include <cmath>

namespace cohort::mlab::advise {
namespace {

// The recommendation of `field` in `rule`, or null.
const Recommendation* recommends(const Rule& rule, Field field) {
  for (const auto& r : rule.recommendations)
    if (r.field == field) return &r;
  return nullptr;
}

}  // namespace

std::string describe_leg(const Plan& plan, const Leg& leg) {
  const auto& step = plan.steps[leg.step];
  const auto& cmd = step.commands[leg.command];
  return "step " + step.label + " (" + plan.units[leg.unit].name + " " + std::string(runtime::to_string(cmd.command)) +
         " " + cmd.point + ")";
}

bool advise_legs(const Plan& plan, const RuleBase& rules, const std::vector<Leg>& legs, std::vector<LegAdvice>* out,
                 support::Diagnostics& diags) {
  out->clear();
  bool ok = true;
  for (const Leg& leg : legs) {
    LegAdvice advice;
    advice.leg = leg;
    double keys[6];
    leg.facts.key_values(keys);
    auto bad = [&](const Rule& rule, const Recommendation& r, double value, const std::string& why) {
      diags.report(kinds::bad_value, {rules.file, r.line, r.column},
                   "rule '" + rule.name + "' gives " + std::string(to_string(r.field)) + " = " +
                       support::rounded_number(value) + " on " + describe_leg(plan, leg) + ": " + why);
      ok = false;
    };
    for (std::size_t k = 0; k < rules.rules.size(); ++k) {
      const Rule& rule = rules.rules[k];
      bool holds = false;
      bool evaluated = false;
      for (int f = 0; f < kFieldCount; ++f) {
        FieldAdvice& field = advice.fields[f];
        if (field.given()) continue;
        const Recommendation* r = recommends(rule, static_cast<Field>(f));
        if (r == nullptr) continue;
        if (!evaluated) {
          holds = rule.when < 0 || evaluate(rules, rule.when, keys, leg.facts.architecture) != 0.0;
          evaluated = true;
        }
        if (!holds) break;
        field.rule = static_cast<int>(k);
        field.shape = r->shape;
        field.reference = r->reference;
        if (r->value < 0) continue;
        field.value = evaluate(rules, r->value, keys, leg.facts.architecture);
        if (!std::isfinite(field.value)) bad(rule, *r, field.value, "not a finite number");
        else if (r->field == Field::spacing_m && !(field.value > 0.0)) bad(rule, *r, field.value, "must be above 0");
        else if (r->field == Field::dead_zone_m && field.value < 0.0) bad(rule, *r, field.value, "must be 0 or more");
      }
    }
    // The zones together: the controlled zone reaches beyond the dead zone.
    const FieldAdvice& dead = advice[Field::dead_zone_m];
    const FieldAdvice& controlled = advice[Field::controlled_zone_m];
    const double dead_m = dead.given() ? dead.value : leg.facts.dead_zone_m;
    const double controlled_m = controlled.given() ? controlled.value : leg.facts.controlled_zone_m;
    if ((dead.given() || controlled.given()) && std::isfinite(dead_m) && std::isfinite(controlled_m) &&
        !(controlled_m > dead_m)) {
      const FieldAdvice& blame = controlled.given() ? controlled : dead;
      const Rule& rule = rules.rules[static_cast<std::size_t>(blame.rule)];
      const Field field = controlled.given() ? Field::controlled_zone_m : Field::dead_zone_m;
      bad(rule, *recommends(rule, field), blame.value,
          controlled.given() ? "the controlled zone must reach beyond the dead zone (" + support::rounded_number(dead_m) + " m)"
                             : "the dead zone must lie inside the controlled zone (" + support::rounded_number(controlled_m) + " m)");
    }
    out->push_back(std::move(advice));
  }
  return ok;
}

}  // namespace cohort::mlab::advise
