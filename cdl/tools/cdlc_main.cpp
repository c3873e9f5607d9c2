// cdlc: compiles a CDL configuration (docs/cdl.md) to one CNL network per binding of
// an agent to an architecture and a robot type. Exit status: 0 compiled, 1 the input
// has errors, 2 usage or I/O.

#include "cohort/cdl/compiler.hpp"
#include "cohort/cnl/tool_support.hpp"
#include "cohort/support/command_line.hpp"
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

namespace cli = cohort::support::cli;

namespace {

std::string library_dir() { return cohort::cnl::installed_library_dir("cdl", "robots.cdl", COHORT_CDL_LIBRARY_DIR); }

// cnlc's library, to check the networks with.
std::string cnl_library_dir() { return cohort::cnl::installed_library_dir("cnl", "core.cnl", COHORT_CNL_LIBRARY_DIR); }

bool write_file(const std::string& path, const std::string& text) {
  std::string error;
  if (cohort::cnl::write_text_file(path, text, &error)) return true;
  std::fprintf(stderr, "cdlc: cannot write %s: %s\n", path.c_str(), error.c_str());
  return false;
}

// The command line.
struct Settings {
  std::string input, output, out_dir, agent, robot, depfile, dot;
  cohort::cdl::LoadOptions options;
  bool no_library = false, dump_ast = false, dump_cnl = false, list = false;
};

void add_options(CLI::App& app, Settings* s) {
  app.add_option("team.cdl", s->input, "The configuration")->required();
  app.add_option("-o", s->output, "Write the one selected binding's CNL network to FILE.cnl")->type_name("FILE.cnl");
  app.add_option("--out-dir", s->out_dir, "Write every selected binding's network to DIR/<network>.cnl")
      ->type_name("DIR");
  app.add_option("--agent", s->agent, "Select the bindings of agent NAME")->type_name("NAME");
  app.add_option("--robot", s->robot,
                 "Bind to robot type TYPE instead of the binding's own; with --agent, the agent's own binding on "
                 "TYPE when it has one")
      ->type_name("TYPE");
  cli::add_repeatable(app, "-I", &s->options.search_path, "Look for imported files in DIR too (repeatable)")
      ->type_name("DIR");
  app.add_flag("--no-library", s->no_library, "Do not look in Cohort's CDL library (aura, ugv, robots)");
  app.add_flag("--dump-ast", s->dump_ast, "Print the definitions read");
  app.add_flag("--dump-cnl", s->dump_cnl, "Print the CNL of the selected bindings");
  app.add_option("--dot", s->dot, "Write the configuration tree and every FSA as a Graphviz graph")->type_name("FILE");
  app.add_option("--depfile", s->depfile, "With -o: write a Makefile rule naming every file read")->type_name("FILE");
  app.add_flag("--list", s->list, "Print the selected bindings: network agent architecture robot");
  app.footer("Without -o or --out-dir, cdlc only checks the configuration.\n"
             "Exit status: 0 compiled, 1 the configuration has errors, 2 usage or I/O.");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cdlc: compiles a CDL configuration to one CNL network per binding of an agent to an "
               "architecture and a robot type (docs/cdlc.md)."};
  cli::set_up(app, "cdlc");
  Settings settings;
  add_options(app, &settings);
  if (const auto status = cli::parse(app, argc, argv)) return *status;
  const auto& [input, output, out_dir, agent, robot, depfile, dot, parsed_options, no_library, dump_ast, dump_cnl,
               list] = settings;
  cohort::cdl::LoadOptions options = parsed_options;
  if (!no_library && !library_dir().empty()) options.search_path.push_back(library_dir());

  cohort::support::FileLoader loader;
  cohort::cdl::Program program;
  cohort::support::Diagnostics diagnostics;
  bool io_failure = false;
  const bool loaded = cohort::cdl::load_program(input, options, loader, program, diagnostics, &io_failure);
  if (io_failure) {
    std::fputs(diagnostics.render().c_str(), stderr);
    return cli::kExitUsage;
  }
  if (dump_ast) std::fputs(cohort::cdl::dump_ast(program).c_str(), stdout);
  if (!dot.empty() && loaded && !write_file(dot, cohort::cdl::to_dot(program))) return cli::kExitUsage;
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
    return cli::kExitBadInput;
  }
  std::vector<const cohort::cdl::CompiledRobot*> selected;
  for (const auto& r : robots)
    if ((agent.empty() || r.agent == agent) && (!robot_selects || r.robot == robot)) selected.push_back(&r);
  if (!agent.empty() && selected.empty()) {
    std::fprintf(stderr, "cdlc: %s binds no agent '%s'\n", input.c_str(), agent.c_str());
    return cli::kExitBadInput;
  }
  for (const auto* r : selected) {
    if (list) std::printf("%s %s %s %s\n", r->network.c_str(), r->agent.c_str(), r->architecture.c_str(), r->robot.c_str());
    if (dump_cnl) std::fputs(r->cnl.c_str(), stdout);
  }
  if (!output.empty()) {
    if (selected.size() != 1) {
      std::fprintf(stderr, "cdlc: -o writes one network, and %zu bindings are selected (use --agent or --out-dir)\n",
                   selected.size());
      return cli::kExitUsage;
    }
    if (!write_file(output, selected.front()->cnl)) return cli::kExitUsage;
    if (!depfile.empty()) {
      const std::string rule = cohort::cnl::make_rule({output}, program.files);
      if (!write_file(depfile, rule)) return cli::kExitUsage;
    }
  }
  if (!out_dir.empty())
    for (const auto* r : selected)
      if (!write_file(out_dir + "/" + r->network + ".cnl", r->cnl)) return cli::kExitUsage;
  return cli::kExitOk;
}
