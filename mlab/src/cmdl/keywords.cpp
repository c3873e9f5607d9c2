#include "keywords.hpp"

#include "cohort/odl/overlay.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace cohort::mlab::cmdl {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alnum(char c) { return is_digit(c) || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

constexpr std::array<std::string_view, 9> kDeclarations{"MISSION",          "SCENARIO",  "OVERLAY", "MISSION-AREA", "SET",
                                                        "CREATE-OBSTACLES", "NEW-ROBOT", "UNIT",    "COMMAND"};
constexpr std::array<std::string_view, 6> kClauses{"FORMATION", "TECHNIQUE", "SPEED", "UNTIL", "PHASE-LINE",
                                                   "ON-COMPLETION"};

bool any_of(std::string_view word, const auto& keywords) {
  return std::any_of(keywords.begin(), keywords.end(), [&](std::string_view k) { return support::same_text_ignoring_case(k, word); });
}

// Digits first, then letters or digits: the label part of "2a.".
bool label_part(std::string_view word) {
  return !word.empty() && is_digit(word.front()) && std::all_of(word.begin(), word.end(), is_alnum);
}

}  // namespace

bool is_declaration_keyword(std::string_view word) { return any_of(word, kDeclarations) || is_overlay_keyword(word); }

bool is_overlay_keyword(std::string_view word) {
  using odl::MeasureKind;
  for (int k = 0; k <= static_cast<int>(MeasureKind::hallway); ++k)
    if (support::same_text_ignoring_case(odl::keyword(static_cast<MeasureKind>(k)), word)) return true;
  return false;
}

bool is_step_label(std::string_view word) {
  return word.size() >= 2 && word.back() == '.' && label_part(word.substr(0, word.size() - 1));
}

bool is_label_without_dot(std::string_view word) { return label_part(word); }

bool is_clause_keyword(std::string_view word) { return any_of(word, kClauses); }

}  // namespace cohort::mlab::cmdl
