// nomadctl: sends one command to a Nomad base (a real one on its serial port, or the
// emulator's pty) and prints the State it answers with: the report's "program to test
// the actuators". Values are in the protocol's units (1/10 inch, 1/10 degree, and
// their velocities). See docs/hardware.md.
//
//   nomadctl --port DEVICE [--baud N] [--timeout-ms MS] COMMAND [VALUE...]
//
// Exit status: 0 the base answered with a State, 1 it refused (NAK) or did not answer
// in time, 2 usage, or a port that cannot be opened.

#include "cohort/hw/nomad/client.hpp"
#include "cohort/hw/nomad/describe.hpp"
#include "cohort/hw/nomad/protocol.hpp"
#include "cohort/hw/nomad/request.hpp"
#include "cohort/hw/serial_port_stream.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/parse_number.hpp"

#include <cstdio>
#include <string>
#include <vector>

using namespace cohort::hw;
namespace cli = cohort::support::cli;

namespace {

std::string command_list() {
  std::string list;
  for (const nomad::Code c : nomad::all_codes()) {
    if (c == nomad::Code::nak) continue;
    const auto shape = nomad::shape_of(c);
    list += "  " + std::string(nomad::name(c));
    if (!shape.words.empty()) list += " " + std::string(shape.words);
    list += "\n";
  }
  return list;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Sends one command to a Nomad 150 base and prints the State it answers with (docs/hardware.md)"};
  cli::set_up(app, "nomadctl");
  std::string port;
  std::int32_t baud = 38400;
  int timeout_ms = 1000;
  std::string command;
  std::vector<std::string> words;
  app.add_option("--port", port, "The base's serial device (or the emulator's pty)")->required()->type_name("DEVICE");
  app.add_option("--baud", baud, "The line's baud rate (38400)")->type_name("N");
  app.add_option("--timeout-ms", timeout_ms, "How long the reply may take, ms (1000)")->type_name("MS");
  app.add_option("command", command, "The command: gs, vm, st, conf_tm, ... (below)")->required();
  app.add_option("values", words, "Its values, in the protocol's units (tk: its text)");
  app.footer("Commands and their values:\n" + command_list() +
             "Exit status: 0 answered with a State, 1 refused (NAK) or no reply in time, 2 usage or a port that cannot "
             "be opened.");
  if (const auto status = cli::parse(app, argc, argv)) return *status;

  const auto code = nomad::code_named(command);
  if (!code || *code == nomad::Code::nak) return cli::usage_error(app, "no such command: '" + command + "'");
  if (!(timeout_ms > 0)) return cli::usage_error(app, "--timeout-ms needs a time > 0");
  std::vector<std::int32_t> values;
  std::string text;
  if (nomad::shape_of(*code).takes_text) {
    for (const auto& w : words) text += (text.empty() ? "" : " ") + w;
  } else {
    for (const auto& w : words) {
      long long v = 0;
      if (!cohort::support::parse_whole_number(w, &v) || v < -2147483647LL || v > 2147483647LL)
        return cli::usage_error(app, command + " needs whole numbers, got '" + w + "'");
      values.push_back(static_cast<std::int32_t>(v));
    }
  }
  nomad::Request request;
  std::string error;
  if (!nomad::make_request(*code, values, text, &request, &error)) return cli::usage_error(app, error);

  auto line = SerialPortStream::open(port, baud, &error);
  if (!line) {
    std::fprintf(stderr, "nomadctl: %s\n", error.c_str());
    return cli::kExitUsage;
  }
  nomad::Client client(*line, {timeout_ms, 20});
  nomad::State state;
  const nomad::Reply reply = client.send(request, &state);
  switch (reply) {
    case nomad::Reply::state:
      std::printf("nomadctl: %s answered with the State:\n%s", command.c_str(), nomad::describe_state(state).c_str());
      return cli::kExitOk;
    case nomad::Reply::nak:
      std::fprintf(stderr, "nomadctl: %s refused by the base (NAK)\n", command.c_str());
      return cli::kExitBadInput;
    case nomad::Reply::timeout:
      std::fprintf(stderr, "nomadctl: %s: no reply within %d ms\n", command.c_str(), timeout_ms);
      return cli::kExitBadInput;
    case nomad::Reply::dropped:
      std::fprintf(stderr, "nomadctl: %s: a bad reply (dropped: bad start, length, checksum or end byte, or another type)\n",
                   command.c_str());
      return cli::kExitBadInput;
    case nomad::Reply::closed:
      std::fprintf(stderr, "nomadctl: %s: the line to %s is gone\n", command.c_str(), port.c_str());
      return cli::kExitBadInput;
  }
  return cli::kExitBadInput;
}
