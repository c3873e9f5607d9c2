#pragma once
/// The catalogue of every diagnostic mlab reports about a CMDL script (diagnostic_kinds.def
/// lists them), and one constant per kind to report it with: `diags.report(kinds::unknown_unit,
/// where, message)`. The golden tests check that every kind has a failing example
/// (tests/mlab/testdata/cmdl/fail_<name>.cmdl; a script that cannot be read has no text, and
/// is shown by the check_mission test instead) and that every diagnostic the examples
/// produce carries a kind of this catalogue or, for control measures (in the overlay or in
/// the script), of ODL's (cohort/odl/diagnostic_kinds.hpp).

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::mlab::cmdl {

/// The catalogue's name in a support::DiagnosticKindId.
inline constexpr std::string_view kDiagnosticCatalogue = "cmdl";

/// Which part reports a kind: the parser (syntax) or make_plan (names, numbers, what
/// is not carried out).
enum class DiagnosticStage { parser, plan };

/// How a kind's failing example is shown.
enum class DiagnosticExample {
  golden,   ///< tests/mlab/testdata/cmdl/fail_<name>.cmdl.
  special,  ///< A script that cannot be read; a unit test shows it.
};

/// The kinds, each a constant named as the kind (kinds::unterminated_quote, ...).
namespace kinds {
/// Each kind's place in the catalogue.
enum class Index {
#define COHORT_CMDL_KIND(name, severity, stage, example, summary) name,
#include "cohort/mlab/cmdl/diagnostic_kinds.def"
#undef COHORT_CMDL_KIND
};
#define COHORT_CMDL_KIND(name, severity, stage, example, summary)                                      \
  inline constexpr support::DiagnosticKindId name{kDiagnosticCatalogue, static_cast<int>(Index::name), \
                                                  support::Severity::severity};
#include "cohort/mlab/cmdl/diagnostic_kinds.def"
#undef COHORT_CMDL_KIND
}  // namespace kinds

/// One kind of CMDL diagnostic: its entry in the catalogue.
struct DiagnosticKind {
  support::DiagnosticKindId id;  ///< What a diagnostic of the kind carries.
  std::string_view name;         ///< snake_case; names the golden file fail_<name>.cmdl.
  DiagnosticStage stage;
  DiagnosticExample example;
  std::string_view summary;  ///< What the kind means, for docs/cmdl.md.
};

/// Every kind, in the catalogue's order (the parser's, then make_plan's).
std::span<const DiagnosticKind> diagnostic_kinds();

/// The entry of the kind `diagnostic` carries; null when it carries no kind of CMDL's.
const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::mlab::cmdl
