// cnlc: compiles a CNL network (docs/cnl.md) to a C++ controller class and a robot
// executable's main. Exit status: 0 compiled, 1 the input has errors, 2 usage or I/O.

#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/compiler.hpp"
#include "cohort/cnl/emitter.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#ifndef COHORT_CNL_LIBRARY_DIR
#define COHORT_CNL_LIBRARY_DIR ""
#endif

namespace {

constexpr const char* kUsage =
    "usage: cnlc [options] network.cnl\n"
    "  -o BASE           write BASE.hpp (the controller class), BASE.cpp and BASE_main.cpp\n"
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
std::string library_dir() {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    std::string exe(self, static_cast<std::size_t>(n));
    const auto slash = exe.find_last_of('/');
    const std::string installed = exe.substr(0, slash) + "/../share/cohort/cnl";
    if (cohort::cnl::FileLoader().exists(installed + "/aura.cnl")) return installed;
  }
  return COHORT_CNL_LIBRARY_DIR;
}

bool write_file(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::fprintf(stderr, "cnlc: cannot write %s: %s\n", path.c_str(), std::strerror(errno));
    return false;
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) {
    std::fprintf(stderr, "cnlc: cannot write %s: %s\n", path.c_str(), std::strerror(errno));
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string input;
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
    if (arg == "-o" || arg == "-I" || arg == "--namespace" || arg == "--depfile") {
      const char* v = value(arg.c_str());
      if (v == nullptr) return usage(("missing value after " + arg).c_str());
      if (arg == "-o") output = v;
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
    } else if (input.empty()) {
      input = arg;
    } else {
      return usage("one network per run");
    }
  }
  if (input.empty()) return usage("no input file");
  if (library) {
    const std::string dir = library_dir();
    if (!dir.empty()) options.search_path.push_back(dir);
  }

  cohort::cnl::FileLoader loader;
  cohort::cnl::Program program;
  cohort::cnl::Network network;
  cohort::runtime::Diagnostics diagnostics;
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
    // Paths in a Makefile rule escape spaces.
    auto escape = [](const std::string& path) {
      std::string out;
      for (char c : path) {
        if (c == ' ' || c == '#' || c == '\\') out.push_back('\\');
        out.push_back(c);
      }
      return out;
    };
    std::string rule = escape(output + ".hpp") + " " + escape(output + ".cpp") + " " + escape(output + "_main.cpp") + ":";
    for (const auto& file : program.files) rule += " " + escape(file);
    if (!write_file(depfile, rule + "\n")) return 2;
  }
  return 0;
}
