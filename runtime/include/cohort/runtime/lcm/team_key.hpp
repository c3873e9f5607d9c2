#pragma once
/// The team key (docs/security.md): 32 random bytes that every process of a team is
/// given (`--team-key FILE`) so that only the team's operator commands the team. The
/// file holds the key as 64 lowercase hexadecimal digits and a newline, and is readable
/// by its owner only (mode 0600): `mlab keygen FILE` writes one.

#include <array>
#include <cstdint>
#include <string>

namespace cohort::runtime::lcm {

/// A key for HMAC-SHA512-256 (libsodium's crypto_auth).
struct TeamKey {
  static constexpr std::size_t kBytes = 32;  ///< crypto_auth_KEYBYTES
  std::array<std::uint8_t, kBytes> bytes{};
};

/// Why a key file was refused.
enum class TeamKeyError {
  none,
  io,        ///< missing, unreadable or not writable (exit 2)
  bad_file,  ///< not a key (wrong size, not hexadecimal) or readable by group or others (exit 1)
};

/// A new random key (libsodium's crypto_auth_keygen). False, with `error`, when
/// libsodium cannot be initialised.
bool generate_team_key(TeamKey* key, std::string* error);

/// Writes `key` to a new file `path`, mode 0600. An existing file is refused unless
/// `overwrite` (then it is replaced, and its mode set to 0600). Returns none, or io
/// with `error` naming the path and why.
TeamKeyError write_team_key(const std::string& path, const TeamKey& key, bool overwrite, std::string* error);

/// Reads the key file `path` into `*key`. Refuses (with `error` naming the path) a
/// file that cannot be opened or read (io), one that holds anything but 64 hexadecimal
/// digits and an optional newline, or whose mode lets its group or others read or write
/// it (bad_file).
TeamKeyError read_team_key(const std::string& path, TeamKey* key, std::string* error);

}  // namespace cohort::runtime::lcm
