// libFuzzer entry point for CMDL: any bytes as a mission script, parsed and, when its
// syntax is sound, resolved into a plan against a fixed overlay served from memory;
// never a crash, a hang or a broken promise of parse_script's and make_plan's contracts.

#include "cohort/mlab/cmdl/parser.hpp"
#include "cohort/mlab/describe_plan.hpp"
#include "cohort/mlab/make_plan.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/read_file.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

// Stops the run with the input saved, as any crash would.
void require(bool condition) {
  if (!condition) __builtin_trap();
}

// The golden files' overlay, read once; every OVERLAY line gets it, but one naming
// "missing" (so that the unreadable case is fuzzed too).
const std::string& overlay_text() {
  static const std::string text = [] {
    std::string t, error;
    if (!cohort::support::read_file(COHORT_CMDL_FUZZ_OVERLAY, &t, &error)) std::abort();
    return t;
  }();
  return text;
}

bool finite(const cohort::runtime::Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cohort::mlab;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  cohort::support::Diagnostics diags;
  cmdl::Script script;
  const bool parsed = cmdl::parse_script(text, "fuzz.cmdl", &script, diags);

  // The result says whether there were errors, and there are never more than the limit.
  require(parsed == !diags.has_errors());
  require(diags.error_count() <= static_cast<std::size_t>(cmdl::kMaxErrors));
  for (const auto& step : script.steps) {
    require(!step.label.empty());
    for (const auto& c : step.commands) require(c.verb != cohort::runtime::MissionCommand::none);
  }

  if (parsed) {
    PlanOptions options;
    options.read_file = [](const std::string& path, std::string* out, std::string* error) {
      if (path.find("missing") != std::string::npos) {
        *error = "No such file or directory";
        return false;
      }
      *out = overlay_text();
      return true;
    };
    Plan plan;
    const std::size_t before = diags.error_count();
    const bool planned = make_plan(script, options, &plan, diags);
    require(planned == (diags.error_count() == before));
    // The plan's indices hold together, whatever was reported.
    for (std::size_t i = 0; i < plan.robots.size(); ++i) {
      require(plan.robots[i].id == static_cast<std::int32_t>(i));
      require(plan.robots[i].kind < plan.kinds.size());
    }
    for (const auto& u : plan.units) {
      for (const auto id : u.members) require(id >= 0 && static_cast<std::size_t>(id) < plan.robots.size());
      for (const auto sub : u.subunits) require(sub < plan.units.size());
      if (u.parent) require(*u.parent < plan.units.size());
    }
    for (const auto& step : plan.steps) {
      for (const auto& c : step.commands) {
        if (c.unit) require(*c.unit < plan.units.size());
        for (const auto& p : c.waypoints) require(finite(p));
        require(std::isfinite(c.speed_mps) && c.speed_mps >= 0.0);
        require(std::isfinite(c.timeout_s) && c.timeout_s >= 0.0);
      }
    }
    const std::string description = describe_plan(plan);
    require(!description.empty() && description.back() == '\n');
  }

  for (const auto& d : diags.all()) {
    require(d.line >= 1 && d.column >= 1);
    require(!d.message.empty());
  }
  const std::string rendered = diags.render();
  require(diags.all().empty() == rendered.empty());
  return 0;
}
