// The golden CNL files (tests/cnl/testdata): each fail_*.cnl with cnlc's whole stderr
// (fail_*.expected: the rendered diagnostics and the summary line), each ok_*.cnl
// compiling with no diagnostic to the schedule in its ok_*.expected; and the
// controllers the build made from the ok files, run for a few cycles.
// scripts/regen-cnl-golden rewrites the expectations; review the diff.

#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/diagnostic_kinds.hpp"
#include "cohort/cnl/emitter.hpp"
#include "cohort/runtime/perception.hpp"
#include "cohort/support/diagnostic.hpp"

#include "cnl_golden_aura_wander.hpp"
#include "cnl_golden_fsa_state.hpp"
#include "cnl_golden_lists_and_checks.hpp"
#include "cnl_golden_minimal.hpp"

#include "golden_files.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace fs = std::filesystem;
using namespace cohort::cnl;
using cohort::support::FileLoader;
using cohort::support::SourceLoader;

using cohort::test::slurp;

namespace {

const fs::path kTestData(COHORT_CNL_TESTDATA_DIR);
// The library as regen-cnl-golden names it from inside testdata.
const std::string kLibrary = "../../../cnl/lib";

// The test files whose names start with `prefix`, sorted.
std::vector<fs::path> files(const std::string& prefix) { return cohort::test::golden_files(kTestData, prefix, ".cnl"); }

fs::path expected_of(const fs::path& cnl) {
  fs::path p = cnl;
  return p.replace_extension(".expected");
}

// Reads files by their paths relative to testdata, as cnlc does when run there:
// the diagnostics then name them as the expectations do, on any machine.
class TestDataLoader final : public SourceLoader {
 public:
  bool load(const std::string& path, std::string* text, std::string* error) override {
    return files_.load(resolve(path), text, error);
  }
  bool exists(const std::string& path) override { return files_.exists(resolve(path)); }

 private:
  static std::string resolve(const std::string& path) {
    return !path.empty() && path[0] == '/' ? path : (kTestData / path).string();
  }
  FileLoader files_;
};

struct Compiled {
  bool io_failure = false;
  bool ok = false;
  Program program;
  Network network;
  cohort::support::Diagnostics diagnostics;
  std::string stderr_text;  ///< What cnlc would print on stderr.
};

// What `cnlc --no-library -I ../../../cnl/lib <name>` does, run in testdata.
void compile_file(const std::string& name, Compiled& c) {
  TestDataLoader loader;
  LoadOptions options;
  options.search_path.push_back(kLibrary);
  const bool loaded = load_program(name, options, loader, c.program, c.diagnostics, &c.io_failure);
  c.ok = loaded && check(c.program, c.network, c.diagnostics);
  c.stderr_text = c.diagnostics.render();
  if (!c.ok && !c.io_failure) {
    const auto errors = c.diagnostics.error_count();
    const auto warnings = c.diagnostics.warning_count();
    char summary[96];
    std::snprintf(summary, sizeof summary, "%zu error%s, %zu warning%s\n", errors, errors == 1 ? "" : "s", warnings,
                  warnings == 1 ? "" : "s");
    c.stderr_text += summary;
  }
}

template <typename Controller>
cohort::runtime::Command run_cycles(int cycles) {
  std::string error;
  auto controller = Controller::create(7, &error);
  INFO(error);
  REQUIRE(controller);
  cohort::runtime::Perception perception;
  cohort::runtime::Command command;
  for (int i = 0; i < cycles; ++i) controller->step(perception, command);
  return command;
}

}  // namespace

TEST_CASE("each fail_*.cnl makes cnlc print exactly its .expected file, carets and summary included") {
  const auto fails = files("fail_");
  REQUIRE(fails.size() >= 80);
  for (const auto& path : fails) {
    const std::string name = path.filename().string();
    INFO(name);
    Compiled c;
    compile_file(name, c);
    REQUIRE(fs::exists(expected_of(path)));
    CHECK(c.stderr_text == slurp(expected_of(path)));
    CHECK_FALSE(c.diagnostics.all().empty());
    CHECK_FALSE(c.io_failure);
    // A file of warnings alone compiles.
    CHECK(c.ok == !c.diagnostics.has_errors());
  }
}

TEST_CASE("every CNL diagnostic kind has a failing example, and every example's diagnostic has a CNL kind") {
  for (const auto& kind : diagnostic_kinds()) {
    if (kind.example == DiagnosticExample::special) continue;  // diagnostic_kinds_test.cpp
    const std::string name = "fail_" + std::string(kind.name) + ".cnl";
    INFO(name);
    REQUIRE(fs::exists(kTestData / name));
    Compiled c;
    compile_file(name, c);
    const bool shown = std::any_of(c.diagnostics.all().begin(), c.diagnostics.all().end(),
                                   [&](const auto& d) { return d.kind == kind.id; });
    CHECK(shown);
  }
  for (const auto& path : files("fail_")) {
    Compiled c;
    compile_file(path.filename().string(), c);
    for (const auto& d : c.diagnostics.all()) {
      INFO(path.filename().string() << ": " << d.message);
      CHECK(kind_of(d) != nullptr);
    }
  }
}

TEST_CASE("each ok_*.cnl compiles with no diagnostic to the schedule in its .expected file, and emits C++") {
  const auto oks = files("ok_");
  REQUIRE(oks.size() >= 4);
  for (const auto& path : oks) {
    const std::string name = path.filename().string();
    INFO(name);
    Compiled c;
    compile_file(name, c);
    INFO(c.stderr_text);
    REQUIRE(c.ok);
    CHECK(c.diagnostics.all().empty());
    REQUIRE(fs::exists(expected_of(path)));
    CHECK(dump_schedule(c.program, c.network) == slurp(expected_of(path)));
    EmitOptions emit;
    emit.header_name = "golden.hpp";
    emit.header_path = "golden.hpp";
    emit.source_path = "golden.cpp";
    emit.generator = "golden test";
    const EmittedFiles out = emit_cpp(c.program, c.network, emit);
    CHECK(out.header.find("class " + class_name(c.network.name) + " final") != std::string::npos);
    CHECK_FALSE(out.source.empty());
    CHECK(out.main.find("make_controller") != std::string::npos);
  }
}

TEST_CASE("the controllers built from the ok files run") {
  SECTION("ok_minimal stands still") {
    const auto command = run_cycles<cohort::generated::ok_minimal::OkMinimal>(3);
    CHECK(command.velocity_mps.norm() == 0.0);
    CHECK(command.fsa_state == -1);
  }
  SECTION("ok_aura_wander moves at most at its top speed") {
    const auto command = run_cycles<cohort::generated::golden_aura_wander::GoldenAuraWander>(5);
    CHECK(command.mode == cohort::runtime::CommandMode::velocity);
    CHECK(std::isfinite(command.velocity_mps.norm()));
    CHECK(command.velocity_mps.norm() <= 3.0 + 1e-9);
  }
  SECTION("ok_lists_and_checks sums its terms and clips them to limit_mps") {
    // east + north at 0.5 each, the joystick idle: (0.5, 0.5), under the 4 m/s limit.
    const auto command = run_cycles<cohort::generated::golden_lists_and_checks::GoldenListsAndChecks>(2);
    CHECK(command.velocity_mps.x() == Approx(0.5));
    CHECK(command.velocity_mps.y() == Approx(0.5));
  }
  SECTION("ok_lists_and_checks binds a parameter with no range whatever its value") {
    std::string error;
    auto controller = cohort::generated::golden_lists_and_checks::GoldenListsAndChecks::create(7, &error);
    INFO(error);
    REQUIRE(controller);
    CHECK(controller->parameters().get("horizon_m") == 1e301);
    CHECK(controller->parameters().set("horizon_m", -1e305, &error));
    CHECK(controller->parameters().get("horizon_m") == -1e305);
  }
  SECTION("ok_fsa_state shows its state in the command") {
    const auto command = run_cycles<cohort::generated::golden_fsa_state::GoldenFsaState>(1);
    CHECK(command.fsa_state == 0);
  }
}

// The parameter store and its validator point into the controller: a copy or a move
// would leave them pointing at the old object.
TEST_CASE("a generated controller can be neither copied nor moved") {
  using Minimal = cohort::generated::ok_minimal::OkMinimal;
  using Lists = cohort::generated::golden_lists_and_checks::GoldenListsAndChecks;
  STATIC_REQUIRE_FALSE(std::is_copy_constructible_v<Minimal>);
  STATIC_REQUIRE_FALSE(std::is_copy_assignable_v<Minimal>);
  STATIC_REQUIRE_FALSE(std::is_move_constructible_v<Minimal>);
  STATIC_REQUIRE_FALSE(std::is_move_assignable_v<Minimal>);
  STATIC_REQUIRE_FALSE(std::is_copy_constructible_v<Lists>);
  STATIC_REQUIRE_FALSE(std::is_move_assignable_v<Lists>);
}
