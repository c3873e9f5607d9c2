#pragma once
/// Where a receiver of command-like messages (mission steps, teleautonomy, parameter
/// and personality changes, simulator control, operator requests) lets them in
/// (docs/security.md). Without a team key it takes every message as it comes, as
/// Cohort always did; with one, only what a Verifier accepts, counting the others by
/// why and logging the first few.

#include "cohort/runtime/lcm/team_key.hpp"
#include "cohort/runtime/lcm/verifier.hpp"

#include "cohort/lcmt_auth_stats.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace cohort::runtime::lcm {

/// What a gate took and refused since it was made.
struct AuthCounts {
  std::uint64_t accepted = 0;          ///< signed with the key, new
  std::uint64_t unsigned_refused = 0;  ///< came unsigned
  std::uint64_t forged = 0;            ///< wrong mac or damaged envelope
  std::uint64_t replayed = 0;          ///< counter not new
  std::uint64_t refused() const { return unsigned_refused + forged + replayed; }
  AuthCounts& operator+=(const AuthCounts& o);
  friend bool operator==(const AuthCounts&, const AuthCounts&) = default;
};

/// The counts a status carries.
AuthCounts from_message(const lcmt_auth_stats& message);

/// The counts as a status carries them.
void to_message(const AuthCounts& counts, lcmt_auth_stats& out);

class CommandGate {
 public:
  /// Where the first refusals are told ("refused an unsigned message on COHORT/PARAMS").
  using Log = std::function<void(const std::string& line)>;
  /// Refusals logged; the rest are only counted.
  static constexpr std::uint64_t kLoggedRefusals = 5;

  /// No key: every message passes as it is.
  CommandGate() = default;
  /// With `key` (null: no key), logging the first refusals to `log` (may be empty).
  explicit CommandGate(const TeamKey* key, Log log = {});

  /// The message to take out of `data`, which came on `channel`: `data` itself without
  /// a key; with one, the payload of a signed message the key accepts (valid until the
  /// next call). False when refused (counted, and logged while few).
  bool admit(std::string_view channel, std::span<const std::uint8_t> data, std::span<const std::uint8_t>* message);

  bool keyed() const { return verifier_ != nullptr; }
  const AuthCounts& counts() const { return counts_; }

 private:
  std::unique_ptr<Verifier> verifier_;
  Log log_;
  AuthCounts counts_;
};

}  // namespace cohort::runtime::lcm
