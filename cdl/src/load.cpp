#include "cohort/cdl/compiler.hpp"
#include "cohort/cdl/diagnostic_kinds.hpp"
#include "cohort/cdl/parser.hpp"
#include "cohort/support/path.hpp"

#include <map>
#include <set>

namespace cohort::cdl {
namespace {

using support::folder_of;
using support::join_path;

class Loader {
 public:
  Loader(const LoadOptions& options, support::SourceLoader& loader, Program& program, support::Diagnostics& diagnostics)
      : options_(options), loader_(loader), program_(program), diagnostics_(diagnostics) {}

  bool main(const std::string& path) {
    std::string text, error;
    if (!loader_.load(path, &text, &error)) {
      diagnostics_.report(kinds::cannot_read_main, {path, 1, 1}, "cannot read: " + error);
      return false;
    }
    seen_.insert(path);
    add(path, text);
    return true;
  }

  // Each import is looked for beside the importing file, then on the search path.
  void imports_from(std::size_t first_import) {
    for (std::size_t u = first_import; u < program_.imports.size(); ++u) {
      const Import im = program_.imports[u];
      const std::string& from = program_.files[static_cast<std::size_t>(im.where.file)];
      std::string found = find(im.path, folder_of(from), true);
      if (found.empty()) {
        diagnostics_.report(kinds::cannot_find_import, where(im.where),
                            "cannot find \"" + im.path + "\"" + looked(im.path, folder_of(from), true));
        continue;
      }
      if (!seen_.insert(found).second) continue;
      std::string text, error;
      if (!loader_.load(found, &text, &error)) {
        diagnostics_.report(kinds::cannot_read_file, where(im.where), "cannot read \"" + found + "\": " + error);
        continue;
      }
      add(found, text);
    }
  }

  // A library file the bindings need (robots.cdl, aura.cdl), from the search path.
  void library(const std::string& file, const Where& needed_at) {
    const std::string found = find(file, "", false);
    if (found.empty()) {
      diagnostics_.report(kinds::cannot_find_library, where(needed_at),
                          "cannot find the library file \"" + file + "\"" + looked(file, "", false));
      return;
    }
    if (!seen_.insert(found).second) return;
    std::string text, error;
    if (!loader_.load(found, &text, &error)) {
      diagnostics_.report(kinds::cannot_read_file, where(needed_at), "cannot read \"" + found + "\": " + error);
      return;
    }
    const std::size_t imports_before = program_.imports.size();
    add(found, text);
    imports_from(imports_before);
  }

 private:
  support::SourceLocation where(const Where& w) const {
    return {program_.files[static_cast<std::size_t>(w.file)], w.line, w.column};
  }
  // An import (`beside`) is looked for first in the importing file's folder, which is
  // "" for a file named without one (cdlc team.cdl); a library file only on the path.
  std::string find(const std::string& file, const std::string& folder, bool beside) {
    if (beside && loader_.exists(join_path(folder, file))) return join_path(folder, file);
    if (!beside && loader_.exists(file) && file.find('/') != std::string::npos) return file;
    for (const auto& dir : options_.search_path)
      if (loader_.exists(join_path(dir, file))) return join_path(dir, file);
    return {};
  }
  std::string looked(const std::string& file, const std::string& folder, bool beside) const {
    std::string s;
    if (beside) s += join_path(folder, file);
    for (const auto& dir : options_.search_path) s += (s.empty() ? "" : ", ") + join_path(dir, file);
    return s.empty() ? "" : " (looked for " + s + ")";
  }
  void add(const std::string& path, const std::string& text) {
    const int index = static_cast<int>(program_.files.size());
    program_.files.push_back(path);
    diagnostics_.add_source(path, text);
    parse(text, index, program_, diagnostics_);
  }

  const LoadOptions& options_;
  support::SourceLoader& loader_;
  Program& program_;
  support::Diagnostics& diagnostics_;
  std::set<std::string> seen_;
};

}  // namespace

bool load_program(const std::string& main_file, const LoadOptions& options, support::SourceLoader& loader, Program& program,
                  support::Diagnostics& diagnostics, bool* io_failure) {
  if (io_failure != nullptr) *io_failure = false;
  const std::size_t errors_before = diagnostics.error_count();
  Loader l(options, loader, program, diagnostics);
  if (!l.main(main_file)) {
    if (io_failure != nullptr) *io_failure = true;
    return false;
  }
  program.main_file = 0;
  l.imports_from(0);
  // Robot types and the architectures the bindings name, unless defined already.
  if (!program.bindings.empty()) {
    const Where first = program.bindings.front().where;
    l.library("robots.cdl", first);
    std::set<std::string> wanted;
    for (const auto& b : program.bindings) wanted.insert(b.architecture);
    for (const auto& name : wanted) {
      bool defined = false;
      for (const auto& a : program.architectures) defined = defined || a.name == name;
      if (defined) continue;
      Where at = first;
      for (const auto& b : program.bindings)
        if (b.architecture == name) at = b.architecture_where;
      if (name == "aura" || name == "ugv") l.library(name + ".cdl", at);
    }
  }
  return diagnostics.error_count() == errors_before;
}

}  // namespace cohort::cdl
