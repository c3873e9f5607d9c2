#include "cohort/mlab/load_plan.hpp"

#include "cohort/mlab/cmdl/parser.hpp"
#include "cohort/support/diagnostic.hpp"

namespace cohort::mlab {

bool load_plan(const std::string& path, Plan* out, support::Diagnostics& diags, bool* unreadable,
               const PlanOptions& options) {
  cmdl::Script script;
  bool cannot_read = false;
  const bool parsed = cmdl::load_script(path, &script, diags, &cannot_read);
  if (unreadable != nullptr) *unreadable = cannot_read;
  if (!parsed) {
    *out = Plan{};
    out->script_path = path;
    return false;
  }
  return make_plan(script, options, out, diags);
}

}  // namespace cohort::mlab
