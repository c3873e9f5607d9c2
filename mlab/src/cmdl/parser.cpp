#include "cohort/mlab/cmdl/parser.hpp"

#include "cohort/mission/mission_command.hpp"
#include "cohort/mlab/cmdl/diagnostic_kinds.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/quote.hpp"
#include "cohort/support/read_file.hpp"
#include "keywords.hpp"
#include "lexer.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace cohort::mlab::cmdl {
namespace {

using runtime::MissionCommand;

// How deep units may nest: far beyond any team, and a bound on the parser's recursion.
constexpr int kMaxUnitDepth = 32;

// A token as written, quoted for a message: 'FOO', '"Robot Lab"', '<scouts>', '(', the end.
std::string quoted(const Token& t) {
  switch (t.type) {
    case TokenType::end: return "the end of the file";
    case TokenType::quoted: return "'\"" + support::shortened(t.text) + (t.unterminated ? "'" : "\"'");
    case TokenType::angle: return "'<" + support::shortened(t.text) + (t.unterminated ? "'" : ">'");
    default: return "'" + support::shortened(t.text) + "'";
  }
}

class Parser {
 public:
  Parser(std::string_view text, Script& out, support::Diagnostics& diags)
      : text_(text), tokens_(tokenize(text)), out_(out), diags_(diags) {}

  bool run() {
    while (peek().type != TokenType::end && !stopped_) {
      if (out_.command_list) {
        step();
      } else {
        declaration();
      }
    }
    return errors_ == 0;
  }

 private:
  // --- tokens ---------------------------------------------------------------------
  const Token& peek() const { return tokens_[pos_]; }

  // Moves past the next token; an unterminated string or unit name is reported here, once.
  const Token& advance() {
    const Token& t = tokens_[pos_];
    if (t.type != TokenType::end) ++pos_;
    if (t.unterminated && t.type == TokenType::quoted)
      error_at(kinds::unterminated_quote, t, "unterminated string: the closing '\"' is missing on this line");
    if (t.unterminated && t.type == TokenType::angle)
      error_at(kinds::unterminated_angle, t,
               "unterminated unit name '<" + support::shortened(t.text) + "': the closing '>' is missing");
    return t;
  }

  static bool is_word(const Token& t) { return t.type == TokenType::word; }
  static bool is_number(const Token& t) { return is_word(t) && support::looks_numeric(t.text); }
  static bool is(const Token& t, std::string_view keyword) { return is_word(t) && support::same_text_ignoring_case(t.text, keyword); }
  // A name operand: a bare word that is not a number, or a quoted string.
  static bool is_name(const Token& t) { return t.type == TokenType::quoted || (is_word(t) && !is_number(t)); }

  // A line that starts a new statement: a keyword, or in the command list a step label.
  bool starts_statement(const Token& t) const {
    if (t.type == TokenType::end) return true;
    if (!t.first_on_line || !is_word(t)) return false;
    if (out_.command_list)
      return is_step_label(t.text) || (is_declaration_keyword(t.text) && !is(t, "UNIT")) || label_without_dot(t);
    return is_declaration_keyword(t.text);
  }
  // "2a UNIT ...": a step whose label lacks its dot, told from a number that continues
  // a command by the UNIT or QUIT after it.
  bool label_without_dot(const Token& t) const {
    if (!is_label_without_dot(t.text)) return false;
    const Token& next = *(&t + 1);
    return t.type != TokenType::end && !next.first_on_line && (is(next, "UNIT") || is(next, "QUIT"));
  }
  // Still inside the statement begun earlier (which may run over several lines).
  bool in_statement() const { return !starts_statement(peek()); }
  // Still on the line of the last token read.
  bool on_line() const { return peek().type != TokenType::end && !peek().first_on_line; }

  void skip_statement() {
    while (in_statement()) advance();
  }
  void skip_line() {
    while (on_line()) advance();
  }

  // --- diagnostics ----------------------------------------------------------------
  SourcePlace place(const Token& t) const { return {out_.file, t.line, t.column}; }

  void report(const support::DiagnosticKindId& kind, int line, int column, std::string message) {
    if (stopped_) return;
    if (kind.severity == support::Severity::error) {
      if (errors_ >= kMaxErrors) {
        diags_.report(kinds::too_many_errors, {out_.file, line, column}, "too many errors, stopping here");
        stopped_ = true;
        return;
      }
      ++errors_;
    }
    diags_.report(kind, {out_.file, line, column}, std::move(message));
  }
  void error_at(const support::DiagnosticKindId& kind, const Token& t, std::string message) {
    report(kind, t.line, t.column, std::move(message));
  }
  // Just after `t`: where something missing should have been.
  void error_after(const support::DiagnosticKindId& kind, const Token& t, std::string message) {
    report(kind, t.line, t.column + t.length, std::move(message));
  }
  // About the next token, or just after `last` when the statement has ended. An
  // unterminated token is reported when moved past, which says more.
  void missing(const support::DiagnosticKindId& kind, const Token& last, bool present, std::string message) {
    if (!present) {
      error_after(kind, last, std::move(message));
    } else if (!peek().unterminated) {
      error_at(kind, peek(), std::move(message));
    }
  }

  Word word_of(const Token& t) const { return {std::string(t.text), t.type == TokenType::quoted, place(t)}; }

  // Reads a number token; reported and none when malformed.
  std::optional<Number> number(const Token& t) {
    double value = 0.0;
    if (!support::parse_finite_number(t.text, &value)) {
      error_at(kinds::bad_number, t, "bad number '" + support::shortened(t.text) + "'");
      return std::nullopt;
    }
    return Number{value, std::string(t.text), place(t)};
  }

  // A value: a number, a bare word or a quoted string. Precondition: one is next.
  std::optional<Value> value() {
    const Token& t = advance();
    Value v{word_of(t), std::nullopt};
    if (is_number(t)) {
      const auto n = number(t);
      if (!n) return std::nullopt;
      v.number = n->value;
    }
    return v;
  }
  static bool is_value(const Token& t) { return t.type == TokenType::quoted || is_word(t); }

  // The end of a one-line statement: anything left on its line is an error.
  bool finish_line(std::string_view statement) {
    if (!on_line()) return true;
    if (!peek().unterminated)
      error_at(kinds::unexpected_token, peek(),
               "unexpected " + quoted(peek()) + " in the " + std::string(statement) + " statement");
    skip_line();
    return false;
  }

  // --- declarations ---------------------------------------------------------------
  void declaration() {
    const Token& t = peek();
    // An unknown line is skipped alone: the next line may be a statement of its own.
    if (!is_word(t) || is_number(t)) {
      if (!t.unterminated) error_at(kinds::expected_statement, t, "expected a statement keyword, found " + quoted(t));
      advance();
      skip_line();
      return;
    }
    if (is(t, "MISSION")) {
      mission_name();
    } else if (is(t, "SCENARIO")) {
      scenario();
    } else if (is(t, "OVERLAY")) {
      overlay_file();
    } else if (is(t, "MISSION-AREA")) {
      mission_area();
    } else if (is(t, "SET")) {
      set();
    } else if (is(t, "CREATE-OBSTACLES")) {
      const Token& keyword = advance();
      if (finish_line("CREATE-OBSTACLES")) out_.statements.emplace_back(CreateObstacles{place(keyword)});
    } else if (is(t, "NEW-ROBOT")) {
      new_robot();
    } else if (is(t, "UNIT")) {
      unit();
    } else if (is(t, "COMMAND")) {
      command_list();
    } else if (is_overlay_keyword(t.text)) {
      overlay_statement();
    } else {
      error_at(kinds::unknown_statement, t, "unknown statement '" + support::shortened(t.text) + "'");
      advance();
      skip_line();
    }
  }

  // Whether a once-only statement was seen before; reported when it was.
  bool repeated(const Token& keyword, std::string_view what, int* first_line) {
    if (*first_line != 0) {
      error_at(kinds::repeated_statement, keyword,
               "'" + std::string(what) + "' is given twice (first at line " + std::to_string(*first_line) + ")");
      return true;
    }
    *first_line = keyword.line;
    return false;
  }

  // The name after a keyword (a quoted string or a bare word), on the keyword's line.
  std::optional<Word> name_after(const support::DiagnosticKindId& kind, const Token& keyword,
                                 const std::string& message) {
    if (!on_line() || !is_name(peek())) {
      missing(kind, keyword, on_line(), message);
      skip_line();
      return std::nullopt;
    }
    const Token& name = advance();
    if (name.unterminated) {
      skip_line();
      return std::nullopt;
    }
    return word_of(name);
  }

  void mission_name() {
    const Token& keyword = advance();
    if (!on_line() || !is(peek(), "NAME")) {
      missing(kinds::bad_mission_name, keyword, on_line(), "expected 'MISSION NAME \"...\"': 'NAME' is missing");
      skip_line();
      return;
    }
    const Token& name_keyword = advance();
    auto name = name_after(kinds::missing_name, name_keyword, "MISSION NAME needs a name: MISSION NAME \"...\"");
    if (!name || !finish_line("MISSION NAME")) return;
    if (repeated(keyword, "MISSION NAME", &mission_line_)) return;
    out_.statements.emplace_back(MissionName{std::move(*name), place(keyword)});
  }

  void scenario() {
    const Token& keyword = advance();
    auto name = name_after(kinds::missing_name, keyword, "SCENARIO needs a name: SCENARIO \"...\"");
    if (!name || !finish_line("SCENARIO")) return;
    if (repeated(keyword, "SCENARIO", &scenario_line_)) return;
    out_.statements.emplace_back(Scenario{std::move(*name), place(keyword)});
  }

  void overlay_file() {
    const Token& keyword = advance();
    auto path = name_after(kinds::missing_file, keyword, "OVERLAY needs a file name: OVERLAY file.ovl");
    if (!path || !finish_line("OVERLAY")) return;
    if (repeated(keyword, "OVERLAY", &overlay_line_)) return;
    out_.statements.emplace_back(OverlayFile{std::move(*path), place(keyword)});
  }

  // MISSION-AREA width height, both positive.
  void mission_area() {
    const Token& keyword = advance();
    std::array<Number, 2> sides;
    const Token* last = &keyword;
    for (std::size_t i = 0; i < sides.size(); ++i) {
      const std::string side = i == 0 ? "width" : "height";
      if (!on_line() || !is_number(peek())) {
        missing(kinds::missing_number, *last, on_line(),
                "MISSION-AREA needs its " + side + ": MISSION-AREA width height");
        skip_line();
        return;
      }
      last = &advance();
      auto n = number(*last);
      if (!n) {
        skip_line();
        return;
      }
      if (n->value <= 0.0) {
        error_at(kinds::bad_mission_area, *last, "MISSION-AREA " + side + " must be positive, found " + n->text);
        skip_line();
        return;
      }
      sides[i] = std::move(*n);
    }
    if (!finish_line("MISSION-AREA")) return;
    if (repeated(keyword, "MISSION-AREA", &area_line_)) return;
    out_.statements.emplace_back(MissionArea{std::move(sides[0]), std::move(sides[1]), place(keyword)});
  }

  void set() {
    const Token& keyword = advance();
    if (!on_line() || !is_word(peek()) || is_number(peek())) {
      missing(kinds::missing_setting, keyword, on_line(), "SET needs the name of a setting: SET name [value]");
      skip_line();
      return;
    }
    Set s;
    s.where = place(keyword);
    s.name = word_of(advance());
    if (on_line() && is_value(peek())) {
      const Token& v = peek();
      s.value = value();
      if (!s.value) {
        skip_line();
        return;
      }
      if (v.unterminated) return skip_line();
    }
    if (!finish_line("SET")) return;
    out_.statements.emplace_back(std::move(s));
  }

  // NEW-ROBOT name executable [colour [host]] [( key = value, ... )], over several lines.
  void new_robot() {
    const Token& keyword = advance();
    NewRobot r;
    r.where = place(keyword);
    std::vector<Word> words;
    const Token* last = &keyword;
    while (words.size() < 4 && in_statement() && is_name(peek())) {
      last = &advance();
      if (last->unterminated) return skip_statement();
      words.push_back(word_of(*last));
    }
    if (words.size() < 2) {
      const std::string syntax = "NEW-ROBOT name executable [colour [host]] [(key = value, ...)]";
      if (words.empty()) {
        missing(kinds::missing_name, *last, in_statement(), "NEW-ROBOT needs a name: " + syntax);
      } else {
        missing(kinds::missing_executable, *last, in_statement(),
                "NEW-ROBOT '" + support::shortened(words[0].text) + "' needs an executable: " + syntax);
      }
      skip_statement();
      return;
    }
    r.name = std::move(words[0]);
    r.executable = std::move(words[1]);
    if (words.size() > 2) r.colour = std::move(words[2]);
    if (words.size() > 3) r.host = std::move(words[3]);
    if (in_statement() && peek().type == TokenType::open_paren) {
      if (!parameters(&r.parameters)) return skip_statement();
    }
    if (in_statement()) {
      if (!peek().unterminated)
        error_at(kinds::unexpected_token, peek(), "unexpected " + quoted(peek()) + " in the NEW-ROBOT statement");
      skip_statement();
      return;
    }
    out_.statements.emplace_back(std::move(r));
  }

  void missing_close(const Token& open, std::string_view what) {
    const std::string message = "missing ')' to close the " + std::string(what) + " opened at line " +
                                std::to_string(open.line) + ", column " + std::to_string(open.column);
    if (in_statement() && !peek().unterminated) {
      error_at(kinds::missing_close, peek(), message + ", found " + quoted(peek()));
    } else if (!in_statement()) {
      error_after(kinds::missing_close, tokens_[pos_ - 1], message);
    }
  }

  // ( key = value, ... ): over lines, comments between; a comma before ')' is allowed,
  // so that the last line of a list can be commented out.
  bool parameters(std::vector<RobotParameter>* out) {
    const Token& open = advance();
    while (true) {
      if (in_statement() && peek().type == TokenType::close_paren) {
        advance();
        return true;
      }
      if (!in_statement() || !is_word(peek()) || is_number(peek())) {
        if (!in_statement()) {
          missing_close(open, "parameter list");
        } else if (!peek().unterminated) {
          error_at(kinds::expected_parameter, peek(),
                   "expected a parameter's name (key = value), found " + quoted(peek()));
        }
        return false;
      }
      const Token& key = advance();
      if (!in_statement() || peek().type != TokenType::equals) {
        missing(kinds::missing_equals, key, in_statement(),
                "expected '=' after parameter '" + support::shortened(key.text) + "', found " +
                    (in_statement() ? quoted(peek()) : std::string("the end of the statement")));
        return false;
      }
      const Token& equals = advance();
      if (!in_statement() || !is_value(peek())) {
        missing(kinds::missing_value, equals, in_statement(),
                "parameter '" + support::shortened(key.text) + "' needs a value after '='");
        return false;
      }
      const Token& v = peek();
      auto val = value();
      if (!val || v.unterminated) return false;
      out->push_back({word_of(key), std::move(*val)});
      if (in_statement() && peek().type == TokenType::comma) {
        advance();
        continue;
      }
      if (in_statement() && peek().type == TokenType::close_paren) continue;
      if (!in_statement()) {
        missing_close(open, "parameter list");
      } else if (!peek().unterminated) {
        error_at(kinds::expected_comma, peek(),
                 "expected ',' or ')' after parameter '" + support::shortened(key.text) + "', found " + quoted(peek()));
      }
      return false;
    }
  }

  // Members continue over lines inside parentheses, and on a line that starts with '('.
  bool in_unit(int depth) const {
    if (!in_statement()) return false;
    return depth > 0 || !peek().first_on_line || peek().type == TokenType::open_paren;
  }

  // UNIT <name> members, a member being a robot or (<name> members).
  void unit() {
    const Token& keyword = advance();
    UnitGroup u;
    u.where = place(keyword);
    if (!unit_body(keyword, 0, &u)) {
      skip_statement();
      return;
    }
    if (on_line()) {
      if (!peek().unterminated)
        error_at(kinds::unexpected_token, peek(), "unexpected " + quoted(peek()) + " in the UNIT statement");
      skip_statement();
      return;
    }
    out_.statements.emplace_back(std::move(u));
  }

  // The name and members of a unit, after its UNIT or '(' (`opener`).
  bool unit_body(const Token& opener, int depth, UnitGroup* u) {
    const bool present = depth > 0 ? in_statement() : on_line();
    if (!present || (peek().type != TokenType::angle && !is_name(peek()))) {
      missing(kinds::missing_unit_name, opener, present, "a unit needs a name in angle brackets: UNIT <name> members");
      return false;
    }
    const Token& name = advance();
    if (name.unterminated) return false;
    if (name.type != TokenType::angle)
      error_at(kinds::unit_name_brackets, name,
               "a unit's name is written in angle brackets: <" + support::shortened(name.text) + ">");
    u->name = word_of(name);
    while (in_unit(depth)) {
      const Token& t = peek();
      if (t.type == TokenType::close_paren) break;
      if (t.type == TokenType::open_paren) {
        if (depth + 1 >= kMaxUnitDepth) {
          error_at(kinds::units_too_deep, t,
                   "units nest too deep (more than " + std::to_string(kMaxUnitDepth) + " levels)");
          return false;
        }
        const Token& open = advance();
        UnitGroup sub;
        sub.where = place(open);
        if (!unit_body(open, depth + 1, &sub)) return false;
        if (!in_unit(depth + 1) || peek().type != TokenType::close_paren) {
          missing_close(open, "unit '" + support::shortened(sub.name.text) + "'");
          return false;
        }
        advance();
        u->members.push_back({Word{}, static_cast<int>(u->subunits.size())});
        u->subunits.push_back(std::move(sub));
        continue;
      }
      if (!is_word(t) || is_number(t)) {
        if (!t.unterminated)
          error_at(kinds::bad_member, t,
                   "expected a robot (a NEW-ROBOT name or ROBOT) or a sub-unit (<name> ...), found " + quoted(t));
        return false;
      }
      u->members.push_back({word_of(advance()), -1});
    }
    if (u->members.empty()) {
      error_at(kinds::empty_unit, name,
               "unit '" + support::shortened(name.text) +
                   "' has no members: UNIT <name> ROBOT ROBOT, or (<sub> ...) groups");
      return false;
    }
    return true;
  }

  void command_list() {
    const Token& keyword = advance();
    bool ok = true;
    if (on_line() && is(peek(), "LIST")) {
      const Token& list = advance();
      if (on_line() && peek().type == TokenType::colon) {
        advance();
      } else {
        error_after(kinds::bad_command_list, list, "expected 'COMMAND LIST:'; the ':' is missing");
        ok = false;
      }
    } else {
      error_after(kinds::bad_command_list, keyword, "expected 'COMMAND LIST:'; 'LIST' is missing");
      ok = false;
    }
    if (!ok) {
      skip_line();
    } else {
      finish_line("COMMAND LIST:");
    }
    // Even a malformed one opens the command list, so that the steps are read as steps.
    out_.command_list = place(keyword);
  }

  // A control measure in the script, read by ODL's own parser over exactly its text:
  // the statement runs on over the lines that start with a number, as in an overlay.
  void overlay_statement() {
    const Token& keyword = advance();
    while (peek().type != TokenType::end &&
           !(peek().first_on_line && !support::looks_numeric(text_.substr(peek().offset))))
      ++pos_;
    const std::size_t end = peek().offset;
    OverlayStatement s;
    s.where = place(keyword);
    const std::size_t before = diags_.error_count();
    bool stopped = false;
    odl::parse_measures(text_.substr(keyword.offset, end - keyword.offset),
                             {out_.file, keyword.line, keyword.column}, kMaxErrors - errors_, &s.measures, diags_,
                             &stopped);
    errors_ += static_cast<int>(diags_.error_count() - before);
    if (stopped) stopped_ = true;
    if (!s.measures.empty()) out_.statements.emplace_back(std::move(s));
  }

  // --- the command list -----------------------------------------------------------
  // The end of a step: the next label, a declaration keyword, or the end of the text.
  bool at_step_end() const { return starts_statement(peek()); }
  // The end of a command: the end of its step, AND, or a new command on a new line.
  bool at_command_end() const {
    const Token& t = peek();
    if (at_step_end() || is(t, "AND")) return true;
    return t.first_on_line && (is(t, "UNIT") || is(t, "QUIT"));
  }
  void skip_command() {
    while (!at_command_end()) advance();
  }

  void step() {
    const Token& t = peek();
    if (is(t, "COMMAND") && t.first_on_line) {
      error_at(kinds::repeated_statement, t,
               "'COMMAND LIST:' is given twice (first at line " + std::to_string(out_.command_list->line) + ")");
      advance();
      skip_line();
      return;
    }
    if (is_word(t) && t.first_on_line && is_declaration_keyword(t.text) && !is(t, "UNIT")) {
      error_at(kinds::after_command_list, t,
               "'" + support::upper_text(t.text) + "' must come before 'COMMAND LIST:' (line " +
                   std::to_string(out_.command_list->line) + ")");
      advance();
      skip_statement();
      return;
    }
    Step s;
    s.where = place(t);
    if (is_word(t) && is_step_label(t.text)) {
      s.label = std::string(t.text.substr(0, t.text.size() - 1));
      advance();
    } else if (label_without_dot(t)) {
      error_at(kinds::label_without_dot, t,
               "step label '" + support::shortened(t.text) + "' needs a '.' after it: '" + support::shortened(t.text) +
                   ".'");
      s.label = std::string(t.text);
      advance();
    } else {
      if (!t.unterminated)
        error_at(kinds::expected_step, t, "expected a numbered step ('0.', '2a.'), found " + quoted(t));
      advance();
      while (!at_step_end()) advance();
      return;
    }
    const Token& label = tokens_[pos_ - 1];
    if (at_step_end()) {
      error_after(kinds::empty_step, label, "step '" + s.label + "' has no command");
      return;
    }
    while (true) {
      command(&s);
      if (is(peek(), "AND")) {
        const Token& and_word = advance();
        if (at_step_end() || is(peek(), "AND")) {
          error_after(kinds::dangling_and, and_word, "AND must be followed by a command");
          while (!at_step_end()) advance();
          break;
        }
        continue;
      }
      if (at_step_end()) break;
      // A command on a new line without AND before it.
      error_at(kinds::missing_and, peek(),
               "the commands of a step are joined by AND: write 'AND' before " + quoted(peek()));
    }
    out_.steps.push_back(std::move(s));
  }

  // UNIT <unit> <verb> [point [dx dy]] [clauses], or QUIT.
  void command(Step* s) {
    const Token& first = peek();
    Command c;
    c.where = place(first);
    // A command without a unit (QUIT) stands alone.
    if (const auto bare = mission::command_by_keyword(first.text); bare && !mission::semantics(*bare).takes_unit) {
      c.verb = *bare;
      c.verb_word = word_of(advance());
      if (!at_command_end()) {
        if (!peek().unterminated)
          error_at(kinds::quit_operands, peek(),
                   std::string(mission::to_string(c.verb)) + " takes nothing after it, found " + quoted(peek()));
        skip_command();
      }
      s->commands.push_back(std::move(c));
      return;
    }
    if (!is(first, "UNIT")) {
      if (!first.unterminated)
        error_at(kinds::expected_command, first,
                 "expected a command (UNIT <unit> ... or QUIT), found " + quoted(first));
      advance();
      skip_command();
      return;
    }
    const Token& unit_keyword = advance();
    if (at_command_end() || (peek().type != TokenType::angle && !is_name(peek()))) {
      missing(kinds::missing_unit, unit_keyword, !at_command_end(),
              "UNIT needs the name of a unit: UNIT <unit> MOVETO point");
      skip_command();
      return;
    }
    const Token& unit_name = advance();
    if (unit_name.unterminated) return skip_command();
    c.unit = word_of(unit_name);
    const std::string who = "UNIT " + support::shortened(unit_name.text);
    if (at_command_end() || !is_word(peek())) {
      missing(kinds::missing_verb, unit_name, !at_command_end(),
              who + " needs a command: " + mission::keyword_list(true));
      skip_command();
      return;
    }
    const Token& verb = advance();
    c.verb = mission::command_by_keyword(verb.text).value_or(MissionCommand::none);
    c.verb_word = word_of(verb);
    if (c.verb != MissionCommand::none && !mission::semantics(c.verb).takes_unit) {
      const std::string keyword(mission::to_string(c.verb));
      error_at(kinds::quit_with_unit, verb,
               keyword + " ends the mission and takes no unit: write '" + s->label + ". " + keyword + "'");
      skip_command();
      return;
    }
    if (c.verb == MissionCommand::none) {
      error_at(kinds::unknown_verb, verb,
               "unknown command '" + support::shortened(verb.text) +
                   "': expected " + mission::keyword_list(std::nullopt));
      skip_command();
      return;
    }
    const std::string what = support::upper_text(verb.text);
    const mission::PointUse point_use = mission::semantics(c.verb).point;
    if (point_use != mission::PointUse::none) {
      const bool place = point_use == mission::PointUse::place;
      const std::string syntax = who + " " + what + " point" + (place ? " [dx dy]" : "");
      if (at_command_end() || !is_name(peek()) || is_clause_keyword(peek().text)) {
        missing(kinds::missing_point, verb, !at_command_end(), what + " needs a point: " + syntax);
        skip_command();
        return;
      }
      const Token& point = advance();
      if (point.unterminated) return skip_command();
      c.point = word_of(point);
      if (place && !at_command_end() && is_number(peek())) {
        const Token& dx = advance();
        c.dx = number(dx);
        if (at_command_end() || !is_number(peek())) {
          missing(kinds::start_needs_dy, dx, !at_command_end(),
                  "START's spacing needs both dx and dy, found only " + quoted(dx));
          skip_command();
          return;
        }
        c.dy = number(advance());
        if (!c.dx || !c.dy) return skip_command();
      }
    }
    if (clauses(what, &c)) s->commands.push_back(std::move(c));
  }

  // The clauses after a command, in any order, each at most once.
  bool clauses(const std::string& what, Command* c) {
    std::vector<std::pair<std::string, int>> seen;  // Upper-case clause keyword, column.
    while (!at_command_end()) {
      const Token& t = peek();
      if (!is_word(t) || !is_clause_keyword(t.text)) {
        if (!t.unterminated)
          error_at(kinds::unknown_clause, t,
                   quoted(t) + " is not a clause of " + what +
                       ": expected FORMATION, TECHNIQUE, SPEED, UNTIL TIMEOUT, PHASE-LINE, ON-COMPLETION or AND");
        skip_command();
        return false;
      }
      const Token& keyword = advance();
      const std::string k = support::upper_text(keyword.text);
      for (const auto& [name, column] : seen) {
        if (name == k) {
          error_at(kinds::repeated_clause, keyword,
                   k + " is given twice in one command (first at column " + std::to_string(column) + ")");
          skip_command();
          return false;
        }
      }
      seen.emplace_back(k, keyword.column);
      bool ok = true;
      if (k == "FORMATION") {
        ok = clause_name(keyword, "FORMATION needs a name: FORMATION Column", &c->formation);
      } else if (k == "TECHNIQUE") {
        ok = clause_name(keyword, "TECHNIQUE needs a name: TECHNIQUE name", &c->technique);
      } else if (k == "PHASE-LINE") {
        ok = clause_name(keyword, "PHASE-LINE needs a name: PHASE-LINE name", &c->phase_line);
      } else if (k == "SPEED") {
        const Token* last = &keyword;
        if (!at_command_end() && peek().type == TokenType::equals) last = &advance();
        ok = clause_number(*last, "SPEED needs a number: SPEED = 5", &c->speed);
      } else if (k == "UNTIL") {
        if (at_command_end() || !is(peek(), "TIMEOUT")) {
          missing(kinds::bad_until, keyword, !at_command_end(),
                  "UNTIL needs TIMEOUT and a number of seconds: UNTIL TIMEOUT 10");
          ok = false;
        } else {
          const Token& timeout = advance();
          ok = clause_number(timeout, "UNTIL TIMEOUT needs a number of seconds: UNTIL TIMEOUT 10", &c->timeout);
        }
      } else {
        ok = on_completion(keyword, c);
      }
      if (!ok) {
        skip_command();
        return false;
      }
    }
    return true;
  }

  bool clause_name(const Token& keyword, const std::string& message, std::optional<Word>* out) {
    if (at_command_end() || !is_name(peek()) || is_clause_keyword(peek().text)) {
      missing(kinds::missing_name, keyword, !at_command_end(), message);
      return false;
    }
    const Token& name = advance();
    if (name.unterminated) return false;
    *out = word_of(name);
    return true;
  }

  bool clause_number(const Token& last, const std::string& message, std::optional<Number>* out) {
    if (at_command_end() || !is_number(peek())) {
      missing(kinds::missing_number, last, !at_command_end(), message);
      return false;
    }
    *out = number(advance());
    return out->has_value();
  }

  // ON-COMPLETION takes the text that follows, up to the next clause or the command's
  // end, as written (mlab passes it through).
  bool on_completion(const Token& keyword, Command* c) {
    const Token* first = nullptr;
    const Token* last = nullptr;
    while (!at_command_end() && !(is_word(peek()) && is_clause_keyword(peek().text))) {
      last = &advance();
      if (last->unterminated) return false;
      if (first == nullptr) first = last;
    }
    if (first == nullptr) {
      missing(kinds::missing_on_completion, keyword, !at_command_end(),
              "ON-COMPLETION needs what to do after it: ON-COMPLETION text");
      return false;
    }
    const std::size_t end = last->offset + static_cast<std::size_t>(last->length);
    c->on_completion = Word{std::string(text_.substr(first->offset, end - first->offset)), false, place(*first)};
    return true;
  }

  std::string_view text_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  Script& out_;
  support::Diagnostics& diags_;
  int errors_ = 0;
  bool stopped_ = false;
  int mission_line_ = 0, scenario_line_ = 0, overlay_line_ = 0, area_line_ = 0;
};

}  // namespace

bool parse_script(std::string_view text, std::string_view file, Script* out, support::Diagnostics& diags) {
  diags.add_source(file, text);
  *out = Script{};
  out->file = std::string(file);
  Parser parser(text, *out, diags);
  return parser.run();
}

bool load_script(const std::string& path, Script* out, support::Diagnostics& diags, bool* unreadable) {
  std::string text, reason;
  const bool read = support::read_file(path, &text, &reason);
  if (unreadable != nullptr) *unreadable = !read;
  if (!read) {
    *out = Script{};
    out->file = path;
    diags.report(kinds::cannot_read_script, {path, 1, 1}, "cannot read '" + path + "': " + reason);
    return false;
  }
  return parse_script(text, path, out, diags);
}

}  // namespace cohort::mlab::cmdl
