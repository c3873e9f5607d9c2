#include "cohort/mlab/operator/check_operator.hpp"

#include "cohort/mlab/operator/diagnostic_kinds.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/text.hpp"

#include <algorithm>

namespace cohort::mlab {

std::optional<OperatorMismatch> check_operator_action(const OperatorAction& a, const OperatorContext& c) {
  const Plan& plan = *c.plan;
  switch (a.verb) {
    case OperatorVerb::joystick:
    case OperatorVerb::joystick_off:
      // The unit's name is the last word.
      if (!a.unit.empty() && !plan.find_unit(a.unit)) {
        std::string units;
        for (const auto& u : plan.units) units += (units.empty() ? "" : ", ") + u.name;
        return OperatorMismatch{op::kinds::unknown_unit, static_cast<std::size_t>(-1),
                                "the mission has no unit '" + a.unit + "' (its units: " + units + ")"};
      }
      return std::nullopt;
    case OperatorVerb::personality: {
      if (c.personality != nullptr && c.personality->find(a.name) != nullptr) return std::nullopt;
      // Robots mlab does not know may declare the trait themselves.
      if (c.parameter_keys.empty()) return std::nullopt;
      std::string traits;
      if (c.personality != nullptr)
        for (const auto& s : c.personality->sliders) traits += (traits.empty() ? "" : ", ") + s.title;
      for (const auto& t : c.robot_traits) {
        if (support::same_text_ignoring_case(t, a.name)) return std::nullopt;
        if (c.personality == nullptr || c.personality->find(t) == nullptr) traits += (traits.empty() ? "" : ", ") + t;
      }
      if (c.personality == nullptr && c.robot_traits.empty())
        return OperatorMismatch{op::kinds::no_personality, 0,
                                "personality " + a.name +
                                    ": the run has no personality file (--personality FILE, or personality_file "
                                    "beside the mission), and its robots declare no traits"};
      return OperatorMismatch{op::kinds::unknown_trait, 1,
                              "the personality has no trait '" + a.name + "' (its traits: " + traits + ")"};
    }
    case OperatorVerb::param:
      if (!c.parameter_keys.empty() &&
          std::find(c.parameter_keys.begin(), c.parameter_keys.end(), a.name) == c.parameter_keys.end())
        return OperatorMismatch{op::kinds::unknown_parameter, 1, "the robots have no parameter '" + a.name + "'"};
      if (a.robot_id >= 0 && static_cast<std::size_t>(a.robot_id) >= plan.robots.size())
        return OperatorMismatch{op::kinds::unknown_robot, static_cast<std::size_t>(-1),
                                "the mission has no robot " + std::to_string(a.robot_id) + " (its robots: 0 to " +
                                    std::to_string(static_cast<long>(plan.robots.size()) - 1) + ")"};
      return std::nullopt;
    case OperatorVerb::continue_mission:
    case OperatorVerb::pause:
    case OperatorVerb::resume:
    case OperatorVerb::single_step: return std::nullopt;
  }
  return std::nullopt;
}

bool check_operator_script(const OperatorScript& script, const OperatorContext& context,
                           support::Diagnostics& diags) {
  bool ok = true;
  // Diagnostics in line order, whatever order the times put the lines in.
  std::vector<const OperatorScriptLine*> by_line;
  for (const auto& l : script.lines) by_line.push_back(&l);
  std::stable_sort(by_line.begin(), by_line.end(),
                   [](const OperatorScriptLine* a, const OperatorScriptLine* b) { return a->line < b->line; });
  for (const OperatorScriptLine* l : by_line) {
    const auto mismatch = check_operator_action(l->action, context);
    if (!mismatch) continue;
    ok = false;
    int column = 1;
    if (!l->word_columns.empty())
      column = mismatch->word < l->word_columns.size() ? l->word_columns[mismatch->word] : l->word_columns.back();
    diags.report(mismatch->kind, {script.file, l->line, column}, mismatch->message);
  }
  return ok;
}

}  // namespace cohort::mlab
