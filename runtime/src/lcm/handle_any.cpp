#include "cohort/runtime/lcm/handle_any.hpp"

#include <lcm/lcm-cpp.hpp>
#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <vector>

namespace cohort::runtime::lcm {

int handle_any(std::span<::lcm::LCM* const> buses, int timeout_ms, exec::TaskFn after) {
  // Kept between calls: a steady stream of calls does not allocate.
  thread_local std::vector<pollfd> fds;
  thread_local std::vector<::lcm::LCM*> distinct;
  fds.clear();
  distinct.clear();
  for (::lcm::LCM* bus : buses) {
    if (std::find(distinct.begin(), distinct.end(), bus) != distinct.end()) continue;
    distinct.push_back(bus);
    fds.push_back({bus->getFileno(), POLLIN, 0});
  }
  if (::poll(fds.data(), static_cast<nfds_t>(fds.size()), timeout_ms) < 0) return errno == EINTR ? 0 : -1;
  int handled = 0;
  for (std::size_t i = 0; i < fds.size(); ++i) {
    if ((fds[i].revents & POLLIN) == 0) continue;
    while (distinct[i]->handleTimeout(0) > 0) {
      ++handled;
      if (!after.empty()) after();
    }
  }
  return handled;
}

}  // namespace cohort::runtime::lcm
