// cdlc: compiles a CDL configuration (docs/cdl.md) to one CNL network per binding of
// an agent to an architecture and a robot type. Exit status: 0 compiled, 1 the input
// has errors, 2 usage or I/O.

#include "cohort/cdl/compiler.hpp"
#include "cohort/cnl/tool_support.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cstdio>
#include <string>
#include <vector>

#ifndef COHORT_CNL_LIBRARY_DIR
#define COHORT_CNL_LIBRARY_DIR ""
#endif
#ifndef COHORT_CDL_LIBRARY_DIR
#define COHORT_CDL_LIBRARY_DIR ""
#endif

namespace {

constexpr const char* kUsage =
    "usage: cdlc [options] team.cdl\n"
    "  -o FILE.cnl       write the one selected binding's CNL network to FILE.cnl\n"
    "  --out-dir DIR     write every binding's network to DIR/<network>.cnl\n"
    "  --agent NAME      select the bindings of agent NAME\n"
    "  --robot TYPE      bind to robot type TYPE instead of the binding's own; with\n"
    "                    --agent, the agent's own binding on TYPE when it has one\n"
    "  -I DIR            look for imported files in DIR too (repeatable)\n"
    "  --no-library      do not look in Cohort's CDL library (aura, ugv, robots)\n"
    "  --dump-ast        print the definitions read\n"
    "  --dump-cnl        print the CNL of the selected bindings\n"
    "  --dot FILE        write the configuration tree and every FSA as a Graphviz graph\n"
    "  --depfile FILE    with -o: write a Makefile rule naming every file read\n"
    "  --list            print the selected bindings: network agent architecture robot\n"
    "  --version         print the version\n"
    "Without -o or --out-dir, cdlc only checks the configuration.\n";

int usage(const std::string& message) {
  std::fprintf(stderr, "cdlc: %s\n%s", message.c_str(), kUsage);
  return 2;
}

std::string library_dir() { return cohort::cnl::installed_library_dir("cdl", "robots.cdl", COHORT_CDL_LIBRARY_DIR); }

// cnlc's library, to check the networks with.
std::string cnl_library_dir() { return cohort::cnl::installed_library_dir("cnl", "core.cnl", COHORT_CNL_LIBRARY_DIR); }

bool write_file(const std::string& path, const std::string& text) {
  std::string error;
  if (cohort::cnl::write_text_file(path, text, &error)) return true;
  std::fprintf(stderr, "cdlc: cannot write %s: %s\n", path.c_str(), error.c_str());
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::string input, output, out_dir, agent, robot, depfile, dot;
  cohort::cdl::LoadOptions options;
  bool library = true, dump_ast = false, dump_cnl = false, list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-o" || arg == "--out-dir" || arg == "--agent" || arg == "--robot" || arg == "-I" || arg == "--depfile" || arg == "--dot") {
      if (i + 1 >= argc) return usage("missing value after " + arg);
      const std::string v = argv[++i];
      if (arg == "-o") output = v;
      if (arg == "--out-dir") out_dir = v;
      if (arg == "--agent") agent = v;
      if (arg == "--robot") robot = v;
      if (arg == "-I") options.search_path.push_back(v);
      if (arg == "--depfile") depfile = v;
      if (arg == "--dot") dot = v;
    } else if (arg == "--no-library") {
      library = false;
    } else if (arg == "--dump-ast") {
      dump_ast = true;
    } else if (arg == "--dump-cnl") {
      dump_cnl = true;
    } else if (arg == "--list") {
      list = true;
    } else if (arg == "--version") {
      std::printf("cdlc %s\n", cohort::cdl::kVersion);
      return 0;
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage("unknown option " + arg);
    } else if (input.empty()) {
      input = arg;
    } else {
      return usage("one configuration per run");
    }
  }
  if (input.empty()) return usage("no input file");
  if (library && !library_dir().empty()) options.search_path.push_back(library_dir());

  cohort::support::FileLoader loader;
  cohort::cdl::Program program;
  cohort::support::Diagnostics diagnostics;
  bool io_failure = false;
  const bool loaded = cohort::cdl::load_program(input, options, loader, program, diagnostics, &io_failure);
  if (io_failure) {
    std::fputs(diagnostics.render().c_str(), stderr);
    return 2;
  }
  if (dump_ast) std::fputs(cohort::cdl::dump_ast(program).c_str(), stdout);
  if (!dot.empty() && loaded && !write_file(dot, cohort::cdl::to_dot(program))) return 2;
  // An agent bound to several robot types (bind Driver to aura on holonomic; bind
  // Driver to ugv on hummer;): --robot selects its own binding on that type, with that
  // binding's architecture, rather than rebinding every binding of the agent to the type.
  bool robot_selects = false;
  for (const auto& b : program.bindings)
    if (!robot.empty() && !agent.empty() && b.robot == robot && b.agent == agent) robot_selects = true;
  std::vector<cohort::cdl::CompiledRobot> robots;
  bool ok = loaded && cohort::cdl::elaborate(program, robot_selects ? std::string() : robot, robots, diagnostics);
  // Last, every network must compile with cnlc's library (when it is there).
  const std::string cnl_library = cnl_library_dir();
  if (ok && !cnl_library.empty()) {
    cohort::cnl::LoadOptions cnl_options;
    cnl_options.search_path.push_back(cnl_library);
    ok = cohort::cdl::verify_cnl(program, robots, cnl_options, loader, diagnostics);
  }
  std::fputs(diagnostics.render().c_str(), stderr);
  if (!ok) {
    std::fprintf(stderr, "%zu error%s, %zu warning%s\n", diagnostics.error_count(), diagnostics.error_count() == 1 ? "" : "s",
                 diagnostics.warning_count(), diagnostics.warning_count() == 1 ? "" : "s");
    return 1;
  }
  std::vector<const cohort::cdl::CompiledRobot*> selected;
  for (const auto& r : robots)
    if ((agent.empty() || r.agent == agent) && (!robot_selects || r.robot == robot)) selected.push_back(&r);
  if (!agent.empty() && selected.empty()) {
    std::fprintf(stderr, "cdlc: %s binds no agent '%s'\n", input.c_str(), agent.c_str());
    return 1;
  }
  for (const auto* r : selected) {
    if (list) std::printf("%s %s %s %s\n", r->network.c_str(), r->agent.c_str(), r->architecture.c_str(), r->robot.c_str());
    if (dump_cnl) std::fputs(r->cnl.c_str(), stdout);
  }
  if (!output.empty()) {
    if (selected.size() != 1) {
      std::fprintf(stderr, "cdlc: -o writes one network, and %zu bindings are selected (use --agent or --out-dir)\n",
                   selected.size());
      return 2;
    }
    if (!write_file(output, selected.front()->cnl)) return 2;
    if (!depfile.empty()) {
      const std::string rule = cohort::cnl::make_rule({output}, program.files);
      if (!write_file(depfile, rule)) return 2;
    }
  }
  if (!out_dir.empty())
    for (const auto* r : selected)
      if (!write_file(out_dir + "/" + r->network + ".cnl", r->cnl)) return 2;
  return 0;
}
