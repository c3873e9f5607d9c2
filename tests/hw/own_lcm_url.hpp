#pragma once
// An LCM URL of the test process's own: one machine may run several builds' tests at
// once, and a fixed port would mix their robots. `n` tells one test's buses apart.

#include <unistd.h>

#include <string>

namespace cohort::hw::test {

inline std::string own_lcm_url(int n) {
  return "udpm://239.255.76.67:" + std::to_string(20000 + (getpid() % 4000) * 10 + n) + "?ttl=0";
}

}  // namespace cohort::hw::test
