// The golden operator scripts (tests/mlab/testdata/operator): each fail_*.op with the
// whole stderr of `mlab check mission.cmdl --operator fail_*.op` (fail_*.expected:
// every diagnostic, its line and caret, the summary line), each ok_*.op checking with
// no diagnostic to the plan and the script's actions in ok_*.expected.
// scripts/regen-operator-golden rewrites the expectations; review the diff.

#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/operator/check_operator.hpp"
#include "cohort/mlab/operator/diagnostic_kinds.hpp"
#include "cohort/mlab/operator/operator_script.hpp"
#include "cohort/mlab/operator/personality_file.hpp"
#include "cohort/support/diagnostic.hpp"
#include "golden_files.hpp"
#include "operator_check_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <optional>

namespace fs = std::filesystem;
using namespace cohort::mlab;
using cohort::mlab::test::check_operator_file;
using cohort::test::slurp;

namespace {

const fs::path kTestData(COHORT_OPERATOR_TESTDATA_DIR);

// The bare names of the scripts named `prefix`...; the working directory is testdata/operator.
std::vector<std::string> files(const std::string& prefix) {
  fs::current_path(kTestData);
  std::vector<std::string> out;
  for (const auto& p : cohort::test::golden_files(kTestData, prefix, ".op")) out.push_back(p.filename().string());
  return out;
}

std::string expected_of(const std::string& op) { return fs::path(op).replace_extension(".expected").string(); }

// Every diagnostic of a script, as mlab check reports them: its words, then the
// lines checked against the mission and the personality beside it.
std::vector<cohort::support::Diagnostic> diagnostics_of(const std::string& name) {
  cohort::support::Diagnostics diags;
  Plan plan;
  REQUIRE(load_plan(cohort::mlab::test::mission_of(name), &plan, diags));
  std::string path, why;
  std::optional<cohort::runtime::Personality> personality;
  REQUIRE(load_run_personality("", cohort::mlab::test::mission_of(name), &path, &personality, &why));
  OperatorScript script;
  load_operator_script(name, &script, diags);
  OperatorContext context;
  context.plan = &plan;
  context.personality = personality ? &*personality : nullptr;
  tools::CheckOptions scouts;
  cohort::mlab::test::scout_keys(&scouts);
  context.parameter_keys = scouts.parameter_keys;
  context.robot_traits = scouts.robot_traits;
  check_operator_script(script, context, diags);
  return diags.all();
}

}  // namespace

TEST_CASE("each fail_*.op checks to exactly the diagnostics in its .expected file, carets included") {
  const auto fails = files("fail_");
  REQUIRE(fails.size() >= op::diagnostic_kinds().size() - 1);
  for (const auto& name : fails) {
    INFO(name);
    const auto c = check_operator_file(name);
    REQUIRE(fs::exists(expected_of(name)));
    CHECK(c.err == slurp(expected_of(name)));
    CHECK(c.status == tools::kCheckErrors);
    CHECK(c.out.empty());
  }
}

TEST_CASE("every operator diagnostic kind has a failing example, and every example's diagnostic has an operator kind") {
  files("fail_");
  for (const auto& kind : op::diagnostic_kinds()) {
    if (kind.example == op::DiagnosticExample::special) continue;
    INFO(std::string(kind.name));
    const std::string name = "fail_" + std::string(kind.name) + ".op";
    REQUIRE(fs::exists(name));
    const auto all = diagnostics_of(name);
    CHECK(std::any_of(all.begin(), all.end(), [&](const auto& d) { return d.kind == kind.id; }));
  }
  for (const auto& name : files("fail_")) {
    for (const auto& d : diagnostics_of(name)) {
      INFO(name << ": " << d.message);
      CHECK(op::kind_of(d) != nullptr);
    }
  }
}

TEST_CASE("the operator catalogue's names are snake_case, each with a summary") {
  for (const auto& k : op::diagnostic_kinds()) {
    INFO(std::string(k.name));
    CHECK(k.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos);
    CHECK_FALSE(k.summary.empty());
  }
}

TEST_CASE("each ok_*.op checks with no diagnostic and prints the plan and its actions as in its .expected file") {
  const auto oks = files("ok_");
  REQUIRE_FALSE(oks.empty());
  for (const auto& name : oks) {
    INFO(name);
    const auto c = check_operator_file(name);
    INFO(c.err);
    CHECK(c.status == tools::kCheckOk);
    CHECK(c.err.empty());
    REQUIRE(fs::exists(expected_of(name)));
    CHECK(c.out == slurp(expected_of(name)));
  }
}
