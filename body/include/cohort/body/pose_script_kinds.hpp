#pragma once
/// The catalogue of every diagnostic a pose script can get (pose_script_kinds.def lists
/// them), and one constant per kind to report it with. tests/body/pose_script_test.cpp
/// checks that every kind has a failing example.

#include "cohort/support/diagnostic.hpp"

#include <span>
#include <string_view>

namespace cohort::body {

/// The catalogue's name in a support::DiagnosticKindId.
inline constexpr std::string_view kPoseScriptCatalogue = "pose_script";

/// The kinds, each a constant named as the kind (pose_script_kinds::bad_number, ...).
namespace pose_script_kinds {
/// Each kind's place in the catalogue.
enum class Index {
#define COHORT_POSE_SCRIPT_KIND(name, severity, summary) name,
#include "cohort/body/pose_script_kinds.def"
#undef COHORT_POSE_SCRIPT_KIND
};
#define COHORT_POSE_SCRIPT_KIND(name, severity, summary)                                               \
  inline constexpr support::DiagnosticKindId name{kPoseScriptCatalogue, static_cast<int>(Index::name), \
                                                  support::Severity::severity};
#include "cohort/body/pose_script_kinds.def"
#undef COHORT_POSE_SCRIPT_KIND
}  // namespace pose_script_kinds

/// One kind of pose-script diagnostic: its entry in the catalogue.
struct PoseScriptKind {
  support::DiagnosticKindId id;  ///< What a diagnostic of the kind carries.
  std::string_view name;         ///< snake_case.
  std::string_view summary;      ///< What the kind means.
};

/// Every kind, in the catalogue's order.
std::span<const PoseScriptKind> pose_script_diagnostic_kinds();

/// The entry of the kind `diagnostic` carries; null when it carries no pose-script kind.
const PoseScriptKind* pose_script_kind_of(const support::Diagnostic& diagnostic);

}  // namespace cohort::body
