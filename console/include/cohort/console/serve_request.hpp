#pragma once
/// The console's settings as a command line gives them: where it listens
/// (`--serve [ADDR:]PORT`, `mlab watch [ADDR:]PORT`), `--token T` and `--public-view
/// [ADDR:]PORT`. Safe by default: an address without one means the loopback one, and
/// a console that listens on any other gets a token, made up when none is given.

#include "cohort/console/console_server.hpp"

#include <string>

namespace cohort::console {

struct ServeRequest {
  std::string endpoint;     ///< "[ADDR:]PORT".
  std::string token;        ///< "": none given.
  std::string public_view;  ///< "[ADDR:]PORT"; "": none.
};

/// False, with a message naming the option, for an endpoint or token that does not
/// read. `*made_token` says whether the token was made up here (print it).
bool make_server_config(const ServeRequest& request, ConsoleServerConfig* out, bool* made_token, std::string* error);

}  // namespace cohort::console
