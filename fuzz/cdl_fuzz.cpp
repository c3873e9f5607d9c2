// libFuzzer entry point for cdlc's front end and elaborator: any bytes in as the main
// .cdl file, with the CDL library (robots.cdl, aura.cdl, ...) and the CNL library served
// from memory, through load, parse and elaborate; every network an accepted program
// yields is then compiled by cnlc's library, which must accept it. Never a crash, a
// hang, a leak or a broken promise of load_program()'s and elaborate()'s contracts.

#include "cohort/cdl/compiler.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#ifndef COHORT_CDL_LIBRARY_DIR
#error "COHORT_CDL_LIBRARY_DIR must name cdl/lib"
#endif
#ifndef COHORT_CNL_LIBRARY_DIR
#error "COHORT_CNL_LIBRARY_DIR must name cnl/lib"
#endif
#ifndef COHORT_CDL_GOLDEN_ARCH
#error "COHORT_CDL_GOLDEN_ARCH must name tests/cdl/testdata/golden_arch.cdl"
#endif

namespace {

// Stops the run with the input saved, as any crash would.
void require(bool condition) {
  if (!condition) __builtin_trap();
}

using Files = std::vector<std::pair<std::string, std::string>>;

// The CDL library's files as "lib/<name>.cdl" (with the golden files' architecture,
// lib/golden_arch.cdl, so that the golden files as seeds reach the elaborator), the
// CNL library's as "cnl/<name>.cnl", read once before the first input.
Files& cdl_library() {
  static Files files;
  return files;
}
Files& cnl_library() {
  static Files files;
  return files;
}

// COHORT_CDL_FUZZ_NO_CNL=1 skips compiling the elaborated CNL (to fuzz the CDL side
// alone while a known elaborator bug is open).
bool check_cnl() {
  static const bool on = std::getenv("COHORT_CDL_FUZZ_NO_CNL") == nullptr;
  return on;
}

std::string read_whole(const std::string& path) {
  std::string text;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return text;
  char buffer[8192];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, got);
  std::fclose(f);
  return text;
}

void read_dir(const std::string& dir, const std::string& ext, const std::string& prefix, Files& out) {
  DIR* d = ::opendir(dir.c_str());
  require(d != nullptr);
  while (const dirent* entry = ::readdir(d)) {
    const std::string name = entry->d_name;
    if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0)
      out.emplace_back(prefix + name, read_whole(dir + "/" + name));
  }
  ::closedir(d);
  require(!out.empty());
}

void check_diagnostics(const cohort::support::Diagnostics& diags) {
  for (const auto& d : diags.all()) {
    require(d.line >= 1 && d.column >= 1);
    require(!d.message.empty());
  }
  const std::string rendered = diags.render();
  require(diags.all().empty() == rendered.empty());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  read_dir(COHORT_CDL_LIBRARY_DIR, ".cdl", "lib/", cdl_library());
  cdl_library().emplace_back("lib/golden_arch.cdl", read_whole(COHORT_CDL_GOLDEN_ARCH));
  require(!cdl_library().back().second.empty());
  read_dir(COHORT_CNL_LIBRARY_DIR, ".cnl", "cnl/", cnl_library());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace cdl = cohort::cdl;
  namespace cnl = cohort::cnl;
  cohort::support::MemoryLoader loader;
  for (const auto& [path, text] : cdl_library()) loader.add(path, text);
  loader.add("fuzz.cdl", std::string(reinterpret_cast<const char*>(data), size));
  cdl::LoadOptions options;
  options.search_path.push_back("lib");

  cdl::Program program;
  cohort::support::Diagnostics diags;
  bool io_failure = true;
  const bool loaded = cdl::load_program("fuzz.cdl", options, loader, program, diags, &io_failure);
  require(!io_failure);
  require(loaded == !diags.has_errors());
  require(!program.files.empty() && program.files[0] == "fuzz.cdl");
  const std::string ast = cdl::dump_ast(program);
  (void)ast;

  std::vector<cdl::CompiledRobot> robots;
  bool elaborated = loaded && cdl::elaborate(program, "", robots, diags);
  if (elaborated) {
    // cdlc's last check, as the tool makes it: the networks compile with cnlc.
    cohort::support::MemoryLoader cnl_loader;
    for (const auto& [path, text] : cnl_library()) cnl_loader.add(path, text);
    cnl::LoadOptions cnl_options;
    cnl_options.search_path.push_back("cnl");
    elaborated = cdl::verify_cnl(program, robots, cnl_options, cnl_loader, diags);
  }
  require(elaborated == !diags.has_errors());
  check_diagnostics(diags);
  if (!elaborated) return 0;

  // One network per binding, each named, and each one cnlc accepts.
  require(robots.size() == program.bindings.size());
  for (const auto& robot : robots) {
    require(!robot.network.empty() && !robot.agent.empty() && !robot.cnl.empty());
    if (!check_cnl()) continue;
    cohort::support::MemoryLoader cnl_loader;
    for (const auto& [path, text] : cnl_library()) cnl_loader.add(path, text);
    cnl_loader.add("robot.cnl", robot.cnl);
    cnl::LoadOptions cnl_options;
    cnl_options.search_path.push_back("cnl");
    cnl::Program cnl_program;
    cnl::Network network;
    cohort::support::Diagnostics cnl_diags;
    bool cnl_io_failure = true;
    const bool compiled = cnl::compile("robot.cnl", cnl_options, cnl_loader, cnl_program, network, cnl_diags,
                                       &cnl_io_failure);
    if (!compiled && std::getenv("COHORT_CDL_FUZZ_VERBOSE") != nullptr)
      std::fprintf(stderr, "%s\n%s", robot.cnl.c_str(), cnl_diags.render().c_str());
    require(!cnl_io_failure);
    require(compiled);
  }
  return 0;
}
