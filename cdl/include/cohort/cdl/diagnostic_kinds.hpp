#pragma once
/// The catalogue of every diagnostic cdlc reports: one entry per kind of message, with
/// the message's pattern. The golden tests check that every kind has a failing example
/// (tests/cdl/testdata/fail_<id>.cdl; the kinds about files that cannot be read or
/// found, which no file in the repository can show, are shown by
/// tests/cdl/diagnostic_kinds_test.cpp instead) and that every message the examples
/// produce belongs to exactly one kind listed here.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::cdl {

/// Which part of cdlc reports a kind.
enum class DiagnosticStage { lexer, parser, loader, elaborator };

/// One kind of CDL diagnostic.
struct DiagnosticKind {
  std::string_view id;  ///< snake_case; names the golden file fail_<id>.cdl.
  support::Severity severity;
  DiagnosticStage stage;
  /// The whole message, with `*` standing for any text (a name, a number, a token):
  /// "unknown agent '*'".
  std::string_view pattern;
  std::string_view summary;  ///< What the kind means, for docs/cdlc.md.
  /// True for the kinds about a file that cannot be read, or a library file that is
  /// not on the search path, which no golden file can show (the golden tests run with
  /// Cohort's library on the search path).
  bool needs_special_files = false;
};

/// Every kind cdlc can report, in a fixed order (lexer, parser, loader, elaborator).
std::span<const DiagnosticKind> diagnostic_kinds();

/// Whether `message` is a message of `kind`: its pattern matches the whole message,
/// each `*` matching any text, the empty text included.
bool matches(const DiagnosticKind& kind, std::string_view message);

/// The one kind of `diagnostic` (its severity and a matching pattern); null when no
/// kind or several kinds match.
const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::cdl
