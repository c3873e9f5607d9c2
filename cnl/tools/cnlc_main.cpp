// cnlc: compiles a CNL network (docs/cnl.md) to a C++ controller class and a robot
// executable's main. Exit status: 0 compiled, 1 the input has errors, 2 usage or I/O.

#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/emitter.hpp"
#include "cohort/cnl/tool_support.hpp"
#include "cohort/support/command_line.hpp"

#include <cstdio>
#include <algorithm>
#include <string>
#include <vector>

#ifndef COHORT_CNL_LIBRARY_DIR
#define COHORT_CNL_LIBRARY_DIR ""
#endif

namespace cli = cohort::support::cli;

namespace {

// The library beside an installed cnlc (<prefix>/bin/../share/cohort/cnl), else the
// source tree's, compiled in.
std::string library_dir() { return cohort::cnl::installed_library_dir("cnl", "aura.cnl", COHORT_CNL_LIBRARY_DIR); }

bool write_file(const std::string& path, const std::string& text) {
  std::string error;
  if (cohort::cnl::write_text_file(path, text, &error)) return true;
  std::fprintf(stderr, "cnlc: cannot write %s: %s\n", path.c_str(), error.c_str());
  return false;
}

struct Settings {
  std::string cpp_namespace;
  std::string depfile;
  cohort::cnl::LoadOptions options;
  bool dump_ast = false;
  bool dump_schedule = false;
};

// The command line: the networks, one output (-o) or a folder of them, and the rest.
struct CommandLine {
  std::vector<std::string> inputs;
  std::string output;
  std::string out_dir;
  bool no_library = false;
  Settings settings;
};

void add_options(CLI::App& app, CommandLine* c) {
  app.add_option("network.cnl", c->inputs, "The networks")->required();
  app.add_option("-o", c->output, "Write BASE.hpp (the controller class), BASE.cpp and BASE_main.cpp")
      ->type_name("BASE");
  app.add_option("--out-dir", c->out_dir,
                 "Write each network's files to DIR/<file stem>.* (several networks in one run share one parse of "
                 "the library)")
      ->type_name("DIR");
  cli::add_repeatable(app, "-I", &c->settings.options.search_path, "Look for used files in DIR too (repeatable)")
      ->type_name("DIR");
  app.add_option("--namespace", c->settings.cpp_namespace,
                 "C++ namespace of the output (default cohort::generated::<network>)")
      ->type_name("NS");
  app.add_flag("--no-library", c->no_library, "Do not look in Cohort's behavior library");
  app.add_option("--depfile", c->settings.depfile, "With -o: write a Makefile rule naming every file read")
      ->type_name("FILE");
  app.add_flag("--dump-ast", c->settings.dump_ast, "Print the declarations read");
  app.add_flag("--dump-schedule", c->settings.dump_schedule, "Print the nodes in the order they run");
  app.footer("Without -o or --out-dir, cnlc only checks the networks.\n"
             "Exit status: 0 compiled, 1 the input has errors, 2 usage or I/O.");
}

int compile(const std::string& input, const std::string& output, const Settings& settings);

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cnlc: compiles a CNL network to a C++ controller class and a robot executable's main "
               "(docs/cnlc.md)."};
  cli::set_up(app, "cnlc");
  CommandLine command_line;
  add_options(app, &command_line);
  if (const auto status = cli::parse(app, argc, argv)) return *status;
  const auto& [inputs, output, out_dir, no_library, parsed_settings] = command_line;
  Settings settings = parsed_settings;
  if (inputs.size() > 1 && !output.empty())
    return cli::usage_error(app, "-o names one network's output; use --out-dir for several");
  if (!settings.depfile.empty() && (output.empty() || inputs.size() > 1))
    return cli::usage_error(app, "--depfile goes with -o and one network");
  if (!no_library) {
    const std::string dir = library_dir();
    if (!dir.empty()) settings.options.search_path.push_back(dir);
  }
  // Several networks share one parse of the files they use (the library).
  cohort::cnl::ParseCache cache;
  if (inputs.size() > 1) settings.options.cache = &cache;
  int status = cli::kExitOk;
  for (const auto& input : inputs) {
    std::string base = output;
    if (!out_dir.empty()) {
      std::string stem = input.substr(input.find_last_of('/') + 1);
      stem = stem.substr(0, stem.find('.'));
      base = out_dir + "/" + stem;
    }
    status = std::max(status, compile(input, base, settings));
  }
  return status;
}

namespace {

int compile(const std::string& input, const std::string& output, const Settings& settings) {
  const auto& options = settings.options;
  const auto& cpp_namespace = settings.cpp_namespace;
  const auto& depfile = settings.depfile;
  const bool dump_ast = settings.dump_ast;
  const bool dump_schedule = settings.dump_schedule;

  cohort::support::FileLoader loader;
  cohort::cnl::Program program;
  cohort::cnl::Network network;
  cohort::support::Diagnostics diagnostics;
  bool io_failure = false;
  const bool loaded = cohort::cnl::load_program(input, options, loader, program, diagnostics, &io_failure);
  if (io_failure) {
    std::fputs(diagnostics.render().c_str(), stderr);
    return cli::kExitUsage;
  }
  if (dump_ast) std::fputs(cohort::cnl::dump_ast(program).c_str(), stdout);
  const bool checked = loaded && cohort::cnl::check(program, network, diagnostics);
  std::fputs(diagnostics.render().c_str(), stderr);
  if (!checked) {
    std::fprintf(stderr, "%zu error%s, %zu warning%s\n", diagnostics.error_count(), diagnostics.error_count() == 1 ? "" : "s",
                 diagnostics.warning_count(), diagnostics.warning_count() == 1 ? "" : "s");
    return cli::kExitBadInput;
  }
  if (dump_schedule) std::fputs(cohort::cnl::dump_schedule(program, network).c_str(), stdout);
  if (output.empty()) return cli::kExitOk;

  cohort::cnl::EmitOptions emit;
  const auto slash = output.find_last_of('/');
  emit.header_name = (slash == std::string::npos ? output : output.substr(slash + 1)) + ".hpp";
  emit.header_path = output + ".hpp";
  emit.source_path = output + ".cpp";
  emit.cpp_namespace = cpp_namespace;
  emit.generator = std::string("cnlc ") + cohort::cnl::kVersion;
  const auto files = cohort::cnl::emit_cpp(program, network, emit);
  if (!write_file(output + ".hpp", files.header) || !write_file(output + ".cpp", files.source) ||
      !write_file(output + "_main.cpp", files.main))
    return cli::kExitUsage;
  if (!depfile.empty()) {
    const std::string rule =
        cohort::cnl::make_rule({output + ".hpp", output + ".cpp", output + "_main.cpp"}, program.files);
    if (!write_file(depfile, rule)) return cli::kExitUsage;
  }
  return cli::kExitOk;
}

}  // namespace
