#include "cohort/mlab/tools/check_mission.hpp"

#include "cohort/mlab/describe_plan.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/operator/check_operator.hpp"
#include "cohort/mlab/operator/operator_script.hpp"
#include "cohort/mlab/operator/personality_file.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/format_number.hpp"

#include <ostream>

namespace cohort::mlab::tools {
namespace {

std::string counted(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// The operator script's actions, by time, after the plan.
std::string describe_script(const OperatorScript& script, const std::string& personality_path) {
  std::string out = "operator: " + script.file + " (" + counted(script.lines.size(), "action") + ")\n";
  if (!personality_path.empty()) out += "  personality: " + personality_path + "\n";
  for (const auto& l : script.lines)
    out += "  at " + support::shortest_number(l.time_s) + "  " + format_operator_action(l.action) + "\n";
  return out;
}

}  // namespace

int check_mission(const std::string& path, std::ostream& out, std::ostream& err, const CheckOptions& options) {
  support::Diagnostics diags;
  Plan plan;
  bool unreadable = false;
  PlanOptions plan_options;
  plan_options.with_operator = !options.operator_path.empty();
  const bool ok = load_plan(path, &plan, diags, &unreadable, plan_options);
  if (unreadable) {
    // A file-level error has no line to show, so it is written GCC's way for files.
    err << path << ": error: " << diags.all().front().message << "\n";
    return kCheckUnreadable;
  }
  bool script_ok = true;
  OperatorScript script;
  std::string personality_path;
  if (ok && !options.operator_path.empty()) {
    std::optional<runtime::Personality> personality;
    std::string why;
    bool no_file = false;
    if (!load_run_personality(options.personality_path, path, &personality_path, &personality, &why, &no_file)) {
      err << diags.render();
      if (no_file) err << "error: " << why << "\n";
      else err << why;
      return no_file ? kCheckUnreadable : kCheckErrors;
    }
    bool cannot_read = false;
    script_ok = load_operator_script(options.operator_path, &script, diags, &cannot_read);
    if (cannot_read) {
      err << options.operator_path << ": error: " << diags.all().back().message << "\n";
      return kCheckUnreadable;
    }
    OperatorContext context;
    context.plan = &plan;
    context.personality = personality ? &*personality : nullptr;
    context.parameter_keys = options.parameter_keys;
    context.robot_traits = options.robot_traits;
    if (!check_operator_script(script, context, diags)) script_ok = false;
  }
  err << diags.render();
  if (!diags.all().empty())
    err << counted(diags.error_count(), "error") << ", " << counted(diags.warning_count(), "warning") << "\n";
  if (!ok || !script_ok) return kCheckErrors;
  out << describe_plan(plan);
  if (!options.operator_path.empty()) out << describe_script(script, personality_path);
  return kCheckOk;
}

}  // namespace cohort::mlab::tools
