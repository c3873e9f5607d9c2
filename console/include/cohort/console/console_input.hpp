#pragma once
/// The web console as one of a run's operator inputs: the actions its pages send, in
/// the order they came, each with its origin ("console 127.0.0.1:53012 #7": the
/// page's address and its number for the request), and those whose words are no
/// action, as refusals. The run carries them out (or refuses them) like any other
/// operator's, logs them, and the console answers each page from the run's record.

#include "cohort/mlab/run/operator_input.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cohort::console {

/// A page's request as the console knows it while the run carries it out.
struct PendingRequest {
  std::uint64_t client = 0;
  std::int64_t id = 0;
};

class ConsoleInput final : public mlab::OperatorInput {
 public:
  /// Takes `text` from the page `client` (at `peer`), its request `id`.
  void take(std::uint64_t client, const std::string& peer, std::int64_t id, const std::string& text);

  void poll(double mission_time_s, std::vector<mlab::OperatorAction>* out) override;
  void poll_refused(double mission_time_s, std::vector<mlab::OperatorEvent>* out) override;

  /// The request an event of the run's is the answer to (by its origin), once; none
  /// for an action that came from elsewhere.
  std::optional<PendingRequest> answered(const mlab::OperatorEvent& event);

 private:
  std::vector<mlab::OperatorAction> pending_;
  std::vector<mlab::OperatorEvent> refusals_;
  std::map<std::string, PendingRequest> waiting_;  // by origin
};

}  // namespace cohort::console
