#pragma once
/// The catalogue of every diagnostic mlab reports about an operator script or action
/// (diagnostic_kinds.def lists them), and one constant per kind to report it with:
/// `diags.report(kinds::unknown_unit, where, message)`. The golden tests check that
/// every kind has a failing example (tests/mlab/testdata/operator/fail_<name>.op; a
/// script that cannot be read has no text, and a unit test shows it instead) and that
/// every diagnostic the examples produce carries a kind of this catalogue.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::mlab::op {

/// The catalogue's name in a support::DiagnosticKindId.
inline constexpr std::string_view kDiagnosticCatalogue = "operator";

/// Which part reports a kind.
enum class DiagnosticStage {
  syntax,   ///< The words of an action or of a script's line.
  mission,  ///< The action against the mission: units, robots, personality, keys.
};

/// How a kind's failing example is shown.
enum class DiagnosticExample {
  golden,   ///< tests/mlab/testdata/operator/fail_<name>.op.
  special,  ///< A script that cannot be read; a unit test shows it.
};

/// The kinds, each a constant named as the kind (kinds::unknown_action, ...).
namespace kinds {
/// Each kind's place in the catalogue.
enum class Index {
#define COHORT_OPERATOR_KIND(name, severity, stage, example, summary) name,
#include "cohort/mlab/operator/diagnostic_kinds.def"
#undef COHORT_OPERATOR_KIND
};
#define COHORT_OPERATOR_KIND(name, severity, stage, example, summary)                                  \
  inline constexpr support::DiagnosticKindId name{kDiagnosticCatalogue, static_cast<int>(Index::name), \
                                                  support::Severity::severity};
#include "cohort/mlab/operator/diagnostic_kinds.def"
#undef COHORT_OPERATOR_KIND
}  // namespace kinds

/// One kind of operator diagnostic: its entry in the catalogue.
struct DiagnosticKind {
  support::DiagnosticKindId id;  ///< What a diagnostic of the kind carries.
  std::string_view name;         ///< snake_case; names the golden file fail_<name>.op.
  DiagnosticStage stage;
  DiagnosticExample example;
  std::string_view summary;  ///< What the kind means, for docs/operator.md.
};

/// Every kind, in the catalogue's order.
std::span<const DiagnosticKind> diagnostic_kinds();

/// The entry of the kind `diagnostic` carries; null when it carries no kind of this catalogue.
const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::mlab::op
