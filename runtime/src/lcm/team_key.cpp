#include "cohort/runtime/lcm/team_key.hpp"

#include <sodium.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace cohort::runtime::lcm {
namespace {

TeamKeyError fail(TeamKeyError kind, std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return kind;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

bool generate_team_key(TeamKey* key, std::string* error) {
  if (sodium_init() < 0) {
    if (error) *error = "libsodium cannot be initialised";
    return false;
  }
  static_assert(TeamKey::kBytes == crypto_auth_KEYBYTES);
  crypto_auth_keygen(key->bytes.data());
  return true;
}

TeamKeyError write_team_key(const std::string& path, const TeamKey& key, bool overwrite, std::string* error) {
  static constexpr char kDigits[] = "0123456789abcdef";
  char text[2 * TeamKey::kBytes + 1];
  for (std::size_t i = 0; i < TeamKey::kBytes; ++i) {
    text[2 * i] = kDigits[key.bytes[i] >> 4];
    text[2 * i + 1] = kDigits[key.bytes[i] & 0xf];
  }
  text[2 * TeamKey::kBytes] = '\n';
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW | (overwrite ? O_TRUNC : O_EXCL);
  const int fd = ::open(path.c_str(), flags, 0600);
  if (fd < 0) {
    if (errno == EEXIST) return fail(TeamKeyError::io, error, "'" + path + "' exists (--force replaces it)");
    return fail(TeamKeyError::io, error, "cannot create '" + path + "': " + std::strerror(errno));
  }
  // A replaced file keeps its mode through O_TRUNC: make it the owner's only.
  const bool ok = ::fchmod(fd, 0600) == 0 && ::write(fd, text, sizeof text) == static_cast<ssize_t>(sizeof text);
  const int saved = errno;
  if (::close(fd) != 0 || !ok)
    return fail(TeamKeyError::io, error, "cannot write '" + path + "': " + std::strerror(ok ? errno : saved));
  return TeamKeyError::none;
}

TeamKeyError read_team_key(const std::string& path, TeamKey* key, std::string* error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return fail(TeamKeyError::io, error, "cannot read team key '" + path + "': " + std::strerror(errno));
  struct stat st {};
  char text[2 * TeamKey::kBytes + 2];
  ssize_t size = 0;
  const bool stat_ok = ::fstat(fd, &st) == 0;
  if (stat_ok && S_ISREG(st.st_mode)) {
    ssize_t n = 0;
    while (size < static_cast<ssize_t>(sizeof text) &&
           (n = ::read(fd, text + size, sizeof text - static_cast<std::size_t>(size))) > 0)
      size += n;
    if (n < 0) size = -1;
  }
  const int saved = errno;
  ::close(fd);
  if (!stat_ok || size < 0)
    return fail(TeamKeyError::io, error, "cannot read team key '" + path + "': " + std::strerror(saved));
  if (!S_ISREG(st.st_mode)) return fail(TeamKeyError::io, error, "team key '" + path + "' is not a file");
  if ((st.st_mode & 077) != 0)
    return fail(TeamKeyError::bad_file, error,
                "team key '" + path + "' is readable or writable by its group or others (chmod 600 it)");
  const auto digits = static_cast<ssize_t>(2 * TeamKey::kBytes);
  const bool newline_only = size == digits || (size == digits + 1 && text[digits] == '\n');
  bool hex = size >= digits;
  for (ssize_t i = 0; hex && i < digits; ++i) hex = hex_digit(text[i]) >= 0;
  if (!newline_only || !hex)
    return fail(TeamKeyError::bad_file, error,
                "team key '" + path + "' is not a key: it must hold 64 hexadecimal digits (32 bytes; mlab keygen "
                "writes one)");
  for (std::size_t i = 0; i < TeamKey::kBytes; ++i)
    key->bytes[i] = static_cast<std::uint8_t>(hex_digit(text[2 * i]) << 4 | hex_digit(text[2 * i + 1]));
  return TeamKeyError::none;
}

}  // namespace cohort::runtime::lcm
