// operator_check SCRIPT.op: `mlab check MISSION --operator SCRIPT.op` as the operator
// golden tests run it (operator_check_support.hpp), for scripts/regen-operator-golden.
// Run inside testdata/operator.

#include "operator_check_support.hpp"

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: operator_check SCRIPT.op\n";
    return 2;
  }
  const auto c = cohort::mlab::test::check_operator_file(argv[1]);
  std::cout << c.out;
  std::cerr << c.err;
  return c.status;
}
