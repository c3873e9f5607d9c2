#include "cohort/mlab/advise/rule_base.hpp"

#include "cohort/mlab/advise/diagnostic_kinds.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/quote.hpp"
#include "cohort/support/read_file.hpp"
#include "rule_lexer.hpp"

#include <algorithm>
#include <array>
#include <map>

namespace cohort::mlab::advise {
namespace {

constexpr std::array<std::string_view, 6> kKeyNames = {"length_m", "turn_deg", "density", "narrowest_m", "team_size",
                                                       "spacing_m"};
constexpr std::array<std::string_view, kFieldCount> kFieldNames = {"formation", "reference", "spacing_m",
                                                                   "dead_zone_m", "controlled_zone_m"};
constexpr std::array<std::string_view, 12> kKeywords = {"rule", "when", "recommend", "because", "and", "or",
                                                        "not",  "is",   "min",       "max",     "true", "false"};

bool is_keyword(std::string_view word) {
  for (auto k : kKeywords)
    if (k == word) return true;
  return false;
}

enum class Type { number, condition };

// A parse error: reported, and the rule is given up at the next `rule`.
struct Failed {};

class Parser {
 public:
  Parser(const std::vector<RuleToken>& tokens, std::string_view file, RuleBase* out, support::Diagnostics& diags)
      : t_(tokens), file_(file), out_(out), diags_(diags) {}

  // `words_ok`: the lexer found no error (an empty rule base is only reported then).
  bool parse(bool words_ok) {
    bool ok = true;
    std::map<std::string, std::pair<int, int>, std::less<>> names;
    while (peek().kind != RuleToken::Kind::end) {
      try {
        Rule rule = parse_rule();
        if (const auto it = names.find(rule.name); it != names.end()) {
          report(kinds::duplicate_rule, rule.line, rule_name_column_, "rule '" + rule.name + "' is defined again");
          report(kinds::first_defined, it->second.first, it->second.second, "first defined here");
          ok = false;
          continue;
        }
        names.emplace(rule.name, std::make_pair(rule.line, rule_name_column_));
        out_->rules.push_back(std::move(rule));
      } catch (const Failed&) {
        ok = false;
        depth_ = 0;
        // On at the next rule.
        if (peek().kind != RuleToken::Kind::end) ++pos_;
        while (peek().kind != RuleToken::Kind::end && !is_name("rule")) ++pos_;
      }
    }
    if (ok && words_ok && out_->rules.empty()) {
      report(kinds::no_rules, 1, 1, "the rule base has no rule: write one as 'rule NAME: [when CONDITION] recommend "
                                    "FIELD VALUE, ... because \"WHY\"'");
      ok = false;
    }
    return ok;
  }

 private:
  const RuleToken& peek(std::size_t ahead = 0) const {
    return t_[std::min(pos_ + ahead, t_.size() - 1)];
  }
  const RuleToken& take() {
    const RuleToken& t = peek();
    if (t.kind != RuleToken::Kind::end) ++pos_;
    return t;
  }
  bool is_name(std::string_view word) const {
    return peek().kind == RuleToken::Kind::name && peek().text == word;
  }
  bool is_punct(std::string_view p) const { return peek().kind == RuleToken::Kind::punct && peek().text == p; }

  void report(const support::DiagnosticKindId& kind, int line, int column, std::string message) {
    diags_.report(kind, {file_, line, column}, std::move(message));
  }
  [[noreturn]] void fail(const support::DiagnosticKindId& kind, const RuleToken& at, std::string message) {
    report(kind, at.line, at.column, std::move(message));
    throw Failed{};
  }
  static std::string shown(const RuleToken& t) {
    switch (t.kind) {
      case RuleToken::Kind::end: return "the end of the file";
      case RuleToken::Kind::string: return "a text \"" + support::shortened(t.text) + "\"";
      default: return "'" + support::shortened(t.text) + "'";
    }
  }

  Rule parse_rule() {
    Rule rule;
    if (!is_name("rule"))
      fail(kinds::expected_rule, peek(), "expected 'rule NAME:', found " + shown(peek()));
    rule.line = peek().line;
    rule.column = peek().column;
    take();
    const RuleToken& name = peek();
    if (name.kind != RuleToken::Kind::name || is_keyword(name.text))
      fail(kinds::expected_rule_name, name, "'rule' needs a name, found " + shown(name));
    rule.name = name.text;
    rule_name_column_ = name.column;
    take();
    if (!is_punct(":")) fail(kinds::expected_colon, peek(), "expected ':' after rule '" + rule.name + "', found " + shown(peek()));
    take();
    if (is_name("when")) {
      take();
      const auto [index, type] = expression();
      require(type, Type::condition, index, "'when' needs a condition");
      rule.when = index;
    }
    if (!is_name("recommend"))
      fail(kinds::expected_recommend, peek(),
           std::string(rule.when < 0 ? "expected 'when' or 'recommend'" : "expected 'recommend' after the condition") +
               ", found " + shown(peek()));
    take();
    bool given[kFieldCount] = {};
    do {
      Recommendation r = recommendation();
      if (given[static_cast<int>(r.field)])
        fail(kinds::field_given_twice, t_[pos_ - 1], "rule '" + rule.name + "' recommends " +
                                                         std::string(to_string(r.field)) + " twice");
      given[static_cast<int>(r.field)] = true;
      rule.recommendations.push_back(r);
    } while (is_punct(",") && (take(), true));
    if (!is_name("because"))
      fail(kinds::expected_because, peek(),
           "expected ',' and another recommendation, or 'because \"WHY\"', found " + shown(peek()));
    take();
    if (peek().kind != RuleToken::Kind::string)
      fail(kinds::expected_because, peek(), "'because' needs the reason as a text in quotes, found " + shown(peek()));
    rule.because = take().text;
    return rule;
  }

  Recommendation recommendation() {
    const RuleToken& f = peek();
    Recommendation r;
    r.line = f.line;
    r.column = f.column;
    int field = -1;
    if (f.kind == RuleToken::Kind::name)
      for (int k = 0; k < kFieldCount; ++k)
        if (kFieldNames[static_cast<std::size_t>(k)] == f.text) field = k;
    if (field < 0)
      fail(kinds::expected_field, f,
           "expected formation, reference, spacing_m, dead_zone_m or controlled_zone_m, found " + shown(f));
    take();
    r.field = static_cast<Field>(field);
    const RuleToken& v = peek();
    if (r.field == Field::formation) {
      const auto shape = v.kind == RuleToken::Kind::name ? runtime::parse_formation_shape(v.text) : std::nullopt;
      if (!shape)
        fail(kinds::unknown_formation, v,
             "unknown formation " + shown(v) + ": expected line, line-left, line-right, column, diamond, wedge, "
                                               "wedge-left, wedge-right, sweep or none");
      r.shape = *shape;
      take();
    } else if (r.field == Field::reference) {
      const auto ref = v.kind == RuleToken::Kind::name ? runtime::parse_formation_reference(v.text) : std::nullopt;
      if (!ref) fail(kinds::unknown_reference, v, "unknown reference " + shown(v) + ": expected unit-center, leader or neighbor");
      r.reference = *ref;
      take();
    } else {
      const auto [index, type] = expression();
      require(type, Type::number, index, std::string(to_string(r.field)) + " needs a number");
      r.value = index;
    }
    return r;
  }

  void require(Type got, Type wanted, int index, const std::string& what) {
    if (got == wanted) return;
    const Expr& e = out_->exprs[static_cast<std::size_t>(index)];
    report(kinds::type_mismatch, e.line, e.column,
           what + ", found " + (got == Type::number ? "a number" : "a condition"));
    throw Failed{};
  }

  // Adds a node; a tree higher than kMaxHeight is refused, so that evaluating it
  // cannot run out of stack (a chain of '+' nests without parentheses).
  static constexpr int kMaxHeight = 256;
  int add(Expr e) {
    int height = 1;
    for (const int child : {e.lhs, e.rhs})
      if (child >= 0) height = std::max(height, heights_[static_cast<std::size_t>(child)] + 1);
    if (height > kMaxHeight) {
      report(kinds::nested_too_deep, e.line, e.column,
             "this expression is more than " + std::to_string(kMaxHeight) + " operations deep");
      throw Failed{};
    }
    out_->exprs.push_back(e);
    heights_.push_back(height);
    return static_cast<int>(out_->exprs.size()) - 1;
  }
  Expr at(const RuleToken& t, Expr::Op op) const {
    Expr e;
    e.op = op;
    e.line = t.line;
    e.column = t.column;
    return e;
  }

  using Typed = std::pair<int, Type>;

  // How deep expressions may nest: each '(', not, unary '-', min and max is a level.
  static constexpr int kMaxDepth = 64;
  struct Nested {
    Nested(Parser& p, const RuleToken& at) : p_(p) {
      if (++p_.depth_ > kMaxDepth)
        p_.fail(kinds::nested_too_deep, at, "this expression is nested more than " + std::to_string(kMaxDepth) + " deep");
    }
    ~Nested() { --p_.depth_; }
    Nested(const Nested&) = delete;
    Nested& operator=(const Nested&) = delete;
    Parser& p_;
  };

  Typed expression() { return logical(); }

  // or, and: conditions only.
  Typed logical(int level = 0) {
    if (level == 2) return negation();
    const std::string_view word = level == 0 ? "or" : "and";
    Typed left = logical(level + 1);
    while (is_name(word)) {
      const RuleToken& op = take();
      require(left.second, Type::condition, left.first, "'" + std::string(word) + "' joins conditions");
      const Typed right = logical(level + 1);
      require(right.second, Type::condition, right.first, "'" + std::string(word) + "' joins conditions");
      Expr e = at(op, level == 0 ? Expr::Op::logical_or : Expr::Op::logical_and);
      const Expr& l = out_->exprs[static_cast<std::size_t>(left.first)];
      e.line = l.line;
      e.column = l.column;
      e.lhs = left.first;
      e.rhs = right.first;
      left = {add(e), Type::condition};
    }
    return left;
  }

  Typed negation() {
    if (!is_name("not")) return comparison();
    const RuleToken& op = take();
    const Nested nested(*this, op);
    const Typed inner = negation();
    require(inner.second, Type::condition, inner.first, "'not' takes a condition");
    Expr e = at(op, Expr::Op::logical_not);
    e.lhs = inner.first;
    return {add(e), Type::condition};
  }

  Typed comparison() {
    if (is_name("architecture")) {
      const RuleToken& a = take();
      if (!is_name("is"))
        fail(kinds::type_mismatch, peek(),
             "'architecture' is a name, not a number: compare it as 'architecture is aura' (or ugv), found " +
                 shown(peek()));
      take();
      Expr e = at(a, Expr::Op::architecture_is);
      if (is_name("not")) {
        take();
        e.negated = true;
      }
      const RuleToken& v = peek();
      if (v.kind == RuleToken::Kind::name && v.text == "aura") e.architecture = Architecture::aura;
      else if (v.kind == RuleToken::Kind::name && v.text == "ugv") e.architecture = Architecture::ugv;
      else fail(kinds::unknown_architecture, v, "unknown architecture " + shown(v) + ": expected aura or ugv");
      take();
      return {add(e), Type::condition};
    }
    Typed left = sum();
    static constexpr std::pair<std::string_view, Expr::Op> kOps[] = {
        {"<", Expr::Op::less},     {"<=", Expr::Op::less_equal}, {">", Expr::Op::greater},
        {">=", Expr::Op::greater_equal}, {"==", Expr::Op::equal}, {"!=", Expr::Op::not_equal}};
    for (const auto& [text, op] : kOps) {
      if (!is_punct(text)) continue;
      take();
      require(left.second, Type::number, left.first, "'" + std::string(text) + "' compares numbers");
      const Typed right = sum();
      require(right.second, Type::number, right.first, "'" + std::string(text) + "' compares numbers");
      Expr e = out_->exprs[static_cast<std::size_t>(left.first)];
      e.op = op;
      e.lhs = left.first;
      e.rhs = right.first;
      return {add(e), Type::condition};
    }
    return left;
  }

  Typed binary(Typed left, const std::string& what, Expr::Op op, Typed (Parser::*next)()) {
    require(left.second, Type::number, left.first, what);
    const Typed right = (this->*next)();
    require(right.second, Type::number, right.first, what);
    Expr e = out_->exprs[static_cast<std::size_t>(left.first)];
    e.op = op;
    e.lhs = left.first;
    e.rhs = right.first;
    return {add(e), Type::number};
  }

  Typed sum() {
    Typed left = product();
    while (is_punct("+") || is_punct("-")) {
      const std::string op = take().text;
      left = binary(left, "'" + op + "' takes numbers", op == "+" ? Expr::Op::add : Expr::Op::subtract,
                    &Parser::product);
    }
    return left;
  }

  Typed product() {
    Typed left = unary();
    while (is_punct("*") || is_punct("/")) {
      const std::string op = take().text;
      left = binary(left, "'" + op + "' takes numbers", op == "*" ? Expr::Op::multiply : Expr::Op::divide,
                    &Parser::unary);
    }
    return left;
  }

  Typed unary() {
    if (!is_punct("-")) return primary();
    const RuleToken& op = take();
    const Nested nested(*this, op);
    const Typed inner = unary();
    require(inner.second, Type::number, inner.first, "'-' takes a number");
    Expr e = at(op, Expr::Op::negate);
    e.lhs = inner.first;
    return {add(e), Type::number};
  }

  void expect_punct(std::string_view p, const std::string& context) {
    if (!is_punct(p)) fail(kinds::expected_punctuation, peek(), "expected '" + std::string(p) + "' " + context + ", found " + shown(peek()));
    take();
  }

  Typed primary() {
    const RuleToken& t = peek();
    if (t.kind == RuleToken::Kind::number) {
      Expr e = at(t, Expr::Op::number);
      e.number = t.number;
      take();
      return {add(e), Type::number};
    }
    if (t.kind == RuleToken::Kind::punct && t.text == "(") {
      const Nested nested(*this, t);
      take();
      const Typed inner = expression();
      expect_punct(")", "to close the '(' at " + std::to_string(t.line) + ":" + std::to_string(t.column));
      return inner;
    }
    if (t.kind == RuleToken::Kind::name && (t.text == "true" || t.text == "false")) {
      Expr e = at(t, Expr::Op::boolean);
      e.number = t.text == "true" ? 1.0 : 0.0;
      take();
      return {add(e), Type::condition};
    }
    if (t.kind == RuleToken::Kind::name && (t.text == "min" || t.text == "max")) {
      const std::string name = t.text;
      Expr e = at(t, name == "min" ? Expr::Op::min : Expr::Op::max);
      const Nested nested(*this, t);
      take();
      expect_punct("(", "after '" + name + "'");
      const Typed a = expression();
      require(a.second, Type::number, a.first, "'" + name + "' takes numbers");
      expect_punct(",", "between the two numbers of '" + name + "'");
      const Typed b = expression();
      require(b.second, Type::number, b.first, "'" + name + "' takes numbers");
      expect_punct(")", "to close '" + name + "('");
      e.lhs = a.first;
      e.rhs = b.first;
      return {add(e), Type::number};
    }
    if (t.kind == RuleToken::Kind::name && !is_keyword(t.text)) {
      Key key;
      if (t.text == "architecture")
        fail(kinds::type_mismatch, t, "'architecture' is a name, not a number: compare it as 'architecture is aura' (or ugv)");
      if (!parse_key(t.text, &key))
        fail(kinds::unknown_key, t,
             "unknown key '" + support::shortened(t.text) +
                 "': expected length_m, turn_deg, density, narrowest_m, team_size, spacing_m or architecture");
      Expr e = at(t, Expr::Op::key);
      e.key = key;
      take();
      return {add(e), Type::number};
    }
    fail(kinds::expected_expression, t, "expected a number, a key, min, max, not, true, false or '(', found " + shown(t));
  }

  const std::vector<RuleToken>& t_;
  std::size_t pos_ = 0;
  std::string_view file_;
  RuleBase* out_;
  support::Diagnostics& diags_;
  int rule_name_column_ = 1;
  int depth_ = 0;
  std::vector<int> heights_;  // by node, as RuleBase::exprs
};

}  // namespace

bool parse_key(std::string_view name, Key* out) {
  for (std::size_t k = 0; k < kKeyNames.size(); ++k)
    if (kKeyNames[k] == name) {
      *out = static_cast<Key>(k);
      return true;
    }
  return false;
}

std::string_view to_string(Key key) { return kKeyNames[static_cast<std::size_t>(key)]; }
std::string_view to_string(Field field) { return kFieldNames[static_cast<std::size_t>(field)]; }
std::string_view to_string(Architecture architecture) { return architecture == Architecture::ugv ? "ugv" : "aura"; }

bool parse_rule_base(std::string_view text, std::string_view file, RuleBase* out, support::Diagnostics& diags) {
  diags.add_source(file, text);
  *out = RuleBase{};
  out->file = std::string(file);
  std::vector<RuleToken> tokens;
  const bool words = lex_rules(text, file, &tokens, diags);
  Parser parser(tokens, file, out, diags);
  const bool grammar = parser.parse(words);
  return words && grammar;
}

bool load_rule_base(const std::string& path, RuleBase* out, support::Diagnostics& diags, bool* unreadable) {
  std::string text, reason;
  const bool read = support::read_file(path, &text, &reason);
  if (unreadable != nullptr) *unreadable = !read;
  if (!read) {
    *out = RuleBase{};
    out->file = path;
    diags.report(kinds::cannot_read_rules, {path, 1, 1}, "cannot read '" + path + "': " + reason);
    return false;
  }
  return parse_rule_base(text, path, out, diags);
}

}  // namespace cohort::mlab::advise
