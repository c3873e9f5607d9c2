// Reading files and sources: read_file, the loaders the compilers read through, and
// the paths `use` and `import` resolve to.

#include "cohort/support/path.hpp"
#include "cohort/support/read_file.hpp"
#include "cohort/support/source_loader.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace cohort::support;

namespace {

// A file of `text` in a fresh folder under the temporary directory.
fs::path scratch_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "cohort_support_tests";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

TEST_CASE("read_file reads every byte of a file, and says why it cannot read one") {
  const fs::path path = scratch_file("bytes.txt", std::string("one\ntwo\0three", 13));
  std::string text = "old", error;
  REQUIRE(read_file(path.string(), &text, &error));
  CHECK(text == std::string("one\ntwo\0three", 13));
  CHECK_FALSE(read_file((path.parent_path() / "no_such_file").string(), &text, &error));
  CHECK(error == "No such file or directory");
  CHECK_FALSE(read_file(path.parent_path().string(), &text, &error));
  CHECK(error == "Is a directory");
}

TEST_CASE("a FileLoader finds regular files only, a MemoryLoader serves the texts it was given") {
  const fs::path path = scratch_file("team.cnl", "network team;\n");
  FileLoader disk;
  CHECK(disk.exists(path.string()));
  CHECK_FALSE(disk.exists(path.parent_path().string()));
  std::string text, error;
  REQUIRE(disk.load(path.string(), &text, &error));
  CHECK(text == "network team;\n");

  MemoryLoader memory;
  memory.add("lib/aura.cnl", "use \"core.cnl\";\n");
  CHECK(memory.exists("lib/aura.cnl"));
  CHECK_FALSE(memory.exists("aura.cnl"));
  REQUIRE(memory.load("lib/aura.cnl", &text, &error));
  CHECK(text == "use \"core.cnl\";\n");
  CHECK_FALSE(memory.load("aura.cnl", &text, &error));
  CHECK(error == "No such file or directory");
}

TEST_CASE("a used file's path is joined to the using file's folder unless it is absolute") {
  CHECK(folder_of("lib/aura.cnl") == "lib/");
  CHECK(folder_of("/usr/share/cohort/cnl/core.cnl") == "/usr/share/cohort/cnl/");
  CHECK(folder_of("team.cdl") == "");
  CHECK(join_path("lib/", "aura.cnl") == "lib/aura.cnl");
  CHECK(join_path("lib", "aura.cnl") == "lib/aura.cnl");
  CHECK(join_path("", "aura.cnl") == "aura.cnl");
  CHECK(join_path("lib/", "/abs/aura.cnl") == "/abs/aura.cnl");
}
