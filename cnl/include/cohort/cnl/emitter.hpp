#pragma once
/// The C++ backend of cnlc: one controller class (the contract in DESIGN.md) in a
/// header and its definitions, plus a `main` that hosts it on the executive and LCM.
/// Procedure bodies keep `#line` directives pointing at their .cnl lines.

#include "cohort/cnl/ast.hpp"
#include "cohort/cnl/network.hpp"

#include <string>

namespace cohort::cnl {

struct EmitOptions {
  std::string header_name;   ///< How the .cpp files include the header ("robot.hpp").
  std::string header_path;   ///< The header's path, for its own `#line` directives.
  std::string source_path;   ///< The .cpp's path, likewise.
  std::string cpp_namespace; ///< "" = cohort::generated::<network name>.
  std::string generator;     ///< "cnlc 0.1.0", for the banner.
};

struct EmittedFiles {
  std::string header;  ///< The controller class and its procedures.
  std::string source;  ///< Its definitions and make_controller().
  std::string main;    ///< main(): robot_main() with make_controller().
};

/// The class is named after the network in CamelCase (formation_robot: FormationRobot).
std::string class_name(const std::string& network_name);

/// Precondition: check() accepted `program` into `network`.
EmittedFiles emit_cpp(const Program& program, const Network& network, const EmitOptions& options);

}  // namespace cohort::cnl
