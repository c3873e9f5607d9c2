// libFuzzer entry point for cnlc's front end and back end: any bytes in as the main
// .cnl file, with the behavior library served from memory, through load, parse,
// check and (when the network is accepted) the C++ emitter; never a crash, a hang,
// a leak or a broken promise of compile()'s contract.

#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/emitter.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <dirent.h>
#include <string>
#include <string_view>
#include <vector>

#ifndef COHORT_CNL_LIBRARY_DIR
#error "COHORT_CNL_LIBRARY_DIR must name cnl/lib"
#endif

namespace {

// Stops the run with the input saved, as any crash would.
void require(bool condition) {
  if (!condition) __builtin_trap();
}

// The library's files as "lib/<name>.cnl", read once before the first input.
std::vector<std::pair<std::string, std::string>>& library() {
  static std::vector<std::pair<std::string, std::string>> files;
  return files;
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

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const std::string dir = COHORT_CNL_LIBRARY_DIR;
  DIR* d = ::opendir(dir.c_str());
  require(d != nullptr);
  while (const dirent* entry = ::readdir(d)) {
    const std::string name = entry->d_name;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".cnl") == 0)
      library().emplace_back("lib/" + name, read_whole(dir + "/" + name));
  }
  ::closedir(d);
  require(!library().empty());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cohort::cnl;
  cohort::support::MemoryLoader loader;
  for (const auto& [path, text] : library()) loader.add(path, text);
  loader.add("fuzz.cnl", std::string(reinterpret_cast<const char*>(data), size));
  LoadOptions options;
  options.search_path.push_back("lib");

  Program program;
  Network network;
  cohort::support::Diagnostics diags;
  bool io_failure = true;
  const bool loaded = load_program("fuzz.cnl", options, loader, program, diags, &io_failure);
  require(!io_failure);
  require(loaded == !diags.has_errors());
  require(!program.files.empty() && program.files[0] == "fuzz.cnl");
  const std::string ast = dump_ast(program);
  (void)ast;

  const bool checked = loaded && check(program, network, diags);
  require(checked == !diags.has_errors());
  for (const auto& d : diags.all()) {
    require(d.line >= 1 && d.column >= 1);
    require(!d.message.empty());
  }
  const std::string rendered = diags.render();
  require(diags.all().empty() == rendered.empty());
  if (!checked) return 0;

  // An accepted network is whole: one command, every node scheduled once, after its sources.
  require(network.command_node >= 0 && network.command_node < static_cast<int>(program.nodes.size()));
  require(network.nodes.size() == program.nodes.size());
  require(network.schedule.size() == program.nodes.size());
  std::vector<int> position(program.nodes.size(), -1);
  for (std::size_t i = 0; i < network.schedule.size(); ++i) {
    const int n = network.schedule[i];
    require(n >= 0 && n < static_cast<int>(program.nodes.size()) && position[static_cast<std::size_t>(n)] < 0);
    position[static_cast<std::size_t>(n)] = static_cast<int>(i);
  }
  for (std::size_t n = 0; n < network.nodes.size(); ++n) {
    const ResolvedNode& node = network.nodes[n];
    require(node.decl != nullptr && node.procedure != nullptr);
    require(node.inputs.size() == node.procedure->inputs.size());
    for (const auto& input : node.inputs)
      for (const auto& source : input.sources)
        if (source.kind == ResolvedSource::Kind::node) {
          require(source.index >= 0 && source.index < static_cast<int>(program.nodes.size()));
          require(position[static_cast<std::size_t>(source.index)] < position[n]);
        }
  }
  const std::string schedule = dump_schedule(program, network);
  require(!schedule.empty());

  EmitOptions emit;
  emit.header_name = "fuzz.hpp";
  emit.header_path = "out/fuzz.hpp";
  emit.source_path = "out/fuzz.cpp";
  emit.generator = "cnlc fuzz";
  const EmittedFiles files = emit_cpp(program, network, emit);
  require(!files.header.empty() && !files.source.empty() && !files.main.empty());
  return 0;
}
