#include "cohort/body/pose_script_kinds.hpp"

#include "cohort/support/diagnostic_catalogue.hpp"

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
  return support::find_kind<PoseScriptKind>(kKinds, kPoseScriptCatalogue, diagnostic.kind);
}

}  // namespace cohort::body
