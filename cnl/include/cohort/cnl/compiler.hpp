#pragma once
/// cnlc as a library: load a .cnl file and every file it uses, parse, check, and
/// emit C++. The tool's main and the tests call these; nothing here prints or exits.

#include "cohort/cnl/ast.hpp"
#include "cohort/cnl/network.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/source_loader.hpp"
#include "cohort/support/version.hpp"

#include <map>
#include <string>
#include <vector>

namespace cohort::cnl {

/// The version the banners of generated files name: the project's.
inline constexpr const char* kVersion = support::kVersion;

class ParseCache;

struct LoadOptions {
  /// Folders searched, in order, for `use "file.cnl";` after the using file's own folder.
  std::vector<std::string> search_path;
  /// When set, a used file is read and parsed once and then taken from here (a tool
  /// compiling many networks against one library; the files must not change meanwhile).
  ParseCache* cache = nullptr;
};

/// Used files already parsed, by path: their declarations and their diagnostics.
class ParseCache {
 public:
  struct Entry {
    Program fragment;  ///< The file alone (files[0] is it).
    std::vector<support::Diagnostic> diagnostics;
  };
  const Entry* find(const std::string& path) const;
  const Entry& add(const std::string& path, Entry entry);

 private:
  std::map<std::string, Entry> entries_;
};

/// Reads `main_file` and, transitively, every file it uses (each once) into
/// `program`. False when a file could not be read or had syntax errors (all
/// reported). `*io_failure` is set when the main file itself could not be read.
bool load_program(const std::string& main_file, const LoadOptions& options, support::SourceLoader& loader, Program& program,
                  support::Diagnostics& diagnostics, bool* io_failure = nullptr);

/// load_program() then check().
bool compile(const std::string& main_file, const LoadOptions& options, support::SourceLoader& loader, Program& program,
             Network& network, support::Diagnostics& diagnostics, bool* io_failure = nullptr);

/// `--dump-ast`: every declaration, one per line, with its location.
std::string dump_ast(const Program& program);
/// `--dump-schedule`: the nodes in run order with the sources of each input.
std::string dump_schedule(const Program& program, const Network& network);

}  // namespace cohort::cnl
