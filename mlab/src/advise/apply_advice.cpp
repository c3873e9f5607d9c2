#include "cohort/mlab/advise/apply_advice.hpp"

#include "cohort/mlab/advise/format_advice.hpp"
#include "cohort/mission/mission_command.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/text.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

namespace cohort::mlab::advise {
namespace {

using runtime::FormationShape;

// Text changes at byte offsets of the script, made from the end backwards.
class Editor {
 public:
  explicit Editor(std::string_view text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t k = 0; k < text.size(); ++k)
      if (text[k] == '\n') starts_.push_back(k + 1);
  }
  std::size_t offset(int line, int column) const {
    if (line < 1) return 0;
    const std::size_t l = std::min(static_cast<std::size_t>(line - 1), starts_.size() - 1);
    return std::min(starts_[l] + static_cast<std::size_t>(std::max(column, 1) - 1), text_.size());
  }
  std::size_t line_start(int line) const { return offset(line, 1); }
  std::size_t end_of(const cmdl::Word& w) const {
    return offset(w.where.line, w.where.column) + w.text.size() + (w.quoted ? 2 : 0);
  }
  void replace(const cmdl::Word& w, std::string text) {
    const std::size_t at = offset(w.where.line, w.where.column);
    edits_.push_back({at, end_of(w) - at, std::move(text), edits_.size()});
  }
  void insert(std::size_t at, std::string text) { edits_.push_back({at, 0, std::move(text), edits_.size()}); }
  std::string result() {
    // Later offsets first; at one offset, the last made first, so that they read in the order made.
    std::sort(edits_.begin(), edits_.end(), [](const Edit& a, const Edit& b) {
      return a.offset != b.offset ? a.offset > b.offset : a.seq > b.seq;
    });
    std::string out(text_);
    for (const auto& e : edits_) out.replace(e.offset, e.erase, e.text);
    return out;
  }

 private:
  struct Edit {
    std::size_t offset, erase;
    std::string text;
    std::size_t seq;
  };
  std::string_view text_;
  std::vector<std::size_t> starts_;
  std::vector<Edit> edits_;
};

std::string number_text(double value) { return support::shortest_number(std::round(value * 100.0) / 100.0); }

Architecture kind_architecture(const RobotKind& kind) {
  for (const auto& [key, value] : kind.settings)
    if (key == "robot_type" && support::same_text_ignoring_case(value, "HUMMER")) return Architecture::ugv;
  return Architecture::aura;
}

// Whether the advice gives `field` a value other than the unit's `now` (as written: to
// the hundredth).
bool changes(const LegAdvice& a, Field field, double now) {
  return a[field].given() && number_text(a[field].value) != number_text(now);
}

// The parameters to write for one robot kind, and the leg they come from.
struct KindAdvice {
  std::vector<std::pair<std::string, double>> parameters;
  const LegAdvice* from = nullptr;
};

std::optional<KindAdvice> kind_advice(const Plan& plan, std::size_t kind, const std::vector<LegAdvice>& advice) {
  const LegAdvice* governing = nullptr;
  for (const auto& a : advice) {
    const auto& members = plan.units[a.leg.unit].members;
    const bool has_kind = std::any_of(members.begin(), members.end(), [&](std::int32_t id) {
      return plan.robots[static_cast<std::size_t>(id)].kind == kind;
    });
    if (!has_kind) continue;
    const LegFacts& f = a.leg.facts;
    const bool numbers = changes(a, Field::spacing_m, f.spacing_m) || changes(a, Field::dead_zone_m, f.dead_zone_m) ||
                         changes(a, Field::controlled_zone_m, f.controlled_zone_m);
    if (!numbers) continue;
    if (governing == nullptr) governing = &a;
    else if (changes(a, Field::spacing_m, f.spacing_m) &&
             (!changes(*governing, Field::spacing_m, governing->leg.facts.spacing_m) ||
              a[Field::spacing_m].value < (*governing)[Field::spacing_m].value))
      governing = &a;
  }
  if (governing == nullptr) return std::nullopt;
  KindAdvice out;
  out.from = governing;
  const LegAdvice& g = *governing;
  const ZoneKeys zones = zone_keys(kind_architecture(plan.kinds[kind]));
  const LegFacts& f = g.leg.facts;
  if (changes(g, Field::spacing_m, f.spacing_m)) out.parameters.emplace_back("formation_spacing", g[Field::spacing_m].value);
  const bool new_dead = changes(g, Field::dead_zone_m, f.dead_zone_m);
  const bool new_controlled = changes(g, Field::controlled_zone_m, f.controlled_zone_m);
  const double dead = new_dead ? g[Field::dead_zone_m].value : f.dead_zone_m;
  const double controlled = new_controlled ? g[Field::controlled_zone_m].value : f.controlled_zone_m;
  if (new_dead) out.parameters.emplace_back(zones.dead_zone_key, dead);
  // The scouts hold the controlled zone as its length beyond the dead zone: a new dead
  // zone moves it.
  if (new_controlled || (zones.controlled_is_length && new_dead))
    out.parameters.emplace_back(zones.controlled_zone_key, zones.controlled_is_length ? controlled - dead : controlled);
  return out;
}

std::string parameter_list(const std::vector<std::pair<std::string, double>>& parameters) {
  std::string out;
  for (const auto& [key, value] : parameters) out += (out.empty() ? "" : ", ") + key + " = " + number_text(value);
  return out;
}

// The comment line before an advised step: what the advice changes on the leg, and by
// which rule; "" when it changes nothing.
std::string step_comment(const Plan& plan, const RuleBase& rules, const LegAdvice& a) {
  const LegFacts& f = a.leg.facts;
  auto by = [&](const FieldAdvice& x) { return " (rule " + rules.rules[static_cast<std::size_t>(x.rule)].name + ")"; };
  std::string parts;
  auto add = [&](std::string part) { parts += (parts.empty() ? " " : ", ") + std::move(part); };
  if (a[Field::formation].given() && a[Field::formation].shape != f.formation)
    add("formation " + cmdl_formation_name(a[Field::formation].shape) + by(a[Field::formation]));
  if (a[Field::reference].given() && a[Field::reference].reference != runtime::FormationReference::unit_center)
    add("reference " + rule_reference_name(a[Field::reference].reference) + by(a[Field::reference]) +
        ", not carried out: mlab's units keep unit-center stations");
  if (changes(a, Field::spacing_m, f.spacing_m))
    add("spacing " + number_text(a[Field::spacing_m].value) + " m" + by(a[Field::spacing_m]));
  if (changes(a, Field::dead_zone_m, f.dead_zone_m))
    add("dead zone " + number_text(a[Field::dead_zone_m].value) + " m" + by(a[Field::dead_zone_m]));
  if (changes(a, Field::controlled_zone_m, f.controlled_zone_m))
    add("controlled zone " + number_text(a[Field::controlled_zone_m].value) + " m" + by(a[Field::controlled_zone_m]));
  if (parts.empty()) return "";
  return "-- mlab advise: " + plan.units[a.leg.unit].name + ":" + parts + "\n";
}

// Every UNIT member word naming the built-in ROBOT, through sub-units.
void robot_members(const cmdl::UnitGroup& group, std::vector<const cmdl::Word*>* out) {
  for (const auto& m : group.members) {
    if (m.subunit >= 0) robot_members(group.subunits[static_cast<std::size_t>(m.subunit)], out);
    else if (support::same_text_ignoring_case(m.robot.text, "ROBOT")) out->push_back(&m.robot);
  }
}

}  // namespace

std::string apply_advice(const ApplyInput& in) {
  const Plan& plan = *in.plan;
  const cmdl::Script& script = *in.script;
  Editor edit(in.text);

  std::map<std::pair<int, int>, const cmdl::Command*> commands;
  for (const auto& step : script.steps)
    for (const auto& c : step.commands) commands[{c.where.line, c.where.column}] = &c;
  std::map<std::pair<std::size_t, std::size_t>, const LegAdvice*> advised;
  for (const auto& a : *in.advice) advised[{a.leg.step, a.leg.command}] = &a;

  // FORMATION clauses: the advised formation, and the script's own where the advice
  // would otherwise carry over.
  std::vector<FormationShape> was(plan.robots.size(), FormationShape::none), now = was;
  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    const auto& step = plan.steps[s];
    std::string comments;
    for (std::size_t c = 0; c < step.commands.size(); ++c) {
      const auto& cmd = step.commands[c];
      if (!cmd.unit || plan.units[*cmd.unit].members.empty()) continue;
      const auto& members = plan.units[*cmd.unit].members;
      const auto fallback = runtime::parse_formation_shape(mission::semantics(cmd.command).default_formation);
      const std::size_t front = static_cast<std::size_t>(members.front());
      const FormationShape original = cmd.formation ? *cmd.formation : fallback ? *fallback : was[front];
      const FormationShape inherited = fallback ? *fallback : now[front];
      const auto a = advised.find({s, c});
      FormationShape wanted = original;
      if (a != advised.end()) {
        if ((*a->second)[Field::formation].given()) wanted = (*a->second)[Field::formation].shape;
        comments += step_comment(plan, *in.rules, *a->second);
      }
      const auto source = commands.find({cmd.where.line, cmd.where.column});
      if (source != commands.end() && mission::moves_unit(cmd.command)) {
        const cmdl::Command& sc = *source->second;
        if (sc.formation) {
          if (wanted != *cmd.formation) edit.replace(*sc.formation, cmdl_formation_name(wanted));
        } else if (wanted != inherited) {
          const cmdl::Word& after = sc.point ? *sc.point : sc.verb_word;
          edit.insert(edit.end_of(after), " FORMATION " + cmdl_formation_name(wanted));
        }
      } else {
        wanted = cmd.formation ? *cmd.formation : inherited;  // left as written
      }
      for (const std::int32_t id : members) {
        was[static_cast<std::size_t>(id)] = original;
        now[static_cast<std::size_t>(id)] = wanted;
      }
    }
    if (!comments.empty()) edit.insert(edit.line_start(step.where.line), comments);
  }

  // The spacing and zones, as each kind's NEW-ROBOT parameters.
  std::string header;
  for (std::size_t k = 0; k < plan.kinds.size(); ++k) {
    const auto kind = kind_advice(plan, k, *in.advice);
    if (!kind || kind->parameters.empty()) continue;  // nothing to change
    const RobotKind& rk = plan.kinds[k];
    header += "-- mlab advise: the robots of " + rk.name + " get " + parameter_list(kind->parameters) +
              " for the whole run, the advice of their tightest leg, " + describe_leg(plan, kind->from->leg) + "\n";
    if (rk.name == "ROBOT") {
      std::string name = "advised-robot";
      for (int n = 2; plan.kinds.end() != std::find_if(plan.kinds.begin(), plan.kinds.end(), [&](const RobotKind& x) {
                        return support::same_text_ignoring_case(x.name, name);
                      });
           ++n)
        name = "advised-robot-" + std::to_string(n);
      const cmdl::UnitGroup* first_unit = nullptr;
      std::vector<const cmdl::Word*> members;
      for (const auto& st : script.statements)
        if (const auto* u = std::get_if<cmdl::UnitGroup>(&st)) {
          if (first_unit == nullptr) first_unit = u;
          robot_members(*u, &members);
        }
      if (first_unit == nullptr) continue;
      edit.insert(edit.line_start(first_unit->where.line),
                  "NEW-ROBOT " + name + " \"mlab-2.0-robot\" ( " + parameter_list(kind->parameters) + " )\n");
      for (const auto* w : members) edit.replace(*w, name);
      continue;
    }
    const cmdl::NewRobot* declared = nullptr;
    for (const auto& st : script.statements)
      if (const auto* n = std::get_if<cmdl::NewRobot>(&st); n && support::same_text_ignoring_case(n->name.text, rk.name))
        declared = n;
    if (declared == nullptr) continue;
    std::vector<std::pair<std::string, double>> added;
    for (const auto& [key, value] : kind->parameters) {
      const auto it = std::find_if(declared->parameters.begin(), declared->parameters.end(),
                                   [&](const cmdl::RobotParameter& p) { return p.key.text == key; });
      if (it != declared->parameters.end()) edit.replace(it->value.word, number_text(value));
      else added.emplace_back(key, value);
    }
    if (added.empty()) continue;
    if (!declared->parameters.empty()) {
      edit.insert(edit.end_of(declared->parameters.back().value.word), ", " + parameter_list(added));
    } else {
      const cmdl::Word& last = declared->host ? *declared->host : declared->colour ? *declared->colour : declared->executable;
      edit.insert(edit.end_of(last), " ( " + parameter_list(added) + " )");
    }
  }

  // OVERLAY from where OUT is.
  namespace fs = std::filesystem;
  const fs::path script_dir = fs::absolute(fs::path(plan.script_path)).parent_path();
  const fs::path out_dir = fs::absolute(fs::path(in.out_path)).parent_path();
  if (fs::weakly_canonical(script_dir) != fs::weakly_canonical(out_dir))
    for (const auto& st : script.statements)
      if (const auto* o = std::get_if<cmdl::OverlayFile>(&st); o && !fs::path(o->path.text).is_absolute())
        edit.replace(o->path, "\"" + fs::weakly_canonical(script_dir / o->path.text).string() + "\"");

  edit.insert(0, "-- Advised by mlab advise with " + in.rules->file + " (docs/advise.md); the lines that start "
                 "'-- mlab advise:' say what changed.\n" + header);
  return edit.result();
}

}  // namespace cohort::mlab::advise
