// The command list: each step's commands with their units, goals and clauses, and
// the checks that need the whole list (placement by START, one command per robot
// and step, steps after QUIT).

#include "builder.hpp"
#include "cmdl/keywords.hpp"
#include "find_measure.hpp"

#include <algorithm>
#include <map>

namespace cohort::mlab::plan {
namespace {

using mission::DoneRule;
using mission::MissionCommand;
using mission::PointUse;
using mission::semantics;

bool ends_mission(MissionCommand c) { return semantics(c).done == DoneRule::end_of_mission; }

class StepBuilder {
 public:
  explicit StepBuilder(Builder& b) : b_(b), plan_(b.plan), placed_by_(b.plan.robots.size(), 0) {}

  void step(const cmdl::Step& s) {
    const std::string key = support::upper_text(s.label);
    const auto [first, inserted] = labels_.try_emplace(key, s.where.line);
    if (!inserted)
      b_.report(kinds::duplicate_label, s.where,
                "step label '" + s.label + "' is given again (first at line " + std::to_string(first->second) + ")");
    if (quit_line_ != 0 && !reported_after_quit_) {
      b_.report(kinds::after_quit, s.where,
                "step '" + s.label + "' comes after QUIT (line " + std::to_string(quit_line_) +
                    ") and is never reached, nor are the steps after it");
      reported_after_quit_ = true;
    }
    PlanStep out;
    out.label = s.label;
    out.where = s.where;
    commanded_.clear();
    for (const auto& c : s.commands) {
      if (auto command = resolve(c, s.label)) out.commands.push_back(std::move(*command));
    }
    // Placement takes effect for the steps after this one.
    for (const auto& [robot, line] : placing_) placed_by_[robot] = line;
    placing_.clear();
    if (quit_line_ == 0 && std::any_of(s.commands.begin(), s.commands.end(),
                                       [](const cmdl::Command& c) { return ends_mission(c.verb); }))
      quit_line_ = s.where.line;
    plan_.steps.push_back(std::move(out));
  }

  // Robots no START ever placed: reported by the highest unit that holds them.
  void finish() {
    std::vector<bool> reported(plan_.robots.size(), false);
    for (const auto& u : plan_.units) {
      std::vector<std::int32_t> missing;
      for (const auto id : u.members)
        if (placed_by_[static_cast<std::size_t>(id)] == 0 && !reported[static_cast<std::size_t>(id)])
          missing.push_back(id);
      if (missing.empty()) continue;
      // A unit partly placed leaves its sub-units to report their own robots.
      const bool whole = missing.size() == u.members.size();
      std::vector<std::int32_t> own;
      for (const auto id : missing) {
        const bool in_sub = std::any_of(u.subunits.begin(), u.subunits.end(), [&](std::size_t sub) {
          const auto& m = plan_.units[sub].members;
          return std::find(m.begin(), m.end(), id) != m.end();
        });
        if (whole || !in_sub) own.push_back(id);
      }
      if (own.empty()) continue;
      std::string names;
      for (const auto id : own) {
        names += (names.empty() ? "" : ", ") + plan_.robots[static_cast<std::size_t>(id)].name;
        reported[static_cast<std::size_t>(id)] = true;
      }
      b_.report(kinds::never_placed, u.where,
                "unit '" + u.name + "' has robots that are never placed (" + names +
                    "): no START names it or a unit above it");
    }
  }

 private:
  std::optional<PlanCommand> resolve(const cmdl::Command& c, const std::string& label) {
    PlanCommand out;
    out.command = c.verb;
    out.where = c.where;
    if (!semantics(c.verb).takes_unit) return out;
    const auto unit = plan_.find_unit(c.unit->text);
    if (!unit) {
      std::string names;
      for (const auto& u : plan_.units) names += (names.empty() ? "" : ", ") + u.name;
      b_.report(kinds::unknown_unit, c.unit->where,
                "unknown unit '" + c.unit->text + "' (" +
                    (names.empty() ? std::string("no UNIT is declared") : "units: " + names) + ")");
      return std::nullopt;
    }
    out.unit = *unit;
    const std::string verb = support::upper_text(c.verb_word.text);
    if (semantics(c.verb).done == DoneRule::operator_continue && !b_.options.with_operator) {
      b_.report(kinds::telop_skipped, c.verb_word.where,
                verb + " is skipped: it needs an operator, and this run has none (--operator, --listen)");
      return std::nullopt;
    }
    const auto& members = plan_.units[*unit].members;
    if (!one_command_each(c, members, label)) return std::nullopt;
    if (semantics(c.verb).point == PointUse::place) {
      for (const auto id : members) {
        if (const int line = placed_by_[static_cast<std::size_t>(id)]; line != 0) {
          b_.report(kinds::start_again, c.verb_word.where,
                    "UNIT " + c.unit->text + " is already placed (by the START at line " + std::to_string(line) +
                        "): this START is not carried out");
          return std::nullopt;
        }
      }
      for (const auto id : members) placing_.emplace_back(static_cast<std::size_t>(id), c.where.line);
    } else {
      for (const auto id : members) {
        if (placed_by_[static_cast<std::size_t>(id)] == 0) {
          b_.report(kinds::command_before_start, c.unit->where,
                    "UNIT " + c.unit->text + " is commanded before it is placed: robot '" +
                        plan_.robots[static_cast<std::size_t>(id)].name + "' has no START in an earlier step");
          break;
        }
      }
    }
    if (c.point) point(*c.point, c.verb, &out);
    if (c.dx && c.dy) out.start_spacing = Vec2(c.dx->value, c.dy->value);
    clauses(c, verb, &out);
    return out;
  }

  // Two commands of one step may not move the same robot.
  bool one_command_each(const cmdl::Command& c, const std::vector<std::int32_t>& members, const std::string& label) {
    for (const auto id : members) {
      const auto [other, inserted] = commanded_.try_emplace(id, c.unit->text);
      if (!inserted) {
        b_.report(kinds::two_commands, c.unit->where,
                  "robot '" + plan_.robots[static_cast<std::size_t>(id)].name + "' gets two commands in step '" +
                      label + "': from UNIT " + other->second + " and UNIT " + c.unit->text);
        return false;
      }
    }
    return true;
  }

  void point(const cmdl::Word& p, MissionCommand verb, PlanCommand* out) {
    out->point = p.text;
    const auto& overlay = plan_.overlay;
    const auto found = find_measure(overlay, p.text);
    const auto* m = found.measure;
    if (m == nullptr) {
      if (!b_.has_overlay && overlay.measures.empty()) {
        b_.report(kinds::no_overlay, p.where,
                  "point '" + p.text + "' needs an overlay: the script has no OVERLAY statement");
      } else if (b_.overlay_read || !b_.has_overlay) {
        const std::string where = b_.has_overlay ? "overlay '" + plan_.overlay_path + "'" : "the script";
        b_.report(kinds::unknown_point, p.where,
                  "unknown point '" + p.text + "': " + where + " has no measure of that name");
      }
      return;
    }
    if (found.other_kind) {
      const auto dash = p.text.find('-');
      b_.report(kinds::point_of_other_kind, p.where,
                "point '" + p.text + "' is " + std::string(odl::keyword(m->kind)) + " '" + m->name +
                    "': there is no " + p.text.substr(0, dash) + " named '" + p.text.substr(dash + 1) + "'");
    }
    if (semantics(verb).point == PointUse::path) {
      out->waypoints = m->points;
    } else {
      out->waypoints = {goal_of(overlay, p.text, *m)};
    }
    out->point_radius_m = radius_of(*m);
  }

  void clauses(const cmdl::Command& c, const std::string& verb, PlanCommand* out) {
    const bool moves = semantics(c.verb).motion != mission::UnitMotion::still;
    auto no_effect = [&](const SourcePlace& at, std::string_view clause, std::string_view why) {
      b_.report(kinds::clause_no_effect, at,
                std::string(clause) + " has no effect on " + verb + ": " + std::string(why));
    };
    if (c.formation) {
      if (!moves) {
        no_effect(c.formation->where, "FORMATION", "a unit keeps the formation of the commands that move it");
      } else if (const auto shape = runtime::parse_formation_shape(c.formation->text)) {
        out->formation = *shape;
      } else {
        b_.report(kinds::unknown_formation, c.formation->where,
                  "unknown formation '" + c.formation->text +
                      "': expected Line, Line-Left, Line-Right, Column, Diamond, Wedge, "
                      "Wedge-Left, Wedge-Right, Sweep or No-Formation");
      }
    }
    if (const auto fallback = semantics(c.verb).default_formation; !fallback.empty() && !out->formation && !c.formation)
      out->formation = runtime::parse_formation_shape(fallback);
    if (c.speed) {
      if (c.speed->value <= 0.0) {
        b_.report(kinds::bad_value, c.speed->where, "SPEED must be positive, found " + c.speed->text);
      } else if (!moves) {
        no_effect(c.speed->where, "SPEED", "only a command that moves the unit has a speed");
      } else {
        out->speed_mps = c.speed->value;
      }
    }
    if (c.timeout) {
      if (c.timeout->value <= 0.0) {
        b_.report(kinds::bad_value, c.timeout->where, "UNTIL TIMEOUT must be positive, found " + c.timeout->text);
      } else if (semantics(c.verb).done != DoneRule::arrival_or_timeout) {
        no_effect(c.timeout->where, "UNTIL TIMEOUT", "only OCCUPY waits for a timeout");
      } else {
        out->timeout_s = c.timeout->value;
      }
    }
    if (c.technique) {
      out->technique = c.technique->text;
      b_.report(kinds::technique_ignored, c.technique->where,
                "TECHNIQUE '" + c.technique->text + "' is not carried out yet: the robots keep their own technique");
    }
    if (c.phase_line) {
      out->phase_line = c.phase_line->text;
      b_.report(
          kinds::phase_line_ignored, c.phase_line->where,
          "PHASE-LINE '" + c.phase_line->text + "' is not carried out yet: the unit does not stop at phase lines");
    }
    if (c.on_completion) {
      out->on_completion = c.on_completion->text;
      b_.report(kinds::on_completion_ignored, c.on_completion->where,
                "ON-COMPLETION is not carried out yet: '" + c.on_completion->text + "' is passed through as text");
    }
  }

  Builder& b_;
  Plan& plan_;
  std::vector<int> placed_by_;  // By robot id: the line of the START that placed it, 0 before.
  std::vector<std::pair<std::size_t, int>> placing_;  // Placed by this step.
  std::map<std::int32_t, std::string> commanded_;      // In this step: robot -> the unit that commands it.
  std::map<std::string, int> labels_;                  // Upper-case label -> line.
  int quit_line_ = 0;
  bool reported_after_quit_ = false;
};

}  // namespace

void resolve_steps(Builder& b) {
  if (!b.script.command_list) {
    b.report(kinds::no_command_list, {b.script.file, 1, 1}, "the script has no COMMAND LIST: the mission has no steps");
    return;
  }
  StepBuilder steps(b);
  for (const auto& s : b.script.steps) steps.step(s);
  steps.finish();
}

}  // namespace cohort::mlab::plan
