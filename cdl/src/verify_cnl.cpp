// cdlc's last check: the CNL it made compiles. The architecture libraries are CDL
// files a user may write; what they say of CNL procedures (their names, inputs and
// types) is only known to cnlc, so each network is compiled here with cnlc's
// library and a refusal is reported at the binding, with cnlc's own diagnostics.

#include "cohort/cdl/compiler.hpp"
#include "cohort/cdl/diagnostic_kinds.hpp"

#include "cohort/cnl/checker.hpp"

namespace cohort::cdl {
namespace {

// The robot's network from memory, everything else through the caller's loader.
class OverlayLoader final : public support::SourceLoader {
 public:
  OverlayLoader(support::SourceLoader& base, std::string path, const std::string& text)
      : base_(base), path_(std::move(path)), text_(text) {}
  bool load(const std::string& path, std::string* text, std::string* error) override {
    if (path == path_) {
      *text = text_;
      return true;
    }
    return base_.load(path, text, error);
  }
  bool exists(const std::string& path) override { return path == path_ || base_.exists(path); }

 private:
  support::SourceLoader& base_;
  std::string path_;
  const std::string& text_;
};

}  // namespace

bool verify_cnl(const Program& program, const std::vector<CompiledRobot>& robots, const cnl::LoadOptions& cnl_options,
                support::SourceLoader& loader, support::Diagnostics& diagnostics) {
  bool ok = true;
  cnl::ParseCache cache;
  cnl::LoadOptions options = cnl_options;
  if (options.cache == nullptr) options.cache = &cache;
  for (const auto& robot : robots) {
    const std::string path = robot.network + ".cnl";
    OverlayLoader overlay(loader, path, robot.cnl);
    cnl::Program cnl_program;
    cnl::Network network;
    support::Diagnostics cnl_diagnostics;
    if (cnl::compile(path, options, overlay, cnl_program, network, cnl_diagnostics)) continue;
    ok = false;
    Where at{program.main_file, 1, 1};
    for (const auto& b : program.bindings)
      if (b.agent == robot.agent) at = b.where;
    std::string first;
    for (const auto& d : cnl_diagnostics.all()) {
      if (d.severity() != support::Severity::error) continue;
      first = d.file + ":" + std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message;
      break;
    }
    diagnostics.report(kinds::cnl_refused, {program.files[static_cast<std::size_t>(at.file)], at.line, at.column},
                       "the CNL network made for agent '" + robot.agent + "' under '" + robot.architecture +
                           "' does not compile (is architecture '" + robot.architecture + "' right?): " + first +
                           " (cdlc --dump-cnl shows the network)");
  }
  return ok;
}

}  // namespace cohort::cdl
