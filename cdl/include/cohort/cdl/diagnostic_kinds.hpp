#pragma once
/// The catalogue of every diagnostic cdlc reports (diagnostic_kinds.def lists them), and
/// one constant per kind to report it with: `diagnostics.report(kinds::unknown_agent,
/// where, message)`. The golden tests check that every kind has a failing example
/// (tests/cdl/testdata/fail_<name>.cdl; the kinds about files that cannot be read or
/// found, which no file in the repository can show, are shown by
/// tests/cdl/diagnostic_kinds_test.cpp instead) and that every diagnostic the examples
/// produce carries a kind of this catalogue.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::cdl {

/// The catalogue's name in a support::DiagnosticKindId.
inline constexpr std::string_view kDiagnosticCatalogue = "cdl";

/// Which part of cdlc reports a kind.
enum class DiagnosticStage { lexer, parser, loader, elaborator };

/// How a kind's failing example is shown.
enum class DiagnosticExample {
  golden,   ///< tests/cdl/testdata/fail_<name>.cdl.
  special,  ///< A file that cannot be read or found; a unit test shows it.
};

/// The kinds, each a constant named as the kind (kinds::unexpected_character, ...).
namespace kinds {
/// Each kind's place in the catalogue.
enum class Index {
#define COHORT_CDL_KIND(name, severity, stage, example, summary) name,
#include "cohort/cdl/diagnostic_kinds.def"
#undef COHORT_CDL_KIND
};
#define COHORT_CDL_KIND(name, severity, stage, example, summary)                                       \
  inline constexpr support::DiagnosticKindId name{kDiagnosticCatalogue, static_cast<int>(Index::name), \
                                                  support::Severity::severity};
#include "cohort/cdl/diagnostic_kinds.def"
#undef COHORT_CDL_KIND
}  // namespace kinds

/// One kind of CDL diagnostic: its entry in the catalogue.
struct DiagnosticKind {
  support::DiagnosticKindId id;  ///< What a diagnostic of the kind carries.
  std::string_view name;         ///< snake_case; names the golden file fail_<name>.cdl.
  DiagnosticStage stage;
  DiagnosticExample example;
  std::string_view summary;  ///< What the kind means, for docs/cdlc.md.
};

/// Every kind cdlc can report, in the catalogue's order (lexer, parser, loader, elaborator).
std::span<const DiagnosticKind> diagnostic_kinds();

/// The entry of the kind `diagnostic` carries; null when it carries no kind of CDL's.
const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::cdl
