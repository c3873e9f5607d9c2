// The golden CMDL files (tests/mlab/testdata/cmdl): each fail_*.cmdl with the whole
// stderr of `mlab check` (fail_*.expected: the rendered diagnostics and the summary
// line), each ok_*.cmdl checking with no diagnostic to the plan in ok_*.expected (what
// `mlab check` prints). scripts/regen-cmdl-golden rewrites the expectations; review
// the diff. The checks run inside testdata, so files are named as the expectations
// name them.

#include "check_support.hpp"
#include "cohort/mlab/cmdl/diagnostic_kinds.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/tools/check_mission.hpp"
#include "cohort/odl/diagnostic_kinds.hpp"
#include "cohort/support/diagnostic.hpp"

#include "golden_files.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace cohort::mlab;
using cohort::mlab::test::check;
using cohort::mlab::test::Checked;
using cohort::support::Diagnostic;
using cohort::support::Diagnostics;

using cohort::test::slurp;

namespace {

const fs::path kTestData(COHORT_CMDL_TESTDATA_DIR);

// The bare names of the test files whose names start with `prefix`, sorted; the
// working directory is testdata from here on.
std::vector<std::string> files(const std::string& prefix) {
  fs::current_path(kTestData);
  std::vector<std::string> out;
  for (const auto& path : cohort::test::golden_files(kTestData, prefix, ".cmdl")) out.push_back(path.filename().string());
  return out;
}

std::string expected_of(const std::string& cmdl) { return fs::path(cmdl).replace_extension(".expected").string(); }

// Every diagnostic of a file, as check_mission reports them.
std::vector<Diagnostic> diagnostics_of(const std::string& name) {
  Diagnostics diags;
  Plan plan;
  load_plan(name, &plan, diags);
  return diags.all();
}
}  // namespace

TEST_CASE("each fail_*.cmdl checks to exactly the diagnostics in its .expected file, carets included") {
  const auto fails = files("fail_");
  REQUIRE(fails.size() >= cmdl::diagnostic_kinds().size() - 1);
  for (const auto& name : fails) {
    INFO(name);
    const Checked c = check(name);
    REQUIRE(fs::exists(expected_of(name)));
    CHECK(c.err == slurp(expected_of(name)));
    CHECK_FALSE(c.err.empty());
    // Errors exit 1 and print no plan; warnings alone exit 0 with the plan.
    const bool errors = c.err.find(": error: ") != std::string::npos;
    CHECK(c.status == (errors ? tools::kCheckErrors : tools::kCheckOk));
    CHECK(c.out.empty() == errors);
  }
}

TEST_CASE("every CMDL diagnostic kind has a failing example, and every example's diagnostic has a CMDL or ODL kind") {
  files("fail_");
  for (const auto& kind : cmdl::diagnostic_kinds()) {
    if (kind.example == cmdl::DiagnosticExample::special) continue;  // check_mission_test.cpp
    INFO(std::string(kind.name));
    const std::string name = "fail_" + std::string(kind.name) + ".cmdl";
    REQUIRE(fs::exists(name));
    const auto all = diagnostics_of(name);
    CHECK(std::any_of(all.begin(), all.end(), [&](const Diagnostic& d) { return d.kind == kind.id; }));
  }
  // Control measures, in the overlay or in the script, are ODL's.
  for (const auto& name : files("fail_")) {
    for (const auto& d : diagnostics_of(name)) {
      INFO(name << ": " << d.message);
      CHECK((cmdl::kind_of(d) != nullptr || cohort::odl::kind_of(d) != nullptr));
    }
  }
}

TEST_CASE("the CMDL catalogue's names are snake_case, each with a summary") {
  for (const auto& k : cmdl::diagnostic_kinds()) {
    INFO(std::string(k.name));
    CHECK(k.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos);
    CHECK_FALSE(k.summary.empty());
  }
}

TEST_CASE("each ok_*.cmdl checks with no diagnostic and prints exactly the plan in its .expected file") {
  const auto oks = files("ok_");
  REQUIRE(oks.size() == 3);
  for (const auto& name : oks) {
    INFO(name);
    const Checked c = check(name);
    INFO(c.err);
    CHECK(c.status == tools::kCheckOk);
    CHECK(c.err.empty());
    REQUIRE(fs::exists(expected_of(name)));
    CHECK(c.out == slurp(expected_of(name)));
  }
}
