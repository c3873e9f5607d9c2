#pragma once
// A bare HTTP and WebSocket client on a POSIX socket, for the server tests: what is
// sent and read is exactly what the test writes, byte for byte. It runs on a thread
// of its own while the test turns the server's event loop.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cstdint>
#include <optional>
#include <string>

namespace cohort::test {

class RawClient {
 public:
  explicit RawClient(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    timeval timeout{5, 0};  // a test that goes wrong ends, it does not hang
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawClient() { ::close(fd_); }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  bool connected() const { return connected_; }

  void send(const std::string& bytes) {
    std::size_t sent = 0;
    while (sent < bytes.size()) {
      const auto n = ::write(fd_, bytes.data() + sent, bytes.size() - sent);
      if (n <= 0) return;
      sent += static_cast<std::size_t>(n);
    }
  }

  // The response's head (status line and headers) and, with a Content-Length, its body.
  std::string read_response() {
    while (buffer_.find("\r\n\r\n") == std::string::npos)
      if (!fill()) return take(buffer_.size());
    const auto head_end = buffer_.find("\r\n\r\n") + 4;
    std::size_t length = 0;
    const auto at = buffer_.find("Content-Length: ");
    if (at != std::string::npos && at < head_end) length = std::stoul(buffer_.substr(at + 16));
    while (buffer_.size() < head_end + length)
      if (!fill()) break;
    return take(std::min(buffer_.size(), head_end + length));
  }

  // The handshake of a WebSocket at /ws (path and headers as given).
  std::string handshake(std::uint16_t port, const std::string& target = "/ws", const std::string& headers = "") {
    send("GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
         "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
         "Sec-WebSocket-Version: 13\r\n" + headers + "\r\n");
    return read_response();
  }

  // One text message, masked as a client's must be.
  void send_text(const std::string& text) {
    std::string frame{'\x81'};
    if (text.size() < 126) {
      frame.push_back(static_cast<char>(0x80 | text.size()));
    } else {
      frame.push_back(static_cast<char>(0x80 | 126));
      frame.push_back(static_cast<char>((text.size() >> 8) & 0xFF));
      frame.push_back(static_cast<char>(text.size() & 0xFF));
    }
    const char mask[4] = {'\x12', '\x34', '\x56', '\x78'};
    frame.append(mask, 4);
    for (std::size_t i = 0; i < text.size(); ++i) frame.push_back(static_cast<char>(text[i] ^ mask[i % 4]));
    send(frame);
  }

  // The next message's payload (the server's are unmasked and unfragmented); none
  // when the connection ends first.
  std::optional<std::string> read_text() {
    while (buffer_.size() < 2)
      if (!fill()) return std::nullopt;
    std::size_t length = static_cast<unsigned char>(buffer_[1]) & 0x7F;
    std::size_t head = 2;
    if (length == 126) {
      while (buffer_.size() < 4)
        if (!fill()) return std::nullopt;
      length = (static_cast<std::size_t>(static_cast<unsigned char>(buffer_[2])) << 8) |
               static_cast<unsigned char>(buffer_[3]);
      head = 4;
    } else if (length == 127) {
      while (buffer_.size() < 10)
        if (!fill()) return std::nullopt;
      length = 0;
      for (int i = 2; i < 10; ++i) length = (length << 8) | static_cast<unsigned char>(buffer_[i]);
      head = 10;
    }
    while (buffer_.size() < head + length)
      if (!fill()) return std::nullopt;
    take(head);
    return take(length);
  }

 private:
  bool fill() {
    char chunk[4096];
    const auto n = ::read(fd_, chunk, sizeof chunk);
    if (n <= 0) return false;
    buffer_.append(chunk, static_cast<std::size_t>(n));
    return true;
  }
  std::string take(std::size_t n) {
    std::string out = buffer_.substr(0, n);
    buffer_.erase(0, n);
    return out;
  }

  int fd_ = -1;
  bool connected_ = false;
  std::string buffer_;
};

}  // namespace cohort::test
