// cnlc: compiles a CNL network (docs/cnl.md) to a C++ controller class and a robot
// executable's main. Exit status: 0 compiled, 1 the input has errors, 2 usage or I/O.

#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/emitter.hpp"
#include "cohort/cnl/tool_support.hpp"

#include <cstdio>
#include <algorithm>
#include <string>
#include <vector>

#ifndef COHORT_CNL_LIBRARY_DIR
#define COHORT_CNL_LIBRARY_DIR ""
#endif

namespace {

constexpr const char* kUsage =
    "usage: cnlc [options] network.cnl [network.cnl ...]\n"
    "  -o BASE           write BASE.hpp (the controller class), BASE.cpp and BASE_main.cpp\n"
    "  --out-dir DIR     write each network's files to DIR/<file stem>.* (several networks\n"
    "                    in one run share one parse of the library)\n"
    "  -I DIR            look for used files in DIR too (repeatable)\n"
    "  --namespace NS    C++ namespace of the output (default cohort::generated::<network>)\n"
    "  --no-library      do not look in Cohort's behavior library\n"
    "  --depfile FILE    with -o: write a Makefile rule naming every file read\n"
    "  --dump-ast        print the declarations read\n"
    "  --dump-schedule   print the nodes in the order they run\n"
    "  --version         print the version\n"
    "Without -o, cnlc only checks the network.\n";

int usage(const char* message) {
  std::fprintf(stderr, "cnlc: %s\n%s", message, kUsage);
  return 2;
}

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

int compile(const std::string& input, const std::string& output, const Settings& settings);

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::string out_dir;
  std::string output;
  std::string cpp_namespace;
  std::string depfile;
  cohort::cnl::LoadOptions options;
  bool library = true;
  bool dump_ast = false;
  bool dump_schedule = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* what) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)what;
      return argv[++i];
    };
    if (arg == "-o" || arg == "-I" || arg == "--namespace" || arg == "--depfile" || arg == "--out-dir") {
      const char* v = value(arg.c_str());
      if (v == nullptr) return usage(("missing value after " + arg).c_str());
      if (arg == "-o") output = v;
      if (arg == "--out-dir") out_dir = v;
      if (arg == "-I") options.search_path.emplace_back(v);
      if (arg == "--namespace") cpp_namespace = v;
      if (arg == "--depfile") depfile = v;
    } else if (arg == "--no-library") {
      library = false;
    } else if (arg == "--dump-ast") {
      dump_ast = true;
    } else if (arg == "--dump-schedule") {
      dump_schedule = true;
    } else if (arg == "--version") {
      std::printf("cnlc %s\n", cohort::cnl::kVersion);
      return 0;
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage(("unknown option " + arg).c_str());
    } else {
      inputs.push_back(arg);
    }
  }
  if (inputs.empty()) return usage("no input file");
  if (inputs.size() > 1 && !output.empty()) return usage("-o names one network's output; use --out-dir for several");
  if (!depfile.empty() && (output.empty() || inputs.size() > 1)) return usage("--depfile goes with -o and one network");
  if (library) {
    const std::string dir = library_dir();
    if (!dir.empty()) options.search_path.push_back(dir);
  }
  Settings settings{cpp_namespace, depfile, options, dump_ast, dump_schedule};
  // Several networks share one parse of the files they use (the library).
  cohort::cnl::ParseCache cache;
  if (inputs.size() > 1) settings.options.cache = &cache;
  int status = 0;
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
    return 2;
  }
  if (dump_ast) std::fputs(cohort::cnl::dump_ast(program).c_str(), stdout);
  const bool checked = loaded && cohort::cnl::check(program, network, diagnostics);
  std::fputs(diagnostics.render().c_str(), stderr);
  if (!checked) {
    std::fprintf(stderr, "%zu error%s, %zu warning%s\n", diagnostics.error_count(), diagnostics.error_count() == 1 ? "" : "s",
                 diagnostics.warning_count(), diagnostics.warning_count() == 1 ? "" : "s");
    return 1;
  }
  if (dump_schedule) std::fputs(cohort::cnl::dump_schedule(program, network).c_str(), stdout);
  if (output.empty()) return 0;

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
    return 2;
  if (!depfile.empty()) {
    const std::string rule =
        cohort::cnl::make_rule({output + ".hpp", output + ".cpp", output + "_main.cpp"}, program.files);
    if (!write_file(depfile, rule)) return 2;
  }
  return 0;
}

}  // namespace
