#pragma once
/// What follows `--hw nomad150:` on a robot executable's command line: the base's
/// device, then KEY=VALUE settings, comma-separated (docs/hardware.md):
///   baud=N           the line's baud rate (38400)
///   timeout=S        conf_tm, whole seconds 1..255 (1)
///   max_speed=M/S    the fastest translation asked (0.6)
///   x=M,y=M          where the robot stands at connection (world frame), and
///   heading=DEG      which way it faces; without heading, the compass says
///   teammates=status teammates as their status reports place them (the default), or
///   teammates=vision as the vision board sees them alone (needs vision=)
///   vision=DEVICE    a Cognachrome vision board on a second line, and its settings:
///   vision_baud=N    its line's baud rate (38400)
///   fov=DEG          its camera's horizontal field of view (60)
///   a=COLOUR         what channel a is trained on (a red, b green, c blue), and so b, c
///   a_size=PX        its target's blob size at 1 m (a Nomad 150's tape: 87.7)
///   a_robot=ID       channel a is teammate ID's tape (not an object)

#include "cohort/hw/nomad/nomad_body.hpp"

#include <string>
#include <string_view>

namespace cohort::hw::nomad {

struct NomadSpec {
  NomadBodyConfig body;
  bool teammates_from_status = true;
};

/// Reads a spec. False with `error` ("x=abc: needs a number", "y= without x=", an
/// unknown key...) for anything else.
bool parse_nomad_spec(std::string_view spec, NomadSpec* out, std::string* error);

}  // namespace cohort::hw::nomad
