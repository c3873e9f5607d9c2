#pragma once
/// The catalogue of every diagnostic cnlc reports: one entry per kind of message, with
/// the message's pattern. The golden tests check that every kind has a failing example
/// (tests/cnl/testdata/fail_<id>.cnl; the two kinds about unreadable files are shown
/// by tests/cnl/diagnostic_kinds_test.cpp instead) and that every message the
/// examples produce belongs to exactly one kind listed here.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::cnl {

/// Which part of cnlc reports a kind.
enum class DiagnosticStage { lexer, parser, loader, checker };

/// One kind of CNL diagnostic.
struct DiagnosticKind {
  std::string_view id;  ///< snake_case; names the golden file fail_<id>.cnl.
  support::Severity severity;
  DiagnosticStage stage;
  /// The whole message, with `*` standing for any text (a name, a number, a token):
  /// "unknown procedure '*' for node '*'".
  std::string_view pattern;
  std::string_view summary;  ///< What the kind means, for docs/cnlc.md.
  /// True for the kinds about a file that exists but cannot be read, which no file
  /// in the repository can show.
  bool needs_unreadable_file = false;
};

/// Every kind cnlc can report, in a fixed order (lexer, parser, loader, checker).
std::span<const DiagnosticKind> diagnostic_kinds();

/// Whether `message` is a message of `kind`: its pattern matches the whole message,
/// each `*` matching any text, the empty text included.
bool matches(const DiagnosticKind& kind, std::string_view message);

/// The one kind of `diagnostic` (its severity and a matching pattern); null when no
/// kind or several kinds match.
const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::cnl
