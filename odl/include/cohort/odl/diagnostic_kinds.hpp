#pragma once
/// The catalogue of every diagnostic the ODL parser and load_overlay report
/// (diagnostic_kinds.def lists them), and one constant per kind to report it with:
/// `diags.report(kinds::bad_number, where, message)`. The golden tests check that every
/// kind has a failing example (tests/odl/testdata/fail_<name>.ovl; a file that cannot
/// be read has no text, and tests/odl/parser_test.cpp shows it instead) and that every
/// diagnostic the examples produce carries a kind of this catalogue.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::odl {

/// The catalogue's name in a support::DiagnosticKindId.
inline constexpr std::string_view kDiagnosticCatalogue = "odl";

/// How a kind's failing example is shown.
enum class DiagnosticExample {
  golden,   ///< tests/odl/testdata/fail_<name>.ovl.
  special,  ///< A file that cannot be read; a unit test shows it.
};

/// The kinds, each a constant named as the kind (kinds::unknown_statement, ...).
namespace kinds {
/// Each kind's place in the catalogue.
enum class Index {
#define COHORT_ODL_KIND(name, severity, example, summary) name,
#include "cohort/odl/diagnostic_kinds.def"
#undef COHORT_ODL_KIND
};
#define COHORT_ODL_KIND(name, severity, example, summary)                                              \
  inline constexpr support::DiagnosticKindId name{kDiagnosticCatalogue, static_cast<int>(Index::name), \
                                                  support::Severity::severity};
#include "cohort/odl/diagnostic_kinds.def"
#undef COHORT_ODL_KIND
}  // namespace kinds

/// One kind of ODL diagnostic: its entry in the catalogue.
struct DiagnosticKind {
  support::DiagnosticKindId id;  ///< What a diagnostic of the kind carries.
  std::string_view name;         ///< snake_case; names the golden file fail_<name>.ovl.
  DiagnosticExample example;
  std::string_view summary;  ///< What the kind means, for docs/odl.md.
};

/// Every kind the parser and load_overlay can report, in the catalogue's order.
std::span<const DiagnosticKind> diagnostic_kinds();

/// The entry of the kind `diagnostic` carries; null when it carries no kind of ODL's.
const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::odl
