// The catalogue of cnlc's diagnostics (cohort/cnl/diagnostic_kinds.hpp): its patterns,
// and the two kinds about unreadable files, which no file in the repository can show.

#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/diagnostic_kinds.hpp"
#include "cohort/support/source_loader.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace cohort::cnl;
using cohort::support::FileLoader;
using cohort::support::MemoryLoader;
using cohort::support::SourceLoader;
using cohort::support::Diagnostics;

namespace {

const DiagnosticKind& kind(std::string_view id) {
  for (const auto& k : diagnostic_kinds())
    if (k.id == id) return k;
  FAIL("no kind " << std::string(id));
  return diagnostic_kinds().front();
}

}  // namespace

TEST_CASE("the catalogue's ids are unique snake_case names with a pattern and a summary") {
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
  CHECK(diagnostic_kinds().size() >= 80);
}

TEST_CASE("a pattern matches the whole message, a star any text") {
  const auto& unknown = kind("unknown_procedure");
  CHECK(matches(unknown, "unknown procedure 'gain' for node 'g'"));
  CHECK(matches(unknown, "unknown procedure '' for node ''"));
  CHECK_FALSE(matches(unknown, "unknown procedure 'gain' for node 'g' and more"));
  CHECK_FALSE(matches(unknown, "an unknown procedure 'gain' for node 'g'"));
  const auto& twice = kind("name_declared_twice");
  CHECK(matches(twice, "'drive' is declared twice (first at a.cnl:1:2)"));
  CHECK_FALSE(matches(twice, "type 'number' is declared twice (first at a.cnl:1:2)"));
  cohort::support::Diagnostic d;
  d.message = "type 'number' is declared twice (first at a.cnl:1:2)";
  CHECK(kind_of(d) == &kind("type_declared_twice"));
  d.severity = cohort::support::Severity::warning;
  CHECK(kind_of(d) == nullptr);
  d.message = "node 'x' is never used: no node reads it and it is not public";
  CHECK(kind_of(d) == &kind("unused_node"));
}

TEST_CASE("a main file that cannot be read is a cannot_read_main error and an I/O failure") {
  FileLoader loader;
  Program program;
  Diagnostics diagnostics;
  bool io_failure = false;
  const std::string missing = "/nonexistent/cohort/cnl/no_such_network.cnl";
  CHECK_FALSE(load_program(missing, {}, loader, program, diagnostics, &io_failure));
  CHECK(io_failure);
  REQUIRE(diagnostics.all().size() == 1);
  CHECK(kind_of(diagnostics.all()[0]) == &kind("cannot_read_main"));
  CHECK(diagnostics.all()[0].message == "cannot read: No such file or directory");
  CHECK(diagnostics.all()[0].file == missing);
}

TEST_CASE("a used file that exists but cannot be read is a cannot_read_used error") {
  // /proc/self/mem is a regular file whose first page is never mapped: reading it
  // from its start fails with EIO, whoever runs the test.
  MemoryLoader memory;
  memory.add("main.cnl", "use \"/proc/self/mem\";\n");
  // The main file from memory, the used one from disk.
  struct Both final : SourceLoader {
    MemoryLoader* memory = nullptr;
    FileLoader disk;
    bool load(const std::string& path, std::string* text, std::string* error) override {
      return memory->exists(path) ? memory->load(path, text, error) : disk.load(path, text, error);
    }
    bool exists(const std::string& path) override { return memory->exists(path) || disk.exists(path); }
  } loader;
  loader.memory = &memory;
  Program program;
  Diagnostics diagnostics;
  bool io_failure = true;
  CHECK_FALSE(load_program("main.cnl", {}, loader, program, diagnostics, &io_failure));
  CHECK_FALSE(io_failure);
  REQUIRE(diagnostics.all().size() == 1);
  const auto& d = diagnostics.all()[0];
  CHECK(kind_of(d) == &kind("cannot_read_used"));
  CHECK(d.message.rfind("cannot read \"/proc/self/mem\": ", 0) == 0);
  CHECK(d.line == 1);
  CHECK(d.column == 5);
}
