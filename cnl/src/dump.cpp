#include "cohort/cnl/compiler.hpp"
#include "cohort/support/format_number.hpp"

#include <string>

namespace cohort::cnl {
namespace {

std::string at(const Program& p, const Where& w) {
  return p.files[static_cast<std::size_t>(w.file)] + ":" + std::to_string(w.line) + ":" + std::to_string(w.column);
}

std::string source_text(const Source& s) { return s.kind == Source::Kind::constant ? "{" + s.text + "}" : s.text; }

}  // namespace

std::string dump_ast(const Program& p) {
  std::string out;
  for (std::size_t i = 0; i < p.files.size(); ++i) out += "file " + std::to_string(i) + " " + p.files[i] + "\n";
  for (const auto& u : p.uses) out += at(p, u.where) + " use \"" + u.path + "\"\n";
  for (const auto& init : p.inits)
    out += at(p, init.where) + " init (" + std::to_string(init.text.size()) + " bytes of C++)\n";
  for (const auto& t : p.types) out += at(p, t.where) + " type " + t.name + " = \"" + t.cpp + "\"\n";
  for (const auto& pr : p.procedures) {
    out += at(p, pr.where) + " procedure " + pr.type + " " + pr.name + "\n";
    for (const auto& in : pr.inputs) {
      out += "  " + at(p, in.where) + " input " + std::string(in.list ? "list " : "") + in.type + " " + in.name;
      if (in.has_default) out += " = {" + in.default_cpp + "}";
      if (!in.matches.empty()) out += " matches " + in.matches;
      out += "\n";
    }
    for (const auto* section : {&pr.header, &pr.start, &pr.check, &pr.body}) {
      if (!section->present) continue;
      const char* name = section == &pr.header ? "header" : section == &pr.start ? "start" : section == &pr.check ? "check" : "body";
      out += "  " + at(p, section->where) + " " + name + " (" + std::to_string(section->text.size()) + " bytes of C++)\n";
    }
  }
  for (const auto& pa : p.params) {
    out += at(p, pa.where) + " param " + pa.type + " " + pa.name + " = " + support::rounded_number(pa.value);
    if (pa.has_range) out += " in [" + support::rounded_number(pa.min) + ", " + support::rounded_number(pa.max) + "]";
    if (!pa.units.empty()) out += " \"" + pa.units + "\"";
    out += "\n";
  }
  for (const auto& n : p.nodes) {
    out += at(p, n.where) + (n.is_public ? " public node " : " node ") + n.name + " is " + n.procedure + "\n";
    for (const auto& w : n.wirings) {
      out += "  " + at(p, w.where) + " " + w.input + " =";
      for (std::size_t k = 0; k < w.sources.size(); ++k) out += (k == 0 ? " " : ", ") + source_text(w.sources[k]);
      out += "\n";
    }
  }
  if (p.network.present) out += at(p, p.network.where) + " network " + p.network.name + "\n";
  return out;
}

std::string dump_schedule(const Program& p, const Network& network) {
  std::string out = "network " + network.name + ": " + std::to_string(network.schedule.size()) + " nodes\n";
  int step = 1;
  for (int i : network.schedule) {
    const auto& r = network.nodes[static_cast<std::size_t>(i)];
    out += std::to_string(step++) + ". " + r.decl->name + " is " + r.procedure->name;
    if (r.decl->is_public) out += " (public)";
    if (i == network.command_node) out += " -> command";
    if (i == network.state_node) out += " -> state";
    out += "\n";
    for (const auto& in : r.inputs) {
      out += "     " + in.decl->name + " <-";
      if (in.sources.empty()) out += " default {" + in.decl->default_cpp + "}";
      for (std::size_t k = 0; k < in.sources.size(); ++k) {
        const auto& s = in.sources[k];
        out += k == 0 ? " " : ", ";
        switch (s.kind) {
          case ResolvedSource::Kind::node: out += network.nodes[static_cast<std::size_t>(s.index)].decl->name; break;
          case ResolvedSource::Kind::param: out += "param " + p.params[static_cast<std::size_t>(s.index)].name; break;
          case ResolvedSource::Kind::constant: out += "{" + s.cpp + "}"; break;
        }
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace cohort::cnl
