#pragma once
// Whether this is a CI run, for the tests that skip where they cannot run (no corpus,
// no root): under CI they fail instead, so CI always runs them.

#include <cstdlib>
#include <string_view>

namespace cohort::test {

// True when the environment says this is a CI run: CI=true (or 1), as CI services set it.
inline bool running_in_ci() {
  const char* ci = std::getenv("CI");
  if (ci == nullptr) return false;
  const std::string_view v(ci);
  return v == "true" || v == "TRUE" || v == "True" || v == "1";
}

}  // namespace cohort::test
