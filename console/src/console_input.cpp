#include "cohort/console/console_input.hpp"

namespace cohort::console {

void ConsoleInput::take(std::uint64_t client, const std::string& peer, std::int64_t id, const std::string& text) {
  const std::string origin = "console " + peer + " #" + std::to_string(id);
  waiting_[origin] = {client, id};
  mlab::OperatorAction action;
  std::string error;
  if (mlab::parse_operator_action(text, &action, &error)) {
    action.origin = origin;
    pending_.push_back(std::move(action));
    return;
  }
  mlab::OperatorEvent refused;
  refused.action.origin = origin;
  refused.unparsed_text = text.empty() ? "(nothing)" : text;
  refused.accepted = false;
  refused.reason = error;
  refusals_.push_back(std::move(refused));
}

void ConsoleInput::poll(double, std::vector<mlab::OperatorAction>* out) {
  for (auto& a : pending_) out->push_back(std::move(a));
  pending_.clear();
}

void ConsoleInput::poll_refused(double mission_time_s, std::vector<mlab::OperatorEvent>* out) {
  for (auto& r : refusals_) {
    r.time_s = mission_time_s;
    out->push_back(std::move(r));
  }
  refusals_.clear();
}

std::optional<PendingRequest> ConsoleInput::answered(const mlab::OperatorEvent& event) {
  const auto it = waiting_.find(event.action.origin);
  if (it == waiting_.end()) return std::nullopt;
  const PendingRequest r = it->second;
  waiting_.erase(it);
  return r;
}

}  // namespace cohort::console
