#include "cohort/mlab/advise/diagnostic_kinds.hpp"

#include "cohort/support/diagnostic_catalogue.hpp"

namespace cohort::mlab::advise {
namespace {

constexpr DiagnosticKind kKinds[] = {
#define COHORT_RULES_KIND(name, severity, stage, example, summary) \
  {kinds::name, #name, DiagnosticStage::stage, DiagnosticExample::example, summary},
#include "cohort/mlab/advise/diagnostic_kinds.def"
#undef COHORT_RULES_KIND
};

}  // namespace

std::span<const DiagnosticKind> diagnostic_kinds() { return kKinds; }

const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic) {
  return support::find_kind<DiagnosticKind>(kKinds, kDiagnosticCatalogue, diagnostic.kind);
}

}  // namespace cohort::mlab::advise
