// The catalogue of cdlc's diagnostics (cohort/cdl/diagnostic_kinds.hpp): its entries,
// found by the kind a diagnostic carries, and the kinds no golden file can show: files
// that cannot be read, and a library file missing from the search path.

#include "cohort/cdl/compiler.hpp"
#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/support/source_loader.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace cohort::cdl;
using cohort::support::Diagnostic;
using cohort::support::Diagnostics;

namespace {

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

TEST_CASE("the CDL catalogue's names are snake_case, each with a summary") {
  for (const auto& k : diagnostic_kinds()) {
    INFO(std::string(k.name));
    CHECK(k.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos);
    CHECK_FALSE(k.summary.empty());
  }
  CHECK(diagnostic_kinds().size() >= 140);
}

TEST_CASE("a CDL diagnostic's entry is found by the kind it carries, whatever its text") {
  Diagnostic d;
  d.kind = kinds::unknown_argument_none;
  d.message = "behavior 'noise' has no parameter 'speed'; its parameters are persistence_cycles";
  REQUIRE(kind_of(d) != nullptr);
  CHECK(kind_of(d)->name == "unknown_argument_none");
  CHECK(kind_of(d)->stage == DiagnosticStage::elaborator);
  d.kind = kinds::state_never_entered;
  REQUIRE(kind_of(d) != nullptr);
  CHECK(kind_of(d)->name == "state_never_entered");
  CHECK(d.severity() == cohort::support::Severity::warning);
  d.kind = kinds::first_defined_here;
  CHECK(d.severity() == cohort::support::Severity::note);
  // No kind, or another catalogue's: no CDL entry.
  d.kind = {};
  CHECK(kind_of(d) == nullptr);
  d.kind = {"cnl", kinds::first_defined_here.index, cohort::support::Severity::note};
  CHECK(kind_of(d) == nullptr);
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
  CHECK(diagnostics.all()[0].kind == kinds::cannot_read_main);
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
  CHECK(d.kind == kinds::cannot_read_file);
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
  CHECK(diagnostics.all()[0].kind == kinds::cannot_find_library);
  CHECK(diagnostics.all()[0].message == "cannot find the library file \"robots.cdl\" (looked for nowhere/robots.cdl)");
  CHECK(diagnostics.all()[0].line == 2);
  CHECK(diagnostics.all()[1].kind == kinds::cannot_find_library);
  CHECK(diagnostics.all()[1].message == "cannot find the library file \"aura.cdl\" (looked for nowhere/aura.cdl)");
  // At the architecture's name in the binding.
  CHECK(diagnostics.all()[1].column == 11);
}
