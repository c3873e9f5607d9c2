#include "cohort/cdl/diagnostic_kinds.hpp"

#include <array>

namespace cohort::cdl {
namespace {

using runtime::Severity;
constexpr auto E = Severity::error;
constexpr auto W = Severity::warning;
constexpr auto N = Severity::note;
constexpr auto lex = DiagnosticStage::lexer;
constexpr auto parse = DiagnosticStage::parser;
constexpr auto load = DiagnosticStage::loader;
constexpr auto elab = DiagnosticStage::elaborator;

constexpr std::array kKinds{
    // The lexer.
    DiagnosticKind{"unexpected_character", E, lex, "unexpected character *", "a byte that starts no token"},
    DiagnosticKind{"bad_number", E, lex, "'*' is not a number", "a number with a name or a second dot glued to it, or out of range"},
    DiagnosticKind{"unterminated_string", E, lex, "unterminated string: a string ends with '\"' on the line it starts",
                   "a string with no closing quote on its line"},
    DiagnosticKind{"unterminated_constant", E, lex, "unterminated constant: no '}' matches this '{'",
                   "a CNL input's C++ constant whose braces never close"},

    // The parser: the top level and imports.
    DiagnosticKind{"expected_definition", E, parse,
                   "expected a definition (import, architecture, robot, assemblage, agent, society or bind), found *",
                   "a statement that starts with no definition keyword"},
    DiagnosticKind{"expected_import_file", E, parse, "expected the file to import as a string (import \"team.cdl\";), found *",
                   "import without a string"},
    DiagnosticKind{"expected_after_import", E, parse, "expected * after the file name, found *", "import \"f.cdl\" without ';'"},
    // Parameters and values.
    DiagnosticKind{"expected_param_name", E, parse, "expected a parameter's name, found *", "a parameter list entry without a name"},
    DiagnosticKind{"expected_param_colon", E, parse, "expected * after parameter '*' (name: type), found *",
                   "a parameter without ':' before its type"},
    DiagnosticKind{"expected_param_type", E, parse, "expected the parameter's type (number, bool, point, label or command), found *",
                   "a parameter without a type"},
    DiagnosticKind{"unknown_type", E, parse, "unknown type '*': a parameter is a number, bool, point, label or command",
                   "a parameter type that is none of the five"},
    DiagnosticKind{"expected_before_params", E, parse, "expected * before the parameters, found *",
                   "a behavior or trigger without '(' for its parameters"},
    DiagnosticKind{"expected_after_params", E, parse, "expected * after the parameters, found *",
                   "a parameter list without ')' (or ',' between entries)"},
    DiagnosticKind{"push_default_not_literal", E, parse,
                   "a pushed-up parameter's default is a number, a \"label\", (x, y), true or false",
                   "^name = DEFAULT with a name, ^ or mission.field as the default"},
    DiagnosticKind{"expected_point_x", E, parse, "expected the point's x (a number), found *", "(x, y) whose x is not a number"},
    DiagnosticKind{"expected_point_comma", E, parse, "expected * between the point's x and y, found *", "(x y) without ','"},
    DiagnosticKind{"expected_point_y", E, parse, "expected the point's y (a number), found *", "(x, y) whose y is not a number"},
    DiagnosticKind{"expected_after_point", E, parse, "expected * after the point, found *", "(x, y without ')'"},
    DiagnosticKind{"expected_mission_dot", E, parse, "expected * after 'mission' (mission.goal), found *",
                   "mission not followed by '.'"},
    DiagnosticKind{"expected_mission_field", E, parse,
                   "expected a field of the mission step (goal, success_radius or speed), found *", "mission. without a name"},
    DiagnosticKind{"expected_value", E, parse,
                   "expected a value (a number, a \"label\", (x, y), true/false, a parameter, ^ or mission.field), found *",
                   "an argument, a default or a gain that is no value"},
    // Calls, conditions and expressions.
    DiagnosticKind{"expected_expression", E, parse, "expected a behavior, an assemblage, coop, compete or fsa, found *",
                   "a definition's or a state's body that is no expression"},
    DiagnosticKind{"expected_member", E, parse, "expected a behavior or an assemblage, found *",
                   "a coop or compete member that is no call"},
    DiagnosticKind{"expected_trigger", E, parse, "expected a trigger, found *", "a condition that is no trigger call"},
    DiagnosticKind{"expected_call_paren", E, parse, "expected * after '*' (a call takes its arguments in parentheses), found *",
                   "a call without '('"},
    DiagnosticKind{"expected_after_arguments", E, parse, "expected * after the arguments of '*', found *",
                   "a call's arguments without ')' (or ',' between them)"},
    DiagnosticKind{"expected_close_condition", E, parse, "expected * to close the condition, found *",
                   "a parenthesised condition without ')'"},
    DiagnosticKind{"nested_too_deep", E, parse, "nested too deep (more than 64 levels)",
                   "expressions or conditions nested more than 64 deep"},
    DiagnosticKind{"expected_block_brace", E, parse, "expected '{' after '*', found *", "coop, compete or fsa without '{'"},
    DiagnosticKind{"expected_close_block", E, parse, "expected '}' to close the * block, found *",
                   "a coop or compete block that the file ends in"},
    DiagnosticKind{"expected_after_member", E, parse, "expected * after a member of the * block, found *",
                   "a coop or compete member without ';'"},
    // FSAs.
    DiagnosticKind{"expected_close_fsa", E, parse, "expected '}' to close the fsa, found *", "an fsa that the file ends in"},
    DiagnosticKind{"expected_state_keyword", E, parse, "expected 'state' after 'start', found *", "start not followed by state"},
    DiagnosticKind{"expected_state_name", E, parse, "expected the state's name, found *", "state without a name"},
    DiagnosticKind{"expected_state_equals", E, parse, "expected * after the state's name (state NAME = behavior;), found *",
                   "state NAME without '='"},
    DiagnosticKind{"expected_after_state", E, parse, "expected * after state '*', found *", "a state without ';'"},
    DiagnosticKind{"expected_transition", E, parse, "expected a state, or a transition (FROM -> TO when trigger;), found *",
                   "an fsa item that is neither a state nor a transition"},
    DiagnosticKind{"expected_arrow", E, parse, "expected * after '*' (FROM -> TO when trigger;), found *",
                   "a transition without '->'"},
    DiagnosticKind{"expected_transition_target", E, parse, "expected the state the transition goes to, found *",
                   "-> without a state"},
    DiagnosticKind{"expected_when", E, parse, "expected 'when' after the transition's states, found *",
                   "a transition without when"},
    DiagnosticKind{"expected_after_transition", E, parse, "expected * after the transition, found *", "a transition without ';'"},
    // Definitions.
    DiagnosticKind{"expected_agent_name", E, parse, "expected the agent's name, found *", "agent without a name"},
    DiagnosticKind{"expected_assemblage_name", E, parse, "expected the assemblage's name, found *", "assemblage without a name"},
    DiagnosticKind{"expected_agent_equals", E, parse, "expected * after the agent's parameters, found *",
                   "agent NAME(...) without '='"},
    DiagnosticKind{"expected_assemblage_equals", E, parse, "expected * after the assemblage's parameters, found *",
                   "assemblage NAME(...) without '='"},
    DiagnosticKind{"expected_after_definition", E, parse, "expected * after the definition of '*', found *",
                   "an agent or assemblage without ';'"},
    // Architectures.
    DiagnosticKind{"expected_architecture_name", E, parse, "expected the architecture's name, found *",
                   "architecture without a name"},
    DiagnosticKind{"expected_architecture_brace", E, parse, "expected * after the architecture's name, found *",
                   "architecture NAME without '{'"},
    DiagnosticKind{"expected_close_architecture", E, parse, "expected '}' to close architecture '*', found *",
                   "an architecture that the file ends in"},
    DiagnosticKind{"expected_cnl_file", E, parse, "expected the CNL file as a string (cnl \"aura.cnl\";), found *",
                   "cnl without a string"},
    DiagnosticKind{"expected_after_cnl_file", E, parse, "expected * after the CNL file, found *", "cnl \"f.cnl\" without ';'"},
    DiagnosticKind{"expected_sensor_name", E, parse, "expected the sensor's name, found *", "sensor without a name"},
    DiagnosticKind{"expected_sensor_equals", E, parse,
                   "expected * after the sensor's name (sensor NAME = procedure(...);), found *", "sensor NAME without '='"},
    DiagnosticKind{"expected_after_sensor", E, parse, "expected * after the sensor, found *", "a sensor without ';'"},
    DiagnosticKind{"expected_param_key", E, parse, "expected the parameter's key, found *",
                   "param without a key (architecture or robot)"},
    DiagnosticKind{"expected_param_key_equals", E, parse, "expected * after the parameter's key, found *",
                   "param KEY without '=' (architecture or robot)"},
    DiagnosticKind{"expected_param_value", E, parse, "expected the parameter's value (a number), found *",
                   "param KEY = something other than a number (architecture or robot)"},
    DiagnosticKind{"expected_after_arch_param", E, parse, "expected * after the parameter, found *",
                   "an architecture's param without ';'"},
    DiagnosticKind{"expected_architecture_item", E, parse,
                   "expected cnl, param, sensor, behavior or trigger in architecture '*', found *",
                   "an architecture line that starts with none of its keywords"},
    DiagnosticKind{"expected_behavior_name", E, parse, "expected the behavior's name, found *", "behavior without a name"},
    DiagnosticKind{"expected_trigger_name", E, parse, "expected the trigger's name, found *", "trigger without a name"},
    DiagnosticKind{"expected_capability", E, parse, "expected a capability the robot must have, found *",
                   "needs without a capability (or a ',' with none after it)"},
    DiagnosticKind{"expected_parts_equals", E, parse,
                   "expected * before the behavior's CNL parts (= vector move_to_point(...)), found *",
                   "a behavior or trigger without '=' before its CNL parts"},
    DiagnosticKind{"expected_channel", E, parse, "expected the part's channel (vector, steer, speed, action or bool), found *",
                   "a CNL part without its channel"},
    DiagnosticKind{"expected_after_behavior", E, parse, "expected * after the behavior, found *",
                   "a behavior or trigger without ';'"},
    DiagnosticKind{"expected_cnl_procedure", E, parse, "expected the CNL procedure, found *", "a CNL part without its procedure"},
    DiagnosticKind{"expected_cnl_input", E, parse, "expected a CNL input, found *", "a CNL part's input without a name"},
    DiagnosticKind{"expected_cnl_input_equals", E, parse, "expected * after the CNL input's name, found *",
                   "a CNL part's input without '='"},
    DiagnosticKind{"expected_sensor_procedure", E, parse, "expected a sensor procedure after '@', found *", "@ without a name"},
    DiagnosticKind{"expected_cnl_source", E, parse, "expected a parameter, @sensor, gain or {constant}, found *",
                   "a CNL part's input with no source"},
    DiagnosticKind{"expected_after_cnl_inputs", E, parse, "expected * after the CNL inputs, found *",
                   "a CNL part's inputs without ')' (or ',' between them)"},
    // Robot types.
    DiagnosticKind{"expected_robot_name", E, parse, "expected the robot type's name, found *", "robot without a name"},
    DiagnosticKind{"expected_robot_brace", E, parse, "expected * after the robot type's name, found *", "robot NAME without '{'"},
    DiagnosticKind{"expected_close_robot", E, parse, "expected '}' to close robot '*', found *", "a robot type that the file ends in"},
    DiagnosticKind{"expected_drive", E, parse, "expected the drive (holonomic, synchro or ackermann), found *",
                   "drive without a name"},
    DiagnosticKind{"expected_list_name", E, parse, "expected a name, found *",
                   "architectures or has without a name (or a ',' with none after it)"},
    DiagnosticKind{"expected_robot_item", E, parse, "expected drive, architectures, has or param in robot '*', found *",
                   "a robot line that starts with none of its keywords"},
    DiagnosticKind{"expected_after_robot_line", E, parse, "expected * after the robot's line, found *", "a robot line without ';'"},
    // Societies and bindings.
    DiagnosticKind{"expected_society_name", E, parse, "expected the society's name, found *", "society without a name"},
    DiagnosticKind{"expected_society_equals", E, parse, "expected * after the society's name, found *", "society NAME without '='"},
    DiagnosticKind{"bad_society_count", E, parse, "a society counts its robots in whole numbers from 1 to 10000, not *",
                   "a society's count that is not a whole number from 1 to 10000"},
    DiagnosticKind{"expected_count_star", E, parse, "expected * after the count (4 * Scout), found *", "a count without '*'"},
    DiagnosticKind{"expected_society_agent", E, parse, "expected an agent, found *", "a society part without an agent"},
    DiagnosticKind{"expected_after_society", E, parse, "expected * after the society, found *",
                   "a society without ';' (or ',' between its parts)"},
    DiagnosticKind{"expected_bind_agent", E, parse, "expected the agent to bind, found *", "bind without an agent"},
    DiagnosticKind{"expected_to", E, parse, "expected 'to' after the agent (bind AGENT to ARCHITECTURE on ROBOT;), found *",
                   "bind AGENT without to"},
    DiagnosticKind{"expected_bind_architecture", E, parse, "expected the architecture (aura or ugv), found *",
                   "bind AGENT to without an architecture"},
    DiagnosticKind{"expected_on", E, parse, "expected 'on' after the architecture (bind AGENT to ARCHITECTURE on ROBOT;), found *",
                   "bind AGENT to ARCH without on"},
    DiagnosticKind{"expected_bind_robot", E, parse, "expected the robot type, found *", "bind ... on without a robot type"},
    DiagnosticKind{"expected_after_binding", E, parse, "expected * after the binding, found *", "a binding without ';'"},

    // The loader.
    DiagnosticKind{"cannot_read_main", E, load, "cannot read: *", "the main file cannot be read (cdlc exits 2)", true},
    DiagnosticKind{"cannot_find_import", E, load, "cannot find \"*\"*", "an imported file that is in none of the folders searched"},
    DiagnosticKind{"cannot_read_file", E, load, "cannot read \"*\": *",
                   "an imported or library file that exists but cannot be read", true},
    DiagnosticKind{"cannot_find_library", E, load, "cannot find the library file \"*\"*",
                   "robots.cdl, aura.cdl or ugv.cdl, needed by a binding, is not on the search path", true},

    // The elaborator: names.
    DiagnosticKind{"architecture_defined_twice", E, elab, "architecture '*' is defined twice", "two architectures of one name"},
    DiagnosticKind{"robot_defined_twice", E, elab, "robot type '*' is defined twice", "two robot types of one name"},
    DiagnosticKind{"definition_defined_twice", E, elab, "definition '*' is defined twice",
                   "two agents or assemblages of one name"},
    DiagnosticKind{"first_defined_here", N, elab, "first defined here", "where the name was defined first"},
    DiagnosticKind{"unknown_drive", E, elab, "unknown drive '*' for robot '*': holonomic, synchro or ackermann",
                   "a robot type whose drive is none of the three"},
    DiagnosticKind{"robot_without_drive", E, elab, "robot '*' has no drive (drive holonomic;, synchro or ackermann)",
                   "a robot type without a drive line"},
    DiagnosticKind{"primitive_defined_twice", E, elab, "architecture '*' defines '*' twice",
                   "two behaviors or triggers of one name in an architecture"},
    DiagnosticKind{"unknown_behavior_channel", E, elab, "unknown channel '*' for behavior '*': vector, steer, speed or action",
                   "a behavior's CNL part on a channel no coordination reads"},
    DiagnosticKind{"unknown_trigger_channel", E, elab, "unknown channel '*' for trigger '*': trigger or bool",
                   "a trigger's CNL part on a channel no fsa reads"},
    DiagnosticKind{"agent_never_bound", W, elab, "agent '*' is never bound to a robot (bind * to aura on holonomic;)",
                   "an agent of the main file that no binding names (when the file has bindings)"},
    DiagnosticKind{"society_counts_non_agent", E, elab, "society '*' counts '*', which is not an agent",
                   "a society's part naming an assemblage, a behavior or nothing defined"},
    // Bindings.
    DiagnosticKind{"unknown_agent", E, elab, "unknown agent '*'", "a binding of an agent that is not defined"},
    DiagnosticKind{"bound_assemblage", E, elab, "'*' is an assemblage; only an agent is bound to a robot",
                   "a binding of an assemblage"},
    DiagnosticKind{"defined_here", N, elab, "defined here", "where the assemblage is defined"},
    DiagnosticKind{"unknown_architecture", E, elab, "unknown architecture '*' (Cohort's are aura and ugv)",
                   "a binding to an architecture that is not defined"},
    DiagnosticKind{"unknown_robot", E, elab, "unknown robot type '*' (known: *)", "a binding to a robot type that is not defined"},
    DiagnosticKind{"robot_lacks_architecture", E, elab, "robot '*' does not run architecture '*'",
                   "a binding to an architecture the robot type does not list"},
    DiagnosticKind{"network_name_taken", E, elab,
                   "this binding makes network '*', as an earlier one does (agent '*' on robot '*'): bind each agent once per "
                   "robot type, and give agents names that differ in more than case and '_'",
                   "two bindings whose networks (agent in snake_case, _robot when bound twice) have one name"},
    DiagnosticKind{"robot_defined_here", N, elab, "robot '*' is defined here", "where the robot type is defined"},
    DiagnosticKind{"agent_param_without_default", E, elab,
                   "parameter '*' of agent '*' has no default: an agent's parameters are its robot's settings",
                   "an agent parameter without a default"},
    DiagnosticKind{"open_param_without_default", E, elab, "parameter '*' reaches agent '*' without a value or a default",
                   "a parameter pushed up to the agent with no default anywhere"},
    DiagnosticKind{"key_named_like_node", E, elab,
                   "parameter '*' has the name of a node cdlc makes in the network ('command', 'state', s_..., nN_...): "
                   "call it something else",
                   "a robot parameter key (an agent's number parameter) named like a generated node"},
    DiagnosticKind{"push_up_type_conflict", E, elab, "parameter '*' is pushed up as * here but as * elsewhere",
                   "one name pushed up with two types"},
    DiagnosticKind{"pushed_up_here_first", N, elab, "pushed up here first", "where the name was pushed up first"},
    // Values.
    DiagnosticKind{"value_type_mismatch", E, elab, "'*' takes * but this is *", "a literal of the wrong type for its parameter"},
    DiagnosticKind{"parameter_type_mismatch", E, elab, "'*' takes * but '*' is *",
                   "a parameter of the enclosing definition of the wrong type"},
    DiagnosticKind{"unknown_mission_command", E, elab,
                   "unknown mission command '*' (start, moveto, sweepto, follow, occupy, telop, stop, quit)",
                   "a command value that names no mission command"},
    DiagnosticKind{"unknown_name", E, elab, "unknown name '*': not a parameter of *",
                   "a bare name that is no parameter of the enclosing definition"},
    DiagnosticKind{"push_up_nowhere", E, elab, "'^*' has nowhere to go: no enclosing definition takes '*'",
                   "^ whose parameter reaches no definition"},
    DiagnosticKind{"mission_goal_type", E, elab, "'*' takes * but mission.goal is a point",
                   "mission.goal for a parameter that is not a point"},
    DiagnosticKind{"mission_radius_type", E, elab, "'*' takes * but mission.success_radius is a number",
                   "mission.success_radius for a parameter that is not a number"},
    DiagnosticKind{"mission_speed_type", E, elab, "'*' takes * but mission.speed is a number",
                   "mission.speed for a parameter that is not a number"},
    DiagnosticKind{"unknown_mission_field", E, elab, "unknown field 'mission.*' (goal, success_radius or speed)",
                   "mission.NAME with another name"},
    // Architecture parts.
    DiagnosticKind{"sensor_reads_itself", E, elab, "sensor '*' reads itself", "sensors whose inputs go round in a cycle"},
    DiagnosticKind{"unknown_arch_param", E, elab, "architecture '*' has no parameter '*'",
                   "a CNL input naming an architecture parameter that is not declared"},
    // Calls.
    DiagnosticKind{"too_many_arguments", E, elab, "* '*' takes * argument*; this is argument *",
                   "more positional arguments than parameters"},
    DiagnosticKind{"unknown_argument", E, elab, "* '*' has no parameter '*'; its parameters are *",
                   "an argument naming no parameter of the callee"},
    DiagnosticKind{"unknown_argument_none", E, elab, "* '*' has no parameter '*' (it takes none)",
                   "a named argument to a callee without parameters"},
    DiagnosticKind{"argument_given_twice", E, elab, "parameter '*' of '*' is given twice", "one parameter given twice in a call"},
    DiagnosticKind{"missing_argument", E, elab, "* '*' needs parameter '*' (*)", "a parameter without a default not given"},
    DiagnosticKind{"trigger_as_behavior", E, elab,
                   "'*' is a trigger: it goes in a transition's condition (A -> B when *(...);)",
                   "a trigger called as a behavior"},
    DiagnosticKind{"missing_capability", E, elab, "'*' needs *, which robot '*' does not have",
                   "a behavior or trigger that needs a capability the robot type lacks"},
    DiagnosticKind{"agent_called", E, elab,
                   "'*' is an agent; an agent is a whole robot's behavior, bound with 'bind', not called",
                   "an agent called as a behavior"},
    DiagnosticKind{"assemblage_uses_itself", E, elab, "assemblage '*' uses itself: *", "assemblages that call each other in a cycle"},
    DiagnosticKind{"assemblages_nested_too_deep", E, elab, "assemblages nested more than * deep (at '*')",
                   "a chain of assemblages calling assemblages more than 256 long"},
    DiagnosticKind{"network_too_big", E, elab,
                   "agent '*' makes more than * CNL nodes (assemblages calling assemblages many times over)",
                   "a binding whose network passes 100000 nodes"},
    DiagnosticKind{"unknown_behavior", E, elab,
                   "unknown behavior '*': architecture '*' has no behavior of that name, and no assemblage is called so",
                   "a call of a name that is neither a behavior nor an assemblage"},
    // Coordination.
    DiagnosticKind{"fsa_in_coop", E, elab, "'*' is an fsa: it sequences whole behaviors and cannot be a member of coop",
                   "an assemblage that is an fsa as a coop member"},
    DiagnosticKind{"compete_not_aura", E, elab,
                   "compete selects one vector and is AuRA's; under * behaviors vote, so use coop (the arbiters weigh the votes)",
                   "compete under an architecture other than aura"},
    // Conditions.
    DiagnosticKind{"not_of_or", E, elab, "'not' of an 'or' of triggers: write it as separate conditions",
                   "not applied to a disjunction of fsa triggers"},
    DiagnosticKind{"and_of_fsa_trigger", E, elab,
                   "'*' is evaluated by the fsa itself (it knows when the state began) and cannot be combined with 'and'; "
                   "give it a transition of its own",
                   "a trigger-channel trigger inside 'and'"},
    DiagnosticKind{"behavior_as_trigger", E, elab, "'*' is a behavior, not a trigger",
                   "a behavior or an assemblage in a condition"},
    DiagnosticKind{"unknown_trigger", E, elab, "unknown trigger '*' (architecture '*')", "a condition calling no known trigger"},
    // FSAs.
    DiagnosticKind{"state_defined_twice", E, elab, "state '*' is defined twice in this fsa", "two states of one name"},
    DiagnosticKind{"state_named_any", E, elab, "'any' names every state in a transition; call the state something else",
                   "a state called any"},
    DiagnosticKind{"second_start_state", E, elab, "a second start state ('*'); the fsa starts in '*'",
                   "more than one start state"},
    DiagnosticKind{"the_start_state", N, elab, "the start state", "where the first start state is"},
    DiagnosticKind{"fsa_without_states", E, elab, "this fsa has no states", "fsa { } with no state"},
    DiagnosticKind{"fsa_without_start", E, elab, "this fsa has no start state (start state NAME = ...;)",
                   "an fsa with states but none marked start"},
    DiagnosticKind{"unknown_state", E, elab, "unknown state '*'", "a transition from or to a state the fsa does not have"},
    DiagnosticKind{"state_never_entered", W, elab, "state '*' is never entered: no transition goes to it",
                   "a state, not the start, that no transition goes to"},
};

// Glob match of the whole text, `*` matching any run of characters.
bool glob(std::string_view pattern, std::string_view text) {
  std::size_t p = 0;
  std::size_t t = 0;
  std::size_t star = std::string_view::npos;
  std::size_t resume = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

}  // namespace

std::span<const DiagnosticKind> diagnostic_kinds() { return kKinds; }

bool matches(const DiagnosticKind& kind, std::string_view message) { return glob(kind.pattern, message); }

const DiagnosticKind* kind_of(const runtime::Diagnostic& diagnostic) {
  const DiagnosticKind* found = nullptr;
  for (const auto& k : kKinds) {
    if (k.severity != diagnostic.severity || !matches(k, diagnostic.message)) continue;
    if (found != nullptr) return nullptr;
    found = &k;
  }
  return found;
}

}  // namespace cohort::cdl
