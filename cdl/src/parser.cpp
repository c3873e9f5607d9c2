#include "cohort/cdl/parser.hpp"

#include "cohort/cdl/diagnostic_kinds.hpp"

#include "lexer.hpp"

#include <string>

namespace cohort::cdl {

const char* to_string(Type type) {
  switch (type) {
    case Type::number: return "number";
    case Type::boolean: return "bool";
    case Type::point: return "point";
    case Type::label: return "label";
    case Type::command: return "command";
    case Type::unknown: return "unknown";
  }
  return "unknown";
}

Type type_named(std::string_view name) {
  if (name == "number") return Type::number;
  if (name == "bool") return Type::boolean;
  if (name == "point") return Type::point;
  if (name == "label") return Type::label;
  if (name == "command") return Type::command;
  return Type::unknown;
}

namespace {

bool is_top_level(const Token& t) {
  if (t.kind != TokenKind::identifier) return false;
  for (const char* k : {"import", "architecture", "robot", "assemblage", "agent", "society", "bind", "personality"})
    if (t.text == k) return true;
  return false;
}

std::string show(const Token& t) {
  switch (t.kind) {
    case TokenKind::identifier: return "'" + t.text + "'";
    case TokenKind::number: return "the number " + t.text;
    case TokenKind::string: return "the string \"" + t.text + "\"";
    default: return describe(t.kind);
  }
}

// Thrown past the statement being parsed after its error was reported; caught at
// the statement's level, which skips to the next statement.
struct SyntaxError {};

class Parser {
 public:
  Parser(std::string_view text, int file_index, Program& program, support::Diagnostics& diagnostics)
      : program_(program),
        diagnostics_(diagnostics),
        file_index_(file_index),
        file_(program.files[static_cast<std::size_t>(file_index)]),
        lexer_(text, file_, diagnostics) {
    take();
  }

  void run() {
    while (token_.kind != TokenKind::end) {
      try {
        braces_ = 0;
        statement();
      } catch (const SyntaxError&) {
        depth_ = 0;
        recover();
      }
    }
  }

 private:
  // Counts the braces the statement has opened, for recover().
  void take() {
    if (token_.kind == TokenKind::left_brace) ++braces_;
    if (token_.kind == TokenKind::right_brace && braces_ > 0) --braces_;
    token_ = lexer_.next();
  }
  Where here() const { return {file_index_, token_.line, token_.column}; }
  bool at(std::string_view keyword) const { return token_.kind == TokenKind::identifier && token_.text == keyword; }
  bool at(TokenKind kind) const { return token_.kind == kind; }

  [[noreturn]] void fail(const support::DiagnosticKindId& kind, const std::string& message) {
    if (token_.kind != TokenKind::invalid)
      diagnostics_.report(kind, lexer_.location(token_.line, token_.column), message);
    throw SyntaxError{};
  }
  void error_at(const support::DiagnosticKindId& kind, const Where& w, const std::string& message) {
    diagnostics_.report(kind, lexer_.location(w.line, w.column), message);
  }

  void expect(const support::DiagnosticKindId& kind, TokenKind token, const std::string& context) {
    if (token_.kind != token)
      fail(kind, std::string("expected ") + describe(token) + " " + context + ", found " + show(token_));
    take();
  }
  void expect_keyword(const support::DiagnosticKindId& kind, std::string_view keyword, const std::string& context) {
    if (!at(keyword)) fail(kind, "expected '" + std::string(keyword) + "' " + context + ", found " + show(token_));
    take();
  }
  std::string name(const support::DiagnosticKindId& kind, const std::string& what, Where* where = nullptr) {
    if (token_.kind != TokenKind::identifier) fail(kind, "expected " + what + ", found " + show(token_));
    if (where != nullptr) *where = here();
    std::string n = token_.text;
    take();
    return n;
  }

  // To the end of the statement (past its ';' or the '}' that closes the braces it
  // opened before the error), or to the next top-level keyword (inside an unclosed
  // block, one at the start of a line).
  void recover() {
    int depth = braces_;
    while (token_.kind != TokenKind::end) {
      if (is_top_level(token_) && (depth == 0 || token_.column == 1)) return;
      if (token_.kind == TokenKind::left_brace) ++depth;
      if (token_.kind == TokenKind::right_brace) {
        if (--depth <= 0) {
          take();
          if (token_.kind == TokenKind::semicolon) take();
          return;
        }
      }
      if (depth == 0 && token_.kind == TokenKind::semicolon) {
        take();
        return;
      }
      take();
    }
  }

  void statement() {
    if (at("import")) return import();
    if (at("architecture")) return architecture();
    if (at("robot")) return robot();
    if (at("assemblage") || at("agent")) return definition();
    if (at("society")) return society();
    if (at("bind")) return bind();
    if (at("personality")) return personality();
    fail(kinds::expected_definition,
         "expected a definition (import, architecture, robot, assemblage, agent, society, bind or personality), "
         "found " +
             show(token_));
  }

  void import() {
    take();
    Import i;
    i.where = here();
    if (!at(TokenKind::string))
      fail(kinds::expected_import_file,
           "expected the file to import as a string (import \"team.cdl\";), found " + show(token_));
    i.path = token_.text;
    take();
    expect(kinds::expected_after_import, TokenKind::semicolon, "after the file name");
    program_.imports.push_back(std::move(i));
  }

  // `name: type [= default]`
  ParamDecl param_decl() {
    ParamDecl p;
    p.name = name(kinds::expected_param_name, "a parameter's name", &p.where);
    expect(kinds::expected_param_colon, TokenKind::colon, "after parameter '" + p.name + "' (name: type)");
    p.type_name =
        name(kinds::expected_param_type, "the parameter's type (number, bool, point, label or command)", &p.type_where);
    p.type = type_named(p.type_name);
    if (p.type == Type::unknown) {
      error_at(kinds::unknown_type, p.type_where,
               "unknown type '" + p.type_name + "': a parameter is a number, bool, point, label or command");
    }
    if (at(TokenKind::equals)) {
      take();
      p.has_default = true;
      p.default_value = value();
    }
    return p;
  }

  std::vector<ParamDecl> param_list() {
    std::vector<ParamDecl> params;
    expect(kinds::expected_before_params, TokenKind::left_paren, "before the parameters");
    if (!at(TokenKind::right_paren)) {
      params.push_back(param_decl());
      while (at(TokenKind::comma)) {
        take();
        params.push_back(param_decl());
      }
    }
    expect(kinds::expected_after_params, TokenKind::right_paren, "after the parameters");
    return params;
  }

  Value value() {
    Value v;
    v.where = here();
    switch (token_.kind) {
      case TokenKind::number:
        v.kind = Value::Kind::number;
        v.number = token_.number;
        take();
        return v;
      case TokenKind::string:
        v.kind = Value::Kind::label;
        v.text = token_.text;
        take();
        return v;
      case TokenKind::caret:
        v.kind = Value::Kind::push_up;
        take();
        if (at(TokenKind::identifier)) {
          v.text = token_.text;
          take();
        }
        if (at(TokenKind::equals)) {
          take();
          auto d = std::make_shared<Value>(value());
          if (d->kind == Value::Kind::push_up || d->kind == Value::Kind::word || d->kind == Value::Kind::mission) {
            error_at(kinds::push_default_not_literal, d->where,
                     "a pushed-up parameter's default is a number, a \"label\", (x, y), true or false");
          }
          v.push_default = std::move(d);
        }
        return v;
      case TokenKind::left_paren: {
        take();
        v.kind = Value::Kind::point;
        if (!at(TokenKind::number))
          fail(kinds::expected_point_x, "expected the point's x (a number), found " + show(token_));
        v.number = token_.number;
        take();
        expect(kinds::expected_point_comma, TokenKind::comma, "between the point's x and y");
        if (!at(TokenKind::number))
          fail(kinds::expected_point_y, "expected the point's y (a number), found " + show(token_));
        v.y = token_.number;
        take();
        expect(kinds::expected_after_point, TokenKind::right_paren, "after the point");
        return v;
      }
      case TokenKind::identifier:
        if (at("true") || at("false")) {
          v.kind = Value::Kind::boolean;
          v.number = at("true") ? 1 : 0;
          take();
          return v;
        }
        if (at("mission")) {
          take();
          expect(kinds::expected_mission_dot, TokenKind::dot, "after 'mission' (mission.goal)");
          v.kind = Value::Kind::mission;
          v.text = name(kinds::expected_mission_field, "a field of the mission step (goal, success_radius or speed)");
          return v;
        }
        v.kind = Value::Kind::word;
        v.text = token_.text;
        take();
        return v;
      default: break;
    }
    fail(kinds::expected_value,
         "expected a value (a number, a \"label\", (x, y), true/false, a parameter, ^ or mission.field), found " +
             show(token_));
  }

  Call call(const support::DiagnosticKindId& kind, const std::string& what) {
    Call c;
    c.name = name(kind, what, &c.where);
    expect(kinds::expected_call_paren, TokenKind::left_paren,
           "after '" + c.name + "' (a call takes its arguments in parentheses)");
    if (!at(TokenKind::right_paren)) {
      for (;;) {
        Argument a;
        a.where = here();
        if (at(TokenKind::identifier) && !at("true") && !at("false") && !at("mission")) {
          // name: value, or a bare word as a positional value.
          Token first = token_;
          take();
          if (at(TokenKind::colon)) {
            take();
            a.name = first.text;
            a.value = value();
          } else {
            a.value.kind = Value::Kind::word;
            a.value.text = first.text;
            a.value.where = {file_index_, first.line, first.column};
          }
        } else {
          a.value = value();
        }
        c.arguments.push_back(std::move(a));
        if (!at(TokenKind::comma)) break;
        take();
      }
    }
    expect(kinds::expected_after_arguments, TokenKind::right_paren, "after the arguments of '" + c.name + "'");
    return c;
  }

  Condition condition() {
    Condition left = conjunction();
    if (!at("or")) return left;
    Condition c;
    c.kind = Condition::Kind::disjunction;
    c.where = left.where;
    c.operands.push_back(std::move(left));
    while (at("or")) {
      take();
      c.operands.push_back(conjunction());
    }
    return c;
  }
  Condition conjunction() {
    Condition left = unary();
    if (!at("and")) return left;
    Condition c;
    c.kind = Condition::Kind::conjunction;
    c.where = left.where;
    c.operands.push_back(std::move(left));
    while (at("and")) {
      take();
      c.operands.push_back(unary());
    }
    return c;
  }
  // Nesting is bounded, so no input can exhaust the stack.
  struct Depth {
    Parser& parser;
    explicit Depth(Parser& p) : parser(p) {
      if (parser.depth_ >= kMaxDepth) parser.fail(kinds::nested_too_deep, "nested too deep (more than 64 levels)");
      ++parser.depth_;
    }
    ~Depth() { --parser.depth_; }
  };
  static constexpr int kMaxDepth = 64;
  int depth_ = 0;
  int braces_ = 0;

  Condition unary() {
    const Depth depth(*this);
    Condition c;
    c.where = here();
    if (at("not")) {
      take();
      c.kind = Condition::Kind::negation;
      c.operands.push_back(unary());
      return c;
    }
    if (at(TokenKind::left_paren)) {
      take();
      c = condition();
      expect(kinds::expected_close_condition, TokenKind::right_paren, "to close the condition");
      return c;
    }
    c.kind = Condition::Kind::call;
    c.call = call(kinds::expected_trigger, "a trigger");
    return c;
  }

  Expression expression() {
    const Depth depth(*this);
    Expression e;
    e.where = here();
    if (at("coop") || at("compete")) {
      e.kind = at("coop") ? Expression::Kind::coop : Expression::Kind::compete;
      const std::string block = token_.text;
      take();
      expect(kinds::expected_block_brace, TokenKind::left_brace, "after '" + block + "'");
      while (!at(TokenKind::right_brace)) {
        if (at(TokenKind::end))
          fail(kinds::expected_close_block, "expected '}' to close the " + block + " block, found " + show(token_));
        Member m;
        m.where = here();
        m.call = call(kinds::expected_member, "a behavior or an assemblage");
        if (at("gain")) {
          take();
          m.has_gain = true;
          m.gain = value();
        }
        expect(kinds::expected_after_member, TokenKind::semicolon, "after a member of the " + block + " block");
        e.members.push_back(std::move(m));
      }
      take();
      return e;
    }
    if (at("fsa")) {
      e.kind = Expression::Kind::fsa;
      take();
      expect(kinds::expected_block_brace, TokenKind::left_brace, "after 'fsa'");
      while (!at(TokenKind::right_brace)) {
        if (at(TokenKind::end)) fail(kinds::expected_close_fsa, "expected '}' to close the fsa, found " + show(token_));
        fsa_item(e);
      }
      take();
      return e;
    }
    e.kind = Expression::Kind::call;
    e.call = call(kinds::expected_expression, "a behavior, an assemblage, coop, compete or fsa");
    return e;
  }

  void fsa_item(Expression& e) {
    if (at("start") || at("state")) {
      StateDecl s;
      if (at("start")) {
        s.is_start = true;
        take();
      }
      expect_keyword(kinds::expected_state_keyword, "state", "after 'start'");
      s.name = name(kinds::expected_state_name, "the state's name", &s.where);
      expect(kinds::expected_state_equals, TokenKind::equals, "after the state's name (state NAME = behavior;)");
      s.behavior = std::make_shared<Expression>(expression());
      expect(kinds::expected_after_state, TokenKind::semicolon, "after state '" + s.name + "'");
      e.states.push_back(std::move(s));
      return;
    }
    TransitionDecl t;
    t.where = here();
    t.from = name(kinds::expected_transition, "a state, or a transition (FROM -> TO when trigger;)", &t.from_where);
    expect(kinds::expected_arrow, TokenKind::arrow, "after '" + t.from + "' (FROM -> TO when trigger;)");
    t.to = name(kinds::expected_transition_target, "the state the transition goes to", &t.to_where);
    expect_keyword(kinds::expected_when, "when", "after the transition's states");
    t.condition = condition();
    expect(kinds::expected_after_transition, TokenKind::semicolon, "after the transition");
    e.transitions.push_back(std::move(t));
  }

  void definition() {
    Definition d;
    d.is_agent = at("agent");
    take();
    d.name = name(d.is_agent ? kinds::expected_agent_name : kinds::expected_assemblage_name,
                  d.is_agent ? "the agent's name" : "the assemblage's name", &d.where);
    if (at(TokenKind::left_paren)) d.params = param_list();
    expect(d.is_agent ? kinds::expected_agent_equals : kinds::expected_assemblage_equals, TokenKind::equals,
           "after the " + std::string(d.is_agent ? "agent" : "assemblage") + "'s parameters");
    d.body = expression();
    expect(kinds::expected_after_definition, TokenKind::semicolon, "after the definition of '" + d.name + "'");
    program_.definitions.push_back(std::move(d));
  }

  void architecture() {
    take();
    Architecture a;
    a.name = name(kinds::expected_architecture_name, "the architecture's name", &a.where);
    expect(kinds::expected_architecture_brace, TokenKind::left_brace, "after the architecture's name");
    while (!at(TokenKind::right_brace)) {
      if (at(TokenKind::end))
        fail(kinds::expected_close_architecture,
             "expected '}' to close architecture '" + a.name + "', found " + show(token_));
      try {
        if (at("cnl")) {
          take();
          if (!at(TokenKind::string))
            fail(kinds::expected_cnl_file,
                 "expected the CNL file as a string (cnl \"aura.cnl\";), found " + show(token_));
          a.cnl_files.push_back(token_.text);
          take();
          expect(kinds::expected_after_cnl_file, TokenKind::semicolon, "after the CNL file");
        } else if (at("behavior") || at("trigger")) {
          a.primitives.push_back(primitive());
        } else if (at("sensor")) {
          take();
          SensorDecl d;
          d.name = name(kinds::expected_sensor_name, "the sensor's name", &d.where);
          expect(kinds::expected_sensor_equals, TokenKind::equals,
                 "after the sensor's name (sensor NAME = procedure(...);)");
          d.part.where = here();
          cnl_call(d.part);
          expect(kinds::expected_after_sensor, TokenKind::semicolon, "after the sensor");
          a.sensors.push_back(std::move(d));
        } else if (at("param")) {
          take();
          ArchParam p;
          p.key = name(kinds::expected_param_key, "the parameter's key", &p.where);
          expect(kinds::expected_param_key_equals, TokenKind::equals, "after the parameter's key");
          if (!at(TokenKind::number))
            fail(kinds::expected_param_value, "expected the parameter's value (a number), found " + show(token_));
          p.value = token_.number;
          take();
          expect(kinds::expected_after_arch_param, TokenKind::semicolon, "after the parameter");
          a.params.push_back(std::move(p));
        } else {
          fail(kinds::expected_architecture_item, "expected cnl, param, sensor, behavior or trigger in architecture '" +
                                                      a.name + "', found " + show(token_));
        }
      } catch (const SyntaxError&) {
        while (!at(TokenKind::end) && !at(TokenKind::semicolon) && !at(TokenKind::right_brace)) take();
        if (at(TokenKind::semicolon)) take();
      }
    }
    take();
    program_.architectures.push_back(std::move(a));
  }

  // behavior NAME(params) [needs a, b] = channel proc(input = source, ...), ...;
  Primitive primitive() {
    Primitive p;
    p.is_trigger = at("trigger");
    take();
    p.name = name(p.is_trigger ? kinds::expected_trigger_name : kinds::expected_behavior_name,
                  p.is_trigger ? "the trigger's name" : "the behavior's name", &p.where);
    p.params = param_list();
    if (at("needs")) {
      take();
      for (;;) {
        Where w;
        p.needs.push_back(name(kinds::expected_capability, "a capability the robot must have", &w));
        p.needs_where.push_back(w);
        if (!at(TokenKind::comma)) break;
        take();
      }
    }
    expect(kinds::expected_parts_equals, TokenKind::equals,
           "before the behavior's CNL parts (= vector move_to_point(...))");
    for (;;) {
      ImplementationPart part;
      part.channel =
          name(kinds::expected_channel, "the part's channel (vector, steer, speed, action or bool)", &part.where);
      cnl_call(part);
      p.parts.push_back(std::move(part));
      if (!at(TokenKind::comma)) break;
      take();
    }
    expect(kinds::expected_after_behavior, TokenKind::semicolon, "after the behavior");
    return p;
  }

  // PROCEDURE[(input = source, ...)]
  void cnl_call(ImplementationPart& part) {
    {
      Where ignored;
      part.procedure = name(kinds::expected_cnl_procedure, "the CNL procedure", &ignored);
      if (at(TokenKind::left_paren)) {
        take();
        while (!at(TokenKind::right_paren)) {
          ImplementationPart::Input in;
          in.name = name(kinds::expected_cnl_input, "a CNL input", &in.where);
          expect(kinds::expected_cnl_input_equals, TokenKind::equals, "after the CNL input's name");
          if (at(TokenKind::at)) {
            take();
            in.kind = ImplementationPart::Input::Kind::sensor;
            in.text = name(kinds::expected_sensor_procedure, "a sensor procedure after '@'");
          } else if (at("gain")) {
            take();
            in.kind = ImplementationPart::Input::Kind::gain;
          } else if (at(TokenKind::left_brace)) {
            const Token brace = token_;
            token_ = lexer_.constant(brace.line, brace.column);
            in.kind = ImplementationPart::Input::Kind::constant;
            in.text = token_.text;
            take();
          } else if (at(TokenKind::number)) {
            in.kind = ImplementationPart::Input::Kind::constant;
            in.text = token_.text;
            take();
          } else {
            in.kind = ImplementationPart::Input::Kind::param;
            in.text = name(kinds::expected_cnl_source, "a parameter, @sensor, gain or {constant}");
          }
          part.inputs.push_back(std::move(in));
          if (!at(TokenKind::comma)) break;
          take();
        }
        expect(kinds::expected_after_cnl_inputs, TokenKind::right_paren, "after the CNL inputs");
      }
    }
  }

  void robot() {
    take();
    RobotType r;
    r.name = name(kinds::expected_robot_name, "the robot type's name", &r.where);
    expect(kinds::expected_robot_brace, TokenKind::left_brace, "after the robot type's name");
    while (!at(TokenKind::right_brace)) {
      if (at(TokenKind::end))
        fail(kinds::expected_close_robot, "expected '}' to close robot '" + r.name + "', found " + show(token_));
      try {
        if (at("drive")) {
          take();
          r.drive = name(kinds::expected_drive, "the drive (holonomic, synchro or ackermann)", &r.drive_where);
        } else if (at("architectures") || at("has")) {
          auto& list = at("has") ? r.has : r.architectures;
          take();
          for (;;) {
            list.push_back(name(kinds::expected_list_name, "a name"));
            if (!at(TokenKind::comma)) break;
            take();
          }
        } else if (at("param")) {
          take();
          RobotType::Setting s;
          s.key = name(kinds::expected_param_key, "the parameter's key", &s.where);
          expect(kinds::expected_param_key_equals, TokenKind::equals, "after the parameter's key");
          if (!at(TokenKind::number))
            fail(kinds::expected_param_value, "expected the parameter's value (a number), found " + show(token_));
          s.value = token_.number;
          take();
          r.settings.push_back(std::move(s));
        } else {
          fail(kinds::expected_robot_item,
               "expected drive, architectures, has or param in robot '" + r.name + "', found " + show(token_));
        }
        expect(kinds::expected_after_robot_line, TokenKind::semicolon, "after the robot's line");
      } catch (const SyntaxError&) {
        while (!at(TokenKind::end) && !at(TokenKind::semicolon) && !at(TokenKind::right_brace)) take();
        if (at(TokenKind::semicolon)) take();
      }
    }
    take();
    program_.robots.push_back(std::move(r));
  }

  void society() {
    take();
    Society s;
    s.name = name(kinds::expected_society_name, "the society's name", &s.where);
    expect(kinds::expected_society_equals, TokenKind::equals, "after the society's name");
    for (;;) {
      Society::Part part;
      part.where = here();
      if (at(TokenKind::number)) {
        if (token_.number < 1 || token_.number > 10000 || token_.number != static_cast<int>(token_.number))
          fail(kinds::bad_society_count,
               "a society counts its robots in whole numbers from 1 to 10000, not " + token_.text);
        part.count = static_cast<int>(token_.number);
        take();
        expect(kinds::expected_count_star, TokenKind::star, "after the count (4 * Scout)");
      }
      part.agent = name(kinds::expected_society_agent, "an agent");
      s.parts.push_back(std::move(part));
      if (!at(TokenKind::comma)) break;
      take();
    }
    expect(kinds::expected_after_society, TokenKind::semicolon, "after the society");
    program_.societies.push_back(std::move(s));
  }

  void bind() {
    take();
    Binding b;
    b.where = here();
    b.agent = name(kinds::expected_bind_agent, "the agent to bind");
    expect_keyword(kinds::expected_to, "to", "after the agent (bind AGENT to ARCHITECTURE on ROBOT;)");
    b.architecture = name(kinds::expected_bind_architecture, "the architecture (aura or ugv)", &b.architecture_where);
    expect_keyword(kinds::expected_on, "on", "after the architecture (bind AGENT to ARCHITECTURE on ROBOT;)");
    b.robot = name(kinds::expected_bind_robot, "the robot type", &b.robot_where);
    if (at("with")) {
      take();
      const std::string form = " (with teammates reported; or with teammates sensed;)";
      expect_keyword(kinds::expected_teammate_source, "teammates", "after 'with'" + form);
      if (!at("reported") && !at("sensed"))
        fail(kinds::expected_teammate_source, "expected reported or sensed after 'teammates'" + form + ", found " +
                                                  show(token_));
      b.teammates_given = true;
      b.teammates_sensed = at("sensed");
      take();
    }
    expect(kinds::expected_after_binding, TokenKind::semicolon, "after the binding");
    program_.bindings.push_back(std::move(b));
  }

  // personality AGENT { trait NAME [= POSITION] { KEY [base B] weight W; ... } ... }
  void personality() {
    PersonalityDecl p;
    p.where = here();
    take();
    p.agent = name(kinds::expected_personality_head, "the agent whose personality this is (personality AGENT {)",
                   &p.agent_where);
    expect(kinds::expected_personality_head, TokenKind::left_brace, "after the agent's name (personality AGENT {)");
    constexpr const char* trait_form = " (trait NAME [= POSITION] { KEY [base B] weight W; ... })";
    while (!at(TokenKind::right_brace)) {
      if (!at("trait"))
        fail(kinds::expected_trait, "expected a trait or '}' in the personality of '" + p.agent + "'" + trait_form +
                                        ", found " + show(token_));
      take();
      PersonalityDecl::Trait t;
      t.name = name(kinds::expected_trait, std::string("the trait's name") + trait_form, &t.where);
      if (at(TokenKind::equals)) {
        take();
        t.position_where = here();
        if (!at(TokenKind::number))
          fail(kinds::expected_trait, "expected the default position of trait '" + t.name + "' (0 to 1), found " +
                                          show(token_));
        t.has_position = true;
        t.default_position = token_.number;
        take();
      }
      if (!at(TokenKind::left_brace))
        fail(kinds::expected_trait, "expected '{' before the parameters trait '" + t.name + "' moves, found " +
                                        show(token_));
      take();
      if (at(TokenKind::right_brace))
        fail(kinds::expected_trait_parameter, "trait '" + t.name + "' moves no parameter: expected one (KEY [base B] "
                                              "weight W;), found " + show(token_));
      while (!at(TokenKind::right_brace)) {
        constexpr const char* form = " (KEY [base B] weight W;)";
        PersonalityDecl::Moved m;
        m.key = name(kinds::expected_trait_parameter,
                     "a parameter trait '" + t.name + "' moves, or '}'" + std::string(form), &m.where);
        if (at("base")) {
          take();
          if (!at(TokenKind::number))
            fail(kinds::expected_trait_parameter, "expected the base value of '" + m.key + "' (a number), found " +
                                                      show(token_));
          m.has_base = true;
          m.base = token_.number;
          take();
        }
        if (!at("weight"))
          fail(kinds::expected_trait_parameter,
               "expected 'weight' after '" + m.key + "'" + std::string(form) + ", found " + show(token_));
        take();
        if (!at(TokenKind::number))
          fail(kinds::expected_trait_parameter, "expected the weight of '" + m.key + "' (a number), found " +
                                                    show(token_));
        m.weight = token_.number;
        take();
        expect(kinds::expected_trait_parameter, TokenKind::semicolon, "after the weight of '" + m.key + "'");
        t.moves.push_back(std::move(m));
      }
      take();
      p.traits.push_back(std::move(t));
    }
    take();
    program_.personalities.push_back(std::move(p));
  }

  Program& program_;
  support::Diagnostics& diagnostics_;
  int file_index_;
  std::string file_;
  Lexer lexer_;
  Token token_;
};

}  // namespace

void parse(std::string_view text, int file_index, Program& program, support::Diagnostics& diagnostics) {
  Parser parser(text, file_index, program, diagnostics);
  parser.run();
}

}  // namespace cohort::cdl
