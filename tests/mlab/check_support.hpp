#pragma once
// `mlab check` (check_mission) run into strings, for the CMDL tests.

#include "cohort/mlab/tools/check_mission.hpp"

#include <sstream>
#include <string>

namespace cohort::mlab::test {

struct Checked {
  int status = 0;
  std::string out, err;
};

inline Checked check(const std::string& path) {
  std::ostringstream out, err;
  Checked c;
  c.status = tools::check_mission(path, out, err);
  c.out = out.str();
  c.err = err.str();
  return c;
}

}  // namespace cohort::mlab::test
