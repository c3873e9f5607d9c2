#include "cohort/console/console.hpp"

namespace cohort::console {
namespace {

std::string http_url(const Endpoint& e) { return "http://" + to_string(e) + "/"; }

}  // namespace

Console::Console(ConsoleScene scene, ActionHandler on_action, Log log, std::string token)
    : feed_(std::move(scene)), on_action_(std::move(on_action)), log_(std::move(log)), token_(std::move(token)) {}

std::unique_ptr<Console> Console::create(const ConsoleServerConfig& config, ConsoleScene scene,
                                         ActionHandler on_action, Log log, std::string* error) {
  std::unique_ptr<Console> c(new Console(std::move(scene), std::move(on_action), std::move(log), config.token));
  ConsoleServer::Handlers handlers;
  Console* self = c.get();
  handlers.on_open = [self](ClientId client, bool may_control) { self->on_open(client, may_control); };
  handlers.on_message = [self](const ClientMessage& m) { self->on_message(m); };
  handlers.on_close = [self](ClientId client) { self->clients_.erase(client); };
  handlers.on_log = [self](const std::string& line) {
    if (self->log_) self->log_(line);
  };
  c->server_ = ConsoleServer::create(config, std::move(handlers), error);
  if (!c->server_) return nullptr;
  return c;
}

void Console::on_open(ClientId client, bool may_control) {
  clients_[client] = may_control;
  server_->send(client, scene_json(feed_.scene(), may_control));
  server_->send(client, feed_.trails_json());
  server_->send(client, feed_.reports_json());
  server_->send(client, feed_.log_json());
}

void Console::on_message(const ClientMessage& m) {
  ControlRequest request;
  std::string reason;
  if (!parse_control_message(m.text, &request, &reason)) {
    server_->send(m.client, reply_json(request.id, "", false, reason));
    if (log_) log_("console: refused a message from " + m.peer + ": " + reason);
    return;
  }
  if (!m.may_control) {
    reason = "this page only watches (no token, or the public view)";
    reply(m.client, request.id, request.text, false, reason);
    if (log_) log_("console: refused '" + request.text + "' from " + m.peer + ": " + reason);
    return;
  }
  if (on_action_) on_action_(m, request);
  else reply(m.client, request.id, request.text, false, "this console takes no controls");
}

void Console::reply(ClientId client, std::int64_t id, std::string_view text, bool ok, std::string_view reason) {
  server_->send(client, reply_json(id, text, ok, reason));
}

void Console::set_scene(ConsoleScene scene, bool fresh_run) {
  feed_.set_scene(std::move(scene), fresh_run);
  const std::string control = scene_json(feed_.scene(), true);
  const std::string view = scene_json(feed_.scene(), false);
  for (const auto& [client, may_control] : clients_) server_->send(client, may_control ? control : view);
}

void Console::send_frame(ConsoleFrame frame, const std::vector<mlab::RobotReport>& reports) {
  server_->broadcast_frame(feed_.next_frame(std::move(frame), reports));
}

std::string Console::url() const {
  return http_url(server_->control_endpoint()) + (token_.empty() ? "" : "?token=" + token_);
}

std::optional<std::string> Console::public_view_url() const {
  const auto view = server_->public_view_endpoint();
  if (!view) return std::nullopt;
  return http_url(*view);
}

}  // namespace cohort::console
