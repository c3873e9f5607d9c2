// advise_check RULES: `mlab advise missions/dogleg --rules RULES` as the rule-base golden
// tests run it (advise_check_support.hpp), for scripts/regen-rules-golden. Run inside
// testdata/rules.

#include "advise_check_support.hpp"

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: advise_check RULES\n";
    return 2;
  }
  const auto a = cohort::mlab::test::advise_with(argv[1]);
  std::cout << a.out;
  std::cerr << a.err;
  return a.status;
}
