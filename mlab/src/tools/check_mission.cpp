#include "cohort/mlab/tools/check_mission.hpp"

#include "cohort/mlab/describe_plan.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/support/diagnostic.hpp"

#include <ostream>

namespace cohort::mlab::tools {
namespace {

std::string counted(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

int check_mission(const std::string& path, std::ostream& out, std::ostream& err) {
  support::Diagnostics diags;
  Plan plan;
  bool unreadable = false;
  const bool ok = load_plan(path, &plan, diags, &unreadable);
  if (unreadable) {
    // A file-level error has no line to show, so it is written GCC's way for files.
    err << path << ": error: " << diags.all().front().message << "\n";
    return kCheckUnreadable;
  }
  err << diags.render();
  if (!diags.all().empty())
    err << counted(diags.error_count(), "error") << ", " << counted(diags.warning_count(), "warning") << "\n";
  if (!ok) return kCheckErrors;
  out << describe_plan(plan);
  return kCheckOk;
}

}  // namespace cohort::mlab::tools
