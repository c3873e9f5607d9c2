#include "cohort/cdl/parser.hpp"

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
  for (const char* k : {"import", "architecture", "robot", "assemblage", "agent", "society", "bind"})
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

  [[noreturn]] void fail(const std::string& message) {
    if (token_.kind != TokenKind::invalid) diagnostics_.error(lexer_.location(token_.line, token_.column), message);
    throw SyntaxError{};
  }
  void error_at(const Where& w, const std::string& message) {
    diagnostics_.error(lexer_.location(w.line, w.column), message);
  }

  void expect(TokenKind kind, const std::string& context) {
    if (token_.kind != kind) fail(std::string("expected ") + describe(kind) + " " + context + ", found " + show(token_));
    take();
  }
  void expect_keyword(std::string_view keyword, const std::string& context) {
    if (!at(keyword)) fail("expected '" + std::string(keyword) + "' " + context + ", found " + show(token_));
    take();
  }
  std::string name(const std::string& what, Where* where = nullptr) {
    if (token_.kind != TokenKind::identifier) fail("expected " + what + ", found " + show(token_));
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
    fail("expected a definition (import, architecture, robot, assemblage, agent, society or bind), found " +
         show(token_));
  }

  void import() {
    take();
    Import i;
    i.where = here();
    if (!at(TokenKind::string)) fail("expected the file to import as a string (import \"team.cdl\";), found " + show(token_));
    i.path = token_.text;
    take();
    expect(TokenKind::semicolon, "after the file name");
    program_.imports.push_back(std::move(i));
  }

  // `name: type [= default]`
  ParamDecl param_decl() {
    ParamDecl p;
    p.name = name("a parameter's name", &p.where);
    expect(TokenKind::colon, "after parameter '" + p.name + "' (name: type)");
    p.type_name = name("the parameter's type (number, bool, point, label or command)", &p.type_where);
    p.type = type_named(p.type_name);
    if (p.type == Type::unknown) {
      error_at(p.type_where, "unknown type '" + p.type_name + "': a parameter is a number, bool, point, label or command");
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
    expect(TokenKind::left_paren, "before the parameters");
    if (!at(TokenKind::right_paren)) {
      params.push_back(param_decl());
      while (at(TokenKind::comma)) {
        take();
        params.push_back(param_decl());
      }
    }
    expect(TokenKind::right_paren, "after the parameters");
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
        if (at(TokenKind::identifier)) v.text = name("");
        if (at(TokenKind::equals)) {
          take();
          auto d = std::make_shared<Value>(value());
          if (d->kind == Value::Kind::push_up || d->kind == Value::Kind::word || d->kind == Value::Kind::mission) {
            error_at(d->where, "a pushed-up parameter's default is a number, a \"label\", (x, y), true or false");
          }
          v.push_default = std::move(d);
        }
        return v;
      case TokenKind::left_paren: {
        take();
        v.kind = Value::Kind::point;
        if (!at(TokenKind::number)) fail("expected the point's x (a number), found " + show(token_));
        v.number = token_.number;
        take();
        expect(TokenKind::comma, "between the point's x and y");
        if (!at(TokenKind::number)) fail("expected the point's y (a number), found " + show(token_));
        v.y = token_.number;
        take();
        expect(TokenKind::right_paren, "after the point");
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
          expect(TokenKind::dot, "after 'mission' (mission.goal)");
          v.kind = Value::Kind::mission;
          v.text = name("a field of the mission step (goal, success_radius or speed)");
          return v;
        }
        v.kind = Value::Kind::word;
        v.text = token_.text;
        take();
        return v;
      default: break;
    }
    fail("expected a value (a number, a \"label\", (x, y), true/false, a parameter, ^ or mission.field), found " +
         show(token_));
  }

  Call call(const std::string& what) {
    Call c;
    c.name = name(what, &c.where);
    expect(TokenKind::left_paren, "after '" + c.name + "' (a call takes its arguments in parentheses)");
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
    expect(TokenKind::right_paren, "after the arguments of '" + c.name + "'");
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
      if (parser.depth_ >= kMaxDepth) parser.fail("nested too deep (more than 64 levels)");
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
      expect(TokenKind::right_paren, "to close the condition");
      return c;
    }
    c.kind = Condition::Kind::call;
    c.call = call("a trigger");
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
      expect(TokenKind::left_brace, "after '" + block + "'");
      while (!at(TokenKind::right_brace)) {
        if (at(TokenKind::end)) fail("expected '}' to close the " + block + " block, found " + show(token_));
        Member m;
        m.where = here();
        m.call = call("a behavior or an assemblage");
        if (at("gain")) {
          take();
          m.has_gain = true;
          m.gain = value();
        }
        expect(TokenKind::semicolon, "after a member of the " + block + " block");
        e.members.push_back(std::move(m));
      }
      take();
      return e;
    }
    if (at("fsa")) {
      e.kind = Expression::Kind::fsa;
      take();
      expect(TokenKind::left_brace, "after 'fsa'");
      while (!at(TokenKind::right_brace)) {
        if (at(TokenKind::end)) fail("expected '}' to close the fsa, found " + show(token_));
        fsa_item(e);
      }
      take();
      return e;
    }
    e.kind = Expression::Kind::call;
    e.call = call("a behavior, an assemblage, coop, compete or fsa");
    return e;
  }

  void fsa_item(Expression& e) {
    if (at("start") || at("state")) {
      StateDecl s;
      if (at("start")) {
        s.is_start = true;
        take();
      }
      expect_keyword("state", "after 'start'");
      s.name = name("the state's name", &s.where);
      expect(TokenKind::equals, "after the state's name (state NAME = behavior;)");
      s.behavior = std::make_shared<Expression>(expression());
      expect(TokenKind::semicolon, "after state '" + s.name + "'");
      e.states.push_back(std::move(s));
      return;
    }
    TransitionDecl t;
    t.where = here();
    t.from = name("a state, or a transition (FROM -> TO when trigger;)", &t.from_where);
    expect(TokenKind::arrow, "after '" + t.from + "' (FROM -> TO when trigger;)");
    t.to = name("the state the transition goes to", &t.to_where);
    expect_keyword("when", "after the transition's states");
    t.condition = condition();
    expect(TokenKind::semicolon, "after the transition");
    e.transitions.push_back(std::move(t));
  }

  void definition() {
    Definition d;
    d.is_agent = at("agent");
    take();
    d.name = name(d.is_agent ? "the agent's name" : "the assemblage's name", &d.where);
    if (at(TokenKind::left_paren)) d.params = param_list();
    expect(TokenKind::equals, "after the " + std::string(d.is_agent ? "agent" : "assemblage") + "'s parameters");
    d.body = expression();
    expect(TokenKind::semicolon, "after the definition of '" + d.name + "'");
    program_.definitions.push_back(std::move(d));
  }

  void architecture() {
    take();
    Architecture a;
    a.name = name("the architecture's name", &a.where);
    expect(TokenKind::left_brace, "after the architecture's name");
    while (!at(TokenKind::right_brace)) {
      if (at(TokenKind::end)) fail("expected '}' to close architecture '" + a.name + "', found " + show(token_));
      try {
        if (at("cnl")) {
          take();
          if (!at(TokenKind::string)) fail("expected the CNL file as a string (cnl \"aura.cnl\";), found " + show(token_));
          a.cnl_files.push_back(token_.text);
          take();
          expect(TokenKind::semicolon, "after the CNL file");
        } else if (at("behavior") || at("trigger")) {
          a.primitives.push_back(primitive());
        } else if (at("sensor")) {
          take();
          SensorDecl d;
          d.name = name("the sensor's name", &d.where);
          expect(TokenKind::equals, "after the sensor's name (sensor NAME = procedure(...);)");
          d.part.where = here();
          cnl_call(d.part);
          expect(TokenKind::semicolon, "after the sensor");
          a.sensors.push_back(std::move(d));
        } else if (at("param")) {
          take();
          ArchParam p;
          p.key = name("the parameter's key", &p.where);
          expect(TokenKind::equals, "after the parameter's key");
          if (!at(TokenKind::number)) fail("expected the parameter's value (a number), found " + show(token_));
          p.value = token_.number;
          take();
          expect(TokenKind::semicolon, "after the parameter");
          a.params.push_back(std::move(p));
        } else {
          fail("expected cnl, param, sensor, behavior or trigger in architecture '" + a.name + "', found " + show(token_));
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
    p.name = name(p.is_trigger ? "the trigger's name" : "the behavior's name", &p.where);
    p.params = param_list();
    if (at("needs")) {
      take();
      for (;;) {
        Where w;
        p.needs.push_back(name("a capability the robot must have", &w));
        p.needs_where.push_back(w);
        if (!at(TokenKind::comma)) break;
        take();
      }
    }
    expect(TokenKind::equals, "before the behavior's CNL parts (= vector move_to_point(...))");
    for (;;) {
      ImplementationPart part;
      part.channel = name("the part's channel (vector, steer, speed, action or bool)", &part.where);
      cnl_call(part);
      p.parts.push_back(std::move(part));
      if (!at(TokenKind::comma)) break;
      take();
    }
    expect(TokenKind::semicolon, "after the behavior");
    return p;
  }

  // PROCEDURE[(input = source, ...)]
  void cnl_call(ImplementationPart& part) {
    {
      Where ignored;
      part.procedure = name("the CNL procedure", &ignored);
      if (at(TokenKind::left_paren)) {
        take();
        while (!at(TokenKind::right_paren)) {
          ImplementationPart::Input in;
          in.name = name("a CNL input", &in.where);
          expect(TokenKind::equals, "after the CNL input's name");
          if (at(TokenKind::at)) {
            take();
            in.kind = ImplementationPart::Input::Kind::sensor;
            in.text = name("a sensor procedure after '@'");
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
            in.text = name("a parameter, @sensor, gain or {constant}");
          }
          part.inputs.push_back(std::move(in));
          if (!at(TokenKind::comma)) break;
          take();
        }
        expect(TokenKind::right_paren, "after the CNL inputs");
      }
    }
  }

  void robot() {
    take();
    RobotType r;
    r.name = name("the robot type's name", &r.where);
    expect(TokenKind::left_brace, "after the robot type's name");
    while (!at(TokenKind::right_brace)) {
      if (at(TokenKind::end)) fail("expected '}' to close robot '" + r.name + "', found " + show(token_));
      try {
        if (at("drive")) {
          take();
          r.drive = name("the drive (holonomic, synchro or ackermann)", &r.drive_where);
        } else if (at("architectures") || at("has")) {
          auto& list = at("has") ? r.has : r.architectures;
          take();
          for (;;) {
            list.push_back(name("a name"));
            if (!at(TokenKind::comma)) break;
            take();
          }
        } else if (at("param")) {
          take();
          RobotType::Setting s;
          s.key = name("the parameter's key", &s.where);
          expect(TokenKind::equals, "after the parameter's key");
          if (!at(TokenKind::number)) fail("expected the parameter's value (a number), found " + show(token_));
          s.value = token_.number;
          take();
          r.settings.push_back(std::move(s));
        } else {
          fail("expected drive, architectures, has or param in robot '" + r.name + "', found " + show(token_));
        }
        expect(TokenKind::semicolon, "after the robot's line");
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
    s.name = name("the society's name", &s.where);
    expect(TokenKind::equals, "after the society's name");
    for (;;) {
      Society::Part part;
      part.where = here();
      if (at(TokenKind::number)) {
        if (token_.number < 1 || token_.number > 10000 || token_.number != static_cast<int>(token_.number))
          fail("a society counts its robots in whole numbers from 1 to 10000, not " + token_.text);
        part.count = static_cast<int>(token_.number);
        take();
        expect(TokenKind::star, "after the count (4 * Scout)");
      }
      part.agent = name("an agent");
      s.parts.push_back(std::move(part));
      if (!at(TokenKind::comma)) break;
      take();
    }
    expect(TokenKind::semicolon, "after the society");
    program_.societies.push_back(std::move(s));
  }

  void bind() {
    take();
    Binding b;
    b.where = here();
    b.agent = name("the agent to bind");
    expect_keyword("to", "after the agent (bind AGENT to ARCHITECTURE on ROBOT;)");
    b.architecture = name("the architecture (aura or ugv)", &b.architecture_where);
    expect_keyword("on", "after the architecture (bind AGENT to ARCHITECTURE on ROBOT;)");
    b.robot = name("the robot type", &b.robot_where);
    expect(TokenKind::semicolon, "after the binding");
    program_.bindings.push_back(std::move(b));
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
