#include "cohort/mlab/make_plan.hpp"

#include "builder.hpp"

#include <algorithm>
#include <utility>

namespace cohort::mlab {

namespace plan {

void Builder::report(const support::DiagnosticKindId& kind, const SourcePlace& at, std::string message) {
  support::Diagnostic d{kind, at.file, at.line, at.column, std::move(message)};
  if (kind.severity == support::Severity::note && !reports_.empty()) {
    reports_.back().push_back(std::move(d));
    return;
  }
  if (kind.severity == support::Severity::error) errors_ = true;
  reports_.push_back({std::move(d)});
}

void Builder::flush() {
  std::stable_sort(reports_.begin(), reports_.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a.front().line, a.front().column) < std::make_pair(b.front().line, b.front().column);
  });
  for (const auto& group : reports_)
    for (const auto& d : group) diags.report(d.kind, {d.file, d.line, d.column}, d.message);
  reports_.clear();
}

}  // namespace plan

bool make_plan(const cmdl::Script& script, const PlanOptions& options, Plan* out, support::Diagnostics& diags) {
  *out = Plan{};
  out->script_path = script.file;
  const std::size_t errors_before = diags.error_count();
  plan::Builder b(script, options, *out, diags);
  plan::resolve_overlay(b);
  plan::resolve_world(b);
  plan::resolve_team(b);
  plan::resolve_steps(b);
  b.flush();
  return diags.error_count() == errors_before;
}

}  // namespace cohort::mlab
