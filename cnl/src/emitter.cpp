#include "cohort/cnl/emitter.hpp"

#include "cohort/support/format_number.hpp"
#include "cohort/support/quote.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::cnl {

std::string class_name(const std::string& network_name) {
  std::string out;
  bool upper = true;
  for (char c : network_name) {
    if (c == '_') {
      upper = true;
      continue;
    }
    out.push_back(upper && c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c);
    upper = false;
  }
  if (out.empty()) out = "Network";
  return out;
}

namespace {

// A text being written, counting its lines so `#line` can point back at it.
class Writer {
 public:
  explicit Writer(std::string path) : path_(std::move(path)) {}

  Writer& operator<<(std::string_view text) {
    line_ += static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    text_.append(text);
    return *this;
  }

  // C++ from a .cnl file, between `#line` directives to it and back here.
  void cpp(const CppText& cpp, const std::string& file, int indent) {
    if (cpp.text.empty()) return;
    *this << "#line " << std::to_string(cpp.where.line) << " " << support::double_quoted(file) << "\n";
    std::string_view rest = cpp.text;
    const std::string pad(static_cast<std::size_t>(indent), ' ');
    while (!rest.empty()) {
      const auto nl = rest.find('\n');
      const std::string_view line = rest.substr(0, nl);
      *this << (line.empty() ? "" : pad) << line << "\n";
      if (nl == std::string_view::npos) break;
      rest.remove_prefix(nl + 1);
    }
    back();
  }

  // A constant's C++, pointing at the .cnl line it was written on.
  void back() { *this << "#line " << std::to_string(line_ + 1) << " " << support::double_quoted(path_) << "\n"; }

  std::string take() { return std::move(text_); }

 private:
  std::string path_;
  std::string text_;
  int line_ = 1;
};

class Emitter {
 public:
  Emitter(const Program& program, const Network& network, const EmitOptions& options)
      : program_(program),
        network_(network),
        options_(options),
        class_(class_name(network.name)),
        namespace_(options.cpp_namespace.empty() ? "cohort::generated::" + network.name : options.cpp_namespace) {
    for (const auto& t : program.types) cpp_types_.emplace(t.name, t.cpp);
  }

  EmittedFiles run() {
    EmittedFiles out;
    out.header = header();
    out.source = source();
    out.main = main_file();
    return out;
  }

 private:
  const std::string& file(const Where& w) const { return program_.files[static_cast<std::size_t>(w.file)]; }
  const std::string& cpp(const std::string& type) const {
    static const std::string none;
    const auto it = cpp_types_.find(type);
    return it == cpp_types_.end() ? none : it->second;
  }
  const ResolvedNode& node(int i) const { return network_.nodes[static_cast<std::size_t>(i)]; }
  static std::string member(const std::string& node_name) { return "n_" + node_name + "_"; }

  std::string banner(const char* what) const {
    std::string main = program_.files[static_cast<std::size_t>(program_.main_file)];
    return "// " + std::string(what) + " of network " + network_.name + ", generated from " + main + " by " +
           options_.generator + ". Do not edit: edit the .cnl file and run cnlc again.\n";
  }

  static bool is_checked(const ProcedureDecl& p, const InputDecl& in) {
    for (const auto& name : p.checked)
      if (name == in.name) return true;
    return false;
  }

  // A procedure's parameter list for step() (every input) or check() (the checked
  // ones), by const reference.
  std::string input_parameters(const ProcedureDecl& p, bool checked_only = false) const {
    std::string out;
    for (const auto& in : p.inputs) {
      if (checked_only && !is_checked(p, in)) continue;
      out += ", [[maybe_unused]] ";
      out += in.list ? "cohort::cnl::List<" + cpp(in.type) + "> " : cpp(in.type) + " const& ";
      out += in.name;
    }
    return out;
  }

  void procedure(Writer& w, const ProcedureDecl& p) const {
    w << "// procedure " << p.type << " " << p.name << " (" << file(p.where) << ":" << std::to_string(p.where.line)
      << ")\n";
    w << "struct " << p.name << " {\n";
    w << "  " << cpp(p.type) << " output{};\n";
    w.cpp(p.header, file(p.header.where), 0);
    if (p.start.present && !p.start.text.empty()) {
      w << "  void start([[maybe_unused]] std::uint64_t seed) {\n";
      w.cpp(p.start, file(p.start.where), 0);
      w << "  }\n";
    }
    if (p.check.present && !p.check.text.empty()) {
      w << "  bool check([[maybe_unused]] std::string* error" << input_parameters(p, true) << ") const {\n";
      w.cpp(p.check, file(p.check.where), 0);
      w << "  }\n";
    }
    w << "  void step([[maybe_unused]] const cohort::runtime::Perception& perception" << input_parameters(p) << ") {\n";
    w.cpp(p.body, file(p.body.where), 0);
    w << "  }\n";
    w << "};\n\n";
  }

  std::string header() const {
    Writer w(options_.header_path);
    w << banner("Controller class");
    w << "#pragma once\n\n#include \"cohort/runtime/generated_support.hpp\"\n\n";
    w << "#include <cstdint>\n#include <memory>\n#include <string>\n#include <string_view>\n\n";
    for (const auto& init : program_.inits) w.cpp(init, file(init.where), 0);
    w << "\nnamespace " << namespace_ << " {\n\n";
    w << "/// The procedures this network uses, one struct each: header state as members,\n"
         "/// the body as step(), the result in `output`.\nnamespace procedures {\n\n";
    for (int i : network_.procedures_used) procedure(w, program_.procedures[static_cast<std::size_t>(i)]);
    w << "}  // namespace procedures\n\n";

    w << "/// Network " << network_.name << ": " << std::to_string(network_.nodes.size()) << " nodes, run in a static order.\n";
    w << "class " << class_ << " final : public cohort::runtime::Controller {\n public:\n";
    w << "  /// Binds the parameters, checks every node's configuration and runs the start\n"
         "  /// sections; nullptr with the message when a check fails.\n";
    w << "  static std::unique_ptr<" << class_ << "> create(std::uint64_t seed, std::string* error);\n\n";
    w << "  /// Neither copied nor moved: the parameter store and its validator point into\n"
         "  /// the object.\n";
    w << "  " << class_ << "(const " << class_ << "&) = delete;\n";
    w << "  " << class_ << "& operator=(const " << class_ << "&) = delete;\n";
    w << "  " << class_ << "(" << class_ << "&&) = delete;\n";
    w << "  " << class_ << "& operator=(" << class_ << "&&) = delete;\n\n";
    w << "  void step(const cohort::runtime::Perception& perception, cohort::runtime::Command& command) override;\n";
    w << "  cohort::runtime::ParameterStore& parameters() override { return store_; }\n";
    w << "  std::string_view name() const override { return \"" << network_.name << "\"; }\n";
    if (!program_.traits.empty())
      w << "  const cohort::runtime::Personality& personality() const override { return personality_; }\n";
    if (program_.teammate_source.present)
      w << "  cohort::runtime::TeammateSource teammate_source() const override {\n    return cohort::runtime::TeammateSource::"
        << (program_.teammate_source.sensed ? "sensed" : "reported") << ";\n  }\n";
    w << "\n";
    w << "  /// Runs every node's check section on its current inputs.\n";
    w << "  bool validate(std::string* error) const;\n\n";
    w << "  /// The public nodes' outputs, by name.\n";
    for (const auto& r : network_.nodes) {
      if (!r.decl->is_public) continue;
      w << "  const " << cpp(r.procedure->type) << "& " << r.decl->name << "() const { return " << member(r.decl->name)
        << ".output; }\n";
    }
    w << "  /// Calls f(name, output) for each public node, in declaration order.\n";
    w << "  template <class F>\n  void visit_public(F&& f) const {\n";
    for (const auto& r : network_.nodes)
      if (r.decl->is_public) w << "    f(std::string_view(\"" << r.decl->name << "\"), " << member(r.decl->name) << ".output);\n";
    w << "  }\n\n private:\n  " << class_ << "() = default;\n  bool bind_parameters(std::string* error);\n\n";
    w << "  cohort::runtime::ParameterStore store_;\n";
    if (!program_.traits.empty()) {
      // The traits, as the personality file's sliders are: {title, {{key, base, inc}...}, default position}.
      w << "  const cohort::runtime::Personality personality_{{\n";
      for (const auto& t : program_.traits) {
        w << "      {" << support::double_quoted(t.name) << ", {";
        for (std::size_t i = 0; i < t.moves.size(); ++i)
          w << (i ? ", " : "") << "{" << support::double_quoted(t.moves[i].key) << ", " << number(t.moves[i].base)
            << ", " << number(t.moves[i].weight) << "}";
        w << "}, " << number(t.default_position) << "},\n";
      }
      w << "  }};\n";
    }
    for (const auto& p : program_.params)
      if (p.alias_of.empty()) w << "  double p_" << p.name << "_ = " << number(p.value) << ";\n";
    for (int i : network_.schedule) {
      const auto& r = node(i);
      w << "  procedures::" << r.procedure->name << " " << member(r.decl->name) << ";\n";
    }
    // Constants of list inputs live in members, so the list can point at them.
    for (int i : network_.schedule) {
      const auto& r = node(i);
      for (const auto& in : r.inputs) {
        if (!in.decl->list) continue;
        for (std::size_t k = 0; k < in.sources.size(); ++k) {
          if (in.sources[k].kind != ResolvedSource::Kind::constant) continue;
          const Source& s = wiring_source(r, in, k);
          w << "#line " << std::to_string(s.where.line) << " " << support::double_quoted(file(s.where)) << "\n";
          w << "  " << cpp(in.decl->type) << " const " << constant_member(r, in, k) << " = " << make(in.decl->type)
            << "(" << in.sources[k].cpp << ");\n";
          w.back();
        }
      }
    }
    w << "};\n\n";
    w << "/// The factory robot_main() and the simulator take.\n";
    w << "std::unique_ptr<cohort::runtime::Controller> make_controller(std::uint64_t seed, std::string* error);\n\n";
    w << "}  // namespace " << namespace_ << "\n";
    return w.take();
  }

  const Source& wiring_source(const ResolvedNode& r, const ResolvedInput& in, std::size_t k) const {
    for (const auto& w : r.decl->wirings)
      if (w.input == in.decl->name) return w.sources[k];
    return r.decl->wirings.front().sources.front();  // unreachable: a constant was wired
  }

  static std::string constant_member(const ResolvedNode& r, const ResolvedInput& in, std::size_t k) {
    return "c_" + r.decl->name + "_" + in.decl->name + "_" + std::to_string(k) + "_";
  }

  // A C++ double literal: every digit, and ".0" where the number would read as an int.
  static std::string number(double v) {
    std::string s = support::exact_number(v);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  }

  int alias_target(const ParamDecl& p) const {
    for (std::size_t i = 0; i < program_.params.size(); ++i)
      if (program_.params[i].name == p.alias_of) return static_cast<int>(i);
    return 0;  // unreachable: the checker resolved the alias
  }

  // A constant of `type` from its C++ expression, which may be several arguments
  // ({1, 2} for a vector) and works for any type, pointers included.
  std::string make(const std::string& type) const { return "cohort::cnl::make<" + cpp(type) + ">"; }

  // The value of a node or parameter source, as a step() argument.
  std::string value(const ResolvedSource& s) const {
    if (s.kind == ResolvedSource::Kind::node) return member(node(s.index).decl->name) + ".output";
    const ParamDecl& p = program_.params[static_cast<std::size_t>(s.index)];
    return "p_" + (p.alias_of.empty() ? p.name : p.alias_of) + "_";
  }

  // Writes the arguments of a node's step() or check() call; list inputs get an
  // array of pointers declared first (in `prelude`).
  std::string arguments(const ResolvedNode& r, Writer& prelude, const std::string& indent, bool checked_only = false) const {
    std::string args;
    for (const auto& in : r.inputs) {
      if (checked_only && !is_checked(*r.procedure, *in.decl)) continue;
      args += ", ";
      if (in.sources.empty()) {
        args += make(in.decl->type) + "(" + in.decl->default_cpp + ")";
        continue;
      }
      if (!in.decl->list) {
        const auto& s = in.sources[0];
        if (s.kind == ResolvedSource::Kind::constant) {
          const Source& src = wiring_source(r, in, 0);
          prelude << "#line " << std::to_string(src.where.line) << " " << support::double_quoted(file(src.where))
                  << "\n";
          const std::string local = "k_" + r.decl->name + "_" + in.decl->name;
          prelude << indent << cpp(in.decl->type) << " const " << local << " = " << make(in.decl->type) << "(" << s.cpp
                  << ");\n";
          prelude.back();
          args += local;
        } else {
          args += value(s);
        }
        continue;
      }
      const std::string array = "l_" + r.decl->name + "_" + in.decl->name;
      prelude << indent << cpp(in.decl->type) << " const* const " << array << "[] = {";
      for (std::size_t k = 0; k < in.sources.size(); ++k) {
        if (k > 0) prelude << ", ";
        if (in.sources[k].kind == ResolvedSource::Kind::constant) {
          prelude << "&" << constant_member(r, in, k);
        } else {
          prelude << "&" << value(in.sources[k]);
        }
      }
      prelude << "};\n";
      args += "cohort::cnl::List<" + cpp(in.decl->type) + ">(" + array + ")";
    }
    return args;
  }

  std::string source() const {
    Writer w(options_.source_path);
    w << banner("Controller definitions");
    w << "#include " << support::double_quoted(options_.header_name) << "\n\n";
    w << "namespace " << namespace_ << " {\n\n";

    // step(): every node in the schedule's order.
    w << "void " << class_ << "::step(const cohort::runtime::Perception& perception, cohort::runtime::Command& command) {\n";
    for (int i : network_.schedule) {
      const auto& r = node(i);
      w << "  {  // " << r.decl->name << " is " << r.procedure->name << "\n";
      const std::string args = arguments(r, w, "    ");
      w << "    " << member(r.decl->name) << ".step(perception" << args << ");\n  }\n";
    }
    w << "  command = " << member(node(network_.command_node).decl->name) << ".output;\n";
    if (network_.state_node >= 0) {
      const std::string s = member(node(network_.state_node).decl->name);
      w << "  command.fsa_state = " << s << ".output.index;\n";
      w << "  command.fsa_state_name = " << s << ".output.name;\n";
    }
    w << "}\n\n";

    // validate(): the check sections, with the inputs' current values.
    w << "bool " << class_ << "::validate(std::string* error) const {\n";
    bool any_check = false;
    for (int i : network_.schedule) {
      const auto& r = node(i);
      if (!r.procedure->check.present || r.procedure->check.text.empty()) continue;
      any_check = true;
      w << "  {  // " << r.decl->name << " is " << r.procedure->name << "\n";
      const std::string args = arguments(r, w, "    ", true);
      w << "    if (!" << member(r.decl->name) << ".check(error" << args << ")) return false;\n  }\n";
    }
    if (!any_check) w << "  (void)error;\n";
    w << "  return true;\n}\n\n";

    // Parameters.
    w << "bool " << class_ << "::bind_parameters(std::string* error) {\n";
    for (const auto& p : program_.params) {
      // An alias is a second key for its target's value, with the target's range.
      const ParamDecl& target = p.alias_of.empty() ? p : program_.params[static_cast<std::size_t>(alias_target(p))];
      w << "  if (!store_.bind({" << support::double_quoted(p.name) << ", &p_" << target.name << "_, "
        << number(target.min) << ", " << number(target.max) << ", " << support::double_quoted(target.units) << ", "
        << support::double_quoted(p.alias_of.empty() ? p.description : "alias of " + target.name)
        << "}, error)) return false;\n";
    }
    w << "  store_.add_validator([this](std::string* message) { return validate(message); });\n";
    w << "  return true;\n}\n\n";

    w << "std::unique_ptr<" << class_ << "> " << class_ << "::create(std::uint64_t seed, std::string* error) {\n";
    w << "  std::unique_ptr<" << class_ << "> controller(new " << class_ << "());\n";
    w << "  if (!controller->bind_parameters(error) || !controller->validate(error)) return nullptr;\n";
    bool any_start = false;
    for (int i : network_.schedule) {
      const auto& r = node(i);
      if (!r.procedure->start.present || r.procedure->start.text.empty()) continue;
      any_start = true;
      w << "  controller->" << member(r.decl->name) << ".start(seed);\n";
    }
    if (!any_start) w << "  (void)seed;\n";
    w << "  return controller;\n}\n\n";

    w << "std::unique_ptr<cohort::runtime::Controller> make_controller(std::uint64_t seed, std::string* error) {\n";
    w << "  return " << class_ << "::create(seed, error);\n}\n\n";
    w << "}  // namespace " << namespace_ << "\n";
    return w.take();
  }

  std::string main_file() const {
    std::string out = banner("Robot executable");
    out += "#include " + support::double_quoted(options_.header_name) + "\n";
    out += "#include \"cohort/runtime/lcm/robot_host.hpp\"\n\n";
    out += "int main(int argc, char** argv) {\n  return cohort::runtime::lcm::robot_main(argc, argv, &" + namespace_ +
           "::make_controller);\n}\n";
    return out;
  }

  const Program& program_;
  const Network& network_;
  const EmitOptions& options_;
  std::string class_;
  std::string namespace_;
  std::map<std::string, std::string, std::less<>> cpp_types_;
};

}  // namespace

EmittedFiles emit_cpp(const Program& program, const Network& network, const EmitOptions& options) {
  return Emitter(program, network, options).run();
}

}  // namespace cohort::cnl
