#include "corpus.hpp"

#include "cohort/runtime/params/parameter_store.hpp"
#include "cohort/runtime/params/personality.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace cohort::runtime;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Gains {
  double goal = 0.8, obstacle = 1.5, noise = 0.1, formation = 1.0;
  double dead = 5.0, controlled = 25.0;
};

ParameterStore store_for(Gains& g) {
  ParameterStore store;
  std::string error;
  REQUIRE(store.bind({"navigation_move_to_goal_gain", &g.goal, 0, 100, "", "move-to-goal gain"}, &error));
  REQUIRE(store.bind({"navigation_avoid_obstacle_gain", &g.obstacle, 0, 100, "", ""}, &error));
  REQUIRE(store.bind({"navigation_noise_gain", &g.noise, 0, 100, "", ""}, &error));
  REQUIRE(store.bind({"navigation_formation_gain", &g.formation, 0, 100, "", ""}, &error));
  REQUIRE(store.bind({"dead_zone_m", &g.dead, 0, 1000, "m", ""}, &error));
  REQUIRE(store.bind({"controlled_zone_m", &g.controlled, 0, 1000, "m", ""}, &error));
  store.add_validator([&g](std::string* e) {
    if (g.dead < g.controlled) return true;
    if (e) *e = "dead zone must be smaller than the controlled zone";
    return false;
  });
  return store;
}

// The format of MissionLab's personality_file, written here so the test does not
// depend on the corpus being present.
constexpr const char* kTwoSliders =
    "Number of sliders: 2\n"
    "\n"
    "title: Aggressiveness\n"
    "num_params: 2\n"
    "key: navigation_move_to_goal_gain\n"
    "base: 0.8\n"
    "inc: 1\n"
    "key: navigation_avoid_obstacle_gain\n"
    "base: 1.5\n"
    "inc: 0\n"
    "\n"
    "title: Wanderlust\n"
    "num_params: 2\n"
    "key: navigation_noise_gain\n"
    "base: 0.1\n"
    "inc: 1\n"
    "key: navigation_formation_gain\n"
    "base: 1.0\n"
    "inc: 0\n";

void check_two_sliders(const Personality& p) {
  REQUIRE(p.sliders.size() == 2);
  CHECK(p.sliders[0].title == "Aggressiveness");
  REQUIRE(p.sliders[0].parameters.size() == 2);
  CHECK(p.sliders[0].parameters[0].key == "navigation_move_to_goal_gain");
  CHECK(p.sliders[0].parameters[0].base == 0.8);
  CHECK(p.sliders[0].parameters[0].inc == 1.0);
  CHECK(p.sliders[0].parameters[1].key == "navigation_avoid_obstacle_gain");
  CHECK(p.sliders[0].parameters[1].inc == 0.0);
  CHECK(p.sliders[1].title == "Wanderlust");
  CHECK(p.sliders[1].parameters[1].key == "navigation_formation_gain");
  CHECK(p.sliders[1].parameters[1].base == 1.0);
}

std::string parse_error(const std::string& text) {
  Personality p;
  std::string error;
  CHECK_FALSE(parse_personality(text, "traits", &p, &error));
  return error;
}

}  // namespace

TEST_CASE("parameter store gets and sets bound parameters by key") {
  Gains g;
  ParameterStore store = store_for(g);
  CHECK(store.get("navigation_noise_gain") == 0.1);
  std::string error;
  CHECK(store.set("navigation_noise_gain", 0.25, &error));
  CHECK(g.noise == 0.25);
  CHECK_FALSE(store.get("no_such_key").has_value());
  REQUIRE(store.parameters().size() == 6);
  CHECK(store.parameters()[0].key == "controlled_zone_m");  // sorted
}

TEST_CASE("parameter store refuses unknown keys, out-of-range values and invalid configurations") {
  Gains g;
  ParameterStore store = store_for(g);
  std::string error;
  CHECK_FALSE(store.set("speed", 3, &error));
  CHECK(error == "unknown parameter speed");
  CHECK_FALSE(store.set("navigation_noise_gain", -1, &error));
  CHECK(error == "parameter navigation_noise_gain = -1: outside [0, 100]");
  CHECK(g.noise == 0.1);
  CHECK_FALSE(store.set("navigation_noise_gain", std::nan(""), &error));
  CHECK_FALSE(store.set("dead_zone_m", 25, &error));
  CHECK(error == "dead zone must be smaller than the controlled zone");
  CHECK(g.dead == 5.0);  // undone
  CHECK(store.set("dead_zone_m", 24.5, &error));
}

TEST_CASE("parameter store refuses bad bindings") {
  ParameterStore store;
  double x = 5, y = -1;
  std::string error;
  CHECK(store.bind({"x", &x, 0, 10, "", ""}, &error));
  CHECK_FALSE(store.bind({"x", &x, 0, 10, "", ""}, &error));
  CHECK(error == "parameter x: bound twice");
  CHECK_FALSE(store.bind({"y", &y, 0, 10, "", ""}, &error));
  CHECK(error == "parameter y = -1: outside [0, 10]");
  CHECK_FALSE(store.bind({"z", nullptr, 0, 10, "", ""}, &error));
  CHECK_FALSE(store.bind({"", &x, 0, 10, "", ""}, &error));
  CHECK_FALSE(store.bind({"w", &x, 10, 0, "", ""}, &error));
}

TEST_CASE("personality file in MissionLab's format parses") {
  Personality p;
  std::string error;
  REQUIRE(parse_personality(kTwoSliders, "personality_file", &p, &error));
  check_two_sliders(p);
  CHECK(p.find("aggressiveness") == &p.sliders[0]);
  CHECK(p.find("Timidity") == nullptr);
}

TEST_CASE("the corpus personality file parses unmodified") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const std::string path = (*corpus / "mlab-2.0_demos/personality_file").string();
  const std::string text = read_file(path);
  REQUIRE_FALSE(text.empty());
  Personality p;
  std::string error;
  REQUIRE(parse_personality(text, path, &p, &error));
  check_two_sliders(p);
}

TEST_CASE("slider moves only the parameters whose inc says so, around the base at the middle") {
  SliderParameter moving{"k", 0.8, 1};
  SliderParameter fixed{"k", 1.5, 0};
  CHECK(slider_value(moving, 0.5) == Approx(0.8));
  CHECK(slider_value(moving, 1.0) == Approx(1.6));
  CHECK(slider_value(moving, 0.0) == Approx(0.0));
  CHECK(slider_value(moving, 0.75) == Approx(1.2));
  CHECK(slider_value(moving, 7.0) == Approx(1.6));  // clamped
  CHECK(slider_value(fixed, 1.0) == Approx(1.5));
  CHECK(slider_value(SliderParameter{"k", 2, -1}, 1.0) == Approx(0.0));
}

TEST_CASE("a declared trait's slider is at its base at its default position, which need not be the middle") {
  SliderParameter moving{"k", 0.8, 1};
  CHECK(slider_value(moving, 0.25, 0.25) == Approx(0.8));
  CHECK(slider_value(moving, 0.75, 0.25) == Approx(1.6));
  CHECK(slider_value(moving, 0.0, 0.25) == Approx(0.4));
  CHECK(slider_value(moving, 0.9) == slider_value(moving, 0.9, 0.5));  // a file's slider: the middle
}

TEST_CASE("a personality file's traits win over a robot's declared traits of the same title") {
  Personality file, declared;
  file.sliders.push_back({"Aggressiveness", {{"a", 1, 1}}, 0.5});
  declared.sliders.push_back({"aggressiveness", {{"b", 2, 1}}, 0.5});
  declared.sliders.push_back({"Boldness", {{"c", 3, 1}}, 0.25});
  const Personality merged = merge_personalities(file, declared);
  REQUIRE(merged.sliders.size() == 2);
  CHECK(merged.sliders[0].parameters[0].key == "a");
  CHECK(merged.sliders[1].title == "Boldness");
  CHECK(merged.sliders[1].default_position == 0.25);
}

TEST_CASE("applying a slider sets every parameter it drives in the store") {
  Personality p;
  std::string error;
  REQUIRE(parse_personality(kTwoSliders, "personality_file", &p, &error));
  Gains g;
  ParameterStore store = store_for(g);
  REQUIRE(apply_slider(p, "Aggressiveness", 1.0, store, &error));
  CHECK(g.goal == Approx(1.6));
  CHECK(g.obstacle == Approx(1.5));
  REQUIRE(apply_slider(p, "Wanderlust", 0.25, store, &error));
  CHECK(g.noise == Approx(0.05));
  CHECK(g.formation == Approx(1.0));
  CHECK_FALSE(apply_slider(p, "Timidity", 0.5, store, &error));
  CHECK(error == "unknown personality slider 'Timidity'");
}

TEST_CASE("applying a slider is all or nothing") {
  Personality p;
  std::string error;
  REQUIRE(parse_personality("Number of sliders: 1\ntitle: T\nnum_params: 2\n"
                            "key: navigation_noise_gain\nbase: 1\ninc: 1\n"
                            "key: dead_zone_m\nbase: 20\ninc: 1\n",
                            "f", &p, &error));
  Gains g;
  ParameterStore store = store_for(g);
  // At 1.0 the noise gain would become 2 and the dead zone 40 > controlled 25.
  CHECK_FALSE(apply_slider(p, "T", 1.0, store, &error));
  CHECK(error == "slider 'T': dead zone must be smaller than the controlled zone");
  CHECK(g.noise == 0.1);
  CHECK(g.dead == 5.0);
  REQUIRE(parse_personality("Number of sliders: 1\ntitle: T\nnum_params: 1\nkey: nope\nbase: 1\ninc: 1\n", "f", &p,
                            &error));
  CHECK_FALSE(apply_slider(p, "T", 1.0, store, &error));
  CHECK(error == "slider 'T' drives unknown parameter nope");
}

TEST_CASE("personality errors name the file, line and column with the line and a caret") {
  CHECK(parse_error("Number of sliders: two\n") ==
        "traits:1:20: error: 'two' is not a number\n"
        "Number of sliders: two\n"
        "                   ^\n");
  CHECK(parse_error("Number of sliders: 1\n\ntitel: Aggressiveness\n") ==
        "traits:3:1: error: expected 'title:' for slider 1 of 1, found 'titel'\n"
        "titel: Aggressiveness\n"
        "^\n");
  CHECK(parse_error("Number of sliders: 1\ntitle: A\nnum_params: 1\nkey: k\nbase: 0.8\n") ==
        "traits:5:10: error: file ends where 'inc:' was expected for parameter 1 of slider 'A'\n"
        "base: 0.8\n"
        "         ^\n");
  CHECK(parse_error("Number of sliders: 1\ntitle: A\nnum_params: 1.5\n") ==
        "traits:3:13: error: '1.5' is not a count (a whole number from 0)\n"
        "num_params: 1.5\n"
        "            ^\n");
  CHECK(parse_error("Number of sliders: 0\ntitle: A\n") ==
        "traits:2:1: error: unexpected 'title' after the 0 slider(s) the file announces\n"
        "title: A\n"
        "^\n");
  CHECK(parse_error("  just words\n") ==
        "traits:1:3: error: expected 'name: value'\n"
        "  just words\n"
        "  ^\n");
  CHECK(parse_error("Number of sliders: 2\ntitle: A\nnum_params: 0\ntitle: a\n") ==
        "traits:4:8: error: slider 'a' is defined twice\n"
        "title: a\n"
        "       ^\n");
  CHECK(parse_error("") == "traits:1:1: error: file ends where 'Number of sliders:' was expected at the start of a personality file\n");
}
