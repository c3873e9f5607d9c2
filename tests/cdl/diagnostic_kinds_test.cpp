// The catalogue of cdlc's diagnostics (cohort/cdl/diagnostic_kinds.hpp): its patterns,
// and the kinds no golden file can show: files that cannot be read, and a library
// file missing from the search path.

#include "cohort/cdl/compiler.hpp"
#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/support/source_loader.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace cohort::cdl;
using cohort::support::Diagnostics;

namespace {

const DiagnosticKind& kind(std::string_view id) {
  for (const auto& k : diagnostic_kinds())
    if (k.id == id) return k;
  FAIL("no kind " << std::string(id));
  return diagnostic_kinds().front();
}

// The main file from memory, any other file from disk.
struct MemoryThenDisk final : cohort::support::SourceLoader {
  cohort::support::MemoryLoader memory;
  cohort::support::FileLoader disk;
  bool load(const std::string& path, std::string* text, std::string* error) override {
    return memory.exists(path) ? memory.load(path, text, error) : disk.load(path, text, error);
  }
  bool exists(const std::string& path) override { return memory.exists(path) || disk.exists(path); }
};

}  // namespace

TEST_CASE("the CDL catalogue's ids are unique snake_case names with a pattern and a summary") {
  std::set<std::string_view> ids;
  for (const auto& k : diagnostic_kinds()) {
    INFO(std::string(k.id));
    CHECK(ids.insert(k.id).second);
    CHECK(k.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos);
    CHECK_FALSE(k.pattern.empty());
    CHECK_FALSE(k.summary.empty());
    // A pattern is never all wildcard: it has to recognise its messages.
    CHECK(k.pattern.find_first_not_of("* '") != std::string_view::npos);
  }
  CHECK(diagnostic_kinds().size() >= 140);
}

TEST_CASE("a CDL pattern matches the whole message, a star any text") {
  const auto& unknown = kind("unknown_agent");
  CHECK(matches(unknown, "unknown agent 'Scout'"));
  CHECK(matches(unknown, "unknown agent ''"));
  CHECK_FALSE(matches(unknown, "unknown agent 'Scout' and more"));
  CHECK_FALSE(matches(unknown, "an unknown agent 'Scout'"));
  cohort::support::Diagnostic d;
  d.message = "architecture 'aura' has no parameter 'speed'";
  CHECK(kind_of(d) == &kind("unknown_arch_param"));
  d.message = "behavior 'noise' has no parameter 'speed'; its parameters are persistence_cycles";
  CHECK(kind_of(d) == &kind("unknown_argument"));
  d.message = "behavior 'stop' has no parameter 'speed' (it takes none)";
  CHECK(kind_of(d) == &kind("unknown_argument_none"));
  d.message = "'x' takes a number but mission.goal is a point";
  CHECK(kind_of(d) == &kind("mission_goal_type"));
  d.message = "'x' takes a number but 'p' is a point";
  CHECK(kind_of(d) == &kind("parameter_type_mismatch"));
  d.severity = cohort::support::Severity::warning;
  CHECK(kind_of(d) == nullptr);
  d.message = "state 'T' is never entered: no transition goes to it";
  CHECK(kind_of(d) == &kind("state_never_entered"));
  d.severity = cohort::support::Severity::note;
  d.message = "first defined here";
  CHECK(kind_of(d) == &kind("first_defined_here"));
}

TEST_CASE("a CDL main file that cannot be read is a cannot_read_main error and an I/O failure") {
  cohort::support::FileLoader loader;
  Program program;
  Diagnostics diagnostics;
  bool io_failure = false;
  const std::string missing = "/nonexistent/cohort/cdl/no_such_team.cdl";
  CHECK_FALSE(load_program(missing, {}, loader, program, diagnostics, &io_failure));
  CHECK(io_failure);
  REQUIRE(diagnostics.all().size() == 1);
  CHECK(kind_of(diagnostics.all()[0]) == &kind("cannot_read_main"));
  CHECK(diagnostics.all()[0].message == "cannot read: No such file or directory");
  CHECK(diagnostics.all()[0].file == missing);
}

TEST_CASE("an imported CDL file that exists but cannot be read is a cannot_read_file error") {
  // /proc/self/mem is a regular file whose first page is never mapped: reading it
  // from its start fails with EIO, whoever runs the test.
  MemoryThenDisk loader;
  loader.memory.add("main.cdl", "import \"/proc/self/mem\";\n");
  Program program;
  Diagnostics diagnostics;
  bool io_failure = true;
  CHECK_FALSE(load_program("main.cdl", {}, loader, program, diagnostics, &io_failure));
  CHECK_FALSE(io_failure);
  REQUIRE(diagnostics.all().size() == 1);
  const auto& d = diagnostics.all()[0];
  CHECK(kind_of(d) == &kind("cannot_read_file"));
  CHECK(d.message.rfind("cannot read \"/proc/self/mem\": ", 0) == 0);
  CHECK(d.line == 1);
  CHECK(d.column == 8);
}

TEST_CASE("a binding whose library files are on no search path is a cannot_find_library error") {
  cohort::support::MemoryLoader loader;
  loader.add("team.cdl", "agent A = stop();\nbind A to aura on holonomic;\n");
  LoadOptions options;
  options.search_path.push_back("nowhere");
  Program program;
  Diagnostics diagnostics;
  bool io_failure = true;
  CHECK_FALSE(load_program("team.cdl", options, loader, program, diagnostics, &io_failure));
  CHECK_FALSE(io_failure);
  REQUIRE(diagnostics.all().size() == 2);
  CHECK(kind_of(diagnostics.all()[0]) == &kind("cannot_find_library"));
  CHECK(diagnostics.all()[0].message == "cannot find the library file \"robots.cdl\" (looked for nowhere/robots.cdl)");
  CHECK(diagnostics.all()[0].line == 2);
  CHECK(kind_of(diagnostics.all()[1]) == &kind("cannot_find_library"));
  CHECK(diagnostics.all()[1].message == "cannot find the library file \"aura.cdl\" (looked for nowhere/aura.cdl)");
  // At the architecture's name in the binding.
  CHECK(diagnostics.all()[1].column == 11);
}
