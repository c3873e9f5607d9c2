#include "cohort/body/pose_script_kinds.hpp"

#include <iterator>

namespace cohort::body {
namespace {

constexpr PoseScriptKind kKinds[] = {
#define COHORT_POSE_SCRIPT_KIND(name, severity, summary) {pose_script_kinds::name, #name, summary},
#include "cohort/body/pose_script_kinds.def"
#undef COHORT_POSE_SCRIPT_KIND
};

}  // namespace

std::span<const PoseScriptKind> pose_script_diagnostic_kinds() { return kKinds; }

const PoseScriptKind* pose_script_kind_of(const support::Diagnostic& diagnostic) {
  const support::DiagnosticKindId& id = diagnostic.kind;
  if (id.catalogue != kPoseScriptCatalogue || id.index < 0 || id.index >= static_cast<int>(std::size(kKinds)))
    return nullptr;
  return &kKinds[id.index];
}

}  // namespace cohort::body
