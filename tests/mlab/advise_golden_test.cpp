// The golden rule bases (tests/mlab/testdata/rules): each fail_*.rules with the whole
// stderr of `mlab advise missions/dogleg --rules fail_*.rules` (fail_*.expected: every
// diagnostic, its line and caret, the summary line), each ok_*.rules advising with no
// diagnostic, the advice in ok_*.expected; and the demo mission's advice from the
// shipped rule base (dogleg.expected). scripts/regen-rules-golden rewrites the
// expectations; review the diff.

#include "advise_check_support.hpp"
#include "golden_files.hpp"

#include "cohort/mlab/advise/diagnostic_kinds.hpp"
#include "cohort/mlab/advise/rule_base.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/read_file.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;
using namespace cohort::mlab;
using cohort::mlab::test::advise_with;
using cohort::test::slurp;

namespace {

const fs::path kTestData(COHORT_RULES_TESTDATA_DIR);

// The bare names of the rule files named `prefix`...; the working directory is testdata/rules.
std::vector<std::string> files(const std::string& prefix) {
  fs::current_path(kTestData);
  std::vector<std::string> out;
  for (const auto& p : cohort::test::golden_files(kTestData, prefix, ".rules")) out.push_back(p.filename().string());
  return out;
}

std::string expected_of(const std::string& rules) { return fs::path(rules).replace_extension(".expected").string(); }

}  // namespace

TEST_CASE("each fail_*.rules advises to exactly the diagnostics in its .expected file, carets included") {
  const auto fails = files("fail_");
  REQUIRE(fails.size() >= advise::diagnostic_kinds().size() - 2);
  for (const auto& name : fails) {
    INFO(name);
    const auto a = advise_with(name);
    REQUIRE(fs::exists(expected_of(name)));
    CHECK(a.err == slurp(expected_of(name)));
    CHECK(a.status == tools::kAdviseErrors);
    CHECK(a.out.empty());
  }
}

TEST_CASE("every rule-base diagnostic kind has a failing example, and every example's diagnostic has a kind") {
  files("fail_");
  for (const auto& kind : advise::diagnostic_kinds()) {
    if (kind.example == advise::DiagnosticExample::special) continue;
    INFO(std::string(kind.name));
    const std::string name = "fail_" + std::string(kind.name) + ".rules";
    REQUIRE(fs::exists(name));
    // The kind's name stands in the rendered diagnostics only through its message, so
    // the example is parsed again and its kinds compared by id.
    cohort::support::Diagnostics diags;
    advise::RuleBase base;
    advise::load_rule_base(name, &base, diags);
    const auto a = advise_with(name);
    if (kind.stage == advise::DiagnosticStage::advice) {
      CHECK(diags.all().empty());
      CHECK(a.err.find("error: rule '") != std::string::npos);
    } else {
      const auto& all = diags.all();
      CHECK(std::any_of(all.begin(), all.end(), [&](const auto& d) { return d.kind == kind.id; }));
    }
  }
  for (const auto& name : files("fail_")) {
    cohort::support::Diagnostics diags;
    advise::RuleBase base;
    advise::load_rule_base(name, &base, diags);
    for (const auto& d : diags.all()) {
      INFO(name << ": " << d.message);
      CHECK(advise::kind_of(d) != nullptr);
    }
  }
}

TEST_CASE("the rules catalogue's names are snake_case, each with a summary") {
  for (const auto& k : advise::diagnostic_kinds()) {
    INFO(std::string(k.name));
    CHECK(k.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos);
    CHECK_FALSE(k.summary.empty());
  }
}

TEST_CASE("each ok_*.rules advises the demo mission with no diagnostic, as in its .expected file") {
  const auto oks = files("ok_");
  REQUIRE(oks.size() >= 2);
  for (const auto& name : oks) {
    INFO(name);
    const auto a = advise_with(name);
    INFO(a.err);
    CHECK(a.status == tools::kAdviseOk);
    CHECK(a.err.empty());
    REQUIRE(fs::exists(expected_of(name)));
    CHECK(a.out == slurp(expected_of(name)));
  }
}

TEST_CASE("the demo mission's advice from the shipped rule base is the one in dogleg.expected") {
  files("ok_");
  const auto a = advise_with("../../../../mlab/rules/formation.rules");
  INFO(a.err);
  CHECK(a.status == tools::kAdviseOk);
  CHECK(a.err.empty());
  CHECK(a.out == slurp("dogleg.expected"));
}

TEST_CASE("a rule base that cannot be read is a cannot_read_rules error at its path, and exit status 2") {
  files("ok_");
  cohort::support::Diagnostics diags;
  advise::RuleBase base;
  bool unreadable = false;
  CHECK_FALSE(advise::load_rule_base("no_such.rules", &base, diags, &unreadable));
  CHECK(unreadable);
  REQUIRE(diags.all().size() == 1);
  CHECK(diags.all()[0].kind == advise::kinds::cannot_read_rules);
  CHECK(diags.all()[0].file == "no_such.rules");
  const auto a = advise_with("no_such.rules");
  CHECK(a.status == tools::kAdviseUnreadable);
  CHECK(a.err.rfind("no_such.rules: error: cannot read 'no_such.rules': ", 0) == 0);
}

TEST_CASE("a duplicate rule's note points at the rule's first name") {
  cohort::support::Diagnostics diags;
  advise::RuleBase base;
  CHECK_FALSE(advise::parse_rule_base("rule a: recommend formation line because \"x\"\n"
                                      "rule a: recommend formation column because \"y\"\n",
                                      "t.rules", &base, diags));
  REQUIRE(diags.all().size() == 2);
  CHECK(diags.all()[0].kind == advise::kinds::duplicate_rule);
  CHECK(diags.all()[1].kind == advise::kinds::first_defined);
  CHECK(diags.all()[1].line == 1);
  CHECK(diags.all()[1].column == 6);
  REQUIRE(base.rules.size() == 1);
  CHECK(base.rules[0].because == "x");
}
