#include "cohort/runtime/lcm/command_gate.hpp"

namespace cohort::runtime::lcm {

AuthCounts& AuthCounts::operator+=(const AuthCounts& o) {
  accepted += o.accepted;
  unsigned_refused += o.unsigned_refused;
  forged += o.forged;
  replayed += o.replayed;
  return *this;
}

void to_message(const AuthCounts& counts, lcmt_auth_stats& out) {
  out.accepted = static_cast<std::int64_t>(counts.accepted);
  out.unsigned_refused = static_cast<std::int64_t>(counts.unsigned_refused);
  out.forged = static_cast<std::int64_t>(counts.forged);
  out.replayed = static_cast<std::int64_t>(counts.replayed);
}

AuthCounts from_message(const lcmt_auth_stats& m) {
  const auto count = [](std::int64_t n) { return n > 0 ? static_cast<std::uint64_t>(n) : 0; };
  return {count(m.accepted), count(m.unsigned_refused), count(m.forged), count(m.replayed)};
}

CommandGate::CommandGate(const TeamKey* key, Log log)
    : verifier_(key ? std::make_unique<Verifier>(*key) : nullptr), log_(std::move(log)) {}

bool CommandGate::admit(std::string_view channel, std::span<const std::uint8_t> data,
                        std::span<const std::uint8_t>* message) {
  if (!verifier_) {
    *message = data;
    return true;
  }
  const Verdict verdict = verifier_->open(channel, data, message);
  switch (verdict) {
    case Verdict::accepted: ++counts_.accepted; return true;
    case Verdict::not_signed: ++counts_.unsigned_refused; break;
    case Verdict::forged: ++counts_.forged; break;
    case Verdict::replayed: ++counts_.replayed; break;
  }
  if (log_ && counts_.refused() <= kLoggedRefusals) {
    std::string line = "refused a";
    line += verdict == Verdict::not_signed ? "n " : " ";
    line += verdict_name(verdict);
    line += " message on ";
    line += channel;
    if (!verifier_->last_sender().empty() && verdict != Verdict::forged) line += " from " + verifier_->last_sender();
    if (counts_.refused() == kLoggedRefusals) line += " (further refusals are only counted)";
    log_(line);
  }
  return false;
}

}  // namespace cohort::runtime::lcm
