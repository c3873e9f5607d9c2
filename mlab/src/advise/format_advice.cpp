#include "cohort/mlab/advise/format_advice.hpp"

#include "cohort/support/format_number.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace cohort::mlab::advise {
namespace {

// One decimal, without a trailing ".0": "743.2", "50", "0.4".
std::string tenths(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f", value);
  std::string s = text;
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s == "-0" ? "0" : s;
}

std::string field_value(Field field, const FieldAdvice& a) {
  switch (field) {
    case Field::formation: return std::string(runtime::to_string(a.shape));
    case Field::reference: return rule_reference_name(a.reference);
    case Field::spacing_m:
    case Field::dead_zone_m:
    case Field::controlled_zone_m: return tenths(a.value) + " m";
  }
  return "";
}

std::string field_now(Field field, const LegFacts& f) {
  switch (field) {
    case Field::formation: return std::string(runtime::to_string(f.formation));
    case Field::reference: return "unit-center";
    case Field::spacing_m: return tenths(f.spacing_m) + " m";
    case Field::dead_zone_m: return tenths(f.dead_zone_m) + " m";
    case Field::controlled_zone_m: return tenths(f.controlled_zone_m) + " m";
  }
  return "";
}

std::string file_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::string cmdl_formation_name(runtime::FormationShape shape) {
  if (shape == runtime::FormationShape::none) return "No-Formation";
  std::string out(runtime::to_string(shape));
  bool start = true;
  for (char& c : out) {
    if (c == '_') c = '-';
    if (start && c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    start = c == '-';
  }
  return out;
}

std::string rule_reference_name(runtime::FormationReference reference) {
  std::string out(runtime::to_string(reference));
  for (char& c : out)
    if (c == '_') c = '-';
  return out;
}

std::string format_advice(const Plan& plan, const RuleBase& rules, const std::vector<LegAdvice>& advice) {
  std::string out = "mlab advise: " + plan.script_path + " with " + rules.file + " (" +
                    std::to_string(rules.rules.size()) + (rules.rules.size() == 1 ? " rule" : " rules") + "): " +
                    std::to_string(advice.size()) + (advice.size() == 1 ? " leg\n" : " legs\n");
  for (const auto& a : advice) {
    const LegFacts& f = a.leg.facts;
    out += describe_leg(plan, a.leg) + "\n";
    out += "  leg: " + tenths(f.length_m) + " m, turn " + tenths(f.turn_deg) + " deg, density " + tenths(f.density) +
           " %, narrowest " + tenths(f.narrowest_m) + " m (corridor " + tenths(2.0 * f.corridor_half_width_m) +
           " m); " + std::to_string(f.team_size) + (f.team_size == 1 ? " robot, " : " robots, ") +
           std::string(to_string(f.architecture)) + "\n";
    for (int k = 0; k < kFieldCount; ++k) {
      const Field field = static_cast<Field>(k);
      const FieldAdvice& fa = a.fields[k];
      std::string line = "  " + std::string(to_string(field)) + " ";
      if (!fa.given()) {
        line += field_now(field, f) + " (no rule: as the mission has it)";
      } else {
        const Rule& rule = rules.rules[static_cast<std::size_t>(fa.rule)];
        const std::string now = field_now(field, f), advised = field_value(field, fa);
        line += advised + (advised == now ? " (as now)" : " (now " + now + ")") + ": rule " + rule.name + " (" +
                file_name(rules.file) + ":" + std::to_string(rule.line) + "): " + rule.because;
      }
      out += line + "\n";
    }
  }
  return out;
}

std::string format_advice_json(const Plan& plan, const RuleBase& rules, const std::vector<LegAdvice>& advice) {
  nlohmann::ordered_json j;
  j["mission"] = plan.script_path;
  j["rules"] = rules.file;
  j["legs"] = nlohmann::ordered_json::array();
  for (const auto& a : advice) {
    const LegFacts& f = a.leg.facts;
    const auto& cmd = plan.steps[a.leg.step].commands[a.leg.command];
    nlohmann::ordered_json leg;
    leg["step"] = plan.steps[a.leg.step].label;
    leg["unit"] = plan.units[a.leg.unit].name;
    leg["command"] = std::string(runtime::to_string(cmd.command));
    leg["point"] = cmd.point;
    leg["facts"] = {{"length_m", f.length_m},
                    {"turn_deg", f.turn_deg},
                    {"density", f.density},
                    {"narrowest_m", f.narrowest_m},
                    {"team_size", f.team_size},
                    {"spacing_m", f.spacing_m},
                    {"architecture", std::string(to_string(f.architecture))},
                    {"corridor_m", 2.0 * f.corridor_half_width_m},
                    {"formation", std::string(runtime::to_string(f.formation))},
                    {"dead_zone_m", f.dead_zone_m},
                    {"controlled_zone_m", f.controlled_zone_m}};
    nlohmann::ordered_json fields;
    for (int k = 0; k < kFieldCount; ++k) {
      const Field field = static_cast<Field>(k);
      const FieldAdvice& fa = a.fields[k];
      const std::string name(to_string(field));
      if (!fa.given()) {
        fields[name] = nullptr;
        continue;
      }
      const Rule& rule = rules.rules[static_cast<std::size_t>(fa.rule)];
      nlohmann::ordered_json v;
      if (field == Field::formation) v["value"] = std::string(runtime::to_string(fa.shape));
      else if (field == Field::reference) v["value"] = rule_reference_name(fa.reference);
      else v["value"] = fa.value;
      v["rule"] = rule.name;
      v["line"] = rule.line;
      v["because"] = rule.because;
      fields[name] = v;
    }
    leg["advice"] = fields;
    j["legs"].push_back(leg);
  }
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace cohort::mlab::advise
