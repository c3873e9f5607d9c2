// The Formation Expert (mlab advise): what it measures of a leg, how the rules are
// evaluated, --apply's script passing `mlab check` and running, and every corpus
// mission advised without error.

#include "child_process.hpp"
#include "corpus.hpp"

#include "cohort/mlab/advise/leg.hpp"
#include "cohort/mlab/advise/rule_base.hpp"
#include "cohort/mlab/cmdl/parser.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/make_plan.hpp"
#include "cohort/mlab/tools/advise_mission.hpp"
#include "cohort/mlab/tools/check_mission.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/read_file.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using namespace cohort::mlab;
using Catch::Matchers::Contains;

namespace {

const std::string kMissions = std::string(COHORT_MISSIONS_DIR) + "/";
const std::string kRules = std::string(COHORT_RULES_DIR) + "/formation.rules";

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cohort_advise_" + name + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

// A plan made from `script`, its overlay served from `overlay`.
Plan plan_of(const std::string& script, const std::string& overlay) {
  cohort::support::Diagnostics diags;
  cmdl::Script parsed;
  REQUIRE(cmdl::parse_script(script, "t.cmdl", &parsed, diags));
  PlanOptions options;
  options.read_file = [&](const std::string&, std::string* text, std::string*) {
    *text = overlay;
    return true;
  };
  Plan plan;
  INFO(diags.render());
  REQUIRE(make_plan(parsed, options, &plan, diags));
  return plan;
}

struct Result {
  int status = -1;
  std::string out, err;
};

Result advised(const std::string& mission, const tools::AdviseOptions& options) {
  std::ostringstream out, err;
  Result r;
  r.status = tools::advise_mission(mission, out, err, options);
  r.out = out.str();
  r.err = err.str();
  return r;
}

}  // namespace

TEST_CASE("a leg's length, turn, narrowest passage and density come from its path and the overlay's obstacles") {
  // Two robots (corridor 2 * 50 / 2 = 50 m each side) east 100 m between two boulders
  // 60 m apart (centre to centre), then north.
  const Plan plan = plan_of("OVERLAY t.ovl\nUNIT <pair> ROBOT ROBOT\nCOMMAND LIST:\n"
                            "0. UNIT pair START PP-A 0 10\n1. UNIT pair MOVETO PP-B\n2. UNIT pair MOVETO PP-C\n",
                            "MISSION-AREA 300 300\nCONTROL MEASURES:\nPP A 0 100\nPP B 100 100\nPP C 100 200\n"
                            "OBSTACLE 30 130 10\nOBSTACLE 30 70 10\n");
  std::vector<advise::Leg> legs;
  std::string error;
  REQUIRE(advise::analyse_legs(plan, {}, &legs, &error));
  REQUIRE(legs.size() == 2);
  const auto& f = legs[0].facts;
  CHECK(f.length_m == Approx(100.0));
  CHECK(f.turn_deg == Approx(90.0));
  CHECK(f.team_size == 2);
  CHECK(f.spacing_m == Approx(50.0));
  CHECK(f.corridor_half_width_m == Approx(50.0));
  // Abeam the boulders: free from -20 to 20 between them (40 m), 10 m outside each.
  CHECK(f.narrowest_m == Approx(40.0).margin(1e-6));
  // Two circles of 314 m2 in a corridor of 100 m by 100 m.
  CHECK(f.density == Approx(6.28).margin(0.1));
  CHECK(f.architecture == advise::Architecture::aura);
  CHECK(f.dead_zone_m == Approx(5.0));
  CHECK(f.controlled_zone_m == Approx(25.0));
  // The last leg turns into nothing; its corridor is clear.
  CHECK(legs[1].facts.turn_deg == Approx(0.0));
  CHECK(legs[1].facts.narrowest_m == Approx(100.0));
  CHECK(legs[1].facts.density == Approx(0.0));
}

TEST_CASE("a HUMMER unit is ugv, with its spacing and zones from its NEW-ROBOT keys") {
  const Plan plan = plan_of("OVERLAY t.ovl\nNEW-ROBOT h \"hummer_platoon\" ( robot_type = HUMMER, formation_spacing = 25, "
                            "formation_dead_zone = 3 )\nUNIT <u> h h h\nCOMMAND LIST:\n0. UNIT u START PP-A 0 10\n"
                            "1. UNIT u MOVETO PP-B FORMATION Column\n",
                            "MISSION-AREA 300 300\nCONTROL MEASURES:\nPP A 0 100\nPP B 200 100\n");
  std::vector<advise::Leg> legs;
  std::string error;
  REQUIRE(advise::analyse_legs(plan, {}, &legs, &error));
  REQUIRE(legs.size() == 1);
  CHECK(legs[0].facts.architecture == advise::Architecture::ugv);
  CHECK(legs[0].facts.spacing_m == Approx(25.0));
  CHECK(legs[0].facts.dead_zone_m == Approx(3.0));
  CHECK(legs[0].facts.controlled_zone_m == Approx(10.0));
  CHECK(legs[0].facts.formation == cohort::runtime::FormationShape::column);
  CHECK(legs[0].facts.corridor_half_width_m == Approx(37.5));
}

TEST_CASE("rule expressions evaluate with C++'s arithmetic and precedence, conditions as 1 and 0") {
  cohort::support::Diagnostics diags;
  advise::RuleBase base;
  REQUIRE(advise::parse_rule_base("rule a: when 1 + 2 * 3 == 7 and not (length_m < 10) or architecture is ugv\n"
                                  "  recommend spacing_m min(length_m / 4, -(-3)) + max(1, team_size) because \"x\"\n",
                                  "t.rules", &base, diags));
  const double keys[6] = {40, 0, 0, 0, 4, 50};  // length_m 40, team_size 4
  const auto& rule = base.rules.at(0);
  CHECK(advise::evaluate(base, rule.when, keys, advise::Architecture::aura) == 1.0);
  CHECK(advise::evaluate(base, rule.recommendations.at(0).value, keys, advise::Architecture::aura) == 7.0);
  const double short_leg[6] = {5, 0, 0, 0, 4, 50};
  CHECK(advise::evaluate(base, rule.when, short_leg, advise::Architecture::aura) == 0.0);
  CHECK(advise::evaluate(base, rule.when, short_leg, advise::Architecture::ugv) == 1.0);
}

TEST_CASE("mlab advise --apply writes the demo mission with the advice, and the result passes mlab check and runs") {
  const fs::path dir = temp_dir("dogleg");
  tools::AdviseOptions options;
  options.rules_path = kRules;
  options.apply_path = (dir / "dogleg").string();
  const Result r = advised(kMissions + "dogleg", options);
  INFO(r.err);
  REQUIRE(r.status == tools::kAdviseOk);
  CHECK_THAT(r.out, Contains("mlab advise: wrote " + options.apply_path));
  std::string text, why;
  REQUIRE(cohort::support::read_file(options.apply_path, &text, &why));
  // A column through the field on every leg; the zones the scouts have already are
  // not written again.
  CHECK_THAT(text, Contains("-- mlab advise: scouts: formation Column (rule narrow_passage)\n"
                            " 1. UNIT scouts MOVETO PP-Bend FORMATION Column\n"));
  CHECK_THAT(text, Contains("\n 2. UNIT scouts MOVETO PP-Saddle FORMATION Column\n"));
  CHECK_THAT(text, Contains(" 3. UNIT scouts MOVETO OBJ-Summit FORMATION Column\n"));
  CHECK_THAT(text, !Contains("NEW-ROBOT"));
  // The rest as it was; the overlay from the mission's folder.
  CHECK_THAT(text, Contains("SET SEED 2718"));
  CHECK_THAT(text, Contains("OVERLAY \"" + fs::weakly_canonical(kMissions + "dogleg.ovl").string() + "\""));

  std::ostringstream out, err;
  CHECK(tools::check_mission(options.apply_path, out, err) == tools::kCheckOk);
  CHECK(err.str().empty());

  const std::string log = (dir / "run.txt").string();
  cohort::test::ChildProcess run({MLAB_PATH, "run", "--inproc", "--quiet", options.apply_path}, log);
  const int status = run.wait(std::chrono::seconds(600));
  INFO(run.output());
  CHECK(status == 0);
  CHECK_THAT(run.output(), Contains("completed: 6 of 6 steps"));
  fs::remove_all(dir);
}

TEST_CASE("mlab advise --apply gives the built-in ROBOT's robots a NEW-ROBOT of their own for advised parameters") {
  const fs::path dir = temp_dir("robot");
  const fs::path rules = dir / "closer.rules";
  {
    std::ofstream(rules) << "rule closer: recommend spacing_m 30 because \"closer\"\n";
  }
  tools::AdviseOptions options;
  options.rules_path = rules.string();
  options.apply_path = (dir / "dogleg").string();
  const Result r = advised(kMissions + "dogleg", options);
  INFO(r.err);
  REQUIRE(r.status == tools::kAdviseOk);
  std::string text, why;
  REQUIRE(cohort::support::read_file(options.apply_path, &text, &why));
  // ROBOT cannot carry parameters: a kind of its own does, and the unit names it.
  CHECK_THAT(text, Contains("NEW-ROBOT advised-robot \"mlab-2.0-robot\" ( formation_spacing = 30 )\n"
                            "UNIT <scouts> (<scouts-1> advised-robot advised-robot) (<scouts-2> advised-robot "
                            "advised-robot)"));
  CHECK_THAT(text, Contains("-- mlab advise: the robots of ROBOT get formation_spacing = 30 for the whole run"));
  std::ostringstream out, err;
  CHECK(tools::check_mission(options.apply_path, out, err) == tools::kCheckOk);
  Plan plan;
  cohort::support::Diagnostics diags;
  REQUIRE(load_plan(options.apply_path, &plan, diags));
  REQUIRE(plan.robots.size() == 4);
  CHECK(plan.robots[0].name == "scouts-1-1");
  CHECK(plan.kinds.at(plan.robots[0].kind).parameters ==
        std::vector<std::pair<std::string, double>>{{"formation_spacing", 30.0}});
  fs::remove_all(dir);
}

TEST_CASE("mlab advise --apply sets a declared NEW-ROBOT's parameters in place and adds the missing ones") {
  const fs::path dir = temp_dir("hummers");
  // A rule base that closes the Hummers up and widens their zones.
  const fs::path rules = dir / "close.rules";
  {
    std::ofstream(rules) << "rule close: recommend spacing_m 15, dead_zone_m 3, controlled_zone_m 12, formation line\n"
                            "  because \"closer\"\n";
  }
  tools::AdviseOptions options;
  options.rules_path = rules.string();
  options.apply_path = (dir / "hummer_democ").string();
  const Result r = advised(kMissions + "hummer_democ", options);
  INFO(r.err);
  REQUIRE(r.status == tools::kAdviseOk);
  std::string text, why;
  REQUIRE(cohort::support::read_file(options.apply_path, &text, &why));
  CHECK_THAT(text, Contains("( robot_type = HUMMER, formation_spacing = 15, formation_slop = 10, "
                            "formation_dead_zone = 3, formation_controlled_zone = 12 )"));
  CHECK_THAT(text, Contains("MOVETO Column-End FORMATION Line"));
  CHECK_THAT(text, Contains("MOVETO Wedge-End FORMATION Line"));
  std::ostringstream out, err;
  CHECK(tools::check_mission(options.apply_path, out, err) == tools::kCheckOk);
  fs::remove_all(dir);
}

TEST_CASE("mlab advise --apply keeps a later command's own formation where the advice would carry over into it") {
  const fs::path dir = temp_dir("carry");
  const fs::path rules = dir / "first.rules";
  {
    std::ofstream(rules) << "rule first: when length_m > 600 recommend formation diamond because \"long\"\n";
  }
  tools::AdviseOptions options;
  options.rules_path = rules.string();
  options.apply_path = (dir / "dogleg").string();
  REQUIRE(advised(kMissions + "dogleg", options).status == tools::kAdviseOk);
  Plan before, after;
  cohort::support::Diagnostics diags;
  REQUIRE(load_plan(kMissions + "dogleg", &before, diags));
  REQUIRE(load_plan(options.apply_path, &after, diags));
  REQUIRE(before.steps.size() == after.steps.size());
  // Only the long first leg (PP-Bend, 760 m) changes; the others keep theirs.
  CHECK(after.steps[1].commands[0].formation == cohort::runtime::FormationShape::diamond);
  for (std::size_t s = 2; s < before.steps.size(); ++s)
    for (std::size_t c = 0; c < before.steps[s].commands.size(); ++c)
      CHECK(after.steps[s].commands[c].formation == before.steps[s].commands[c].formation);
  fs::remove_all(dir);
}

TEST_CASE("mlab advise --json gives every leg's facts and advice") {
  tools::AdviseOptions options;
  options.rules_path = kRules;
  options.json = true;
  const Result r = advised(kMissions + "dogleg", options);
  REQUIRE(r.status == tools::kAdviseOk);
  CHECK_THAT(r.out, Contains("\"legs\": ["));
  CHECK_THAT(r.out, Contains("\"narrowest_m\":"));
  CHECK_THAT(r.out, Contains("\"rule\": \"zones_follow_spacing\""));
}

// Every mission of the corpus (the extension-less scripts of mlab-2.0_demos and the
// usability tasks' examples), advised with the shipped rules, and --apply's script
// passing mlab check.
TEST_CASE("mlab advise prints advice for every corpus mission without an error, and --apply's script checks") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  std::vector<fs::path> missions;
  for (const auto& e : fs::directory_iterator(*corpus / "mlab-2.0_demos")) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && !e.path().has_extension() && name != "README" && name != "personality_file")
      missions.push_back(e.path());
  }
  for (const auto& e : fs::recursive_directory_iterator(*corpus / "usability_demos-1997"))
    if (e.is_regular_file() && e.path().filename() == "example") missions.push_back(e.path());
  std::sort(missions.begin(), missions.end());
  REQUIRE(missions.size() >= 15);
  const fs::path dir = temp_dir("corpus");
  for (const auto& m : missions) {
    INFO(m.string());
    tools::AdviseOptions options;
    options.rules_path = kRules;
    const Result r = advised(m.string(), options);
    INFO(r.err);
    CHECK(r.status == tools::kAdviseOk);
    CHECK(r.err.find(": error:") == std::string::npos);
    CHECK_THAT(r.out, Contains("mlab advise: " + m.string()));
    // And the advised script is a valid mission.
    options.apply_path = (dir / ("advised_" + std::to_string(&m - missions.data()))).string();
    REQUIRE(advised(m.string(), options).status == tools::kAdviseOk);
    std::ostringstream out, err;
    CHECK(tools::check_mission(options.apply_path, out, err) == tools::kCheckOk);
    CHECK(err.str().find(": error:") == std::string::npos);
  }
  fs::remove_all(dir);
}
