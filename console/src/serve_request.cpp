#include "cohort/console/serve_request.hpp"

#include "cohort/console/token.hpp"

namespace cohort::console {

bool make_server_config(const ServeRequest& request, ConsoleServerConfig* out, bool* made_token, std::string* error) {
  auto fail = [&](const std::string& option, const std::string& why) {
    if (error) *error = option + ": " + why;
    return false;
  };
  ConsoleServerConfig c;
  std::string why;
  if (!parse_endpoint(request.endpoint, &c.control, &why)) return fail("the console's address", why);
  if (!request.public_view.empty()) {
    Endpoint view;
    if (!parse_endpoint(request.public_view, &view, &why)) return fail("--public-view", why);
    c.public_view = view;
  }
  *made_token = false;
  if (!request.token.empty()) {
    if (!is_valid_token(request.token, &why)) return fail("--token", why);
    c.token = request.token;
  } else if (!is_loopback(c.control)) {
    c.token = generate_token();
    *made_token = true;
  }
  *out = std::move(c);
  return true;
}

}  // namespace cohort::console
