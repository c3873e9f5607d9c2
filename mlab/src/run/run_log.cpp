#include "cohort/mlab/run/run_log.hpp"

#include <lcm/lcm-cpp.hpp>

namespace cohort::mlab {

std::unique_ptr<RunLog> RunLog::open(const std::string& path, std::string* error) {
  std::unique_ptr<RunLog> log(new RunLog());
  log->file_ = std::make_unique<::lcm::LogFile>(path, "w");
  if (!log->file_->good()) {
    if (error) *error = "cannot write the log " + path;
    return nullptr;
  }
  return log;
}

RunLog::~RunLog() = default;

void RunLog::write(std::string_view channel, const void* data, std::size_t size, std::int64_t timestamp_us) {
  ::lcm::LogEvent event{};
  event.eventnum = static_cast<std::int64_t>(events_);
  event.timestamp = timestamp_us;
  event.channel = std::string(channel);
  event.datalen = static_cast<std::int32_t>(size);
  event.data = const_cast<void*>(data);
  file_->writeEvent(&event);
  ++events_;
}

void RunLog::on_message(const ::lcm::ReceiveBuffer* rb, const std::string& channel) {
  if (written_by_run_.count(channel) != 0) return;
  write(channel, rb->data, rb->data_size, rb->recv_utime);
}

void RunLog::written_by_run(std::string channel) { written_by_run_.insert(std::move(channel)); }

void RunLog::record_all(::lcm::LCM& bus) {
  bus.subscribe(".*", &RunLog::on_message, this);
}

}  // namespace cohort::mlab
