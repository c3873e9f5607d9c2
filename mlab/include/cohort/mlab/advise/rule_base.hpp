#pragma once
/// The Formation Expert's rule base (report, section 2.5): a text file users edit, with
/// rules that say which formation, reference, spacing and maintain-formation zones suit
/// a leg of a mission, and why. The language is in docs/advise.md:
///
///   rule narrow_passage:
///     when narrowest_m < 3 * spacing_m and team_size >= 2
///     recommend formation column, reference unit-center, spacing_m min(spacing_m, narrowest_m / 3)
///     because "a column is one robot wide"
///
/// Rules are tried in file order; each recommended field comes from the first rule
/// whose condition holds on the leg and that recommends it (advice.hpp).

#include "cohort/runtime/formation/shape.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::support {
class Diagnostics;
}

namespace cohort::mlab::advise {

/// What a rule can ask of a leg (leg.hpp's LegFacts).
enum class Key : std::uint8_t {
  length_m,     ///< The leg's length.
  turn_deg,     ///< The largest turn on the leg and at its end, degrees, 0..180.
  density,      ///< Percent of the leg's corridor covered by obstacles.
  narrowest_m,  ///< The narrowest passage along the leg.
  team_size,    ///< The unit's robots.
  spacing_m,    ///< The unit's formation spacing now (its robots' formation_spacing).
};

/// The key named `name` (exact, snake_case), or false.
bool parse_key(std::string_view name, Key* out);
/// The key's name as written in rules.
std::string_view to_string(Key key);

/// Which robots a unit has: the architecture their configuration is bound to.
enum class Architecture : std::uint8_t {
  aura,  ///< Motor schemas summed by gain: the scouts and every holonomic robot.
  ugv,   ///< Steering and speed votes: a NEW-ROBOT with robot_type = HUMMER.
};
/// "aura" or "ugv", as rules write it.
std::string_view to_string(Architecture architecture);

/// One node of an expression; the rule base keeps them all in one array.
struct Expr {
  enum class Op : std::uint8_t {
    number, key, boolean, architecture_is,  // leaves
    negate, logical_not,                    // unary: lhs
    add, subtract, multiply, divide, min, max,
    less, less_equal, greater, greater_equal, equal, not_equal,
    logical_and, logical_or,
  };
  Op op = Op::number;
  double number = 0.0;                            ///< Op::number; Op::boolean (0 or 1).
  Key key = Key::length_m;                        ///< Op::key.
  Architecture architecture = Architecture::aura; ///< Op::architecture_is.
  bool negated = false;                           ///< Op::architecture_is: `is not`.
  int lhs = -1, rhs = -1;                         ///< Indices into RuleBase::exprs.
  int line = 1, column = 1;                       ///< Where it starts.
};

/// What a rule can recommend.
enum class Field : std::uint8_t { formation, reference, spacing_m, dead_zone_m, controlled_zone_m };
/// How many fields there are (the size of arrays indexed by Field).
inline constexpr int kFieldCount = 5;
/// The field's name as rules write it ("spacing_m").
std::string_view to_string(Field field);

/// One `field value` of a rule's recommend list.
struct Recommendation {
  Field field = Field::formation;
  runtime::FormationShape shape = runtime::FormationShape::none;              ///< Field::formation.
  runtime::FormationReference reference = runtime::FormationReference::unit_center;  ///< Field::reference.
  int value = -1;  ///< The numeric fields: an index into RuleBase::exprs.
  int line = 1, column = 1;
};

/// One `rule NAME: [when ...] recommend ... because "..."`.
struct Rule {
  std::string name;
  int when = -1;  ///< An index into RuleBase::exprs; -1: the rule always holds.
  std::vector<Recommendation> recommendations;  ///< In the order written, each field at most once.
  std::string because;  ///< Without its quotes.
  int line = 1, column = 1;  ///< The `rule` keyword.
};

/// A whole rule file: its rules and the expression nodes they point into.
struct RuleBase {
  std::string file;
  std::vector<Rule> rules;  ///< In file order.
  std::vector<Expr> exprs;
};

/// Parses a rule base's `text`, named `file` in diagnostics (file:line:col, the line
/// and a caret). Reads every rule, reporting each rule's first error and going on at
/// the next `rule`; names, keys and types are checked here. False when anything was an
/// error; `*out` holds the rules that parsed.
bool parse_rule_base(std::string_view text, std::string_view file, RuleBase* out, support::Diagnostics& diags);

/// Reads the file at `path` and parses it. False when it has errors or cannot be read
/// (a cannot_read_rules error at `path:1:1`, and `*unreadable` set when given).
bool load_rule_base(const std::string& path, RuleBase* out, support::Diagnostics& diags, bool* unreadable = nullptr);

/// The value of expression `index` (a condition: 1 or 0) on a leg with these key
/// values (by Key) and architecture. Division by zero gives an infinity, as in C++.
double evaluate(const RuleBase& base, int index, const double (&keys)[6], Architecture architecture);

}  // namespace cohort::mlab::advise
