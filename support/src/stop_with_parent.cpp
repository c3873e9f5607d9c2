#include "cohort/support/stop_with_parent.hpp"

#include <csignal>
#include <cstdlib>
#include <string>

#if defined(__linux__)
#include <sys/prctl.h>
#include <unistd.h>
#endif

namespace cohort::support {

bool stop_with_parent(int signal) {
#if defined(__linux__)
  const char* named = std::getenv(kParentPidVariable);
  if (named == nullptr || *named == '\0') return false;
  char* end = nullptr;
  const long pid = std::strtol(named, &end, 10);
  if (end == named || *end != '\0' || pid <= 1) return false;
  if (::prctl(PR_SET_PDEATHSIG, signal) != 0) return false;
  // The parent may have died between starting this process and the prctl: then this
  // process was already handed to another (init or a subreaper) and no signal comes.
  if (static_cast<long>(::getppid()) != pid) std::raise(signal);
  return true;
#else
  (void)signal;
  return false;
#endif
}

}  // namespace cohort::support
