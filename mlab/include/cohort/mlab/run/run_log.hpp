#pragma once
/// The log of a run, in lcm-logger's event-log format (lcm-logplayer replays it,
/// lcm-spy reads it): every message on the bus when robots run as processes, and in
/// process (where there is no bus) the messages a bus would carry for the console:
/// the run's description, the world state after each tick, mission steps and progress.

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <string_view>

namespace lcm {
class LCM;
class LogFile;
struct ReceiveBuffer;
}

namespace cohort::mlab {

class RunLog {
 public:
  /// Opens `path` for writing; nullptr (with a message) when it cannot.
  static std::unique_ptr<RunLog> open(const std::string& path, std::string* error);
  ~RunLog();

  /// Writes one event: `data` as received (or as it would be sent) on `channel`.
  void write(std::string_view channel, const void* data, std::size_t size, std::int64_t timestamp_us);
  /// Encodes an lcm-gen message and writes it.
  template <class Message>
  void write_message(std::string_view channel, const Message& message, std::int64_t timestamp_us) {
    std::string buffer(static_cast<std::size_t>(message.getEncodedSize()), '\0');
    message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
    write(channel, buffer.data(), buffer.size(), timestamp_us);
  }
  /// Logs every message `bus` receives from now on (stamped with its receive time),
  /// but on the channels the run writes itself.
  void record_all(::lcm::LCM& bus);
  /// The run writes `channel` itself (write_message), so what a bus carries on it is
  /// not logged: a bus may drop a message (UDP), or not deliver the last one before
  /// the run ends, and the log must hold every one.
  void written_by_run(std::string channel);
  std::uint64_t events() const { return events_; }
  /// The bus's handler (record_all).
  void on_message(const ::lcm::ReceiveBuffer* rb, const std::string& channel);

 private:
  RunLog() = default;
  std::unique_ptr<::lcm::LogFile> file_;
  std::uint64_t events_ = 0;
  std::set<std::string, std::less<>> written_by_run_;
};

}  // namespace cohort::mlab
