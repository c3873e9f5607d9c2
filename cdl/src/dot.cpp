// `cdlc --dot`: the configuration tree of every agent (assemblages expanded down to
// their behaviors, with gains) and each FSA (states, the start state doubled, and
// transitions labelled with their conditions), as one Graphviz digraph.

#include "cohort/cdl/compiler.hpp"
#include "cohort/support/quote.hpp"

#include "source_text.hpp"

#include <map>
#include <string>
#include <vector>

namespace cohort::cdl {
namespace {

class Dot {
 public:
  explicit Dot(const Program& p) : p_(p) {
    for (const auto& d : p.definitions) definitions_.emplace(d.name, &d);
  }

  std::string run() {
    out_ = "digraph cdl {\n  rankdir=TB;\n  node [fontname=\"Helvetica\", fontsize=11];\n"
           "  edge [fontname=\"Helvetica\", fontsize=9];\n";
    for (const auto& d : p_.definitions) {
      if (!d.is_agent) continue;
      const std::string id = node("agent " + d.name, "box", "bold");
      expression(d.body, id, {d.name});
    }
    for (const auto& b : p_.bindings) {
      const std::string id = node("on " + b.robot + " under " + b.architecture, "note", "");
      for (const auto& [name, agent_id] : agent_ids_)
        if (name == b.agent) out_ += "  " + id + " -> " + agent_id + " [style=dotted, arrowhead=none];\n";
    }
    out_ += "}\n";
    return out_;
  }

 private:
  std::string node(const std::string& label, const char* shape, const char* style) {
    const std::string id = "n" + std::to_string(++count_);
    out_ += "  " + id + " [label=" + support::double_quoted(label) + ", shape=" + shape +
            (style[0] ? std::string(", style=") + style : "") + "];\n";
    if (label.rfind("agent ", 0) == 0) agent_ids_.emplace_back(label.substr(6), id);
    return id;
  }
  void edge(const std::string& from, const std::string& to, const std::string& label = "", const char* style = "") {
    out_ += "  " + from + " -> " + to;
    std::string attributes;
    if (!label.empty()) attributes += "label=" + support::double_quoted(label);
    if (style[0]) attributes += std::string(attributes.empty() ? "" : ", ") + "style=" + style;
    out_ += attributes.empty() ? ";\n" : " [" + attributes + "];\n";
  }

  // A call: an assemblage expands (once per path: a recursive one is cut), a
  // behavior is a leaf.
  void call(const Call& c, const std::string& parent, const std::string& gain, std::vector<std::string> path) {
    const auto it = definitions_.find(c.name);
    if (it == definitions_.end() || it->second->is_agent) {
      edge(parent, node(call_text(c), "ellipse", ""), gain);
      return;
    }
    const std::string id = node("assemblage " + call_text(c), "box", "rounded");
    edge(parent, id, gain);
    for (const auto& name : path)
      if (name == c.name) return;
    path.push_back(c.name);
    expression(it->second->body, id, path);
  }

  void expression(const Expression& e, const std::string& parent, const std::vector<std::string>& path) {
    switch (e.kind) {
      case Expression::Kind::call: call(e.call, parent, "", path); return;
      case Expression::Kind::coop:
      case Expression::Kind::compete: {
        const std::string id = node(e.kind == Expression::Kind::coop ? "coop" : "compete", "diamond", "");
        edge(parent, id);
        for (const auto& m : e.members) call(m.call, id, m.has_gain ? "gain " + value_text(m.gain) : "", path);
        return;
      }
      case Expression::Kind::fsa: {
        const std::string cluster = "cluster_" + std::to_string(++count_);
        out_ += "  subgraph " + cluster + " {\n  label=\"fsa\";\n  style=dashed;\n";
        std::map<std::string, std::string> ids;
        for (const auto& s : e.states) ids[s.name] = node(s.name, s.is_start ? "doublecircle" : "circle", "");
        for (const auto& t : e.transitions) {
          const std::string label = condition_text(t.condition);
          const auto to = ids.find(t.to);
          if (to == ids.end()) continue;
          if (t.from == "any") {
            for (const auto& [name, id] : ids)
              if (name != t.to) edge(id, to->second, label, "dashed");
          } else if (ids.count(t.from) != 0) {
            edge(ids[t.from], to->second, label);
          }
        }
        out_ += "  }\n";
        for (const auto& s : e.states) {
          if (!ids.count(s.name)) continue;
          edge(parent, ids[s.name], "", "invis");
          if (s.behavior) expression(*s.behavior, ids[s.name], path);
        }
        return;
      }
    }
  }

  const Program& p_;
  std::map<std::string, const Definition*> definitions_;
  std::vector<std::pair<std::string, std::string>> agent_ids_;
  std::string out_;
  int count_ = 0;
};

}  // namespace

std::string to_dot(const Program& program) { return Dot(program).run(); }

}  // namespace cohort::cdl
