#pragma once
/// `mlab send ACTION ...`: one operator action, in its words (docs/operator.md), to a
/// running mission that listens (`mlab run --listen`), over LCM; then the run's answer.

#include "cohort/runtime/lcm/team_key.hpp"

#include <iosfwd>
#include <string>

namespace cohort::mlab {

/// Exit status of `send_action`.
inline constexpr int kSendAccepted = 0;  ///< The run carried the action out.
inline constexpr int kSendRefused = 1;   ///< The run refused it, or no run answered in time.
inline constexpr int kSendUsage = 2;     ///< The words are no action, or LCM does not open.

struct SendOptions {
  std::string lcm_url;  ///< "" is LCM's default.
  double wait_s = 2.0;  ///< How long to wait for the run's answer (wall time); 0: do not wait.
  /// Sign the request with this team key (--team-key; docs/security.md): a run with a
  /// key takes no other. Null: unsigned. Must outlive the call.
  const runtime::lcm::TeamKey* team_key = nullptr;
};

/// Parses `words` (refused before anything is sent when they are no action: the
/// message on `err`, kSendUsage), publishes them on COHORT/MLAB/SEND, and waits for
/// the run's record of them on COHORT/MLAB/OPERATOR, which it prints on `out` as the
/// run printed it ("mlab: operator  t=... s  ..."). Returns kSendAccepted when the
/// run carried it out (or, with wait_s 0, once sent), kSendRefused when it refused
/// it (the reason on `err`) or nothing answered within `wait_s`.
int send_action(const std::string& words, const SendOptions& options, std::ostream& out, std::ostream& err);

}  // namespace cohort::mlab
