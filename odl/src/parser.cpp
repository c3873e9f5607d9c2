#include "cohort/odl/parser.hpp"

#include "cohort/odl/diagnostic_kinds.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/parse_number.hpp"
#include "cohort/support/quote.hpp"
#include "cohort/support/text.hpp"
#include "lexer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cohort::odl {
namespace {

// How a control measure's numbers are laid out after its keyword (and name).
enum class Shape : std::uint8_t { fixed, list };   // Exactly `points` points, or at least `points`.
enum class Size : std::uint8_t { none, optional, required };  // A trailing radius or width.
enum class Words : std::uint8_t { none, colour, mobility_colour };  // Words after the numbers.
enum class Naming : std::uint8_t { none, required, optional };  // A name before the numbers.

struct Spec {
  std::string_view keyword;
  MeasureKind kind;
  Naming named;
  Shape shape;
  int points;
  Size size;
  std::string_view size_name;
  Words words;
  std::string_view syntax;
};

// Every control measure. An odd count of numbers ends in the size where the kind
// takes one, so "PP Charlie 50 400" has no radius and "PP Charlie 50 400 4" has 4.
constexpr std::array<Spec, 19> kSpecs{{
    {"PP", MeasureKind::pp, Naming::required, Shape::fixed, 1, Size::optional, "radius", Words::none, "PP name x y [radius]"},
    {"OBSTACLE", MeasureKind::obstacle, Naming::none, Shape::fixed, 1, Size::required, "radius", Words::none,
     "OBSTACLE x y radius"},
    {"BOUNDARY", MeasureKind::boundary, Naming::required, Shape::list, 2, Size::none, "", Words::none,
     "BOUNDARY name x1 y1 x2 y2 ..."},
    {"AA", MeasureKind::aa, Naming::required, Shape::list, 1, Size::none, "", Words::none, "AA name x1 y1 ..."},
    {"BP", MeasureKind::bp, Naming::required, Shape::list, 1, Size::optional, "radius", Words::none,
     "BP name x1 y1 ... [radius]"},
    {"OBJ", MeasureKind::obj, Naming::required, Shape::list, 1, Size::optional, "radius", Words::none,
     "OBJ name x1 y1 ... [radius]"},
    {"ATK", MeasureKind::atk, Naming::required, Shape::list, 1, Size::optional, "radius", Words::none,
     "ATK name x1 y1 ... [radius]"},
    {"AXIS", MeasureKind::axis, Naming::required, Shape::list, 2, Size::optional, "width", Words::none,
     "AXIS name x1 y1 x2 y2 ... [width]"},
    {"GAP", MeasureKind::gap, Naming::required, Shape::fixed, 2, Size::optional, "width", Words::none,
     "GAP name x1 y1 x2 y2 [width]"},
    {"PL", MeasureKind::pl, Naming::required, Shape::list, 2, Size::none, "", Words::none, "PL name x1 y1 x2 y2 ..."},
    {"LDLC", MeasureKind::ldlc, Naming::required, Shape::list, 2, Size::none, "", Words::none, "LDLC name x1 y1 x2 y2 ..."},
    {"SP", MeasureKind::sp, Naming::required, Shape::list, 1, Size::none, "", Words::none, "SP name x1 y1 ..."},
    {"ATTRACTOR", MeasureKind::attractor, Naming::none, Shape::fixed, 1, Size::required, "radius", Words::colour,
     "ATTRACTOR x y radius [colour]"},
    {"BASKET", MeasureKind::basket, Naming::none, Shape::fixed, 1, Size::required, "radius", Words::colour,
     "BASKET x y radius [colour]"},
    {"OBJECT", MeasureKind::object, Naming::none, Shape::fixed, 1, Size::required, "radius", Words::mobility_colour,
     "OBJECT x y radius FIXED|MOVABLE|CONTAINER colour"},
    {"WALL", MeasureKind::wall, Naming::optional, Shape::list, 2, Size::none, "", Words::none,
     "WALL [name] x1 y1 x2 y2 ..."},
    {"ROOM", MeasureKind::room, Naming::required, Shape::list, 3, Size::none, "", Words::none,
     "ROOM name x1 y1 x2 y2 x3 y3 ..."},
    {"DOOR", MeasureKind::door, Naming::required, Shape::fixed, 2, Size::none, "", Words::none, "DOOR name x1 y1 x2 y2"},
    {"HALLWAY", MeasureKind::hallway, Naming::required, Shape::list, 2, Size::required, "width", Words::none,
     "HALLWAY name x1 y1 x2 y2 ... width"},
}};

constexpr std::array<std::string_view, 8> kHeaderKeywords{"SCENARIO", "SITE",      "ORIGIN",    "MISSION-AREA",
                                                          "HEADING",  "HEIGHTMAP", "LOAD-MAP", "CONTROL"};

constexpr std::string_view kOriginSyntax = "ORIGIN x y, or ORIGIN UTM LAT lat LON lon";
constexpr std::string_view kHeadingSyntax = "HEADING degrees";
constexpr std::string_view kHeightmapSyntax = "HEIGHTMAP file.hm size_x size_y size_z scale";
constexpr std::string_view kCenterlineSyntax = "HALLWAY name CENTERLINE x1 y1 x2 y2 WIDTH w [EXTENTS x y x y x y x y]";

const Spec* find_spec(std::string_view word) {
  for (const auto& s : kSpecs)
    if (support::same_text_ignoring_case(s.keyword, word)) return &s;
  return nullptr;
}

bool is_keyword(std::string_view word) {
  if (find_spec(word) != nullptr) return true;
  return std::any_of(kHeaderKeywords.begin(), kHeaderKeywords.end(),
                     [&](std::string_view k) { return support::same_text_ignoring_case(k, word); });
}

// A token as written, quoted for a message: 'FOO', '"Robot Lab"', ':'.
std::string quoted(const Token& t) {
  if (t.type == TokenType::quoted) return "'\"" + support::shortened(t.text) + (t.unterminated ? "'" : "\"'");
  return "'" + support::shortened(t.text) + "'";
}

struct Number {
  double value = 0.0;
  const Token* token = nullptr;
};

// Where the text stands in its file and how many errors it may report: a whole
// overlay starts at 1:1 with kMaxErrors; statements inside another file (CMDL) start
// where they stand there, with the measures already open.
struct Placement {
  int line = 1;
  int column = 1;
  int max_errors = kMaxErrors;
  bool embedded = false;
};

class Parser {
 public:
  Parser(std::string_view text, std::string_view file, Overlay& out, support::Diagnostics& diags,
         const Placement& at = {})
      : tokens_(tokenize(text)), file_(file), out_(out), diags_(diags), max_errors_(at.max_errors) {
    if (at.line != 1 || at.column != 1) {
      for (Token& t : tokens_) {
        if (t.line == 1) t.column += at.column - 1;
        t.line += at.line - 1;
      }
    }
    if (at.embedded) control_line_ = at.line;
  }

  bool run() {
    while (peek().type != TokenType::end && !stopped_) statement();
    return errors_ == 0;
  }

  int errors() const { return errors_; }
  bool stopped() const { return stopped_; }

 private:
  // --- tokens ---------------------------------------------------------------------
  const Token& peek() const { return tokens_[pos_]; }

  // Moves past the next token; an unterminated quoted name is reported here, once.
  const Token& advance() {
    const Token& t = tokens_[pos_];
    if (t.type != TokenType::end) ++pos_;
    if (t.unterminated)
      error_at(kinds::unterminated_quote, t, "unterminated quoted name: the closing '\"' is missing on this line");
    return t;
  }

  static bool is_number(const Token& t) { return t.type == TokenType::word && support::looks_numeric(t.text); }

  // A statement runs on over following lines until a line starts with something
  // other than a number: numbers continue a point list, anything else starts anew.
  bool in_statement() const {
    const Token& t = peek();
    return t.type != TokenType::end && !(t.first_on_line && !is_number(t));
  }

  void resync() {
    while (in_statement()) advance();
  }

  // --- diagnostics ----------------------------------------------------------------
  void report(const support::DiagnosticKindId& kind, int line, int column, std::string message) {
    if (stopped_) return;
    if (kind.severity == support::Severity::error) {
      if (errors_ >= max_errors_) {
        diags_.report(kinds::too_many_errors, {file_, line, column}, "too many errors, stopping here");
        stopped_ = true;
        return;
      }
      ++errors_;
    }
    diags_.report(kind, {file_, line, column}, std::move(message));
  }
  void error_at(const support::DiagnosticKindId& kind, const Token& t, std::string message) {
    report(kind, t.line, t.column, std::move(message));
  }
  // Just after `t`: where something missing should have been.
  void error_after(const support::DiagnosticKindId& kind, const Token& t, std::string message) {
    report(kind, t.line, t.column + t.length, std::move(message));
  }
  // About a token not yet moved past: an unterminated one is reported when it is
  // moved past, which says more than a complaint about its place.
  void complain_about(const support::DiagnosticKindId& kind, const Token& t, std::string message) {
    if (!t.unterminated) error_at(kind, t, std::move(message));
  }

  // --- statements -----------------------------------------------------------------
  void statement() {
    const Token& t = peek();
    if (t.type != TokenType::word || is_number(t)) {
      complain_about(kinds::expected_statement, t, "expected a statement keyword, found " + quoted(t));
      advance();
      resync();
      return;
    }
    if (support::same_text_ignoring_case(t.text, "SCENARIO")) {
      header_name(&out_.scenario, &scenario_line_);
    } else if (support::same_text_ignoring_case(t.text, "SITE")) {
      header_name(&out_.site, &site_line_);
    } else if (support::same_text_ignoring_case(t.text, "LOAD-MAP")) {
      std::string map;
      if (header_name(&map, nullptr)) out_.maps.push_back(std::move(map));
    } else if (support::same_text_ignoring_case(t.text, "ORIGIN")) {
      origin();
    } else if (support::same_text_ignoring_case(t.text, "MISSION-AREA")) {
      mission_area();
    } else if (support::same_text_ignoring_case(t.text, "HEADING")) {
      heading();
    } else if (support::same_text_ignoring_case(t.text, "HEIGHTMAP")) {
      heightmap();
    } else if (support::same_text_ignoring_case(t.text, "CONTROL")) {
      control_measures();
    } else if (const Spec* spec = find_spec(t.text)) {
      measure(*spec);
    } else {
      error_at(kinds::unknown_statement, t, "unknown statement '" + support::shortened(t.text) + "'");
      advance();
      resync();
    }
  }

  std::string keyword_of(const Token& t) const { return support::upper_text(t.text); }

  void header_placement(const Token& keyword) {
    if (control_line_ != 0)
      error_at(kinds::header_after_control_measures, keyword,
               "'" + keyword_of(keyword) + "' must come before 'CONTROL MEASURES:' (line " +
                   std::to_string(control_line_) + ")");
  }

  bool repeated(const Token& keyword, int* first_line) {
    if (*first_line != 0) {
      error_at(kinds::repeated_header, keyword,
               "'" + keyword_of(keyword) + "' is given twice (first at line " + std::to_string(*first_line) + ")");
      return true;
    }
    *first_line = keyword.line;
    return false;
  }

  // The end of a statement: anything left on its lines is an error.
  // `name` is the statement's name token when it was the last thing read.
  bool finish(std::string_view keyword, const Token* name) {
    if (!in_statement()) return true;
    const Token& t = peek();
    if (t.type == TokenType::word && is_keyword(t.text)) {
      complain_about(kinds::keyword_mid_line, t, "'" + keyword_of(t) + "' must start a new line");
    } else if (name != nullptr && name->type == TokenType::word &&
               (t.type == TokenType::word || t.type == TokenType::quoted)) {
      // A bare name and then a word: most likely a name with a blank in it.
      complain_about(
          kinds::unexpected_token, t,
          "unexpected " + quoted(t) + " after the name " + quoted(*name) + ": a name with spaces must be quoted");
    } else {
      complain_about(kinds::unexpected_token, t,
                     "unexpected " + quoted(t) + " in the " + std::string(keyword) + " statement");
    }
    resync();
    return false;
  }

  // SCENARIO "name", SITE "name", LOAD-MAP "file". `first_line` is null for a
  // statement that may repeat.
  bool header_name(std::string* target, int* first_line) {
    const Token& keyword = advance();
    const std::string k = keyword_of(keyword);
    header_placement(keyword);
    if (!in_statement() || peek().type == TokenType::colon || is_number(peek())) {
      const std::string message = k + " needs a name (quoted when it has spaces): " + k + " \"...\"";
      if (in_statement()) {
        complain_about(kinds::missing_name, peek(), message);
      } else {
        error_after(kinds::missing_name, keyword, message);
      }
      resync();
      return false;
    }
    const Token& name = advance();
    if (name.unterminated) {
      resync();
      return false;
    }
    if (!finish(k, &name)) return false;
    if (first_line != nullptr && repeated(keyword, first_line)) return false;
    *target = std::string(name.text);
    return true;
  }

  // Reads the numbers that follow, over continuation lines. False (each reported)
  // when one is malformed.
  bool read_numbers(std::vector<Number>* numbers) {
    bool ok = true;
    while (in_statement() && is_number(peek())) {
      const Token& t = advance();
      double v = 0.0;
      if (!support::parse_finite_number(t.text, &v)) {
        error_at(kinds::bad_number, t, "bad number '" + support::shortened(t.text) + "'");
        ok = false;
        continue;
      }
      numbers->push_back({v, &t});
    }
    return ok;
  }

  static bool is_word(const Token& t, std::string_view word) {
    return t.type == TokenType::word && support::same_text_ignoring_case(t.text, word);
  }

  // The two numbers of ORIGIN x y and MISSION-AREA width height (read, the statement
  // finished); false (reported) when they are not two, or not positive where `positive`.
  bool pair(const Token& keyword, const std::string& syntax, bool positive, const std::vector<Number>& n) {
    const std::string k = keyword_of(keyword);
    if (n.empty()) {
      error_after(kinds::missing_coordinates, keyword, k + " needs coordinates: " + syntax);
      return false;
    }
    if (n.size() == 1) {
      error_at(kinds::odd_point, *n[0].token, k + " has a point with only one number: " + syntax);
      return false;
    }
    if (n.size() > 2) {
      error_at(kinds::too_many_numbers, *n[2].token,
               "too many numbers for " + k + " (" + std::to_string(n.size()) + " given): " + syntax);
      return false;
    }
    if (positive) {
      for (std::size_t i = 0; i < 2; ++i) {
        if (n[i].value <= 0.0) {
          error_at(
              kinds::bad_size, *n[i].token,
              k + (i == 0 ? " width" : " height") + " must be positive, found " + support::shortened(n[i].token->text));
          return false;
        }
      }
    }
    return true;
  }

  // Reads the numbers of a statement and finishes it; false (reported) on a bad number
  // or anything left over.
  bool numbers_to_end(std::string_view statement, std::vector<Number>* n) {
    if (!read_numbers(n)) {
      resync();
      return false;
    }
    return finish(statement, nullptr);
  }

  // MISSION-AREA width height.
  void mission_area() {
    const Token& keyword = advance();
    header_placement(keyword);
    std::vector<Number> n;
    if (!numbers_to_end("MISSION-AREA", &n) || !pair(keyword, "MISSION-AREA width height", true, n)) return;
    if (repeated(keyword, &area_line_)) return;
    out_.mission_area = Vec2(n[0].value, n[1].value);
  }

  // ORIGIN x y, or ORIGIN UTM LAT lat LON lon. Given twice, the last one holds.
  void origin() {
    const Token& keyword = advance();
    header_placement(keyword);
    if (in_statement() && is_word(peek(), "UTM")) {
      const Token& utm = advance();
      const Token* after = &utm;
      const auto lat = word_and_number("ORIGIN UTM", "LAT", kOriginSyntax, &after);
      if (!lat) return;
      const auto lon = word_and_number("ORIGIN UTM", "LON", kOriginSyntax, &after);
      if (!lon || !finish("ORIGIN", nullptr)) return;
      if (std::abs(lat->value) > 90.0 || std::abs(lon->value) > 180.0) {
        const bool bad_lat = std::abs(lat->value) > 90.0;
        error_at(kinds::bad_angle, *(bad_lat ? lat : lon)->token,
                 std::string("ORIGIN UTM ") + (bad_lat ? "LAT must be within -90..90" : "LON must be within -180..180") +
                     ", found " + support::shortened((bad_lat ? lat : lon)->token->text));
        return;
      }
      origin_holds(keyword);
      out_.origin.reset();
      out_.utm_origin = GeoOrigin{lat->value, lon->value};
      report(kinds::not_carried_out, keyword.line, keyword.column,
             "ORIGIN UTM is not carried out: the world's frame is the overlay's own metres, with no place on the "
             "Earth");
      return;
    }
    std::vector<Number> n;
    if (!numbers_to_end("ORIGIN", &n) || !pair(keyword, std::string(kOriginSyntax), false, n)) return;
    origin_holds(keyword);
    out_.utm_origin.reset();
    out_.origin = Vec2(n[0].value, n[1].value);
  }

  // A second ORIGIN replaces the first, with a warning naming both lines.
  void origin_holds(const Token& keyword) {
    if (origin_line_ != 0)
      report(kinds::repeated_origin, keyword.line, keyword.column,
             "ORIGIN is given again: this one (line " + std::to_string(keyword.line) + ") holds, the one at line " +
                 std::to_string(origin_line_) + " is replaced");
    origin_line_ = keyword.line;
  }

  // `WORD number` inside a later form (ORIGIN UTM's LAT and LON, HALLWAY's WIDTH): the
  // number, or nothing (reported, the statement skipped). `*after` is the token read
  // last, where a missing word is reported; it moves past the number.
  std::optional<Number> word_and_number(const std::string& what, std::string_view word, std::string_view syntax,
                                        const Token** after) {
    if (!in_statement() || !is_word(peek(), word)) {
      const std::string message = what + " needs " + std::string(word) + " after " + quoted(**after) + ": " +
                                  std::string(syntax);
      if (in_statement()) {
        complain_about(kinds::missing_keyword, peek(), message);
      } else {
        error_after(kinds::missing_keyword, **after, message);
      }
      resync();
      return std::nullopt;
    }
    const Token& w = advance();
    std::vector<Number> n;
    if (!in_statement() || !is_number(peek())) {
      error_after(kinds::missing_number, w, what + " needs a number after " + std::string(word) + ": " +
                                                std::string(syntax));
      resync();
      return std::nullopt;
    }
    const Token& t = advance();
    double v = 0.0;
    if (!support::parse_finite_number(t.text, &v)) {
      error_at(kinds::bad_number, t, "bad number '" + support::shortened(t.text) + "'");
      resync();
      return std::nullopt;
    }
    *after = &t;
    return Number{v, &t};
  }

  // HEADING degrees.
  void heading() {
    const Token& keyword = advance();
    header_placement(keyword);
    std::vector<Number> n;
    if (!numbers_to_end("HEADING", &n)) return;
    if (n.empty()) {
      error_after(kinds::missing_number, keyword, "HEADING needs its angle in degrees: " + std::string(kHeadingSyntax));
      return;
    }
    if (n.size() > 1) {
      error_at(kinds::too_many_numbers, *n[1].token,
               "too many numbers for HEADING (" + std::to_string(n.size()) + " given): " + std::string(kHeadingSyntax));
      return;
    }
    if (repeated(keyword, &heading_line_)) return;
    out_.heading_deg = n[0].value;
  }

  // HEIGHTMAP file size_x size_y size_z scale. The file is read by load_heightmap.
  void heightmap() {
    const Token& keyword = advance();
    header_placement(keyword);
    if (!in_statement() || peek().type == TokenType::colon || is_number(peek())) {
      const std::string message = "HEIGHTMAP needs a file name: " + std::string(kHeightmapSyntax);
      if (in_statement()) {
        complain_about(kinds::missing_name, peek(), message);
      } else {
        error_after(kinds::missing_name, keyword, message);
      }
      resync();
      return;
    }
    const Token& file = advance();
    if (file.unterminated) {
      resync();
      return;
    }
    std::vector<Number> n;
    if (!read_numbers(&n)) {
      resync();
      return;
    }
    if (!finish("HEIGHTMAP", n.empty() ? &file : nullptr)) return;
    if (n.size() < 4) {
      error_after(kinds::missing_number, n.empty() ? file : *n.back().token,
                  "HEIGHTMAP needs 4 numbers after its file, found " + std::to_string(n.size()) + ": " +
                      std::string(kHeightmapSyntax));
      return;
    }
    if (n.size() > 4) {
      error_at(kinds::too_many_numbers, *n[4].token,
               "too many numbers for HEIGHTMAP (" + std::to_string(n.size()) + " given): " +
                   std::string(kHeightmapSyntax));
      return;
    }
    constexpr std::array<std::string_view, 4> kParts{"size_x", "size_y", "size_z", "scale"};
    for (std::size_t i = 0; i < 4; ++i) {
      if (n[i].value <= 0.0) {
        error_at(kinds::bad_size, *n[i].token,
                 "HEIGHTMAP " + std::string(kParts[i]) + " must be positive, found " +
                     support::shortened(n[i].token->text));
        return;
      }
    }
    if (repeated(keyword, &heightmap_line_)) return;
    Heightmap h;
    h.file = std::string(file.text);
    h.size_m = Vec2(n[0].value, n[1].value);
    h.size_z_m = n[2].value;
    h.scale = n[3].value;
    h.line = keyword.line;
    h.column = keyword.column;
    out_.heightmap = std::move(h);
  }

  // CONTROL MEASURES: (a space before the colon or not).
  void control_measures() {
    const Token& keyword = advance();
    bool ok = true;
    if (in_statement() && peek().type == TokenType::word && support::same_text_ignoring_case(peek().text, "MEASURES")) {
      const Token& measures = advance();
      if (in_statement() && peek().type == TokenType::colon) {
        advance();
      } else {
        error_after(kinds::bad_control_measures, measures, "expected 'CONTROL MEASURES:'; the ':' is missing");
        ok = false;
      }
    } else {
      error_after(kinds::bad_control_measures, keyword, "expected 'CONTROL MEASURES:'; 'MEASURES' is missing");
      ok = false;
    }
    if (!ok) {
      resync();
    } else if (!finish("CONTROL MEASURES:", nullptr)) {
      ok = false;
    }
    if (control_line_ != 0) {
      if (ok)
        error_at(kinds::repeated_header, keyword,
                 "'CONTROL MEASURES:' is given twice (first at line " + std::to_string(control_line_) + ")");
      return;
    }
    // Even a malformed one opens the measures, so that what follows is not also
    // reported as out of place.
    control_line_ = keyword.line;
  }

  // Lays the numbers out as points and a size; false (reported) when they do not fit.
  bool shape(const Spec& spec, const std::string& what, const Token& before, const std::vector<Number>& n,
             Measure* m) {
    const std::size_t count = n.size();
    const std::size_t fixed_count = 2 * static_cast<std::size_t>(spec.points);
    if (count == 0) {
      error_after(kinds::missing_coordinates, before, what + " needs coordinates: " + std::string(spec.syntax));
      return false;
    }
    const Token& last = *n.back().token;
    auto odd_point = [&] {
      error_at(kinds::odd_point, last,
               what + " has a point with only one number (" + std::to_string(count) +
                   (count == 1 ? " number" : " numbers") + " in all): " + std::string(spec.syntax));
      return false;
    };
    auto missing_size = [&] {
      error_after(kinds::missing_size, last,
                  what + " needs its " + std::string(spec.size_name) + " after the " +
                      (spec.shape == Shape::fixed ? "coordinates" : "points") + ": " + std::string(spec.syntax));
      return false;
    };
    bool has_size = false;
    if (spec.shape == Shape::fixed) {
      const std::size_t most = fixed_count + (spec.size == Size::none ? 0 : 1);
      if (count > most) {
        error_at(
            kinds::too_many_numbers, *n[most].token,
            "too many numbers for " + what + " (" + std::to_string(count) + " given): " + std::string(spec.syntax));
        return false;
      }
      if (count < fixed_count) {
        if (count % 2 == 1) return odd_point();
        error_after(kinds::too_few_points, last,
                    what + " needs " + std::to_string(spec.points) + " points, found " + std::to_string(count / 2) +
                        ": " + std::string(spec.syntax));
        return false;
      }
      if (count == fixed_count && spec.size == Size::required) return missing_size();
      has_size = count == fixed_count + 1;
    } else {
      if (count == 1) return odd_point();
      if (spec.size == Size::none && count % 2 == 1) return odd_point();
      if (spec.size == Size::required && count % 2 == 0) return missing_size();
      has_size = spec.size != Size::none && count % 2 == 1;
      const std::size_t points = (count - (has_size ? 1 : 0)) / 2;
      if (points < static_cast<std::size_t>(spec.points)) {
        error_after(kinds::too_few_points, last,
                    what + " needs at least " + std::to_string(spec.points) + " points, found " +
                        std::to_string(points) + ": " + std::string(spec.syntax));
        return false;
      }
    }
    if (has_size) {
      if (n.back().value <= 0.0) {
        error_at(
            kinds::bad_size, last,
            what + " " + std::string(spec.size_name) + " must be positive, found " + support::shortened(last.text));
        return false;
      }
      m->size = n.back().value;
    }
    const std::size_t coordinates = count - (has_size ? 1 : 0);
    m->points.reserve(coordinates / 2);
    for (std::size_t i = 0; i + 1 < coordinates; i += 2) m->points.emplace_back(n[i].value, n[i + 1].value);
    return true;
  }

  // OBJECT's mobility and colour, ATTRACTOR's and BASKET's optional colour.
  bool words(const Spec& spec, const std::string& what, Measure* m) {
    auto is_word = [&] {
      return in_statement() && (peek().type == TokenType::quoted || (peek().type == TokenType::word && !is_number(peek())));
    };
    const Token* last = &tokens_[pos_ - 1];
    if (spec.words == Words::mobility_colour) {
      if (!is_word()) {
        error_after(kinds::missing_mobility, *last,
                    what + " needs a mobility after its radius: FIXED, MOVABLE or CONTAINER");
        resync();
        return false;
      }
      const Token& mobility = peek();
      if (support::same_text_ignoring_case(mobility.text, "FIXED")) {
        m->mobility = Mobility::fixed;
      } else if (support::same_text_ignoring_case(mobility.text, "MOVABLE")) {
        m->mobility = Mobility::movable;
      } else if (support::same_text_ignoring_case(mobility.text, "CONTAINER")) {
        m->mobility = Mobility::container;
      } else {
        complain_about(kinds::bad_mobility, mobility,
                       what + " mobility must be FIXED, MOVABLE or CONTAINER, found " + quoted(mobility));
        resync();
        return false;
      }
      last = &advance();
      if (!is_word()) {
        error_after(kinds::missing_colour, *last,
                    what + " needs a colour after its mobility: " + std::string(spec.syntax));
        resync();
        return false;
      }
    }
    if (is_word()) m->colour = std::string(advance().text);
    return true;
  }

  void measure(const Spec& spec) {
    const Token& keyword = advance();
    if (control_line_ == 0)
      error_at(kinds::measure_before_control_measures, keyword,
               "'" + std::string(spec.keyword) + "' must come after 'CONTROL MEASURES:'");
    Measure m;
    m.kind = spec.kind;
    m.line = keyword.line;
    m.column = keyword.column;
    std::string what(spec.keyword);
    const Token* name = nullptr;
    const bool optional_name = spec.named == Naming::optional && in_statement() &&
                               (peek().type == TokenType::quoted ||
                                (peek().type == TokenType::word && !is_number(peek()) && !is_keyword(peek().text)));
    if (spec.named == Naming::required || optional_name) {
      if (!in_statement() || peek().type == TokenType::colon || is_number(peek())) {
        const std::string message =
            what + " needs a name" + (in_statement() && is_number(peek()) ? " before its coordinates" : "") + ": " +
            std::string(spec.syntax);
        if (in_statement()) {
          complain_about(kinds::missing_name, peek(), message);
        } else {
          error_after(kinds::missing_name, keyword, message);
        }
        resync();
        return;
      }
      name = &advance();
      if (name->unterminated) {
        resync();
        return;
      }
      std::string_view text = name->text;
      if (!text.empty() && text.back() == '*') {
        m.hidden = true;
        text.remove_suffix(1);
      }
      m.name = std::string(text);
      if (!name->text.empty()) what += " '" + support::shortened(name->text) + "'";
    }
    if (spec.kind == MeasureKind::hallway && in_statement() && is_word(peek(), "CENTERLINE")) {
      if (centerline_hallway(what, &m)) add_measure(std::move(m), what);
      return;
    }
    std::vector<Number> n;
    if (!read_numbers(&n)) {
      resync();
      return;
    }
    const Token& before = n.empty() ? (name != nullptr ? *name : keyword) : *n.back().token;
    if (spec.words == Words::none) {
      if (!finish(spec.keyword, n.empty() ? name : nullptr)) return;
      if (!shape(spec, what, before, n, &m)) return;
    } else {
      if (!shape(spec, what, before, n, &m)) {
        resync();
        return;
      }
      if (!words(spec, what, &m)) return;
      if (!finish(spec.keyword, nullptr)) return;
    }
    add_measure(std::move(m), what);
  }

  // `count` points of a later form's part (CENTERLINE's 2, EXTENTS' 4) read after
  // `after`; false (reported) when the numbers are not 2 x count.
  bool exact_points(const std::string& what, const Token& after, const std::vector<Number>& n, std::size_t count,
                    std::vector<Vec2>* points) {
    const std::string part = keyword_of(after);
    if (n.empty()) {
      error_after(kinds::missing_coordinates, after,
                  what + " needs " + std::to_string(count) + " points after " + part + ": " +
                      std::string(kCenterlineSyntax));
      return false;
    }
    if (n.size() > 2 * count) {
      error_at(kinds::too_many_numbers, *n[2 * count].token,
               "too many numbers after " + part + " for " + what + " (" + std::to_string(n.size()) + " given): " +
                   std::string(kCenterlineSyntax));
      return false;
    }
    if (n.size() % 2 == 1) {
      error_at(kinds::odd_point, *n.back().token,
               what + " has a point with only one number after " + part + ": " + std::string(kCenterlineSyntax));
      return false;
    }
    if (n.size() < 2 * count) {
      error_after(kinds::too_few_points, *n.back().token,
                  what + " needs " + std::to_string(count) + " points after " + part + ", found " +
                      std::to_string(n.size() / 2) + ": " + std::string(kCenterlineSyntax));
      return false;
    }
    for (std::size_t i = 0; i + 1 < n.size(); i += 2) points->emplace_back(n[i].value, n[i + 1].value);
    return true;
  }

  // HALLWAY name CENTERLINE x1 y1 x2 y2 WIDTH w [EXTENTS x y x y x y x y], the later
  // MissionLab form; the next token is CENTERLINE. False (reported) when malformed.
  bool centerline_hallway(const std::string& what, Measure* m) {
    const Token* after = nullptr;
    if (!keyword_points(what, 2, &m->points, &after)) return false;
    const auto width = word_and_number(what, "WIDTH", kCenterlineSyntax, &after);
    if (!width) return false;
    if (width->value <= 0.0) {
      error_at(kinds::bad_size, *width->token,
               what + " width must be positive, found " + support::shortened(width->token->text));
      resync();
      return false;
    }
    m->size = width->value;
    if (in_statement() && is_word(peek(), "EXTENTS") && !keyword_points(what, 4, &m->extents, nullptr)) return false;
    return finish("HALLWAY", nullptr);
  }

  // The keyword at hand (CENTERLINE, EXTENTS) and exactly `count` points after it, into
  // `points`; `last` (when given) the last number's token. False (reported, resynced)
  // when malformed.
  bool keyword_points(const std::string& what, std::size_t count, std::vector<Vec2>* points, const Token** last) {
    const Token& keyword = advance();
    std::vector<Number> n;
    if (!read_numbers(&n) || !exact_points(what, keyword, n, count, points)) {
      resync();
      return false;
    }
    if (last) *last = n.back().token;
    return true;
  }

  // Keeps a measure read whole; a name its kind already has is a warning.
  void add_measure(Measure m, const std::string& what) {
    if (!m.name.empty()) {
      const auto key = std::make_pair(static_cast<int>(m.kind), support::lower_text(m.name));
      const auto [first, inserted] = names_.try_emplace(key, std::make_pair(m.line, m.column));
      if (!inserted) {
        report(kinds::duplicate_name, m.line, m.column, what + " is defined again; missions refer to the first");
        report(kinds::first_definition, first->second.first, first->second.second, "first defined here");
      }
    }
    out_.measures.push_back(std::move(m));
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::string_view file_;
  Overlay& out_;
  support::Diagnostics& diags_;
  int max_errors_ = kMaxErrors;
  int errors_ = 0;
  bool stopped_ = false;
  int control_line_ = 0;  // Line of CONTROL MEASURES:, 0 before it.
  int scenario_line_ = 0, site_line_ = 0, origin_line_ = 0, area_line_ = 0, heading_line_ = 0, heightmap_line_ = 0;
  std::map<std::pair<int, std::string>, std::pair<int, int>> names_;  // (kind, name) -> line, column.
};

}  // namespace

bool parse_overlay(std::string_view text, std::string_view file, Overlay* out, support::Diagnostics& diags) {
  diags.add_source(file, text);
  *out = Overlay{};
  out->file = std::string(file);
  Parser parser(text, out->file, *out, diags);
  return parser.run();
}

bool parse_measures(std::string_view text, const support::SourceLocation& start, int max_errors,
                    std::vector<Measure>* out, support::Diagnostics& diags, bool* stopped) {
  Overlay overlay;
  overlay.file = std::string(start.file);
  Parser parser(text, overlay.file, overlay, diags, {start.line, start.column, max_errors, true});
  const bool ok = parser.run();
  for (auto& m : overlay.measures) out->push_back(std::move(m));
  if (stopped != nullptr) *stopped = parser.stopped();
  return ok;
}

}  // namespace cohort::odl
