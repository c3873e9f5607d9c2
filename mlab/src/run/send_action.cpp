#include "cohort/mlab/run/send_action.hpp"

#include "cohort/lcmt_operator_action.hpp"
#include "cohort/lcmt_operator_request.hpp"
#include "cohort/lcmtypes/channels.hpp"
#include "cohort/mlab/operator/operator_action.hpp"
#include "cohort/mlab/run/operator_event.hpp"
#include "cohort/runtime/lcm/command_sender.hpp"

#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <ostream>

namespace cohort::mlab {
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// "host:pid:n": unique to this request among the senders on the bus.
std::string sender_name() {
  static std::atomic<int> requests{0};
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return std::string(host[0] ? host : "unknown") + ":" + std::to_string(getpid()) + ":" + std::to_string(++requests);
}

struct Answer {
  std::string origin;
  std::optional<lcmt_operator_action> record;
  void on_record(const ::lcm::ReceiveBuffer* rb, const std::string&) {
    lcmt_operator_action m;
    if (m.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0) return;
    if (m.origin == origin) record = std::move(m);
  }
};

}  // namespace

int send_action(const std::string& words, const SendOptions& o, std::ostream& out, std::ostream& err) {
  OperatorAction action;
  std::string error;
  if (!parse_operator_action(words, &action, &error)) {
    err << "mlab: send: '" << words << "': " << error << "\n";
    return kSendUsage;
  }
  ::lcm::LCM bus(o.lcm_url);
  if (!bus.good()) {
    err << "mlab: send: cannot open LCM at '" << o.lcm_url << "'\n";
    return kSendUsage;
  }
  lcmt_operator_request request{};
  request.utime = utime_now();
  request.sender = sender_name();
  request.text = format_operator_action(action);
  Answer answer;
  answer.origin = "send " + request.sender;
  bus.subscribe(std::string(lcmtypes::kOperatorChannel), &Answer::on_record, &answer);
  runtime::lcm::CommandSender sender(bus, o.team_key, "send");
  sender.publish(std::string(lcmtypes::kOperatorRequestChannel), request);
  if (!(o.wait_s > 0.0)) return kSendAccepted;
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.wait_s));
  while (!answer.record && Clock::now() < until) bus.handleTimeout(50);
  if (!answer.record) {
    err << "mlab: send: no run answered within " << o.wait_s << " s (is one running with --listen on this LCM?"
        << (o.team_key ? " With the same --team-key?" : " A run with --team-key answers only requests signed with it.")
        << ")\n";
    return kSendRefused;
  }
  const OperatorEvent event = operator_event_of(*answer.record);
  out << operator_line(event) << "\n";
  if (!event.accepted) {
    err << "mlab: send: refused: " << event.reason << "\n";
    return kSendRefused;
  }
  return kSendAccepted;
}

}  // namespace cohort::mlab
