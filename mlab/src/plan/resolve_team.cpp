// NEW-ROBOT, ROBOT and UNIT: the kinds of robot, the robots, and the units they form.

#include "builder.hpp"
#include "cmdl/keywords.hpp"
#include "cohort/runtime/mission_step.hpp"

#include <algorithm>
#include <variant>

namespace cohort::mlab::plan {
namespace {

// Parameters that tell the original console how to reach a real robot, which mlab
// does not need: kept as settings, with a warning.
std::optional<std::string_view> not_carried_out(std::string_view key) {
  if (support::same_text_ignoring_case(key, "tty_num")) return "mlab does not drive robots over a serial port";
  if (support::same_text_ignoring_case(key, "run_type")) return "mlab runs robots simulated ('mlab run') or real ('mlab run --robots')";
  return std::nullopt;
}

class TeamBuilder {
 public:
  explicit TeamBuilder(Builder& b) : b_(b), plan_(b.plan) {}

  void kind(const cmdl::NewRobot& r) {
    if (support::same_text_ignoring_case(r.name.text, "ROBOT")) {
      b_.report(kinds::robot_named_robot, r.name.where,
                "NEW-ROBOT cannot be named '" + r.name.text + "': ROBOT is the built-in robot");
      return;
    }
    for (std::size_t i = 0; i < plan_.kinds.size(); ++i) {
      if (support::same_text_ignoring_case(plan_.kinds[i].name, r.name.text)) {
        b_.report(kinds::duplicate_robot_kind, r.name.where, "NEW-ROBOT '" + r.name.text + "' is declared again");
        b_.report(kinds::first_declared, plan_.kinds[i].where, "first declared here");
        return;
      }
    }
    // Filled in place: a local moved in afterwards trips GCC 12's maybe-uninitialized.
    RobotKind& k = plan_.kinds.emplace_back();
    used_.push_back(false);
    k.name = r.name.text;
    k.executable = r.executable.text;
    if (r.colour) k.colour = r.colour->text;
    if (r.host) k.host = r.host->text;
    k.where = r.name.where;
    if (!k.host.empty())
      b_.report(kinds::host_ignored, r.host->where,
                "NEW-ROBOT '" + k.name + "' names host '" + k.host + "': mlab runs every robot on this machine");
    std::vector<const cmdl::RobotParameter*> seen;
    for (const auto& p : r.parameters) {
      const auto first = std::find_if(seen.begin(), seen.end(),
                                      [&](const cmdl::RobotParameter* q) { return support::same_text_ignoring_case(q->key.text, p.key.text); });
      if (first != seen.end()) {
        b_.report(kinds::duplicate_parameter, p.key.where, "parameter '" + p.key.text + "' is given twice");
        b_.report(kinds::first_declared, (*first)->key.where, "first declared here");
        continue;
      }
      seen.push_back(&p);
      if (const auto why = not_carried_out(p.key.text)) {
        b_.report(kinds::robot_setting_ignored, p.key.where,
                  "parameter '" + p.key.text + "' is not carried out: " + std::string(*why));
        k.settings.emplace_back(p.key.text, p.value.word.text);
      } else if (p.value.number && !p.value.word.quoted) {
        k.parameters.emplace_back(p.key.text, *p.value.number);
      } else {
        k.settings.emplace_back(p.key.text, p.value.word.text);
      }
    }
  }

  // Every unit name in the script, to tell a unit used as a robot from an unknown name.
  void collect_names(const cmdl::UnitGroup& u) {
    unit_names_.push_back(&u.name);
    for (const auto& sub : u.subunits) collect_names(sub);
  }

  // Adds `u` (and, after it, its sub-units) to the plan; returns its index.
  std::size_t unit(const cmdl::UnitGroup& u, std::optional<std::size_t> parent) {
    for (const auto& existing : plan_.units) {
      if (support::same_text_ignoring_case(existing.name, u.name.text)) {
        b_.report(kinds::duplicate_unit, u.name.where, "unit '" + u.name.text + "' is declared again");
        b_.report(kinds::first_declared, existing.where, "first declared here");
        break;
      }
    }
    const std::size_t index = plan_.units.size();
    Unit out;
    out.name = u.name.text;
    out.parent = parent;
    out.where = u.name.where;
    plan_.units.push_back(std::move(out));
    int own = 0;  // Robots directly in this unit, for their names.
    for (const auto& m : u.members) {
      if (m.subunit >= 0) {
        const std::size_t sub = unit(u.subunits[static_cast<std::size_t>(m.subunit)], index);
        plan_.units[index].subunits.push_back(sub);
        const auto& below = plan_.units[sub].members;
        plan_.units[index].members.insert(plan_.units[index].members.end(), below.begin(), below.end());
        continue;
      }
      const auto kind = kind_of(m.robot, u.name.text);
      if (!kind) continue;
      PlanRobot r;
      r.id = static_cast<std::int32_t>(plan_.robots.size());
      r.kind = *kind;
      r.name = u.name.text + "-" + std::to_string(++own);
      plan_.units[index].members.push_back(r.id);
      plan_.robots.push_back(std::move(r));
    }
    const auto& members = plan_.units[index].members;
    if (members.size() > runtime::kMaxUnitMembers)
      b_.report(kinds::unit_too_large, u.name.where,
                "unit '" + u.name.text + "' has " + std::to_string(members.size()) + " robots; a unit holds at most " +
                    std::to_string(runtime::kMaxUnitMembers));
    return index;
  }

  void finish() {
    for (std::size_t i = 0; i < used_.size(); ++i)
      if (!used_[i])
        b_.report(kinds::unused_robot_kind, plan_.kinds[i].where,
                  "NEW-ROBOT '" + plan_.kinds[i].name + "' is not a member of any unit");
  }

 private:
  // The kind a member names: a NEW-ROBOT, or ROBOT (added after the NEW-ROBOTs when first used).
  std::optional<std::size_t> kind_of(const cmdl::Word& member, const std::string& unit) {
    for (std::size_t i = 0; i < used_.size(); ++i) {
      if (support::same_text_ignoring_case(plan_.kinds[i].name, member.text)) {
        used_[i] = true;
        return i;
      }
    }
    if (support::same_text_ignoring_case(member.text, "ROBOT")) {
      if (!robot_kind_) {
        robot_kind_ = plan_.kinds.size();
        RobotKind& k = plan_.kinds.emplace_back();
        k.name = "ROBOT";
        k.executable = "ROBOT";
        k.where = member.where;
      }
      return robot_kind_;
    }
    const bool is_unit = std::any_of(unit_names_.begin(), unit_names_.end(),
                                     [&](const cmdl::Word* w) { return support::same_text_ignoring_case(w->text, member.text); });
    if (is_unit) {
      b_.report(kinds::unit_as_member, member.where,
                "'" + member.text + "' is a unit, not a robot: a robot belongs to one unit; nest units " +
                    "with parentheses, (<" + member.text + "> ...)");
    } else {
      b_.report(kinds::unknown_robot, member.where,
                "unknown robot '" + member.text + "' in unit '" + unit + "': a member is a NEW-ROBOT name or ROBOT");
    }
    return std::nullopt;
  }

  Builder& b_;
  Plan& plan_;
  std::vector<bool> used_;  // By NEW-ROBOT kind.
  std::optional<std::size_t> robot_kind_;
  std::vector<const cmdl::Word*> unit_names_;
};

}  // namespace

void resolve_team(Builder& b) {
  TeamBuilder team(b);
  for (const auto& statement : b.script.statements)
    if (const auto* r = std::get_if<cmdl::NewRobot>(&statement)) team.kind(*r);
  for (const auto& statement : b.script.statements)
    if (const auto* u = std::get_if<cmdl::UnitGroup>(&statement)) team.collect_names(*u);
  bool any = false;
  for (const auto& statement : b.script.statements) {
    if (const auto* u = std::get_if<cmdl::UnitGroup>(&statement)) {
      team.unit(*u, std::nullopt);
      any = true;
    }
  }
  team.finish();
  if (!any) {
    const SourcePlace at = b.script.command_list ? *b.script.command_list : SourcePlace{b.script.file, 1, 1};
    b.report(kinds::no_units, at, "the script declares no UNIT: a mission needs robots (UNIT <name> ROBOT ...)");
  }
}

}  // namespace cohort::mlab::plan
