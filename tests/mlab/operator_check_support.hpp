#pragma once
// `mlab check MISSION --operator FILE` (check_mission) run into strings, for the
// operator golden tests and scripts/regen-operator-golden: the mission is
// testdata/operator/mission.cmdl, or the one the script's first line names
// ("# mission: bare/mission.cmdl"), and the robots' keys and traits are the scouts'.

#include "cohort/mlab/tools/check_mission.hpp"
#include "scouts.hpp"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cohort::mlab::test {

struct OperatorChecked {
  int status = 0;
  std::string out, err;
};

// The scouts' parameter keys and declared traits, as mlab knows them for the default robot.
inline void scout_keys(tools::CheckOptions* options) {
  std::string error;
  auto controller = generated::scout::make_controller(1, &error);
  for (const auto& p : controller->parameters().parameters()) options->parameter_keys.push_back(p.key);
  for (const auto& s : controller->personality().sliders) options->robot_traits.push_back(s.title);
}

// The mission a golden operator script is checked against (paths relative to testdata/operator).
inline std::string mission_of(const std::string& script) {
  std::ifstream in(script);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# mission: ";
  return first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : "mission.cmdl";
}

inline OperatorChecked check_operator_file(const std::string& script) {
  tools::CheckOptions options;
  options.operator_path = script;
  scout_keys(&options);
  std::ostringstream out, err;
  OperatorChecked c;
  c.status = tools::check_mission(mission_of(script), out, err, options);
  c.out = out.str();
  c.err = err.str();
  return c;
}

}  // namespace cohort::mlab::test
