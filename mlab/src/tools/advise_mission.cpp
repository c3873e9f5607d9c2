#include "cohort/mlab/tools/advise_mission.hpp"

#include "cohort/mlab/advise/advice.hpp"
#include "cohort/mlab/advise/apply_advice.hpp"
#include "cohort/mlab/advise/format_advice.hpp"
#include "cohort/mlab/cmdl/parser.hpp"
#include "cohort/mlab/make_plan.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/read_file.hpp"

#include <fstream>
#include <ostream>

namespace cohort::mlab::tools {
namespace {

std::string counted(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

void write_diagnostics(const support::Diagnostics& diags, std::ostream& err) {
  err << diags.render();
  if (!diags.all().empty())
    err << counted(diags.error_count(), "error") << ", " << counted(diags.warning_count(), "warning") << "\n";
}

}  // namespace

int advise_mission(const std::string& path, std::ostream& out, std::ostream& err, const AdviseOptions& options) {
  support::Diagnostics diags;
  std::string text, reason;
  if (!support::read_file(path, &text, &reason)) {
    err << path << ": error: cannot read '" << path << "': " << reason << "\n";
    return kAdviseUnreadable;
  }
  cmdl::Script script;
  Plan plan;
  // TELOP steps are kept, so that --apply sees every command that moves a unit.
  PlanOptions plan_options;
  plan_options.with_operator = true;
  bool ok = cmdl::parse_script(text, path, &script, diags);
  if (ok) ok = make_plan(script, plan_options, &plan, diags);
  if (!ok) {
    write_diagnostics(diags, err);
    return kAdviseErrors;
  }
  advise::RuleBase rules;
  bool unreadable = false;
  if (!advise::load_rule_base(options.rules_path, &rules, diags, &unreadable)) {
    if (unreadable) {
      err << options.rules_path << ": error: " << diags.all().back().message << "\n";
      return kAdviseUnreadable;
    }
    write_diagnostics(diags, err);
    return kAdviseErrors;
  }
  std::vector<advise::Leg> legs;
  std::string why;
  if (!advise::analyse_legs(plan, advise::LegOptions{}, &legs, &why)) {
    write_diagnostics(diags, err);
    err << path << ": error: " << why << "\n";
    return kAdviseErrors;
  }
  std::vector<advise::LegAdvice> advice;
  const bool values_ok = advise::advise_legs(plan, rules, legs, &advice, diags);
  write_diagnostics(diags, err);
  if (!values_ok) return kAdviseErrors;
  out << (options.json ? advise::format_advice_json(plan, rules, advice) : advise::format_advice(plan, rules, advice));
  if (options.apply_path.empty()) return kAdviseOk;
  const std::string advised =
      advise::apply_advice({text, &script, &plan, &rules, &advice, options.apply_path});
  std::ofstream file(options.apply_path, std::ios::binary | std::ios::trunc);
  file << advised;
  file.close();
  if (!file) {
    err << "mlab advise: cannot write " << options.apply_path << "\n";
    return kAdviseUnreadable;
  }
  if (!options.json) out << "mlab advise: wrote " << options.apply_path << "\n";
  return kAdviseOk;
}

}  // namespace cohort::mlab::tools
