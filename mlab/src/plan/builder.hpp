#pragma once
// What make_plan's parts share while they fill a plan: the script, the plan, the
// diagnostics, and what one part learns for the next (whether the overlay could be
// read, which robots are placed).

#include "cohort/mlab/cmdl/diagnostic_kinds.hpp"
#include "cohort/mlab/cmdl/script.hpp"
#include "cohort/mlab/make_plan.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/support/diagnostic.hpp"

#include <string>
#include <vector>

namespace cohort::mlab::plan {

// make_plan's parts report CMDL's kinds.
namespace kinds = cmdl::kinds;

class Builder {
 public:
  Builder(const cmdl::Script& s, const PlanOptions& o, Plan& p, support::Diagnostics& d)
      : script(s), options(o), plan(p), diags(d) {}

  const cmdl::Script& script;
  const PlanOptions& options;
  Plan& plan;
  support::Diagnostics& diags;
  bool has_overlay = false;     // An OVERLAY statement was given.
  bool overlay_read = false;    // ... and its file could be read.

  // The parts report in their own order; `flush` passes the reports on in the order
  // of the script's lines, each note after the report it belongs to.
  void report(const support::DiagnosticKindId& kind, const SourcePlace& at, std::string message);
  void flush();
  bool has_errors() const { return errors_; }

 private:
  std::vector<std::vector<support::Diagnostic>> reports_;  // Each with its notes.
  bool errors_ = false;
};

// MISSION NAME, SCENARIO, the overlay file and the script's own measures.
void resolve_overlay(Builder& b);
// SET and CREATE-OBSTACLES.
void resolve_world(Builder& b);
// NEW-ROBOT, ROBOT and the UNIT trees: kinds, robots and units.
void resolve_team(Builder& b);
// The steps and their commands, with their points found in the overlay.
void resolve_steps(Builder& b);

}  // namespace cohort::mlab::plan
