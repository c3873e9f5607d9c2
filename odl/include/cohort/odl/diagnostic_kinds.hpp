#pragma once
/// The catalogue of every diagnostic the ODL parser reports: one entry per kind, with
/// a fixed fragment that each message of that kind contains. The golden tests check
/// that every kind has a failing example (tests/sim/testdata/odl/fail_<id>.ovl) and
/// that every message the examples produce belongs to a kind listed here.

#include "cohort/runtime/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::odl {

/// One kind of ODL diagnostic.
struct DiagnosticKind {
  std::string_view id;        ///< snake_case; names the golden file fail_<id>.ovl.
  runtime::Severity severity;
  std::string_view fragment;  ///< Text every message of this kind contains.
  std::string_view summary;   ///< What the kind means, for docs/odl.md.
};

/// Every kind the parser can report from text, in a fixed order. (A file that cannot
/// be read is reported by `load_overlay` and is not listed: it has no text.)
std::span<const DiagnosticKind> diagnostic_kinds();

}  // namespace cohort::odl
