#include "cohort/cnl/checker.hpp"

#include "cohort/cnl/diagnostic_kinds.hpp"
#include "cohort/cnl/emitter.hpp"
#include "cohort/support/format_number.hpp"
#include "cohort/support/text.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <string_view>

namespace cohort::cnl {

std::string cpp_type(const Program& program, const std::string& type) {
  for (const auto& t : program.types)
    if (t.name == type) return t.cpp;
  return {};
}

namespace {

class Checker {
  // A node or a parameter: what a source may name.
  struct Named {
    bool param = false;
    int index = -1;
    Where where;
  };

 public:
  Checker(const Program& program, Network& network, support::Diagnostics& diagnostics)
      : program_(program), network_(network), diagnostics_(diagnostics) {}

  bool run() {
    errors_before_ = diagnostics_.error_count();
    types();
    procedures();
    names();
    params();
    traits();
    nodes();
    if (failed()) return false;
    schedule();
    if (failed()) return false;
    publics();
    unused();
    network_.name = program_.network.present ? program_.network.name : default_name();
    if (program_.network.present) {
      cpp_name(program_.network.where, network_.name, "network");
      namespace_name(program_.network.where, network_.name, "network");
    }
    return !failed();
  }

 private:
  support::SourceLocation at(const Where& w) const {
    return {program_.files[static_cast<std::size_t>(w.file)], w.line, w.column};
  }
  std::string show(const Where& w) const {
    return program_.files[static_cast<std::size_t>(w.file)] + ":" + std::to_string(w.line) + ":" +
           std::to_string(w.column);
  }
  void report(const support::DiagnosticKindId& kind, const Where& w, std::string message) {
    diagnostics_.report(kind, at(w), std::move(message));
  }
  bool failed() const { return diagnostics_.error_count() > errors_before_; }

  // Names become C++ names in the output (structs, parameters, members, accessors).
  void cpp_name(const Where& w, const std::string& name, const char* what) {
    static constexpr std::string_view kKeywords[] = {
        "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
        "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
        "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
        "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
        "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
        "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
        "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
        "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union",
        "unsigned",
        "using", "virtual", "void", "volatile", "wchar_t", "while",
        "xor", "xor_eq", "main"};
    // A name C++ reserves starts with a lowercase letter (or is main): most names are
    // rejected or passed on their first letter and length before any comparison.
    bool keyword = false;
    if (!name.empty() && name[0] >= 'a' && name[0] <= 'z' && name.size() <= 16)
      for (const auto k : kKeywords)
        if (k.size() == name.size() && k[0] == name[0] && k == name) keyword = true;
    const bool reserved = name.find("__") != std::string::npos || (name.size() > 1 && name[0] == '_' && name[1] >= 'A' && name[1] <= 'Z');
    if (keyword || reserved)
      report(kinds::cpp_reserved_name, w, std::string(what) + " '" + name + "' is a name C++ reserves; choose another");
  }

  // The generated C++ names std:: and cohort:: from inside the network's namespace and
  // the procedures' structs: a struct or namespace of either name there would hide them.
  void namespace_name(const Where& w, const std::string& name, const char* what) {
    if (name == "std" || name == "cohort") {
      report(kinds::cpp_namespace_name, w,
             std::string(what) + " '" + name + "' would hide namespace '" + name +
                 "' from the generated C++; choose another");
    }
  }

  std::string default_name() const {
    std::string stem = program_.files[static_cast<std::size_t>(program_.main_file)];
    const auto slash = stem.find_last_of('/');
    if (slash != std::string::npos) stem = stem.substr(slash + 1);
    const auto dot = stem.find('.');
    if (dot != std::string::npos) stem = stem.substr(0, dot);
    std::string name;
    for (char c : stem) name.push_back(((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) ? c : '_');
    if (name.empty() || (name[0] >= '0' && name[0] <= '9')) name.insert(0, "network_");
    return name;
  }

  bool known_type(const std::string& name) const { return types_.count(name) != 0; }

  void types() {
    for (const auto& t : program_.types) {
      const auto [it, fresh] = types_.emplace(t.name, &t);
      if (!fresh)
        report(kinds::type_declared_twice, t.where,
               "type '" + t.name + "' is declared twice (first at " + show(it->second->where) + ")");
    }
  }

  void procedures() {
    for (std::size_t i = 0; i < program_.procedures.size(); ++i) {
      const auto& p = program_.procedures[i];
      const auto [it, fresh] = procedures_.emplace(p.name, static_cast<int>(i));
      if (!fresh) {
        report(kinds::procedure_declared_twice, p.where,
               "procedure '" + p.name + "' is declared twice (first at " +
                   show(program_.procedures[static_cast<std::size_t>(it->second)].where) + ")");
      }
      cpp_name(p.where, p.name, "procedure");
      if (p.name == "step" || p.name == "output" || p.name == "check" ||
          (p.name == "start" && p.start.present && !p.start.text.empty())) {
        report(kinds::procedure_member_name, p.where,
               "a procedure cannot be called '" + p.name + "': the C++ it becomes has a member of that name");
      }
      namespace_name(p.where, p.name, "procedure");
      if (!known_type(p.type))
        report(kinds::unknown_output_type, p.type_where,
               "unknown type '" + p.type + "' for the output of procedure '" + p.name + "'");
      std::map<std::string, const InputDecl*, std::less<>> inputs;
      for (const auto& in : p.inputs) {
        if (!known_type(in.type))
          report(kinds::unknown_input_type, in.type_where,
                 "unknown type '" + in.type + "' for input '" + in.name + "' of procedure '" + p.name + "'");
        cpp_name(in.where, in.name, "input");
        if (in.name == "output" || in.name == "perception" || in.name == "check" || in.name == "seed" || in.name == "error") {
          report(kinds::input_name_taken, in.where,
                 "'" + in.name + "' is a name the procedure's C++ sections already use; call the input something else");
        }
        const auto [jt, new_input] = inputs.emplace(in.name, &in);
        if (!new_input)
          report(kinds::duplicate_input, in.where, "procedure '" + p.name + "' has two inputs named '" + in.name + "'");
      }
      for (std::size_t k = 0; k < p.checked.size(); ++k) {
        const auto named = inputs.find(p.checked[k]);
        if (named == inputs.end()) {
          report(
              kinds::check_names_unknown, p.checked_where[k],
              "the check of procedure '" + p.name + "' names '" + p.checked[k] + "', which is not one of its inputs");
        } else if (named->second->list) {
          report(kinds::check_names_list, p.checked_where[k],
                 "the check of procedure '" + p.name + "' names list input '" + p.checked[k] +
                     "'; a check takes configuration: single inputs wired to parameters or constants");
        }
      }
      for (const auto& in : p.inputs) {
        if (in.matches.empty()) continue;
        const auto other = inputs.find(in.matches);
        if (other == inputs.end() || other->second == &in || !other->second->list) {
          report(kinds::matches_not_list, in.matches_where,
                 "'" + in.matches + "' is not another list input of procedure '" + p.name + "'");
        }
      }
    }
  }

  void names() {
    // Nodes and parameters share one namespace: a source names either.
    for (std::size_t i = 0; i < program_.params.size(); ++i) {
      const auto& p = program_.params[i];
      const auto [it, fresh] = sources_.emplace(p.name, Named{true, static_cast<int>(i), p.where});
      if (!fresh)
        report(kinds::name_declared_twice, p.where,
               "'" + p.name + "' is declared twice (first at " + show(it->second.where) + ")");
    }
    for (std::size_t i = 0; i < program_.nodes.size(); ++i) {
      const auto& n = program_.nodes[i];
      if (n.is_public) cpp_name(n.where, n.name, "public node");
      if (n.is_public && (n.name == "step" || n.name == "parameters" || n.name == "name" || n.name == "create" ||
                          n.name == "validate" || n.name == "visit_public" || n.name == "bind_parameters")) {
        report(kinds::public_method_name, n.where,
               "a public node cannot be called '" + n.name + "': every controller has a method of that name");
      }
      if (n.is_public && (n.name.back() == '_' || n.name == class_name(program_.network.present ? program_.network.name
                                                                                                 : default_name()))) {
        report(kinds::public_member_name, n.where,
               "a public node cannot be called '" + n.name +
                   "': the controller class uses that name (its own, or a member's: names ending in '_')");
      }
      const auto [it, fresh] = sources_.emplace(n.name, Named{false, static_cast<int>(i), n.where});
      if (!fresh)
        report(kinds::name_declared_twice, n.where,
               "'" + n.name + "' is declared twice (first at " + show(it->second.where) + ")");
    }
  }

  void traits() {
    for (std::size_t i = 0; i < program_.traits.size(); ++i) {
      const auto& t = program_.traits[i];
      for (std::size_t j = 0; j < i; ++j)
        if (support::same_text_ignoring_case(program_.traits[j].name, t.name)) {
          report(kinds::trait_declared_twice, t.where,
                 "trait '" + t.name + "' is declared twice (first at " + show(program_.traits[j].where) + ")");
          break;
        }
      if (!(t.default_position >= 0.0 && t.default_position <= 1.0))
        report(kinds::trait_position_out_of_range, t.position_where,
               "trait '" + t.name + "': its default position " + support::shortest_number(t.default_position) +
                   " is not a slider's position (0 to 1)");
      for (const auto& m : t.moves) {
        const auto it = sources_.find(m.key);
        if (it == sources_.end() || !it->second.param)
          report(kinds::trait_unknown_key, m.where,
                 "trait '" + t.name + "' moves '" + m.key + "', which is not a parameter");
      }
    }
  }

  void params() {
    for (const auto& p : program_.params) {
      if (!p.alias_of.empty()) {
        const auto it = sources_.find(p.alias_of);
        if (it == sources_.end() || !it->second.param) {
          report(kinds::alias_unknown, p.value_where,
                 "parameter '" + p.name + "' aliases '" + p.alias_of + "', which is not a parameter");
        } else {
          const auto& target = program_.params[static_cast<std::size_t>(it->second.index)];
          if (!target.alias_of.empty()) {
            report(kinds::alias_of_alias, p.value_where,
                   "parameter '" + p.name + "' aliases '" + p.alias_of + "', itself an alias; alias '" +
                       target.alias_of + "' instead");
          } else if (target.type != p.type) {
            report(kinds::alias_type, p.type_where,
                   "parameter '" + p.name + "' is " + article(p.type) + " but '" + p.alias_of + "' is " +
                       article(target.type));
          }
        }
        continue;
      }
      if (!known_type(p.type)) {
        report(kinds::param_unknown_type, p.type_where, "unknown type '" + p.type + "' for parameter '" + p.name + "'");
      } else if (cpp_type(program_, p.type) != "double") {
        report(kinds::param_not_number, p.type_where,
               "parameter '" + p.name + "' has type '" + p.type + "': a parameter is a number (C++ double)");
      }
      if (p.has_range && !(p.min <= p.max)) {
        report(kinds::param_empty_range, p.range_where,
               "parameter '" + p.name + "' has an empty range [" + support::shortest_number(p.min) + ", " +
                   support::shortest_number(p.max) + "]");
      } else if (p.has_range && (p.value < p.min || p.value > p.max)) {
        report(kinds::param_out_of_range, p.value_where,
               "parameter '" + p.name + "' = " + support::shortest_number(p.value) + " is outside its range [" +
                   support::shortest_number(p.min) + ", " + support::shortest_number(p.max) + "]");
      }
    }
  }

  // The type a source produces ("" for a constant, which takes the input's type).
  std::string source_type(const Named& n) const {
    if (n.param) return program_.params[static_cast<std::size_t>(n.index)].type;
    const auto& node = program_.nodes[static_cast<std::size_t>(n.index)];
    const auto p = procedures_.find(node.procedure);
    return p == procedures_.end() ? std::string() : program_.procedures[static_cast<std::size_t>(p->second)].type;
  }

  void nodes() {
    network_.nodes.resize(program_.nodes.size());
    std::vector<bool> used_procedure(program_.procedures.size(), false);
    for (std::size_t i = 0; i < program_.nodes.size(); ++i) {
      const auto& n = program_.nodes[i];
      auto& r = network_.nodes[i];
      r.decl = &n;
      const auto p = procedures_.find(n.procedure);
      if (p == procedures_.end()) {
        report(kinds::unknown_procedure, n.procedure_where,
               "unknown procedure '" + n.procedure + "' for node '" + n.name + "'");
        continue;
      }
      r.procedure_index = p->second;
      r.procedure = &program_.procedures[static_cast<std::size_t>(p->second)];
      used_procedure[static_cast<std::size_t>(p->second)] = true;
      const ProcedureDecl& proc = *r.procedure;
      for (const auto& w : n.wirings) {
        const bool known = std::any_of(proc.inputs.begin(), proc.inputs.end(), [&](const InputDecl& in) { return in.name == w.input; });
        if (!known)
          report(kinds::unknown_input, w.where,
                 "procedure '" + proc.name + "' has no input '" + w.input + "'" + input_list(proc));
      }
      for (const auto& in : proc.inputs) {
        ResolvedInput ri;
        ri.decl = &in;
        const Wiring* w = nullptr;
        for (const auto& candidate : n.wirings)
          if (candidate.input == in.name) w = &candidate;
        if (w == nullptr) {
          if (!in.has_default) {
            report(kinds::input_not_wired, n.where,
                   "input '" + in.name + "' of node '" + n.name + "' (procedure '" + proc.name + "') is not wired");
          }
          r.inputs.push_back(std::move(ri));
          continue;
        }
        if (!in.list && w->sources.size() > 1) {
          report(
              kinds::several_sources, w->sources[1].where,
              "input '" + in.name + "' of procedure '" + proc.name + "' takes one source; a list input takes several");
        }
        for (const auto& s : w->sources) ri.sources.push_back(resolve(s, in, n));
        // A checked input is configuration: its value is known before the first cycle.
        const bool checked = std::find(proc.checked.begin(), proc.checked.end(), in.name) != proc.checked.end();
        if (checked && !in.list && !w->sources.empty() && ri.sources[0].kind == ResolvedSource::Kind::node) {
          report(kinds::checked_input_from_node, w->sources[0].where,
                 "input '" + in.name + "' of node '" + n.name + "' is checked before the network runs (procedure '" +
                     proc.name + "' checks it), so it takes a parameter or a constant, not node '" +
                     w->sources[0].text + "'");
        }
        r.inputs.push_back(std::move(ri));
      }
      // A list input matched to another must have as many sources.
      for (std::size_t k = 0; k < proc.inputs.size(); ++k) {
        const auto& in = proc.inputs[k];
        if (in.matches.empty()) continue;
        for (std::size_t m = 0; m < proc.inputs.size(); ++m) {
          if (proc.inputs[m].name != in.matches) continue;
          const auto a = r.inputs[k].sources.size();
          const auto b = r.inputs[m].sources.size();
          if (a != b) {
            const Wiring* w = nullptr;
            for (const auto& candidate : n.wirings)
              if (candidate.input == in.name) w = &candidate;
            report(kinds::list_count_mismatch, w != nullptr ? w->where : n.where,
                   "input '" + in.name + "' of node '" + n.name + "' has " + std::to_string(a) + " source" +
                       (a == 1 ? "" : "s") + " but '" + in.matches + "' has " + std::to_string(b) +
                       "; they are taken in pairs");
          }
        }
      }
    }
    for (std::size_t i = 0; i < used_procedure.size(); ++i)
      if (used_procedure[i]) network_.procedures_used.push_back(static_cast<int>(i));
  }

  static std::string input_list(const ProcedureDecl& proc) {
    if (proc.inputs.empty()) return " (it has no inputs)";
    std::string s = "; its inputs are ";
    for (std::size_t i = 0; i < proc.inputs.size(); ++i) {
      if (i > 0) s += i + 1 == proc.inputs.size() ? " and " : ", ";
      s += proc.inputs[i].name;
    }
    return s;
  }

  ResolvedSource resolve(const Source& s, const InputDecl& in, const NodeDecl& n) {
    ResolvedSource r;
    if (s.kind == Source::Kind::constant) {
      r.kind = ResolvedSource::Kind::constant;
      r.cpp = s.text;
      return r;
    }
    const auto it = sources_.find(s.text);
    if (it == sources_.end()) {
      report(kinds::unknown_source, s.where,
             "unknown node or parameter '" + s.text + "' wired to input '" + in.name + "' of node '" + n.name + "'");
      return r;
    }
    r.kind = it->second.param ? ResolvedSource::Kind::param : ResolvedSource::Kind::node;
    r.index = it->second.index;
    const std::string type = source_type(it->second);
    if (!type.empty() && type != in.type) {
      report(kinds::type_mismatch, s.where,
             "type mismatch: '" + s.text + "' is " + article(type) + " but input '" + in.name + "' of node '" + n.name +
                 "' takes " + article(in.type));
    }
    return r;
  }

  static std::string article(const std::string& type) {
    const char c = type.empty() ? 'x' : static_cast<char>(type[0] | 0x20);
    return (c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u' ? "an " : "a ") + type;
  }

  // Kahn's algorithm, taking ready nodes in declaration order, so the schedule is
  // the order written wherever the data allow it.
  void schedule() {
    const std::size_t count = network_.nodes.size();
    std::vector<std::vector<int>> readers(count);
    std::vector<int> waiting(count, 0);
    for (std::size_t i = 0; i < count; ++i) {
      std::vector<int> deps;
      for (const auto& in : network_.nodes[i].inputs)
        for (const auto& s : in.sources)
          if (s.kind == ResolvedSource::Kind::node) deps.push_back(s.index);
      std::sort(deps.begin(), deps.end());
      deps.erase(std::unique(deps.begin(), deps.end()), deps.end());
      for (int d : deps) {
        readers[static_cast<std::size_t>(d)].push_back(static_cast<int>(i));
        network_.nodes[static_cast<std::size_t>(d)].used = true;
      }
      waiting[i] = static_cast<int>(deps.size());
    }
    // A min-heap on index keeps the declaration order among ready nodes.
    std::vector<int> ready;
    for (std::size_t i = 0; i < count; ++i)
      if (waiting[i] == 0) ready.push_back(static_cast<int>(i));
    std::make_heap(ready.begin(), ready.end(), std::greater<>());
    while (!ready.empty()) {
      std::pop_heap(ready.begin(), ready.end(), std::greater<>());
      const int n = ready.back();
      ready.pop_back();
      network_.schedule.push_back(n);
      for (int r : readers[static_cast<std::size_t>(n)]) {
        if (--waiting[static_cast<std::size_t>(r)] == 0) {
          ready.push_back(r);
          std::push_heap(ready.begin(), ready.end(), std::greater<>());
        }
      }
    }
    if (network_.schedule.size() == count) return;
    report_cycles(waiting);
  }

  // Every node left waiting is on a cycle or downstream of one; report each cycle
  // once, as the path of nodes, at its first node in declaration order.
  void report_cycles(const std::vector<int>& waiting) {
    const std::size_t count = network_.nodes.size();
    std::vector<int> colour(count, 0);  // 0 unvisited, 1 on the path, 2 done
    std::vector<int> path;
    std::vector<bool> reported(count, false);
    for (std::size_t start = 0; start < count; ++start) {
      if (waiting[start] == 0 || colour[start] != 0) continue;
      dfs(static_cast<int>(start), colour, path, reported, waiting);
    }
  }

  void dfs(int n, std::vector<int>& colour, std::vector<int>& path, std::vector<bool>& reported, const std::vector<int>& waiting) {
    colour[static_cast<std::size_t>(n)] = 1;
    path.push_back(n);
    for (const auto& in : network_.nodes[static_cast<std::size_t>(n)].inputs) {
      for (const auto& s : in.sources) {
        if (s.kind != ResolvedSource::Kind::node || waiting[static_cast<std::size_t>(s.index)] == 0) continue;
        const int m = s.index;
        if (colour[static_cast<std::size_t>(m)] == 1) {
          // The path from m back to m: m reads ... reads n reads m; print in data-flow order.
          const auto from = std::find(path.begin(), path.end(), m);
          std::vector<int> cycle(from, path.end());
          std::reverse(cycle.begin(), cycle.end());
          // Start at the first-declared node of the cycle.
          const auto first = std::min_element(cycle.begin(), cycle.end());
          std::rotate(cycle.begin(), first, cycle.end());
          if (reported[static_cast<std::size_t>(cycle.front())]) continue;
          reported[static_cast<std::size_t>(cycle.front())] = true;
          std::string text;
          for (int c : cycle) text += program_.nodes[static_cast<std::size_t>(c)].name + " -> ";
          text += program_.nodes[static_cast<std::size_t>(cycle.front())].name;
          report(kinds::cycle, program_.nodes[static_cast<std::size_t>(cycle.front())].where,
                 "cycle: " + text + " (each node reads the next one's output in the same cycle)");
        } else if (colour[static_cast<std::size_t>(m)] == 0) {
          dfs(m, colour, path, reported, waiting);
        }
      }
    }
    path.pop_back();
    colour[static_cast<std::size_t>(n)] = 2;
  }

  void publics() {
    std::vector<int> commands;
    std::vector<int> states;
    for (std::size_t i = 0; i < network_.nodes.size(); ++i) {
      const auto& r = network_.nodes[i];
      if (!r.decl->is_public) continue;
      network_.nodes[i].used = true;
      if (r.procedure->type == "Command") commands.push_back(static_cast<int>(i));
      if (r.procedure->type == "State") states.push_back(static_cast<int>(i));
    }
    if (commands.empty()) {
      Where w{program_.main_file, 1, 1};
      if (program_.network.present) w = program_.network.where;
      report(kinds::no_command, w,
             "the network has no command: make one node of type Command public (public node drive is ...)");
    }
    for (std::size_t k = 1; k < commands.size(); ++k) {
      report(kinds::second_command, program_.nodes[static_cast<std::size_t>(commands[k])].where,
             "a second public node of type Command; the command is '" +
                 program_.nodes[static_cast<std::size_t>(commands[0])].name + "'");
    }
    for (std::size_t k = 1; k < states.size(); ++k) {
      report(kinds::second_state, program_.nodes[static_cast<std::size_t>(states[k])].where,
             "a second public node of type State; the FSA state is '" +
                 program_.nodes[static_cast<std::size_t>(states[0])].name + "'");
    }
    if (!commands.empty()) network_.command_node = commands[0];
    if (!states.empty()) network_.state_node = states[0];
  }

  void unused() {
    for (const auto& r : network_.nodes) {
      if (r.used) continue;
      report(kinds::unused_node, r.decl->where,
             "node '" + r.decl->name + "' is never used: no node reads it and it is not public");
    }
  }

  std::size_t errors_before_ = 0;

  const Program& program_;
  Network& network_;
  support::Diagnostics& diagnostics_;
  std::map<std::string, const TypeDecl*, std::less<>> types_;
  std::map<std::string, int, std::less<>> procedures_;
  std::map<std::string, Named, std::less<>> sources_;
};

}  // namespace

bool check(const Program& program, Network& network, support::Diagnostics& diagnostics) {
  Checker checker(program, network, diagnostics);
  return checker.run();
}

}  // namespace cohort::cnl
