// The golden CDL files (tests/cdl/testdata): each fail_*.cdl with cdlc's whole stderr
// (fail_*.expected: the rendered diagnostics and, when it fails, the summary line),
// each ok_*.cdl elaborating with no diagnostic to the CNL in its ok_*.expected (what
// `cdlc --dump-cnl` prints), every network of which cnlc's library accepts.
// scripts/regen-cdl-golden rewrites the expectations; review the diff.

#include "cohort/cdl/compiler.hpp"
#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/support/diagnostic.hpp"

#include "golden_files.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

using cohort::test::slurp;

namespace {

const fs::path kTestData(COHORT_CDL_TESTDATA_DIR);
// The folder regen-cdl-golden searches, named from inside testdata: Cohort's library.
// The golden architecture (golden_arch.cdl) is imported, so found beside the files.
const std::vector<std::string> kSearchPath{"../../../cdl/lib"};

// The test files whose names start with `prefix`, sorted.
std::vector<fs::path> files(const std::string& prefix) { return cohort::test::golden_files(kTestData, prefix, ".cdl"); }

fs::path expected_of(const fs::path& cdl) {
  fs::path p = cdl;
  return p.replace_extension(".expected");
}

// Reads files by their paths relative to testdata, as cdlc does when run there:
// the diagnostics then name them as the expectations do, on any machine.
class TestDataLoader final : public cohort::support::SourceLoader {
 public:
  bool load(const std::string& path, std::string* text, std::string* error) override {
    return files_.load(resolve(path), text, error);
  }
  bool exists(const std::string& path) override { return files_.exists(resolve(path)); }

 private:
  static std::string resolve(const std::string& path) {
    return !path.empty() && path[0] == '/' ? path : (kTestData / path).string();
  }
  cohort::support::FileLoader files_;
};

struct Elaborated {
  bool io_failure = false;
  bool ok = false;
  cohort::cdl::Program program;
  std::vector<cohort::cdl::CompiledRobot> robots;
  cohort::support::Diagnostics diagnostics;
  std::string stderr_text;  ///< What cdlc would print on stderr.
  std::string dump_cnl;     ///< What cdlc --dump-cnl would print on stdout.
};

// What `cdlc --no-library -I ../../../cdl/lib [--dump-cnl] <name>` does, run in testdata.
void elaborate_file(const std::string& name, Elaborated& e) {
  TestDataLoader loader;
  cohort::cdl::LoadOptions options;
  options.search_path = kSearchPath;
  const bool loaded = cohort::cdl::load_program(name, options, loader, e.program, e.diagnostics, &e.io_failure);
  e.ok = loaded && cohort::cdl::elaborate(e.program, "", e.robots, e.diagnostics);
  if (e.ok) {
    // cdlc's last check: the networks compile with cnlc's library.
    cohort::cnl::LoadOptions cnl_options;
    cnl_options.search_path.push_back(COHORT_CNL_LIBRARY_DIR);
    e.ok = cohort::cdl::verify_cnl(e.program, e.robots, cnl_options, loader, e.diagnostics);
  }
  e.stderr_text = e.diagnostics.render();
  if (!e.ok && !e.io_failure) {
    const auto errors = e.diagnostics.error_count();
    const auto warnings = e.diagnostics.warning_count();
    char summary[96];
    std::snprintf(summary, sizeof summary, "%zu error%s, %zu warning%s\n", errors, errors == 1 ? "" : "s", warnings,
                  warnings == 1 ? "" : "s");
    e.stderr_text += summary;
  }
  if (e.ok)
    for (const auto& r : e.robots) e.dump_cnl += r.cnl;
}

// cnlc's library on one elaborated network, served from memory, with cnl/lib on its
// search path (read from disk).
struct CnlResult {
  bool ok = false;
  std::string diagnostics;
  std::string network_name;
};

CnlResult compile_cnl(const cohort::cdl::CompiledRobot& robot) {
  struct Loader final : cohort::support::SourceLoader {
    cohort::support::MemoryLoader memory;
    cohort::support::FileLoader disk;
    bool load(const std::string& path, std::string* text, std::string* error) override {
      return memory.exists(path) ? memory.load(path, text, error) : disk.load(path, text, error);
    }
    bool exists(const std::string& path) override { return memory.exists(path) || disk.exists(path); }
  } loader;
  const std::string file = robot.network + ".cnl";
  loader.memory.add(file, robot.cnl);
  cohort::cnl::LoadOptions options;
  options.search_path.push_back(COHORT_CNL_LIBRARY_DIR);
  cohort::cnl::Program program;
  cohort::cnl::Network network;
  cohort::support::Diagnostics diagnostics;
  CnlResult out;
  out.ok = cohort::cnl::compile(file, options, loader, program, network, diagnostics) && diagnostics.all().empty();
  out.diagnostics = diagnostics.render();
  out.network_name = network.name;
  return out;
}

}  // namespace

TEST_CASE("each fail_*.cdl makes cdlc print exactly its .expected file, carets and summary included") {
  const auto fails = files("fail_");
  REQUIRE(fails.size() >= 140);
  for (const auto& path : fails) {
    const std::string name = path.filename().string();
    INFO(name);
    Elaborated e;
    elaborate_file(name, e);
    REQUIRE(fs::exists(expected_of(path)));
    CHECK(e.stderr_text == slurp(expected_of(path)));
    CHECK_FALSE(e.diagnostics.all().empty());
    CHECK_FALSE(e.io_failure);
    // A file of warnings alone elaborates.
    CHECK(e.ok == !e.diagnostics.has_errors());
  }
}

TEST_CASE("every CDL diagnostic kind has a failing example, and every example's diagnostic has a CDL kind") {
  using cohort::cdl::diagnostic_kinds;
  using cohort::cdl::kind_of;
  for (const auto& kind : diagnostic_kinds()) {
    if (kind.example == cohort::cdl::DiagnosticExample::special) continue;  // diagnostic_kinds_test.cpp
    const std::string name = "fail_" + std::string(kind.name) + ".cdl";
    INFO(name);
    REQUIRE(fs::exists(kTestData / name));
    Elaborated e;
    elaborate_file(name, e);
    const bool shown = std::any_of(e.diagnostics.all().begin(), e.diagnostics.all().end(),
                                   [&](const auto& d) { return d.kind == kind.id; });
    CHECK(shown);
  }
  for (const auto& path : files("fail_")) {
    Elaborated e;
    elaborate_file(path.filename().string(), e);
    for (const auto& d : e.diagnostics.all()) {
      INFO(path.filename().string() << ": " << d.message);
      CHECK(kind_of(d) != nullptr);
    }
  }
}

TEST_CASE("each ok_*.cdl elaborates with no diagnostic to the CNL in its .expected file, which cnlc accepts") {
  const auto oks = files("ok_");
  REQUIRE(oks.size() >= 5);
  for (const auto& path : oks) {
    const std::string name = path.filename().string();
    INFO(name);
    Elaborated e;
    elaborate_file(name, e);
    INFO(e.stderr_text);
    REQUIRE(e.ok);
    CHECK(e.diagnostics.all().empty());
    REQUIRE(fs::exists(expected_of(path)));
    CHECK(e.dump_cnl == slurp(expected_of(path)));
    REQUIRE(e.robots.size() == e.program.bindings.size());
    for (const auto& robot : e.robots) {
      INFO(robot.network);
      const CnlResult cnl = compile_cnl(robot);
      INFO(cnl.diagnostics);
      CHECK(cnl.ok);
      CHECK(cnl.network_name == robot.network);
    }
  }
}

TEST_CASE("an agent bound to two robot types makes one network per robot type, named after it") {
  Elaborated e;
  elaborate_file("ok_two_robots.cdl", e);
  REQUIRE(e.ok);
  REQUIRE(e.robots.size() == 2);
  CHECK(e.robots[0].network == "roamer_walker");
  CHECK(e.robots[1].network == "roamer_blind");
  CHECK(e.robots[0].agent == "Roamer");
  CHECK(e.robots[1].robot == "blind");
  // walker overrides mini's max_velocity; blind keeps it.
  CHECK(e.robots[0].cnl.find("param number max_velocity = 1.5;") != std::string::npos);
  CHECK(e.robots[1].cnl.find("param number max_velocity = 2;") != std::string::npos);
}
