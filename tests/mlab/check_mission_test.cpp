// `mlab check` (check_mission): its exit statuses and what it writes where.

#include "check_support.hpp"
#include "cohort/mlab/cmdl/diagnostic_kinds.hpp"
#include "cohort/mlab/load_plan.hpp"
#include "cohort/mlab/tools/check_mission.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

using namespace cohort::mlab;
using cohort::mlab::test::check;
using cohort::mlab::test::Checked;

namespace {

const std::string kTestData(COHORT_CMDL_TESTDATA_DIR);

}  // namespace

TEST_CASE("mlab check prints the plan of a valid script on stdout and exits 0") {
  const Checked c = check(kTestData + "/ok_basic.cmdl");
  CHECK(c.status == tools::kCheckOk);
  CHECK(c.err.empty());
  CHECK(c.out.rfind("mission: \"Basic\"\n", 0) == 0);
  CHECK(c.out.find("  2b. scouts-1 MOVETO BP-End at (850, 300) radius 4\n") != std::string::npos);
}

TEST_CASE("mlab check writes warnings and their count on stderr, and still the plan, for a valid script") {
  const Checked c = check(kTestData + "/fail_duplicate_label.cmdl");
  CHECK(c.status == tools::kCheckOk);
  CHECK(c.err.find(": warning: step label '1' is given again (first at line 7)\n") != std::string::npos);
  CHECK(c.err.find("\n0 errors, 1 warning\n") != std::string::npos);
  CHECK_FALSE(c.out.empty());
}

TEST_CASE("mlab check exits 1 for a script with errors, with every diagnostic and no plan") {
  const Checked c = check(kTestData + "/fail_several_errors.cmdl");
  CHECK(c.status == tools::kCheckErrors);
  CHECK(c.out.empty());
  CHECK(c.err.find("fail_several_errors.cmdl:3:19: error: unexpected 'extra' in the OVERLAY statement\n") !=
        std::string::npos);
  CHECK(c.err.substr(c.err.find_last_of('\n', c.err.size() - 2) + 1) == "5 errors, 0 warnings\n");
}

TEST_CASE("mlab check exits 2 for a script it cannot read, naming the file and the reason") {
  const Checked c = check(kTestData + "/no_such_mission");
  CHECK(c.status == tools::kCheckUnreadable);
  CHECK(c.out.empty());
  const std::string path = kTestData + "/no_such_mission";
  CHECK(c.err == path + ": error: cannot read '" + path + "': No such file or directory\n");
  // That diagnostic is the catalogue's cannot_read_script kind, which no golden file shows.
  cohort::support::Diagnostics diags;
  Plan plan;
  bool unreadable = false;
  CHECK_FALSE(load_plan(path, &plan, diags, &unreadable));
  CHECK(unreadable);
  REQUIRE(diags.all().size() == 1);
  CHECK(diags.all()[0].kind == cmdl::kinds::cannot_read_script);
  CHECK(diags.all()[0].message == "cannot read '" + path + "': No such file or directory");
  REQUIRE(cmdl::kind_of(diags.all()[0]) != nullptr);
  CHECK(cmdl::kind_of(diags.all()[0])->example == cmdl::DiagnosticExample::special);
}

TEST_CASE("mlab check of a folder is an I/O error too") {
  const Checked c = check(kTestData);
  CHECK(c.status == tools::kCheckUnreadable);
  CHECK(c.err.find(": error: cannot read '") != std::string::npos);
}
