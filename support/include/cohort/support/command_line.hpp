#pragma once
/// The command lines of Cohort's tools (cdlc, cnlc, simserver, mlab and every robot
/// executable), read with CLI11: the same --help, --version, error messages and exit
/// statuses everywhere. CLI11 is header-only and slow to compile, so only a tool's
/// main file includes this (link cohort::command_line); never include it from a
/// library header.

#include "cohort/support/parse_number.hpp"
#include "cohort/support/version.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cohort::support::cli {

/// Every tool's exit statuses.
inline constexpr int kExitOk = 0;        ///< done (also after --help and --version)
inline constexpr int kExitBadInput = 1;  ///< the input is wrong, or the run it asked for failed
inline constexpr int kExitUsage = 2;     ///< a usage error, or a file that cannot be read or written

/// "NAME VERSION", what `NAME --version` prints.
inline std::string version_line(const std::string& name) { return name + " " + kVersion; }

/// Sets `app` up as the tool `name`: -h/--help, --version printing version_line(name),
/// errors printed as "name: message" and a pointer to --help, and a repeated option's
/// last value wins (as the tools' options always did). Call it before adding options
/// and subcommands, which inherit it.
inline void set_up(CLI::App& app, const std::string& name) {
  app.name(name);
  app.set_version_flag("--version", version_line(name), "Print the version and exit");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
    const CLI::App* top = failed;
    while (top->get_parent() != nullptr) top = top->get_parent();
    return top->get_name() + ": " + e.what() + "\nRun with --help for more information.\n";
  });
}

/// Parses the command line: std::nullopt to go on, or the status to exit with at once:
/// kExitOk after --help (printed to stdout) or --version, kExitUsage after an error
/// (printed to stderr).
inline std::optional<int> parse(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  return std::nullopt;
}

/// A usage error found after parsing (options that exclude each other, ...), printed
/// as CLI11's own; returns kExitUsage.
inline int usage_error(const CLI::App& app, const std::string& message) {
  app.exit(CLI::ValidationError(message));
  return kExitUsage;
}

/// An option `name` taking a finite number (parse_finite_number: no "inf", "nan" or
/// trailing characters), handed to `set`; a word that is not one is a usage error.
template <class Set>
CLI::Option* add_number(CLI::App& app, const std::string& name, Set set, const std::string& help) {
  return app
      .add_option_function<std::string>(
          name,
          [name, set](const std::string& text) {
            double x = 0;
            if (!parse_finite_number(text, &x)) throw CLI::ValidationError(name + " needs a number, got '" + text + "'");
            set(x);
          },
          help)
      ->type_name("NUMBER");
}

/// add_number() into `*out`.
inline CLI::Option* add_number(CLI::App& app, const std::string& name, double* out, const std::string& help) {
  return add_number(app, name, [out](double x) { *out = x; }, help);
}

/// An option `name` that may be given several times, one value each time, each value
/// handed to `each` in the order given (`each` may throw CLI::ValidationError).
template <class Each>
CLI::Option* add_repeatable(CLI::App& app, const std::string& name, Each each, const std::string& help) {
  return app
      .add_option_function<std::vector<std::string>>(
          name,
          [each](const std::vector<std::string>& values) {
            for (const auto& v : values) each(v);
          },
          help)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->type_name("TEXT");
}

/// add_repeatable() appending to `*out`.
inline CLI::Option* add_repeatable(CLI::App& app, const std::string& name, std::vector<std::string>* out,
                                   const std::string& help) {
  return add_repeatable(app, name, [out](const std::string& v) { out->push_back(v); }, help);
}

}  // namespace cohort::support::cli
