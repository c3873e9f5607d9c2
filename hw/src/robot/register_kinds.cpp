// The hardware Cohort's robot executables can drive (`--hw`): registered with the
// runtime as the program starts. This file is linked into every robot executable
// (cmake/CohortCnl.cmake), so the runtime itself stays free of drivers.

#include "cohort/body/hosted_body.hpp"
#include "cohort/hw/nomad/nomad_body.hpp"
#include "cohort/hw/nomad/nomad_spec.hpp"
#include "cohort/runtime/lcm/robot_hardware.hpp"

namespace {

using namespace cohort;

std::unique_ptr<runtime::lcm::RobotHardware> open_nomad150(const runtime::lcm::HardwareRequest& request,
                                                           std::string* error) {
  hw::nomad::NomadSpec spec;
  if (!hw::nomad::parse_nomad_spec(request.spec, &spec, error)) return nullptr;
  auto base = hw::nomad::NomadBody::connect(spec.body, error);
  if (!base) return nullptr;
  body::BodyServerConfig server;
  server.lcm_url = request.lcm_url;
  server.rate_hz = request.rate_hz;
  server.teammates_from_status = spec.teammates_from_status;
  return body::HostedBody::start(std::move(base), request.robot_id, server, error);
}

[[maybe_unused]] const bool registered = runtime::lcm::register_hardware_kind(
    {"nomad150",
     "nomad150:DEVICE[,baud=N][,timeout=S][,max_speed=M/S][,x=M,y=M[,heading=DEG]][,teammates=status|vision]"
     "[,vision=DEVICE[,vision_baud=N][,fov=DEG][,a=COLOUR][,a_size=PX][,a_robot=ID]...]",
     &open_nomad150});

}  // namespace
