#pragma once
// An LCM URL of the test process's own: one machine may run several builds' tests at
// once, and a fixed port would mix their robots. `n` tells one test's buses apart.
// Ports 20000..39999: below the ones mlab picks for a run of its own (40000..59999).

#include <unistd.h>

#include <string>

namespace cohort::hw::test {

inline std::string own_lcm_url(int n) {
  return "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() % 2000) * 10 + n) + "?ttl=0";
}

}  // namespace cohort::hw::test
