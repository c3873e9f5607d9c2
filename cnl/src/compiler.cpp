#include "cohort/cnl/compiler.hpp"

#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/parser.hpp"

#include <map>
#include <set>

namespace cohort::cnl {
namespace {

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string join(const std::string& folder, const std::string& file) {
  if (folder.empty() || (!file.empty() && file[0] == '/')) return file;
  return folder.back() == '/' ? folder + file : folder + "/" + file;
}

}  // namespace

bool load_program(const std::string& main_file, const LoadOptions& options, SourceLoader& loader, Program& program,
                  runtime::Diagnostics& diagnostics, bool* io_failure) {
  if (io_failure != nullptr) *io_failure = false;
  const std::size_t errors_before = diagnostics.error_count();
  std::set<std::string> seen{main_file};
  std::vector<std::string> queue{main_file};
  std::map<std::string, std::string> read_ahead;  // used files, read when their use was resolved
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const std::string path = queue[next];
    std::string text;
    std::string error;
    if (next == 0) {
      if (!loader.load(path, &text, &error)) {
        diagnostics.error({path, 1, 1}, "cannot read: " + error);
        if (io_failure != nullptr) *io_failure = true;
        return false;
      }
    } else {
      text = std::move(read_ahead[path]);
    }
    const int index = static_cast<int>(program.files.size());
    program.files.push_back(path);
    diagnostics.add_source(path, text);
    const std::size_t uses_before = program.uses.size();
    parse(text, index, program, diagnostics);
    // Each `use` is looked for beside the using file, then on the search path.
    for (std::size_t u = uses_before; u < program.uses.size(); ++u) {
      const UseDecl& use = program.uses[u];
      std::vector<std::string> candidates{join(folder_of(path), use.path)};
      for (const auto& dir : options.search_path) candidates.push_back(join(dir, use.path));
      std::string found;
      for (const auto& c : candidates) {
        if (loader.exists(c)) {
          found = c;
          break;
        }
      }
      const runtime::SourceLocation where{program.files[static_cast<std::size_t>(use.where.file)], use.where.line,
                                          use.where.column};
      if (found.empty()) {
        std::string looked;
        for (const auto& c : candidates) looked += (looked.empty() ? "" : ", ") + c;
        diagnostics.error(where, "cannot find \"" + use.path + "\" (looked for " + looked + ")");
        continue;
      }
      std::string probe;
      if (!loader.load(found, &probe, &error)) {
        diagnostics.error(where, "cannot read \"" + found + "\": " + error);
        continue;
      }
      if (seen.insert(found).second) {
        queue.push_back(found);
        read_ahead[found] = std::move(probe);
      }
    }
  }
  return diagnostics.error_count() == errors_before;
}

bool compile(const std::string& main_file, const LoadOptions& options, SourceLoader& loader, Program& program,
             Network& network, runtime::Diagnostics& diagnostics, bool* io_failure) {
  if (!load_program(main_file, options, loader, program, diagnostics, io_failure)) return false;
  return check(program, network, diagnostics);
}

}  // namespace cohort::cnl
