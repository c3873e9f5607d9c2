#include "cohort/mlab/run/robot_executables.hpp"

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace cohort::mlab {
namespace {

bool executable_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && access(path.c_str(), X_OK) == 0;
}

std::string expand(const std::string& written, const std::string& script_dir) {
  if (!written.empty() && written[0] == '~') {
    const char* home = std::getenv("HOME");
    return std::string(home ? home : "") + written.substr(1);
  }
  if (!written.empty() && written[0] == '/') return written;
  return (std::filesystem::path(script_dir) / written).string();
}

bool this_host(const std::string& host) {
  if (host.empty() || host == "localhost" || host == "127.0.0.1") return true;
  char name[HOST_NAME_MAX + 1] = {};
  if (gethostname(name, sizeof name) != 0) return false;
  const std::string mine(name);
  return host == mine || host.rfind(mine + ".", 0) == 0;
}

}  // namespace

bool is_default_robot_name(std::string_view executable) {
  return executable == "ROBOT" || executable == "mlab-2.0-robot" || executable == "robot";
}

bool resolve_executables(const Plan& plan, const ExecutableOptions& options, std::vector<ResolvedKind>* out,
                         std::vector<std::string>* notes, std::string* error) {
  out->clear();
  std::string missing;
  const std::string script_dir = std::filesystem::path(plan.script_path).parent_path().string();
  for (const auto& kind : plan.kinds) {
    ResolvedKind r;
    const std::pair<std::string, std::string>* mapping = nullptr;
    for (const auto& m : options.mappings)
      if (m.first == kind.name || m.first == kind.executable) mapping = &m;
    if (mapping != nullptr) {
      r.executable = is_default_robot_name(mapping->second) ? options.default_robot : mapping->second;
      r.default_robot = is_default_robot_name(mapping->second);
      if (!executable_file(r.executable)) {
        missing += "\n  --robot " + mapping->first + "=" + mapping->second + ": no executable file " + r.executable;
      }
    } else if (is_default_robot_name(kind.executable)) {
      r.executable = options.default_robot;
      r.default_robot = true;
      if (!executable_file(r.executable))
        missing += "\n  the default robot (" + kind.executable + ") is not built: no executable " + r.executable;
    } else {
      r.executable = expand(kind.executable, script_dir);
      if (!executable_file(r.executable))
        missing += "\n  " + kind.where.file + ":" + std::to_string(kind.where.line) + ": NEW-ROBOT " + kind.name +
                   " runs \"" + kind.executable + "\", which does not exist here; map it with --robot " +
                   kind.name + "=EXECUTABLE (or =ROBOT for the default robot)";
    }
    if (!this_host(kind.host))
      notes->push_back("NEW-ROBOT " + kind.name + " names host \"" + kind.host +
                       "\", which is not this machine: mlab starts it here (robots on other machines: mlab run "
                       "--robots)");
    out->push_back(std::move(r));
  }
  if (!missing.empty()) {
    if (error) *error = "robots without a program to run:" + missing;
    return false;
  }
  return true;
}

}  // namespace cohort::mlab
