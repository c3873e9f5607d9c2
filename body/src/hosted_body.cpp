#include "cohort/body/hosted_body.hpp"

#include "cohort/runtime/exec/steady_clock.hpp"

namespace cohort::body {

std::unique_ptr<HostedBody> HostedBody::start(std::unique_ptr<Body> body, std::int32_t robot_id,
                                              const BodyServerConfig& config, std::string* error) {
  if (!body) {
    if (error) *error = "hosted body: no body";
    return nullptr;
  }
  std::unique_ptr<HostedBody> hosted(new HostedBody());
  hosted->body_ = std::move(body);
  hosted->clock_ = std::make_unique<runtime::exec::SteadyClock>();
  hosted->server_ = BodyServer::create({{robot_id, hosted->body_.get()}}, config, *hosted->clock_, error);
  if (!hosted->server_) return nullptr;
  HostedBody* h = hosted.get();
  hosted->thread_ = std::thread([h] { h->server_->run(h->stop_); });
  return hosted;
}

HostedBody::~HostedBody() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

}  // namespace cohort::body
