// The only file that includes toml++ (it is heavy): the spec is read here into plain
// structs, and nothing else sees TOML.
#include "cohort/mlab/experiment/experiment_spec.hpp"

#include "cohort/mlab/experiment/metrics.hpp"
#include "cohort/runtime/formation/shape.hpp"
#include "cohort/runtime/mission_step.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/read_file.hpp"
#include "cohort/support/text.hpp"

#define TOML_EXCEPTIONS 0
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

namespace cohort::mlab {
namespace {

namespace fs = std::filesystem;

// Collects the spec's problems, each rendered at its node's place.
class Problems {
 public:
  Problems(const std::string& path, const std::string& text) : path_(path), text_(text) {}
  void at(const toml::source_region& where, const std::string& message) {
    support::SourceLocation loc{path_, static_cast<int>(std::max<toml::source_index>(where.begin.line, 1)),
                                static_cast<int>(std::max<toml::source_index>(where.begin.column, 1))};
    out_ += support::render_diagnostic(loc, "error", message, text_);
  }
  void at(const toml::node& node, const std::string& message) { at(node.source(), message); }
  bool any() const { return !out_.empty(); }
  const std::string& text() const { return out_; }

 private:
  const std::string& path_;
  const std::string& text_;
  std::string out_;
};

// A number the spec gives (an integer or a float).
std::optional<double> number_of(const toml::node& node) {
  if (auto i = node.value_exact<std::int64_t>()) return static_cast<double>(*i);
  if (auto d = node.value_exact<double>()) return *d;
  return std::nullopt;
}

// `key` of `table`, a positive number; `fallback` when absent.
double positive(const toml::table& table, std::string_view key, double fallback, Problems& p, bool zero_ok = false) {
  const toml::node* node = table.get(key);
  if (node == nullptr) return fallback;
  const auto x = number_of(*node);
  if (!x || !std::isfinite(*x) || *x < 0.0 || (!zero_ok && *x == 0.0)) {
    p.at(*node, std::string(key) + " must be a " + (zero_ok ? "number >= 0" : "positive number"));
    return fallback;
  }
  return *x;
}

// A factor's levels: an array of strings (or of numbers, for team_size and param.*),
// each checked by `check` (which says what is wrong, or "").
template <class Check>
void read_levels(const std::string& name, const toml::node& node, bool numbers, Check check, Problems& p,
                 ExperimentSpec* spec) {
  const toml::array* array = node.as_array();
  if (array == nullptr || array->empty()) {
    p.at(node, "factor " + name + " must be a non-empty array of its levels");
    return;
  }
  ExperimentFactor f;
  f.name = name;
  for (const toml::node& level : *array) {
    std::string text;
    if (numbers) {
      const auto x = number_of(level);
      if (!x || !std::isfinite(*x)) {
        p.at(level, "a level of " + name + " must be a number");
        continue;
      }
      text = support::shortest_number(*x);
    } else if (auto s = level.value_exact<std::string>()) {
      text = *s;
    } else {
      p.at(level, "a level of " + name + " must be a string");
      continue;
    }
    if (const std::string why = check(text); !why.empty()) {
      p.at(level, why);
      continue;
    }
    if (std::find(f.levels.begin(), f.levels.end(), text) != f.levels.end()) {
      p.at(level, "level '" + text + "' of " + name + " is given twice");
      continue;
    }
    f.levels.push_back(text);
  }
  spec->factors.push_back(std::move(f));
}

std::string no_problem(const std::string&) { return {}; }

void read_factors(const toml::table& factors, const fs::path& base, Problems& p, ExperimentSpec* spec) {
  // In the order the spec writes them (a TOML table keeps no order of its own).
  std::vector<std::pair<std::string, const toml::node*>> entries;
  for (const auto& [key, node] : factors) {
    if (key.str() == "param" && node.is_table()) {
      for (const auto& [param, levels] : *node.as_table()) entries.emplace_back("param." + std::string(param.str()), &levels);
    } else {
      entries.emplace_back(std::string(key.str()), &node);
    }
  }
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    const auto& x = a.second->source().begin;
    const auto& y = b.second->source().begin;
    return x.line != y.line ? x.line < y.line : x.column < y.column;
  });
  for (const auto& [name, node] : entries) {
    if (name == "formation") {
      read_levels(name, *node, false, [](const std::string& v) -> std::string {
        const auto s = runtime::parse_formation_shape(v);
        return s && *s != runtime::FormationShape::none ? "" : "unknown formation '" + v + "' (line, column, diamond, wedge, ...)";
      }, p, spec);
    } else if (name == "reference") {
      read_levels(name, *node, false, [](const std::string& v) -> std::string {
        return runtime::parse_formation_reference(v) ? "" : "unknown reference '" + v + "' (unit-center, leader, neighbor)";
      }, p, spec);
    } else if (name == "architecture") {
      read_levels(name, *node, false, [](const std::string& v) -> std::string {
        return support::same_text_ignoring_case(v, "AuRA") || support::same_text_ignoring_case(v, "UGV")
                   ? ""
                   : "unknown architecture '" + v + "' (AuRA, UGV)";
      }, p, spec);
    } else if (name == "team_size") {
      read_levels(name, *node, true, [](const std::string& v) -> std::string {
        double x = std::stod(v);
        return x >= 1 && x <= static_cast<double>(runtime::kMaxUnitMembers) && x == std::floor(x)
                   ? ""
                   : "a team size must be a whole number from 1 to " + std::to_string(runtime::kMaxUnitMembers);
      }, p, spec);
      if (!spec->has_scenario) p.at(*node, "team_size needs a generated scenario ([scenario]): a mission names its robots");
    } else if (name == "operator") {
      read_levels(name, *node, false, [&base](const std::string& v) -> std::string {
        if (v == "none") return "";
        std::error_code ec;
        return fs::is_regular_file(base / v, ec) ? "" : "no operator script '" + (base / v).string() + "'";
      }, p, spec);
    } else if (name.starts_with("param.")) {
      read_levels(name, *node, true, no_problem, p, spec);
    } else {
      p.at(*node, "unknown factor '" + name + "' (formation, reference, architecture, team_size, operator, param.KEY)");
    }
  }
  // Operator scripts by absolute path, so the runs find them from anywhere.
  for (auto& f : spec->factors)
    if (f.name == "operator")
      for (auto& level : f.levels)
        if (level != "none") level = fs::absolute(base / level).lexically_normal().string();
}

void read_scenario(const toml::table& t, Problems& p, ScenarioSpec* s) {
  if (const toml::node* kind = t.get("kind")) {
    const auto name = kind->value_exact<std::string>();
    if (name == "straight") s->kind = ScenarioSpec::Kind::straight;
    else if (name == "turn") s->kind = ScenarioSpec::Kind::turn;
    else if (name == "obstacle-field") s->kind = ScenarioSpec::Kind::obstacle_field;
    else p.at(*kind, "scenario kind must be \"straight\", \"turn\" or \"obstacle-field\"");
  } else {
    p.at(t.source(), "[scenario] needs kind = \"straight\", \"turn\" or \"obstacle-field\"");
  }
  s->length_m = positive(t, "length_m", s->length_m, p);
  if (const toml::node* turn = t.get("turn_deg")) {
    const auto x = number_of(*turn);
    if (!x || !(std::abs(*x) <= 180.0)) p.at(*turn, "turn_deg must be a number from -180 to 180");
    else s->turn_deg = *x;
  }
  s->coverage_percent = positive(t, "coverage_percent", s->coverage_percent, p);
  if (s->coverage_percent >= 50.0) p.at(*t.get("coverage_percent"), "coverage_percent must be below 50");
  if (const toml::node* radii = t.get("radius_m")) {
    const toml::array* a = radii->as_array();
    std::optional<double> r1, r2;
    if (a != nullptr && a->size() == 2) {
      r1 = number_of(*a->get(0));
      r2 = number_of(*a->get(1));
    }
    if (!r1 || !r2 || !(*r1 > 0.0) || !(*r2 >= *r1) || !std::isfinite(*r2)) p.at(*radii, "radius_m must be [R1, R2] with 0 < R1 <= R2");
    else {
      s->min_radius_m = *r1;
      s->max_radius_m = *r2;
    }
  }
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    if (k != "kind" && k != "length_m" && k != "turn_deg" && k != "coverage_percent" && k != "radius_m")
      p.at(node, "unknown scenario key '" + k + "' (kind, length_m, turn_deg, coverage_percent, radius_m)");
  }
}

void read_seeds(const toml::node& node, Problems& p, ExperimentSpec* spec) {
  auto whole = [](const toml::node& n) -> std::optional<long long> {
    if (auto i = n.value_exact<std::int64_t>(); i && *i >= 0) return *i;
    return std::nullopt;
  };
  if (const toml::array* a = node.as_array(); a != nullptr && !a->empty()) {
    for (const toml::node& s : *a) {
      if (const auto x = whole(s)) spec->seeds.push_back(*x);
      else p.at(s, "a seed must be a whole number >= 0");
    }
    return;
  }
  if (const toml::table* t = node.as_table()) {
    const toml::node* first = t->get("first");
    const toml::node* count = t->get("count");
    const long long f = first ? whole(*first).value_or(-1) : 1;
    const long long c = count ? whole(*count).value_or(0) : 0;
    if (f < 0) p.at(first ? *first : node, "seeds.first must be a whole number >= 0");
    if (c < 1) p.at(count ? *count : node, "seeds needs count, a whole number >= 1");
    if (f >= 0)
      for (long long k = 0; k < c; ++k) spec->seeds.push_back(f + k);
    return;
  }
  p.at(node, "seeds must be an array of seeds or { first = N, count = M }");
}

}  // namespace

bool read_experiment_spec(const std::string& path, ExperimentSpec* spec, std::string* error, bool* unreadable) {
  std::string text;
  std::string why;
  if (!support::read_file(path, &text, &why)) {
    if (unreadable) *unreadable = true;
    if (error) *error = "mlab: " + why + "\n";
    return false;
  }
  if (unreadable) *unreadable = false;
  Problems p(path, text);
  toml::parse_result parsed = toml::parse(text, path);
  if (!parsed) {
    p.at(parsed.error().source(), std::string(parsed.error().description()));
    if (error) *error = p.text();
    return false;
  }
  const toml::table& root = parsed.table();
  ExperimentSpec s;
  s.path = path;
  const fs::path base = fs::path(path).parent_path();
  s.name = fs::path(path).stem().string();
  if (const toml::node* n = root.get("name")) {
    if (auto v = n->value_exact<std::string>(); v && !v->empty()) s.name = *v;
    else p.at(*n, "name must be a non-empty string");
  }
  const toml::node* mission = root.get("mission");
  const toml::node* scenario = root.get("scenario");
  if (mission != nullptr) {
    const auto v = mission->value_exact<std::string>();
    std::error_code ec;
    if (!v) p.at(*mission, "mission must be the path of a CMDL script");
    else if (!fs::is_regular_file(base / *v, ec)) p.at(*mission, "no mission script '" + (base / *v).string() + "'");
    else s.mission = fs::absolute(base / *v).lexically_normal().string();
  }
  if (scenario != nullptr) {
    if (const toml::table* t = scenario->as_table()) {
      s.has_scenario = true;
      read_scenario(*t, p, &s.scenario);
    } else {
      p.at(*scenario, "scenario must be a table ([scenario])");
    }
  }
  if ((mission != nullptr) == (scenario != nullptr))
    p.at(mission ? mission->source() : root.source(), "the spec needs one of mission = \"PATH\" and [scenario]");
  if (const toml::node* f = root.get("factors")) {
    if (const toml::table* t = f->as_table()) read_factors(*t, base, p, &s);
    else p.at(*f, "factors must be a table ([factors])");
  }
  if (const toml::node* seeds = root.get("seeds")) read_seeds(*seeds, p, &s);
  else s.seeds = {1};
  if (const toml::node* m = root.get("metrics")) {
    const toml::array* a = m->as_array();
    if (a == nullptr || a->empty()) p.at(*m, "metrics must be a non-empty array of metric names");
    else
      for (const toml::node& name : *a) {
        const auto v = name.value_exact<std::string>();
        if (!v || find_metric(*v) == nullptr) p.at(name, "unknown metric" + (v ? " '" + *v + "'" : std::string()) + " (mlab score --list lists them)");
        else s.metrics.push_back(*v);
      }
  } else {
    for (const auto& metric : all_metrics()) s.metrics.emplace_back(metric.name);
  }
  s.max_mission_time_s = positive(root, "max_mission_time_s", s.max_mission_time_s, p);
  s.time_limit_s = positive(root, "time_limit_s", s.time_limit_s, p);
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "name" && k != "mission" && k != "scenario" && k != "factors" && k != "seeds" && k != "metrics" &&
        k != "max_mission_time_s" && k != "time_limit_s")
      p.at(node, "unknown key '" + k + "' (name, mission, scenario, factors, seeds, metrics, max_mission_time_s, "
                 "time_limit_s)");
  }
  if (p.any()) {
    if (error) *error = p.text();
    return false;
  }
  *spec = std::move(s);
  return true;
}

}  // namespace cohort::mlab
