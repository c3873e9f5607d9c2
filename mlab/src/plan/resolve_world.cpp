// SET and CREATE-OBSTACLES: the world the mission runs in.

#include "builder.hpp"
#include "cmdl/keywords.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/parse_number.hpp"

#include <map>
#include <optional>
#include <variant>

namespace cohort::mlab::plan {
namespace {

// The settings mlab knows but does not carry out yet, and why.
std::optional<std::string_view> not_carried_out(std::string_view name) {
  if (name == "HIGHLIGHT-REPELLING-OBSTACLES") return "mlab's pictures do not highlight repelling obstacles";
  if (name == "SCALE-ROBOTS") return "mlab draws every robot at its own size";
  return std::nullopt;
}

class WorldReader {
 public:
  explicit WorldReader(Builder& b) : b_(b), world_(b.plan.world) {}

  void set(const cmdl::Set& s) {
    const std::string name = support::upper_text(s.name.text);
    const auto [first, inserted] = lines_.try_emplace(name, s.where.line);
    if (!inserted)
      b_.report(
          kinds::setting_repeated, s.where,
          "SET " + name + " is given again (first at line " + std::to_string(first->second) + "); the last one counts");
    if (name == "OBSTACLE-COVERAGE") {
      if (auto v = number(s, name)) {
        if (*v < 0.0 || *v > 100.0) return bad(s, name, "between 0 and 100 (percent)");
        world_.obstacle_coverage_percent = *v;
        coverage_ = &s;
      }
    } else if (name == "MIN-OBSTACLE-RADIUS" || name == "MAX-OBSTACLE-RADIUS") {
      if (auto v = number(s, name)) {
        if (*v <= 0.0) return bad(s, name, "positive");
        (name[1] == 'I' ? world_.min_obstacle_radius_m : world_.max_obstacle_radius_m) = *v;
        radius_ = &s;
      }
    } else if (name == "SEED") {
      seed(s);
    } else if (name == "SHOW-TRAILS") {
      switch_value(s, name, &world_.show_trails);
    } else if (name == "CYCLE-DURATION" || name == "ROBOT-LENGTH") {
      if (auto v = number(s, name)) {
        if (*v <= 0.0) return bad(s, name, "positive");
        (name == "CYCLE-DURATION" ? world_.cycle_duration_s : world_.robot_length_m) = *v;
      }
    } else if (const auto why = not_carried_out(name)) {
      b_.report(kinds::setting_ignored, s.where, "SET " + name + " is not carried out yet: " + std::string(*why));
    } else {
      b_.report(kinds::unknown_setting, s.where, "SET " + name + " is not a setting mlab knows; it has no effect");
    }
  }

  void create(const cmdl::CreateObstacles& c) {
    world_.create_obstacles = true;
    if (create_ == nullptr) create_ = &c;
  }

  // What the settings say together.
  void finish() {
    if (radius_ != nullptr && world_.min_obstacle_radius_m > world_.max_obstacle_radius_m)
      b_.report(kinds::min_above_max, radius_->where,
                "MIN-OBSTACLE-RADIUS " + support::shortest_number(world_.min_obstacle_radius_m) +
                    " is larger than MAX-OBSTACLE-RADIUS " + support::shortest_number(world_.max_obstacle_radius_m));
    if (coverage_ != nullptr && world_.obstacle_coverage_percent > 0.0 && !world_.create_obstacles)
      b_.report(kinds::coverage_without_create, coverage_->where,
                "SET OBSTACLE-COVERAGE without CREATE-OBSTACLES: no random obstacles are created");
    if (create_ != nullptr && world_.obstacle_coverage_percent == 0.0)
      b_.report(kinds::create_without_coverage, create_->where,
                "CREATE-OBSTACLES with no OBSTACLE-COVERAGE above 0 percent creates no obstacles");
  }

 private:
  // The setting's value as a number; reported and none when missing or not a number.
  std::optional<double> number(const cmdl::Set& s, const std::string& name) {
    if (!s.value) {
      b_.report(kinds::setting_needs_value, s.where, "SET " + name + " needs a value: SET " + name + " number");
      return std::nullopt;
    }
    if (!s.value->number) {
      b_.report(kinds::setting_needs_number, s.value->word.where,
                "SET " + name + " takes a number, found '" + s.value->word.text + "'");
      return std::nullopt;
    }
    return s.value->number;
  }

  void bad(const cmdl::Set& s, const std::string& name, std::string_view range) {
    b_.report(kinds::bad_value, s.value->word.where,
              name + " must be " + std::string(range) + ", found " + s.value->word.text);
  }

  // SEED: a whole number, read from its text so that a 64-bit seed keeps every digit.
  void seed(const cmdl::Set& s) {
    if (!number(s, "SEED")) return;
    const std::string& text = s.value->word.text;
    std::uint64_t v = 0;
    if (!support::parse_whole_number(text, &v, support::PlusSign::refused))
      return bad(s, "SEED", "a whole number from 0 to 18446744073709551615");
    world_.seed = v;
    world_.seed_set = true;
  }

  // ON or OFF; the name alone means ON.
  void switch_value(const cmdl::Set& s, const std::string& name, bool* target) {
    if (!s.value) {
      *target = true;
      return;
    }
    const std::string v = support::upper_text(s.value->word.text);
    if (v != "ON" && v != "OFF") {
      b_.report(kinds::bad_switch, s.value->word.where,
                "SET " + name + " takes ON or OFF, found '" + s.value->word.text + "'");
      return;
    }
    *target = v == "ON";
  }

  Builder& b_;
  WorldSettings& world_;
  std::map<std::string, int> lines_;  // Setting -> line of its first SET.
  const cmdl::Set* coverage_ = nullptr;
  const cmdl::Set* radius_ = nullptr;
  const cmdl::CreateObstacles* create_ = nullptr;
};

}  // namespace

void resolve_world(Builder& b) {
  WorldReader world(b);
  for (const auto& statement : b.script.statements) {
    if (const auto* s = std::get_if<cmdl::Set>(&statement)) world.set(*s);
    if (const auto* c = std::get_if<cmdl::CreateObstacles>(&statement)) world.create(*c);
  }
  world.finish();
}

}  // namespace cohort::mlab::plan
