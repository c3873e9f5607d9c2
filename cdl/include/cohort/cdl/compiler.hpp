#pragma once
/// cdlc as a library: load a .cdl file with what it imports and the architecture
/// libraries and robot types its bindings name, check it, and emit one CNL network
/// per binding (AuRA: vectors summed by gain; UGV: steering and speed votes to the
/// arbiters). The tool's main and the tests call these; nothing here prints or exits.

#include "cohort/cdl/ast.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/source_loader.hpp"
#include "cohort/support/version.hpp"

#include <string>
#include <vector>

namespace cohort::cdl {

/// The version the banners of the CNL it emits name: the project's.
inline constexpr const char* kVersion = support::kVersion;

struct LoadOptions {
  /// Folders searched, in order, for imports after the importing file's own folder;
  /// the last is usually Cohort's library (aura.cdl, ugv.cdl, robots.cdl).
  std::vector<std::string> search_path;
};

/// One robot executable's configuration: an agent bound to an architecture and a
/// robot type, as a CNL network.
struct CompiledRobot {
  std::string agent;
  std::string architecture;
  std::string robot;
  std::string network;  ///< The CNL network's (and the executable's) name.
  std::string cnl;      ///< The CNL text.
};

/// Reads `main_file` and every file it imports, then robots.cdl and the library of
/// each architecture a binding names (aura.cdl, ugv.cdl) unless the program defines
/// it. False when a file could not be read or had syntax errors.
bool load_program(const std::string& main_file, const LoadOptions& options, support::SourceLoader& loader,
                  Program& program, support::Diagnostics& diagnostics, bool* io_failure = nullptr);

/// Checks the whole program and elaborates every binding into CNL. `robot_override`
/// (non-empty) rebinds every agent to that robot type (cohort_add_robot's ROBOT).
/// False when an error was reported.
bool elaborate(const Program& program, const std::string& robot_override, std::vector<CompiledRobot>& robots,
               support::Diagnostics& diagnostics);

/// Compiles each robot's CNL with cnlc's library (`cnl_options`' search path, files
/// through `loader`) and reports, at its binding, any network cnlc would refuse: an
/// architecture library naming a CNL procedure or input that does not exist, or
/// wiring a type to another. False when one was refused.
bool verify_cnl(const Program& program, const std::vector<CompiledRobot>& robots,
                const cnl::LoadOptions& cnl_options, support::SourceLoader& loader, support::Diagnostics& diagnostics);

/// `--dump-ast`: every definition, one per line, with its location.
std::string dump_ast(const Program& program);

/// `--dot`: every agent's configuration tree and FSAs as one Graphviz digraph
/// (`dot -Tsvg team.dot -o team.svg`).
std::string to_dot(const Program& program);

}  // namespace cohort::cdl
