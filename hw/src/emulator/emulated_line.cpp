#include "cohort/hw/emulator/emulated_line.hpp"

#include "cohort/hw/pty.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <limits>

namespace cohort::hw::emulator {

EmulatedLine::EmulatedLine(std::string link_path, std::uint64_t seed) : link_path_(std::move(link_path)), rng_(seed) {}

EmulatedLine::~EmulatedLine() { unplug(); }

bool EmulatedLine::plug(std::string* error) {
  if (plugged()) return true;
  PtyPair pty;
  if (!open_pty(&pty, error)) return false;
  if (!link_path_.empty()) {
    ::unlink(link_path_.c_str());
    if (::symlink(pty.slave_path.c_str(), link_path_.c_str()) != 0) {
      if (error) *error = link_path_ + ": cannot make the link: " + std::strerror(errno);
      ::close(pty.master_fd);
      ::close(pty.slave_fd);
      return false;
    }
  }
  master_ = std::make_unique<FdStream>(pty.master_fd, pty.slave_path);
  slave_fd_ = pty.slave_fd;
  pty_path_ = pty.slave_path;
  held_.clear();
  return true;
}

void EmulatedLine::unplug() {
  if (!plugged()) return;
  if (!link_path_.empty()) ::unlink(link_path_.c_str());
  master_.reset();
  ::close(slave_fd_);
  slave_fd_ = -1;
  pty_path_.clear();
  held_.clear();
  ++stats_.unplugs;
}

std::string EmulatedLine::path() const { return link_path_.empty() ? pty_path_ : link_path_; }

int EmulatedLine::fd() const { return master_ ? master_->fd() : -1; }

void EmulatedLine::spoil(std::vector<std::uint8_t>& bytes) {
  if (faults.drop_rate <= 0.0 && faults.corrupt_rate <= 0.0) return;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (faults.drop_rate > 0.0 && rng_.uniform() < faults.drop_rate) {
      ++stats_.dropped_bytes;
      continue;
    }
    std::uint8_t b = bytes[i];
    if (faults.corrupt_rate > 0.0 && rng_.uniform() < faults.corrupt_rate) {
      b = static_cast<std::uint8_t>(b ^ (1u << (rng_.next_u64() % 8)));
      ++stats_.corrupted_bytes;
    }
    bytes[kept++] = b;
  }
  bytes.resize(kept);
}

std::vector<std::uint8_t> EmulatedLine::receive(int timeout_ms) {
  std::vector<std::uint8_t> got;
  if (!master_) return got;
  std::array<std::uint8_t, 256> buffer{};
  const ReadResult r = master_->read(buffer, timeout_ms);
  if (r.closed) {
    // The master side does not close by itself while the emulator holds the slave
    // open; should it fail, the device is as good as unplugged.
    unplug();
    return got;
  }
  got.assign(buffer.begin(), buffer.begin() + static_cast<long>(r.count));
  if (faults.frozen) {
    stats_.frozen_bytes += got.size();
    got.clear();
    return got;
  }
  spoil(got);
  stats_.bytes_in += got.size();
  return got;
}

void EmulatedLine::write_now(std::span<const std::uint8_t> bytes) {
  std::vector<std::uint8_t> out(bytes.begin(), bytes.end());
  spoil(out);
  if (!master_ || out.empty()) return;
  // Never wait for the host: with nobody reading, the pty's buffer fills, and what does
  // not fit is lost, as on a wire.
  const ssize_t n = ::write(master_->fd(), out.data(), out.size());
  const std::size_t sent = n > 0 ? static_cast<std::size_t>(n) : 0;
  stats_.bytes_out += sent;
  stats_.overflow_bytes += out.size() - sent;
}

void EmulatedLine::send(std::span<const std::uint8_t> bytes, double now_s) {
  if (!master_ || faults.frozen) return;
  if (faults.delay_s > 0.0) {
    held_.push_back({now_s + faults.delay_s, std::vector<std::uint8_t>(bytes.begin(), bytes.end())});
    ++stats_.delayed_sends;
    return;
  }
  write_now(bytes);
}

void EmulatedLine::flush(double now_s) {
  while (!held_.empty() && held_.front().due_s <= now_s) {
    write_now(held_.front().bytes);
    held_.pop_front();
  }
}

double EmulatedLine::next_due_s() const {
  return held_.empty() ? std::numeric_limits<double>::infinity() : held_.front().due_s;
}

}  // namespace cohort::hw::emulator
