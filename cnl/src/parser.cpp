#include "cohort/cnl/parser.hpp"

#include "cohort/cnl/diagnostic_kinds.hpp"

#include "lexer.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace cohort::cnl {
namespace {

constexpr std::array<std::string_view, 11> kTopLevel{"use", "init", "type", "procedure", "param", "trait", "node",
                                                      "public", "network", "teammate_source", "nend"};

bool is_top_level(const Token& t) {
  if (t.kind != TokenKind::identifier) return false;
  for (const auto k : kTopLevel)
    if (t.text == k) return true;
  return false;
}

bool is_section_keyword(const Token& t) {
  return t.kind == TokenKind::identifier &&
         (t.text == "header" || t.text == "start" || t.text == "check" || t.text == "body");
}

std::string show(const Token& t) {
  switch (t.kind) {
    case TokenKind::identifier: return "'" + t.text + "'";
    case TokenKind::number: return "the number " + t.text;
    case TokenKind::string: return "the string \"" + t.text + "\"";
    default: return describe(t.kind);
  }
}

class Parser {
 public:
  Parser(std::string_view text, int file_index, Program& program, support::Diagnostics& diagnostics)
      : program_(program),
        diagnostics_(diagnostics),
        file_(program.files[static_cast<std::size_t>(file_index)]),
        lexer_(text, file_, file_index, diagnostics) {
    take();
  }

  void run() {
    while (token_.kind != TokenKind::end) statement();
  }

 private:
  void take() { token_ = lexer_.next(); }
  Where here() const { return lexer_.where(token_.line, token_.column); }
  bool at(std::string_view keyword) const { return token_.kind == TokenKind::identifier && token_.text == keyword; }

  void error_at(const support::DiagnosticKindId& kind, const Token& t, const std::string& message) {
    diagnostics_.report(kind, lexer_.location(t.line, t.column), message);
  }
  void error_at(const support::DiagnosticKindId& kind, const Where& w, const std::string& message) {
    diagnostics_.report(kind, lexer_.location(w.line, w.column), message);
  }
  void error_here(const support::DiagnosticKindId& kind, const std::string& message) {
    // An invalid token was reported by the lexer already.
    if (token_.kind != TokenKind::invalid) error_at(kind, token_, message);
  }

  bool expect(const support::DiagnosticKindId& kind, TokenKind token, const char* context) {
    if (token_.kind == token) {
      take();
      return true;
    }
    error_here(kind, std::string("expected ") + describe(token) + " " + context + ", found " + show(token_));
    return false;
  }

  bool expect_keyword(const support::DiagnosticKindId& kind, std::string_view keyword, const char* context) {
    if (at(keyword)) {
      take();
      return true;
    }
    error_here(kind, "expected '" + std::string(keyword) + "' " + context + ", found " + show(token_));
    return false;
  }

  bool name(const support::DiagnosticKindId& kind, std::string* out, Where* where, const char* what) {
    if (token_.kind == TokenKind::identifier) {
      *out = token_.text;
      *where = here();
      take();
      return true;
    }
    error_here(kind, std::string("expected ") + what + ", found " + show(token_));
    return false;
  }

  // After an error: on to the next statement. C++ sections met on the way are
  // skipped whole, so their text does not read as a stream of bad tokens.
  void recover() {
    while (token_.kind != TokenKind::end && !is_top_level(token_)) {
      if (is_section_keyword(token_)) {
        std::string found;
        Where found_where;
        lexer_.section({"pend"}, &found, &found_where);
        take();
        return;
      }
      const bool semicolon = token_.kind == TokenKind::semicolon;
      take();
      if (semicolon) return;
    }
    if (at("nend")) take();
  }

  void statement() {
    if (at("use")) return use();
    if (at("init")) return init();
    if (at("type")) return type();
    if (at("procedure")) return procedure();
    if (at("param")) return param();
    if (at("trait")) return trait();
    if (at("public") || at("node")) return node();
    if (at("network")) return network();
    if (at("teammate_source")) return teammate_source();
    if (is_section_keyword(token_) || at("pend") || at("iend")) {
      error_here(at("iend") ? kinds::stray_iend : kinds::stray_section_keyword,
                 "'" + token_.text + "' outside " + (at("iend") ? "an init block" : "a procedure"));
    } else if (at("nend")) {
      error_here(kinds::nend_without_node, "'nend' without a node");
      take();
      return;
    } else {
      error_here(kinds::expected_statement,
                 "expected a statement (use, init, type, procedure, param, trait, node, public node, network or "
                     "teammate_source), found " +
                     show(token_));
    }
    take();
    recover();
  }

  void use() {
    take();
    UseDecl u;
    u.where = here();
    if (token_.kind != TokenKind::string) {
      error_here(kinds::use_not_string,
                 "expected the file to use as a string (use \"aura.cnl\";), found " + show(token_));
      return recover();
    }
    u.path = token_.text;
    take();
    if (!expect(kinds::expected_after_use_file, TokenKind::semicolon, "after the file name")) return recover();
    program_.uses.push_back(std::move(u));
  }

  void init() {
    const Token keyword = token_;
    std::string found;
    Where found_where;
    CppText text = lexer_.section({"iend"}, &found, &found_where);
    if (found.empty()) error_at(kinds::init_without_iend, keyword, "this init block has no 'iend'");
    program_.inits.push_back(std::move(text));
    take();
  }

  void type() {
    take();
    TypeDecl t;
    if (!name(kinds::expected_type_name, &t.name, &t.where, "the type's name")) return recover();
    if (!expect(kinds::expected_after_type_name, TokenKind::equals, "after the type's name")) return recover();
    if (token_.kind != TokenKind::string) {
      error_here(kinds::type_not_string,
                 "expected the C++ type as a string (type number = \"double\";), found " + show(token_));
      return recover();
    }
    t.cpp = token_.text;
    if (t.cpp.find_first_not_of(" \t") == std::string::npos) {
      error_here(kinds::empty_cpp_type, "the C++ type of '" + t.name + "' is empty");
      take();
      return recover();
    }
    take();
    if (!expect(kinds::expected_after_type, TokenKind::semicolon, "after the type")) return recover();
    program_.types.push_back(std::move(t));
  }

  // [list] TYPE NAME [= {default}] [matches OTHER] ;
  bool input(ProcedureDecl& p) {
    InputDecl in;
    if (at("list")) {
      in.list = true;
      take();
    }
    if (!name(kinds::expected_input_type, &in.type, &in.type_where, "an input's type")) return false;
    if (!name(kinds::expected_input_name, &in.name, &in.where, "the input's name")) return false;
    if (std::find(kTopLevel.begin(), kTopLevel.end(), in.name) != kTopLevel.end()) {
      error_at(kinds::input_keyword_name, in.where,
               "an input cannot be called '" + in.name + "': a node could not wire it (it starts a statement)");
    }
    if (token_.kind == TokenKind::equals) {
      take();
      if (token_.kind == TokenKind::constant || token_.kind == TokenKind::number) {
        in.has_default = true;
        in.default_cpp = token_.text;
        take();
      } else {
        error_here(kinds::bad_default,
                   "expected a default value ({...} or a number) for input '" + in.name + "', found " + show(token_));
        return false;
      }
    }
    if (at("matches")) {
      take();
      if (!name(kinds::expected_matches_name, &in.matches, &in.matches_where, "the list input it matches"))
        return false;
      if (!in.list) {
        error_at(kinds::matches_on_single, in.matches_where,
                 "only a list input can match another list: '" + in.name + "' is not a list");
      }
    }
    if (!expect(kinds::expected_after_input, TokenKind::semicolon, "after the input")) return false;
    p.inputs.push_back(std::move(in));
    return true;
  }

  void procedure() {
    const Token keyword = token_;
    take();
    ProcedureDecl p;
    if (!name(kinds::expected_procedure_type, &p.type, &p.type_where,
              "the procedure's type (procedure TYPE NAME with ...)"))
      return recover();
    if (!name(kinds::expected_procedure_name, &p.name, &p.where, "the procedure's name")) return recover();
    if (at("with")) {
      take();
      while (token_.kind != TokenKind::end && !is_section_keyword(token_) && !at("pend")) {
        if (is_top_level(token_)) break;
        if (!input(p)) {
          while (token_.kind != TokenKind::end && token_.kind != TokenKind::semicolon && !is_section_keyword(token_) &&
                 !is_top_level(token_))
            take();
          if (token_.kind == TokenKind::semicolon) take();
        }
      }
    }
    if (!is_section_keyword(token_)) {
      error_here(kinds::expected_section,
                 "expected 'header', 'start', 'check' or 'body' in procedure '" + p.name + "', found " + show(token_));
      return recover();
    }
    // Sections in their order; each runs to the next keyword.
    std::string current = token_.text;
    const Token first_section = token_;
    bool saw_body = false;
    int rank = -1;
    auto section_rank = [](std::string_view s) {
      return s == "header" ? 0 : s == "start" ? 1 : s == "check" ? 2 : 3;
    };
    for (;;) {
      std::string found;
      Where found_where;
      if (current == "check") checked_inputs(p);
      CppText text = lexer_.section({"header", "start", "check", "body", "pend"}, &found, &found_where);
      const int this_rank = section_rank(current);
      if (this_rank <= rank) {
        diagnostics_.report(kinds::section_out_of_order, lexer_.location(text.where.line - 1, 1),
                            "section '" + current + "' of procedure '" + p.name +
                                "' is out of place: the order is header, start, check, body");
      }
      rank = std::max(rank, this_rank);
      CppText* slot = current == "header" ? &p.header : current == "start" ? &p.start : current == "check" ? &p.check : &p.body;
      *slot = std::move(text);
      if (current == "body") saw_body = true;
      if (found.empty()) {
        error_at(kinds::procedure_without_pend, keyword, "procedure '" + p.name + "' has no 'pend'");
        take();
        return;
      }
      if (found == "pend") break;
      current = found;
    }
    take();
    if (!saw_body) {
      error_at(kinds::procedure_without_body, first_section, "procedure '" + p.name + "' has no body");
      return;
    }
    program_.procedures.push_back(std::move(p));
  }

  // `check a, b`: the inputs the check section validates, on its keyword's line.
  void checked_inputs(ProcedureDecl& p) {
    int line = 0;
    int column = 0;
    const std::string rest = lexer_.rest_of_line(&line, &column);
    std::size_t i = 0;
    bool expect_name = true;
    while (i < rest.size()) {
      const char c = rest[i];
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
        continue;
      }
      const bool name_start = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
      if (c == ',' && !expect_name) {
        expect_name = true;
        ++i;
        continue;
      }
      if (!name_start || !expect_name) {
        diagnostics_.report(
            kinds::check_names_syntax, lexer_.location(line, column + static_cast<int>(i)),
            "expected the names of the inputs the check validates (check a, b), found '" + std::string(1, c) + "'");
        return;
      }
      std::size_t end = i;
      while (end < rest.size() && ((rest[end] >= 'a' && rest[end] <= 'z') || (rest[end] >= 'A' && rest[end] <= 'Z') ||
                                   (rest[end] >= '0' && rest[end] <= '9') || rest[end] == '_'))
        ++end;
      p.checked.push_back(rest.substr(i, end - i));
      p.checked_where.push_back(lexer_.where(line, column + static_cast<int>(i)));
      expect_name = false;
      i = end;
    }
    if (expect_name && !p.checked.empty()) {
      diagnostics_.report(kinds::check_trailing_comma, lexer_.location(line, column + static_cast<int>(rest.size())),
                          "expected an input's name after ','");
    }
  }

  bool number(const support::DiagnosticKindId& kind, double* out, Where* where, const char* what) {
    if (token_.kind == TokenKind::number) {
      *out = token_.number;
      *where = here();
      take();
      return true;
    }
    error_here(kind, std::string("expected ") + what + ", found " + show(token_));
    return false;
  }

  // param TYPE NAME = value [in [min, max]] ["units" ["description"]] ;
  void param() {
    take();
    ParamDecl p;
    if (!name(kinds::expected_param_type, &p.type, &p.type_where, "the parameter's type (param number NAME = value;)"))
      return recover();
    if (!name(kinds::expected_param_name, &p.name, &p.where, "the parameter's name")) return recover();
    if (!expect(kinds::expected_after_param_name, TokenKind::equals, "after the parameter's name")) return recover();
    if (token_.kind == TokenKind::identifier) {
      p.alias_of = token_.text;
      p.value_where = here();
      take();
      if (!expect(kinds::expected_after_param_alias, TokenKind::semicolon, "after the parameter it aliases"))
        return recover();
      program_.params.push_back(std::move(p));
      return;
    }
    if (!number(kinds::expected_param_value, &p.value, &p.value_where,
                "the parameter's value (a number, or the parameter it aliases)"))
      return recover();
    if (at("in")) {
      take();
      p.range_where = here();
      if (!expect(kinds::expected_before_range, TokenKind::left_bracket, "before the range")) return recover();
      if (!number(kinds::expected_range_low, &p.min, &p.range_where, "the range's lowest value")) return recover();
      if (!expect(kinds::expected_between_range_ends, TokenKind::comma, "between the range's ends")) return recover();
      Where ignored;
      if (!number(kinds::expected_range_high, &p.max, &ignored, "the range's highest value")) return recover();
      if (!expect(kinds::expected_after_range, TokenKind::right_bracket, "after the range")) return recover();
      p.has_range = true;
    }
    if (token_.kind == TokenKind::string) {
      p.units = token_.text;
      take();
      if (token_.kind == TokenKind::string) {
        p.description = token_.text;
        take();
      }
    }
    if (!expect(kinds::expected_after_param, TokenKind::semicolon, "after the parameter")) return recover();
    program_.params.push_back(std::move(p));
  }

  // trait NAME = POSITION moves KEY = BASE weight W, ... ;
  void trait() {
    take();
    TraitDecl t;
    constexpr const char* form = " (trait NAME = POSITION moves KEY = BASE weight W, ...;)";
    auto fail = [&](const std::string& what) {
      error_here(kinds::expected_trait, "expected " + what + form + ", found " + show(token_));
      recover();
    };
    if (token_.kind != TokenKind::identifier) return fail("the trait's name");
    t.name = token_.text;
    t.where = here();
    take();
    if (token_.kind != TokenKind::equals) return fail("'=' after the trait's name");
    take();
    if (token_.kind != TokenKind::number) return fail("the trait's default position (a number from 0 to 1)");
    t.default_position = token_.number;
    t.position_where = here();
    take();
    if (!at("moves")) return fail("'moves' after the trait's position");
    take();
    for (;;) {
      TraitDecl::Moved m;
      if (token_.kind != TokenKind::identifier) return fail("a parameter the trait moves");
      m.key = token_.text;
      m.where = here();
      take();
      if (token_.kind != TokenKind::equals) return fail("'=' after the parameter '" + m.key + "'");
      take();
      if (token_.kind != TokenKind::number) return fail("the base value of '" + m.key + "' (a number)");
      m.base = token_.number;
      take();
      if (!at("weight")) return fail("'weight' after the base value of '" + m.key + "'");
      take();
      if (token_.kind != TokenKind::number) return fail("the weight of '" + m.key + "' (a number)");
      m.weight = token_.number;
      take();
      t.moves.push_back(std::move(m));
      if (token_.kind != TokenKind::comma) break;
      take();
    }
    if (token_.kind != TokenKind::semicolon) return fail("',' or ';' after a parameter the trait moves");
    take();
    program_.traits.push_back(std::move(t));
  }

  bool source(Wiring& w) {
    Source s;
    s.where = here();
    if (token_.kind == TokenKind::identifier) {
      s.kind = Source::Kind::name;
    } else if (token_.kind == TokenKind::constant || token_.kind == TokenKind::number) {
      s.kind = Source::Kind::constant;
    } else {
      error_here(kinds::expected_source, "expected a source (a node, a parameter, {constant} or a number) for input '" +
                                             w.input + "', found " + show(token_));
      return false;
    }
    s.text = token_.text;
    take();
    w.sources.push_back(std::move(s));
    return true;
  }

  bool wiring(NodeDecl& n) {
    Wiring w;
    if (!name(kinds::expected_wiring_name, &w.input, &w.where, "an input's name (input = source;)")) return false;
    if (!expect(kinds::expected_after_wiring_input, TokenKind::equals, "after the input's name")) return false;
    if (!source(w)) return false;
    while (token_.kind == TokenKind::comma) {
      take();
      if (!source(w)) return false;
    }
    if (!expect(kinds::expected_after_sources, TokenKind::semicolon, "after the input's sources")) return false;
    // Repeated lines for one input add to its list.
    for (auto& existing : n.wirings) {
      if (existing.input == w.input) {
        for (auto& s : w.sources) existing.sources.push_back(std::move(s));
        return true;
      }
    }
    n.wirings.push_back(std::move(w));
    return true;
  }

  void node() {
    NodeDecl n;
    if (at("public")) {
      n.is_public = true;
      take();
      if (!expect_keyword(kinds::expected_after_public, "node", "after 'public'")) return recover();
    } else {
      take();
    }
    // `node is stop;` lacks the name; "is" read as one would only blame "stop".
    if (at("is")) {
      error_here(kinds::expected_node_name, "expected the node's name, found 'is'");
      return recover();
    }
    if (!name(kinds::expected_node_name, &n.name, &n.where, "the node's name")) return recover();
    if (!expect_keyword(kinds::expected_is, "is", "after the node's name (node NAME is PROCEDURE ...)"))
      return recover();
    if (!name(kinds::expected_procedure_name, &n.procedure, &n.procedure_where, "the procedure's name"))
      return recover();
    if (token_.kind == TokenKind::semicolon) {
      take();
    } else if (at("with")) {
      take();
      while (!at("nend")) {
        if (token_.kind == TokenKind::end || (is_top_level(token_) && !at("nend"))) {
          error_here(kinds::expected_nend, "expected 'nend' to close node '" + n.name + "', found " + show(token_));
          program_.nodes.push_back(std::move(n));
          return;
        }
        if (!wiring(n)) {
          while (token_.kind != TokenKind::end && token_.kind != TokenKind::semicolon && !is_top_level(token_)) take();
          if (token_.kind == TokenKind::semicolon) take();
        }
      }
      take();
    } else {
      error_here(kinds::expected_with,
                 "expected 'with' or ';' after 'node " + n.name + " is " + n.procedure + "', found " + show(token_));
      program_.nodes.push_back(std::move(n));
      return recover();
    }
    program_.nodes.push_back(std::move(n));
  }

  void network() {
    const Token keyword = token_;
    take();
    NetworkDecl d;
    if (!name(kinds::expected_network_name, &d.name, &d.where, "the network's name")) return recover();
    if (!expect(kinds::expected_after_network_name, TokenKind::semicolon, "after the network's name")) return recover();
    if (program_.network.present) {
      error_at(kinds::network_named_twice, d.where,
               "the network is named twice (first '" + program_.network.name + "')");
      return;
    }
    d.present = true;
    program_.network = std::move(d);
  }

  // teammate_source reported; | teammate_source sensed;
  void teammate_source() {
    take();
    TeammateSourceDecl d;
    d.where = here();
    constexpr const char* form = " (teammate_source reported; or teammate_source sensed;)";
    if (!at("reported") && !at("sensed")) {
      error_here(kinds::expected_teammate_source, "expected reported or sensed" + std::string(form) + ", found " + show(token_));
      return recover();
    }
    d.sensed = at("sensed");
    take();
    if (!expect(kinds::expected_teammate_source, TokenKind::semicolon, "after the teammate source")) return recover();
    if (program_.teammate_source.present) {
      error_at(kinds::teammate_source_twice, d.where,
               std::string("the teammate source is given twice (first ") +
                   (program_.teammate_source.sensed ? "sensed" : "reported") + ")");
      return;
    }
    d.present = true;
    program_.teammate_source = d;
  }

  Program& program_;
  support::Diagnostics& diagnostics_;
  std::string file_;
  Lexer lexer_;
  Token token_;
};

}  // namespace

void parse(std::string_view text, int file_index, Program& program, support::Diagnostics& diagnostics) {
  Parser parser(text, file_index, program, diagnostics);
  parser.run();
}

}  // namespace cohort::cnl
