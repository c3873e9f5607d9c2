#include "cohort/cnl/compiler.hpp"

#include "cohort/cnl/checker.hpp"
#include "cohort/cnl/diagnostic_kinds.hpp"
#include "cohort/cnl/parser.hpp"
#include "cohort/support/path.hpp"

#include <map>
#include <set>

namespace cohort::cnl {

const ParseCache::Entry* ParseCache::find(const std::string& path) const {
  const auto it = entries_.find(path);
  return it == entries_.end() ? nullptr : &it->second;
}

const ParseCache::Entry& ParseCache::add(const std::string& path, Entry entry) {
  return entries_.insert_or_assign(path, std::move(entry)).first->second;
}

namespace {

// Appends a file parsed alone (its Where::file all 0) to `into` as its next file.
void append_fragment(const Program& fragment, Program& into, support::Diagnostics& diagnostics) {
  const int file = static_cast<int>(into.files.size());
  into.files.push_back(fragment.files.front());
  into.texts.push_back(fragment.texts.front());
  auto fix = [file](Where w) {
    w.file = file;
    return w;
  };
  for (CppText c : fragment.inits) {
    c.where = fix(c.where);
    into.inits.push_back(c);
  }
  for (TypeDecl t : fragment.types) {
    t.where = fix(t.where);
    into.types.push_back(std::move(t));
  }
  for (ProcedureDecl p : fragment.procedures) {
    p.where = fix(p.where);
    p.type_where = fix(p.type_where);
    for (auto& w : p.checked_where) w = fix(w);
    for (CppText* c : {&p.header, &p.start, &p.check, &p.body}) c->where = fix(c->where);
    for (auto& in : p.inputs) {
      in.where = fix(in.where);
      in.type_where = fix(in.type_where);
      in.matches_where = fix(in.matches_where);
    }
    into.procedures.push_back(std::move(p));
  }
  for (ParamDecl p : fragment.params) {
    p.where = fix(p.where);
    p.type_where = fix(p.type_where);
    p.value_where = fix(p.value_where);
    p.range_where = fix(p.range_where);
    into.params.push_back(std::move(p));
  }
  for (NodeDecl n : fragment.nodes) {
    n.where = fix(n.where);
    n.procedure_where = fix(n.procedure_where);
    for (auto& w : n.wirings) {
      w.where = fix(w.where);
      for (auto& src : w.sources) src.where = fix(src.where);
    }
    into.nodes.push_back(std::move(n));
  }
  for (UseDecl u : fragment.uses) {
    u.where = fix(u.where);
    into.uses.push_back(std::move(u));
  }
  if (fragment.network.present) {
    if (into.network.present) {
      diagnostics.report(kinds::network_named_twice,
                         {into.files.back(), fragment.network.where.line, fragment.network.where.column},
                         "the network is named twice (first '" + into.network.name + "')");
    } else {
      into.network = fragment.network;
      into.network.where = fix(into.network.where);
    }
  }
}

}  // namespace

bool load_program(const std::string& main_file, const LoadOptions& options, support::SourceLoader& loader, Program& program,
                  support::Diagnostics& diagnostics, bool* io_failure) {
  if (io_failure != nullptr) *io_failure = false;
  const std::size_t errors_before = diagnostics.error_count();
  std::set<std::string> seen{main_file};
  std::vector<std::string> queue{main_file};
  std::map<std::string, std::pair<std::string, Where>> used_at;  // file -> where it was first used
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const std::string path = queue[next];
    const std::size_t uses_before = program.uses.size();
    const ParseCache::Entry* cached = next > 0 && options.cache != nullptr ? options.cache->find(path) : nullptr;
    if (cached == nullptr) {
      std::string text;
      std::string error;
      if (!loader.load(path, &text, &error)) {
        if (next == 0) {
          diagnostics.report(kinds::cannot_read_main, {path, 1, 1}, "cannot read: " + error);
          if (io_failure != nullptr) *io_failure = true;
          return false;
        }
        const auto& [from, w] = used_at[path];
        diagnostics.report(kinds::cannot_read_used, {from, w.line, w.column}, "cannot read \"" + path + "\": " + error);
        continue;
      }
      auto shared = std::make_shared<const std::string>(std::move(text));
      if (next > 0 && options.cache != nullptr) {
        // Parsed alone, once; its diagnostics are kept to be reported at every use.
        ParseCache::Entry entry;
        entry.fragment.files.push_back(path);
        entry.fragment.texts.push_back(shared);
        support::Diagnostics alone;
        parse(*shared, 0, entry.fragment, alone);
        entry.diagnostics = alone.all();
        cached = &options.cache->add(path, std::move(entry));
      } else {
        const int index = static_cast<int>(program.files.size());
        program.files.push_back(path);
        program.texts.push_back(shared);
        diagnostics.add_source(path, shared);
        parse(*shared, index, program, diagnostics);
      }
    }
    if (cached != nullptr) {
      diagnostics.add_source(path, cached->fragment.texts.front());
      for (const auto& d : cached->diagnostics) diagnostics.report(d.kind, {path, d.line, d.column}, d.message);
      append_fragment(cached->fragment, program, diagnostics);
    }
    // Each `use` is looked for beside the using file, then on the search path.
    for (std::size_t u = uses_before; u < program.uses.size(); ++u) {
      const UseDecl& use = program.uses[u];
      std::vector<std::string> candidates{support::join_path(support::folder_of(path), use.path)};
      for (const auto& dir : options.search_path) candidates.push_back(support::join_path(dir, use.path));
      std::string found;
      for (const auto& c : candidates) {
        if (loader.exists(c)) {
          found = c;
          break;
        }
      }
      if (found.empty()) {
        std::string looked;
        for (const auto& c : candidates) looked += (looked.empty() ? "" : ", ") + c;
        const support::SourceLocation where{program.files[static_cast<std::size_t>(use.where.file)], use.where.line,
                                            use.where.column};
        diagnostics.report(kinds::use_not_found, where, "cannot find \"" + use.path + "\" (looked for " + looked + ")");
        continue;
      }
      if (seen.insert(found).second) {
        queue.push_back(found);
        used_at[found] = {program.files[static_cast<std::size_t>(use.where.file)], use.where};
      }
    }
  }
  return diagnostics.error_count() == errors_before;
}

bool compile(const std::string& main_file, const LoadOptions& options, support::SourceLoader& loader, Program& program,
             Network& network, support::Diagnostics& diagnostics, bool* io_failure) {
  if (!load_program(main_file, options, loader, program, diagnostics, io_failure)) return false;
  return check(program, network, diagnostics);
}

}  // namespace cohort::cnl
