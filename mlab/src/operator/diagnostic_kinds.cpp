#include "cohort/mlab/operator/diagnostic_kinds.hpp"

#include "cohort/support/diagnostic_catalogue.hpp"

namespace cohort::mlab::op {
namespace {

constexpr DiagnosticKind kKinds[] = {
#define COHORT_OPERATOR_KIND(name, severity, stage, example, summary) \
  {kinds::name, #name, DiagnosticStage::stage, DiagnosticExample::example, summary},
#include "cohort/mlab/operator/diagnostic_kinds.def"
#undef COHORT_OPERATOR_KIND
};

}  // namespace

std::span<const DiagnosticKind> diagnostic_kinds() { return kKinds; }

const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic) {
  return support::find_kind<DiagnosticKind>(kKinds, kDiagnosticCatalogue, diagnostic.kind);
}

}  // namespace cohort::mlab::op
