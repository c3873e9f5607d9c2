#pragma once
/// The catalogue of every diagnostic cnlc reports (diagnostic_kinds.def lists them), and
/// one constant per kind to report it with: `diagnostics.report(kinds::cycle, where,
/// message)`. The golden tests check that every kind has a failing example
/// (tests/cnl/testdata/fail_<name>.cnl; the two kinds about unreadable files are shown
/// by tests/cnl/diagnostic_kinds_test.cpp instead) and that every diagnostic the
/// examples produce carries a kind of this catalogue.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::cnl {

/// The catalogue's name in a support::DiagnosticKindId.
inline constexpr std::string_view kDiagnosticCatalogue = "cnl";

/// Which part of cnlc reports a kind.
enum class DiagnosticStage { lexer, parser, loader, checker };

/// How a kind's failing example is shown.
enum class DiagnosticExample {
  golden,   ///< tests/cnl/testdata/fail_<name>.cnl.
  special,  ///< A file that cannot be read; a unit test shows it.
};

/// The kinds, each a constant named as the kind (kinds::unexpected_character, ...).
namespace kinds {
/// Each kind's place in the catalogue.
enum class Index {
#define COHORT_CNL_KIND(name, severity, stage, example, summary) name,
#include "cohort/cnl/diagnostic_kinds.def"
#undef COHORT_CNL_KIND
};
#define COHORT_CNL_KIND(name, severity, stage, example, summary)                                       \
  inline constexpr support::DiagnosticKindId name{kDiagnosticCatalogue, static_cast<int>(Index::name), \
                                                  support::Severity::severity};
#include "cohort/cnl/diagnostic_kinds.def"
#undef COHORT_CNL_KIND
}  // namespace kinds

/// One kind of CNL diagnostic: its entry in the catalogue.
struct DiagnosticKind {
  support::DiagnosticKindId id;  ///< What a diagnostic of the kind carries.
  std::string_view name;         ///< snake_case; names the golden file fail_<name>.cnl.
  DiagnosticStage stage;
  DiagnosticExample example;
  std::string_view summary;  ///< What the kind means, for docs/cnlc.md.
};

/// Every kind cnlc can report, in the catalogue's order (lexer, parser, loader, checker).
std::span<const DiagnosticKind> diagnostic_kinds();

/// The entry of the kind `diagnostic` carries; null when it carries no kind of CNL's.
const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::cnl
