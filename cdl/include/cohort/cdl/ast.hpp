#pragma once
/// CDL, the Configuration Description Language (docs/cdl.md): what the parser makes
/// of a set of .cdl files. Configurations compose recursively (the Societal Agent
/// architecture): behaviors and triggers from an architecture library, assemblages
/// (coordinated groups used as one behavior), agents (a robot's whole behavior,
/// often an FSA of assemblages), societies of agents; a binding names the
/// architecture and the robot type late. Plain structs; the checker and the CNL
/// emitter read them.

#include <memory>
#include <string>
#include <vector>

namespace cohort::cdl {

/// Where something was written: an index into Program::files, 1-based line and column.
struct Where {
  int file = 0;
  int line = 1;
  int column = 1;
};

/// A parameter's or an argument's type.
enum class Type { number, boolean, point, label, command, unknown };

/// A value written in a call, a default or a gain.
struct Value {
  enum class Kind {
    number,   ///< 5, -1.5
    boolean,  ///< true, false
    label,    ///< "can"
    point,    ///< (x, y)
    word,     ///< moveto, occupy... (a mission command), or a parameter's name
    push_up,  ///< ^ or ^name: the enclosing definition's parameter (added there if missing)
    mission,  ///< mission.goal, mission.success_radius, mission.speed
  };
  Kind kind = Kind::number;
  double number = 0.0;
  double y = 0.0;    ///< A point's second coordinate.
  std::string text;  ///< The label, word, pushed-up name ("" for a bare ^) or mission field.
  /// `^name = default`: the pushed-up parameter's default (else the inner one's).
  std::shared_ptr<Value> push_default;
  Where where;
};

/// `name: type [= default]` in a definition's parameter list.
struct ParamDecl {
  std::string name;
  Type type = Type::unknown;
  std::string type_name;  ///< As written, for messages.
  bool has_default = false;
  Value default_value;
  Where where;
  Where type_where;
};

/// `[name:] value` in a call.
struct Argument {
  std::string name;  ///< "" for a positional argument.
  Value value;
  Where where;
};

/// `name(arguments)`: a behavior, a trigger or an assemblage.
struct Call {
  std::string name;
  std::vector<Argument> arguments;
  Where where;
};

/// A trigger condition: a call, or not/and/or of conditions.
struct Condition {
  enum class Kind { call, negation, conjunction, disjunction };
  Kind kind = Kind::call;
  Call call;
  std::vector<Condition> operands;  ///< One for not, two or more for and/or.
  Where where;
};

struct Expression;

/// One member of a coop or compete block: `call [gain value];`.
struct Member {
  Call call;
  bool has_gain = false;
  Value gain;
  Where where;
};

/// `[start] state NAME = expression;`
struct StateDecl {
  std::string name;
  bool is_start = false;
  std::shared_ptr<Expression> behavior;
  Where where;
};

/// `FROM -> TO when condition;` (FROM `any`: from every other state, tried after
/// the state's own transitions).
struct TransitionDecl {
  std::string from;  ///< "any" for a fall-back.
  std::string to;
  Condition condition;
  Where where;
  Where from_where;
  Where to_where;
};

/// What a definition's `=` stands for.
struct Expression {
  enum class Kind { call, coop, compete, fsa };
  Kind kind = Kind::call;
  Call call;                        ///< Kind::call
  std::vector<Member> members;      ///< coop, compete
  std::vector<StateDecl> states;    ///< fsa
  std::vector<TransitionDecl> transitions;
  Where where;
};

/// `assemblage NAME(params) = expression;` or `agent NAME(params) = expression;`
/// An agent's parameters (and whatever is pushed up to it) become the robot
/// executable's parameter keys.
struct Definition {
  bool is_agent = false;
  std::string name;
  std::vector<ParamDecl> params;
  Expression body;
  Where where;
};

/// In an architecture library: how one CDL behavior or trigger is made of CNL
/// procedures. `channel` says what each part contributes: AuRA `vector`, UGV
/// `steer` and `speed`, both `action`; triggers `bool`.
struct ImplementationPart {
  std::string channel;
  std::string procedure;  ///< The CNL procedure.
  struct Input {
    std::string name;    ///< The CNL input.
    enum class Kind { param, sensor, gain, constant } kind = Kind::param;
    std::string text;    ///< The CDL parameter, the sensor procedure (@name), or the C++ constant.
    Where where;
  };
  std::vector<Input> inputs;
  Where where;
};

/// `behavior NAME(params) [needs caps] = part, part;` or `trigger ...` inside an
/// architecture block.
struct Primitive {
  bool is_trigger = false;
  std::string name;
  std::vector<ParamDecl> params;
  std::vector<std::string> needs;
  std::vector<Where> needs_where;
  std::vector<ImplementationPart> parts;
  Where where;
};

/// `sensor NAME = procedure(input = source, ...);` inside an architecture block: a
/// CNL node made once per network, which behaviors read as `@NAME`.
struct SensorDecl {
  std::string name;
  ImplementationPart part;  ///< channel unused
  Where where;
};

/// `param KEY = value;` inside an architecture block: a robot parameter the
/// architecture's sensors or coordination read (detect_obs_range, base_velocity...).
struct ArchParam {
  std::string key;
  double value = 0.0;
  Where where;
};

/// `architecture NAME { cnl "file.cnl"; param ...; sensor ...; behavior ...; trigger ...; }`
struct Architecture {
  std::string name;
  std::vector<std::string> cnl_files;
  std::vector<ArchParam> params;
  std::vector<SensorDecl> sensors;
  std::vector<Primitive> primitives;
  Where where;
};

/// `robot NAME { drive KIND; architectures a, b; has caps; param key = value; }`
struct RobotType {
  std::string name;
  std::string drive;  ///< holonomic, synchro, ackermann
  Where drive_where;
  std::vector<std::string> architectures;
  std::vector<std::string> has;
  struct Setting {
    std::string key;
    double value = 0.0;
    Where where;
  };
  std::vector<Setting> settings;  ///< Parameter defaults for this robot (max_velocity...).
  Where where;
};

/// `society NAME = [n *] agent, ...;`: the team's units.
struct Society {
  std::string name;
  struct Part {
    int count = 1;
    std::string agent;
    Where where;
  };
  std::vector<Part> parts;
  Where where;
};

/// `bind AGENT to ARCHITECTURE on ROBOT [with teammates reported|sensed];`: the late
/// binding a robot executable is built from, and where its teammates come from (their
/// position reports, the default, or the robot's own sensors).
struct Binding {
  std::string agent;
  std::string architecture;
  std::string robot;
  bool teammates_given = false;  ///< `with teammates ...` written.
  bool teammates_sensed = false;
  Where where;
  Where architecture_where;
  Where robot_where;
};

/// `personality AGENT { trait NAME [= POSITION] { KEY [base B] weight W; ... } ... }`:
/// the traits an operator's sliders move on the agent's robots (docs/cdl.md). At
/// POSITION (0..1, 0.5 when not written) every KEY is at its base (B, or the key's
/// default), and the slider moves it as a personality file's `inc` W says.
struct PersonalityDecl {
  std::string agent;
  struct Moved {
    std::string key;
    bool has_base = false;
    double base = 0.0;
    double weight = 0.0;
    Where where;
  };
  struct Trait {
    std::string name;
    bool has_position = false;
    double default_position = 0.5;
    std::vector<Moved> moves;
    Where where;
    Where position_where;
  };
  std::vector<Trait> traits;
  Where where;
  Where agent_where;
};

/// `import "file.cdl";`
struct Import {
  std::string path;
  Where where;
};

/// Everything read: the main file and every file it imports.
struct Program {
  std::vector<std::string> files;
  std::vector<Import> imports;
  std::vector<Architecture> architectures;
  std::vector<RobotType> robots;
  std::vector<Definition> definitions;
  std::vector<Society> societies;
  std::vector<Binding> bindings;
  std::vector<PersonalityDecl> personalities;
  int main_file = 0;
};

const char* to_string(Type type);

}  // namespace cohort::cdl
