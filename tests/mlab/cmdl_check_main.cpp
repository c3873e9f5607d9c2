// cmdl_check FILE: `mlab check` on its own (check_mission), without the robots mlab
// links; scripts/regen-cmdl-golden uses it to rewrite the golden expectations.

#include "cohort/mlab/tools/check_mission.hpp"

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: cmdl_check MISSION\n";
    return 2;
  }
  return cohort::mlab::tools::check_mission(argv[1], std::cout, std::cerr);
}
