#pragma once
// What the parts of elaboration share: the Elaborator, which checks a CDL program and
// elaborates each binding (an agent on an architecture and a robot type) into a CNL
// network, and the values it passes between its parts. Each concern is its own file:
//   elaborate.cpp               the entry point, the program's names, each binding
//   elaborate_parameters.cpp    values, arguments, and parameters that bubble up (^)
//   elaborate_behaviors.cpp     calls of behaviors and assemblages, coop and compete,
//                               gains, sensors and shared nodes
//   elaborate_coordination.cpp  contributions into the architecture's Command node
//   elaborate_fsa.cpp           FSAs and their triggers
//   elaborate_personality.cpp   the traits an agent declares, as CNL traits
//   elaborate_cnl.cpp           the network written as CNL

#include "cohort/cdl/compiler.hpp"
#include "cohort/support/diagnostic.hpp"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace cohort::cdl::elaboration {

// A value as a CNL source: a node or parameter name, a {constant} or a number.
struct Src {
  std::string cnl;
  Type type = Type::unknown;
};

// What a behavior contributes to its architecture's coordination.
struct Contribution {
  std::string channel;  // vector, steer, speed, action
  std::string node;
  Src gain;
  std::string behavior;  // the behavior's name in the configuration, for the status
};

// What an expression compiles to: contributions to coordinate, or (an FSA) a
// finished Command node.
struct Compiled {
  std::vector<Contribution> parts;
  std::string command;  // non-empty: a Command node
  bool ok = true;
};

// A parameter that bubbles up from inner components (pushed with ^).
struct OpenParam {
  Type type = Type::unknown;
  bool has_default = false;
  Value default_value;
  Where where;
};

struct Scope {
  std::map<std::string, Src> params;
  const Definition* definition = nullptr;  // nullptr: an architecture's sensor
};

struct NodeText {
  std::string name;
  std::string procedure;
  std::vector<std::pair<std::string, std::string>> inputs;
  bool is_public = false;
};

struct Key {
  double value = 0.0;
  Where where;
};

// A second name for a key (an agent parameter whose default names another).
struct Alias {
  std::string key;
  Where where;
};

// The open parameters of one definition, by name.
using OpenParams = std::map<std::string, OpenParam>;

// What a part's `@turn_steer` input holds until finish() makes the turn arbiter.
inline constexpr const char* kTurnSteerPending = "<turn_steer>";

// "a, b, c": the sources of a list input.
std::string join(const std::vector<std::string>& items);

class Elaborator {
 public:
  Elaborator(const Program& program, support::Diagnostics& diagnostics) : p_(program), d_(diagnostics) {}

  bool run(const std::string& robot_override, std::vector<CompiledRobot>& out);

 private:
  // elaborate.cpp: diagnostics, the program's names, a binding.
  support::SourceLocation at(const Where& w) const;
  void report(const support::DiagnosticKindId& kind, const Where& w, std::string message);
  void index();
  const Primitive* primitive(const std::string& name) const;
  const Definition* definition(const std::string& name) const;
  void definitions_unused();
  bool bind(const Binding& b, const std::string& robot_override, bool several, CompiledRobot& out);
  const Definition* bound_agent(const Binding& b, const std::string& robot_override);
  void start_binding();
  Scope agent_scope(const Definition& agent);
  void keys_unlike_nodes();
  std::string fresh(const std::string& what);

  // elaborate_parameters.cpp: values, arguments, parameters that bubble up.
  Src agent_value(const std::string& name, Type type, const Value& v, const Where& where);
  void agent_aliases(const Definition& agent, const std::vector<const ParamDecl*>& aliases, Scope& scope);
  const OpenParams& open_params(const Definition& d);
  void add_open(const Definition& d, OpenParams& open, const std::string& name, const OpenParam& param);
  void open_in_call(const Definition& d, OpenParams& open, const Call& c);
  void open_in_condition(const Definition& d, OpenParams& open, const Condition& c);
  void open_in_expression(const Definition& d, OpenParams& open, const Expression& e);
  Src literal(const Value& v, Type type, const Scope& scope, const std::string& param, const Value* param_default);
  Src mission(const Value& v, Type type, const std::string& param, const Value* param_default);
  std::map<std::string, Src> arguments(const Call& c, const std::vector<ParamDecl>& params, const Scope& scope,
                                       const std::string& what);

  // elaborate_behaviors.cpp: shared nodes and sensors, gains, calls, expressions.
  std::string shared_node(const std::string& key, const std::string& procedure,
                          std::vector<std::pair<std::string, std::string>> inputs);
  std::string shared(const std::string& name, const Where& where);
  std::string speed_node(const Where& where);
  std::string arch_key(const std::string& key, const Where& where);
  std::string part_input(const ImplementationPart::Input& in, const std::map<std::string, Src>* args, const Src& gain,
                         const Where& where);
  Src product(const Src& a, const Src& b);
  Compiled primitive_call(const Call& c, const Primitive& prim, const Scope& scope, const Src& gain);
  void needs(const Call& c, const Primitive& prim);
  Compiled assemblage_call(const Call& c, const Definition& def, const Scope& caller, const Src& gain);
  Compiled call(const Call& c, const Scope& scope, const Src& gain);
  Compiled expression(const Expression& e, const Scope& scope, const Src& gain);
  Compiled compete(const Expression& e, const Scope& scope, const Src& gain);

  // elaborate_coordination.cpp: contributions into one Command node.
  std::string behaviors_node(const std::vector<Contribution>& parts);
  std::string finish(const std::vector<Contribution>& parts);

  // elaborate_fsa.cpp: FSAs, their states, transitions and triggers.
  struct TriggerParts {
    std::string trigger;  // a node of type Trigger, evaluated by the fsa
    std::string boolean;  // a node of type bool
  };
  // The fsa's three lists of transitions, one entry each, in the order the fsa tries them.
  struct Transitions {
    std::vector<std::string> from, to, triggers;
  };
  std::string fsa(const Expression& e, const Scope& scope);
  const StateDecl* fsa_states(const Expression& e, std::map<std::string, std::size_t>& index);
  Transitions fsa_transitions(const Expression& e, const Scope& scope);
  std::vector<std::string> triggers(const Condition& c, const Scope& scope);
  std::string boolean(const Condition& c, const Scope& scope);
  const Primitive* trigger_primitive(const Call& c);
  TriggerParts trigger_parts(const Call& c, const Primitive& prim, const Scope& scope);

  // elaborate_personality.cpp: personalities, checked once (personalities_), and
  // the bound agent's traits as CNL (reporting keys it does not have).
  void check_personalities();
  std::string personality_cnl(const Definition& agent);

  // elaborate_cnl.cpp: the network as CNL.
  std::string render(const CompiledRobot& r) const;

  const Program& p_;
  support::Diagnostics& d_;
  std::map<std::string, const Architecture*> architectures_;
  std::map<std::string, const RobotType*> robots_;
  std::map<std::string, const Definition*> definitions_;
  std::map<std::string, const PersonalityDecl*> personalities_;  // by agent, the first of each
  std::set<std::string> used_;

  const Architecture* arch_ = nullptr;
  const RobotType* robot_ = nullptr;
  const Binding* binding_ = nullptr;
  std::vector<NodeText> nodes_;
  std::map<std::string, std::string> shared_;
  std::map<std::string, Key> keys_;
  std::map<std::string, Alias> aliases_;
  std::map<const Definition*, OpenParams> open_memo_;
  std::vector<const Definition*> open_stack_;
  std::vector<const Definition*> stack_;
  std::vector<std::string> sensor_stack_;
  std::string state_node_;
  bool fsa_claimed_ = false;
  int counter_ = 0;
  std::set<std::string> missing_keys_;
  std::string traits_cnl_;  // the bound agent's traits, as render() writes them
  std::string teammates_cnl_;  // the binding's `teammate_source ...;` statement, if it gives one
  bool abandoned_ = false;  ///< the binding met an error after which cdlc stops elaborating it
  static constexpr std::size_t kMaxAssemblageDepth = 256;
  static constexpr std::size_t kMaxNodes = 20000;  // one robot's controller; the formation robot has 34
};

}  // namespace cohort::cdl::elaboration
