#include "cohort/mlab/cmdl/diagnostic_kinds.hpp"

#include "cohort/support/diagnostic_catalogue.hpp"

namespace cohort::mlab::cmdl {
namespace {

constexpr DiagnosticKind kKinds[] = {
#define COHORT_CMDL_KIND(name, severity, stage, example, summary) \
  {kinds::name, #name, DiagnosticStage::stage, DiagnosticExample::example, summary},
#include "cohort/mlab/cmdl/diagnostic_kinds.def"
#undef COHORT_CMDL_KIND
};

}  // namespace

std::span<const DiagnosticKind> diagnostic_kinds() { return kKinds; }

const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic) {
  return support::find_kind<DiagnosticKind>(kKinds, kDiagnosticCatalogue, diagnostic.kind);
}

}  // namespace cohort::mlab::cmdl
