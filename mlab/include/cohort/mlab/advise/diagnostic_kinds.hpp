#pragma once
/// The catalogue of every diagnostic `mlab advise` reports about a rule base
/// (diagnostic_kinds.def lists them), and one constant per kind to report it with:
/// `diags.report(kinds::unknown_key, where, message)`. The golden tests check that
/// every kind has a failing example (tests/mlab/testdata/rules/fail_<name>.rules; a file
/// that cannot be read has no text, and a unit test shows it instead) and that every
/// diagnostic the examples produce carries a kind of this catalogue.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::mlab::advise {

/// The catalogue's name in a support::DiagnosticKindId.
inline constexpr std::string_view kDiagnosticCatalogue = "rules";

/// Which part reports a kind.
enum class DiagnosticStage {
  syntax,  ///< The rule base's words, grammar, names and types.
  advice,  ///< A rule's value on one of a mission's legs.
};

/// How a kind's failing example is shown.
enum class DiagnosticExample {
  golden,   ///< tests/mlab/testdata/rules/fail_<name>.rules.
  special,  ///< A file that cannot be read, or a note; a unit test or another example shows it.
};

/// The kinds, each a constant named as the kind (kinds::unknown_key, ...).
namespace kinds {
/// Each kind's place in the catalogue.
enum class Index {
#define COHORT_RULES_KIND(name, severity, stage, example, summary) name,
#include "cohort/mlab/advise/diagnostic_kinds.def"
#undef COHORT_RULES_KIND
};
#define COHORT_RULES_KIND(name, severity, stage, example, summary)                                     \
  inline constexpr support::DiagnosticKindId name{kDiagnosticCatalogue, static_cast<int>(Index::name), \
                                                  support::Severity::severity};
#include "cohort/mlab/advise/diagnostic_kinds.def"
#undef COHORT_RULES_KIND
}  // namespace kinds

/// One kind of rule-base diagnostic: its entry in the catalogue.
struct DiagnosticKind {
  support::DiagnosticKindId id;  ///< What a diagnostic of the kind carries.
  std::string_view name;         ///< snake_case; names the golden file fail_<name>.rules.
  DiagnosticStage stage;
  DiagnosticExample example;
  std::string_view summary;  ///< What the kind means, for docs/advise.md.
};

/// Every kind, in the catalogue's order.
std::span<const DiagnosticKind> diagnostic_kinds();

/// The entry of the kind `diagnostic` carries; null when it carries no kind of this catalogue.
const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::mlab::advise
