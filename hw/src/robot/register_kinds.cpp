// The hardware Cohort's robot executables can drive (`--hw`): registered with the
// runtime as the program starts. This file is linked into every robot executable
// (cmake/CohortCnl.cmake), so the runtime itself stays free of drivers.

#include "cohort/body/hosted_body.hpp"
#include "cohort/hw/hummer/hummer_spec.hpp"
#include "cohort/hw/hummer/port_io_bus.hpp"
#include "cohort/hw/hummer/stream_bus.hpp"
#include "cohort/hw/nomad/nomad_body.hpp"
#include "cohort/hw/nomad/nomad_spec.hpp"
#include "cohort/runtime/lcm/robot_hardware.hpp"

namespace {

using namespace cohort;

std::unique_ptr<runtime::lcm::RobotHardware> open_nomad150(const runtime::lcm::HardwareRequest& request,
                                                           std::string* error) {
  hw::nomad::NomadSpec spec;
  if (!hw::nomad::parse_nomad_spec(request.spec, &spec, error)) return nullptr;
  // A configuration that senses its teammates sees them on the vision board alone.
  if (request.teammate_source == runtime::TeammateSource::sensed) {
    if (!spec.body.has_vision) {
      *error = "the robot senses its teammates (its configuration's with teammates sensed): give vision=DEVICE";
      return nullptr;
    }
    spec.teammates_from_status = false;
  }
  auto base = hw::nomad::NomadBody::connect(spec.body, error);
  if (!base) return nullptr;
  body::BodyServerConfig server;
  server.lcm_url = request.lcm_url;
  server.rate_hz = request.rate_hz;
  server.team_key = request.team_key;
  server.auth_log = request.auth_log;
  server.teammates_from_status = spec.teammates_from_status;
  return body::HostedBody::start(std::move(base), request.robot_id, server, error);
}

std::unique_ptr<runtime::lcm::RobotHardware> open_hummer(const runtime::lcm::HardwareRequest& request,
                                                         std::string* error) {
  hw::hummer::HummerSpec spec;
  if (!hw::hummer::parse_hummer_spec(request.spec, &spec, error)) return nullptr;
  if (request.teammate_source == runtime::TeammateSource::sensed) {
    *error = "the robot senses its teammates (its configuration's with teammates sensed): the Hummer has no sensor "
             "that sees them";
    return nullptr;
  }
  std::unique_ptr<hw::hummer::RegisterBus> bus;
  if (spec.serial.empty()) {
    bus = hw::hummer::PortIoBus::open(spec.port, error);
  } else {
    bus = hw::hummer::StreamBus::open(spec.serial, static_cast<int>(spec.reply_timeout_s * 1000.0), error);
  }
  if (!bus) return nullptr;
  auto stack = hw::hummer::HummerStack::open(std::move(bus), error);
  if (!stack) return nullptr;
  auto vehicle = hw::hummer::HummerBody::create(std::move(stack), spec.body, error);
  if (!vehicle) return nullptr;
  body::BodyServerConfig server;
  server.lcm_url = request.lcm_url;
  server.rate_hz = request.rate_hz;
  server.team_key = request.team_key;
  server.auth_log = request.auth_log;
  // The report's safety case: no command for 250 ms and the vehicle brakes to a stop.
  server.command_timeout_s = hw::hummer::kCommandTimeoutS;
  return body::HostedBody::start(std::move(vehicle), request.robot_id, server, error);
}

[[maybe_unused]] const bool registered = runtime::lcm::register_hardware_kind(
    {"nomad150",
     "nomad150:DEVICE[,baud=N][,timeout=S][,max_speed=M/S][,fault_after=S][,x=M,y=M[,heading=DEG]]"
     "[,teammates=status|vision]"
     "[,vision=DEVICE[,vision_baud=N][,fov=DEG][,a=COLOUR][,a_size=PX][,a_robot=ID]...]",
     &open_nomad150}) &&
    runtime::lcm::register_hardware_kind(
        {"hummer", "hummer[:serial=DEVICE[,timeout=S]|port=DEVICE][,x=M,y=M[,heading=DEG]][,max_speed=M/S]", &open_hummer});

}  // namespace
