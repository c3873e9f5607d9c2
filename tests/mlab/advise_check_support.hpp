#pragma once
// `mlab advise` as the rule-base golden tests run it (tests/mlab/testdata/rules): the
// demo mission (missions/dogleg) advised with a rule file of the folder, named bare,
// from inside the folder, so that the expected output names files as a user sees them.

#include "cohort/mlab/tools/advise_mission.hpp"

#include <sstream>
#include <string>

namespace cohort::mlab::test {

// The mission, from inside testdata/rules.
inline constexpr const char* kAdvisedMission = "../../../../missions/dogleg";

struct Advised {
  int status = -1;
  std::string out, err;
};

// Run inside testdata/rules.
inline Advised advise_with(const std::string& rules) {
  std::ostringstream out, err;
  tools::AdviseOptions options;
  options.rules_path = rules;
  Advised a;
  a.status = tools::advise_mission(kAdvisedMission, out, err, options);
  a.out = out.str();
  a.err = err.str();
  return a;
}

}  // namespace cohort::mlab::test
