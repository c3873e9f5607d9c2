// The catalogue of cnlc's diagnostics (cohort/cnl/diagnostic_kinds.hpp): its entries,
// found by the kind a diagnostic carries, and the two kinds about unreadable files,
// which no file in the repository can show.

#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/diagnostic_kinds.hpp"
#include "cohort/support/source_loader.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace cohort::cnl;
using cohort::support::Diagnostic;
using cohort::support::Diagnostics;
using cohort::support::FileLoader;
using cohort::support::MemoryLoader;
using cohort::support::SourceLoader;

TEST_CASE("the catalogue's names are snake_case, each with a summary") {
  for (const auto& k : diagnostic_kinds()) {
    INFO(std::string(k.name));
    CHECK(k.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos);
    CHECK_FALSE(k.summary.empty());
  }
  CHECK(diagnostic_kinds().size() >= 80);
}

TEST_CASE("a diagnostic's entry is found by the kind it carries, whatever its text") {
  Diagnostic d;
  d.kind = kinds::type_declared_twice;
  d.message = "node 'x' is never used: no node reads it and it is not public";
  REQUIRE(kind_of(d) != nullptr);
  CHECK(kind_of(d)->name == "type_declared_twice");
  CHECK(kind_of(d)->stage == DiagnosticStage::checker);
  d.kind = kinds::unused_node;
  REQUIRE(kind_of(d) != nullptr);
  CHECK(kind_of(d)->name == "unused_node");
  CHECK(d.severity() == cohort::support::Severity::warning);
  // No kind, or another catalogue's: no CNL entry.
  d.kind = {};
  CHECK(kind_of(d) == nullptr);
  d.kind = {"cdl", kinds::unused_node.index, cohort::support::Severity::warning};
  CHECK(kind_of(d) == nullptr);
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
  CHECK(diagnostics.all()[0].kind == kinds::cannot_read_main);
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
  CHECK(d.kind == kinds::cannot_read_used);
  CHECK(d.message.rfind("cannot read \"/proc/self/mem\": ", 0) == 0);
  CHECK(d.line == 1);
  CHECK(d.column == 5);
}
