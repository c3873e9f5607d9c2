#include "cohort/runtime/lcm/verifier.hpp"

#include "command_mac.hpp"

#include <sodium.h>

#include <algorithm>
#include <chrono>

namespace cohort::runtime::lcm {
namespace {

std::int64_t wall_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

std::string_view verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::accepted: return "accepted";
    case Verdict::not_signed: return "unsigned";
    case Verdict::forged: return "forged";
    case Verdict::replayed: return "replayed";
  }
  return "?";
}

Verifier::Verifier(const TeamKey& key)
    : Verifier(key, wall_us() - static_cast<std::int64_t>(kClockSkewAllowance_s * 1e6)) {}

Verifier::Verifier(const TeamKey& key, std::int64_t floor_counter) : key_(key), floor_(floor_counter) {}

Verdict Verifier::open(std::string_view channel, std::span<const std::uint8_t> data,
                       std::span<const std::uint8_t>* payload) {
  envelope_.sender.clear();
  // The fingerprint says whether it is an envelope at all.
  const auto hash = static_cast<std::uint64_t>(lcmt_signed::getHash());
  bool envelope = data.size() >= 8;
  for (std::size_t k = 0; envelope && k < 8; ++k)
    envelope = data[k] == static_cast<std::uint8_t>(hash >> (56 - 8 * k));
  if (!envelope) return Verdict::not_signed;
  if (envelope_.decode(data.data(), 0, static_cast<int>(std::min<std::size_t>(data.size(), INT32_MAX))) < 0 ||
      envelope_.sender.empty() || envelope_.sender.size() > 63)
    return Verdict::forged;
  const CommandMac mac = command_mac(key_, channel, envelope_.sender, envelope_.counter, envelope_.payload);
  if (crypto_verify_32(mac.data(), envelope_.mac) != 0) return Verdict::forged;
  slot_.assign(channel);
  slot_ += '\n';
  slot_ += envelope_.sender;
  auto it = last_.find(slot_);
  if (envelope_.counter <= (it == last_.end() ? floor_ : it->second)) return Verdict::replayed;
  if (it == last_.end()) {
    if (last_.size() >= kMaxSenders) {
      // Forget the sender longest quiet; nothing at or below its counter is new now.
      auto oldest = std::min_element(last_.begin(), last_.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
      floor_ = std::max(floor_, oldest->second);
      last_.erase(oldest);
      if (envelope_.counter <= floor_) return Verdict::replayed;
    }
    it = last_.emplace(slot_, envelope_.counter).first;
  }
  it->second = envelope_.counter;
  *payload = std::span<const std::uint8_t>(envelope_.payload);
  return Verdict::accepted;
}

}  // namespace cohort::runtime::lcm
