#pragma once
/// The LCM a run puts its own robot processes on when no --lcm-url is given, so that
/// any number of runs share a machine without hearing each other (two `mlab run`s on
/// LCM's one default URL answered each other's robots).

#include <string>

namespace cohort::mlab {

/// udpm://239.255.76.67:PORT?ttl=0 (LCM's group, kept on this machine) where no socket
/// of this machine holds PORT nor the `robots` ports above it, the links of robots 0 ..
/// robots-1 (lcmtypes::robot_link_url): the first such PORT from a place the pid `pid`
/// picks in 40000..59999. The ports are what keep runs apart: Linux hands a socket
/// bound to a port the datagrams of every group joined on it, so a group of its own
/// would not be enough.
std::string own_lcm_url(long pid, int robots);

}  // namespace cohort::mlab
