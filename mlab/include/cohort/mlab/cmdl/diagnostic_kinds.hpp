#pragma once
/// The catalogue of every diagnostic mlab reports about a CMDL script: one entry per
/// kind of message, with the message's pattern. The golden tests check that every
/// kind has a failing example (tests/mlab/testdata/cmdl/fail_<id>.cmdl; a script that
/// cannot be read has no text, and is shown by the check_mission test instead) and
/// that every message the examples produce belongs to exactly one kind listed here
/// or, for control measures (in the overlay or in the script), to ODL's catalogue
/// (cohort/odl/diagnostic_kinds.hpp).

#include "cohort/runtime/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::mlab::cmdl {

/// Which part reports a kind: the parser (syntax) or make_plan (names, numbers, what
/// is not carried out).
enum class DiagnosticStage { parser, plan };

/// One kind of CMDL diagnostic.
struct DiagnosticKind {
  std::string_view id;  ///< snake_case; names the golden file fail_<id>.cmdl.
  runtime::Severity severity;
  DiagnosticStage stage;
  /// The whole message, with `*` standing for any text: "unknown unit '*' (*)".
  std::string_view pattern;
  std::string_view summary;  ///< What the kind means, for docs/cmdl.md.
  /// True for a script that cannot be read, which no golden file can show.
  bool needs_special_files = false;
};

/// Every kind, in a fixed order (the parser's, then make_plan's).
std::span<const DiagnosticKind> diagnostic_kinds();

/// Whether `message` is a message of `kind`: its pattern matches the whole message.
bool matches(const DiagnosticKind& kind, std::string_view message);

/// The one kind of `diagnostic` (its severity and a matching pattern); null when no
/// kind or several kinds match.
const DiagnosticKind* kind_of(const runtime::Diagnostic& diagnostic);

}  // namespace cohort::mlab::cmdl
