// odl_check FILE.ovl: the overlay checker on its own, as `simserver --check` runs it;
// tests/sim/testdata/odl/regenerate.sh uses it to rewrite the golden expectations.

#include "cohort/odl/check_overlay.hpp"

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: odl_check FILE.ovl\n";
    return 2;
  }
  return cohort::odl::check_overlay(argv[1], std::cout, std::cerr);
}
