#include "cohort/cdl/diagnostic_kinds.hpp"

#include <iterator>

namespace cohort::cdl {
namespace {

constexpr DiagnosticKind kKinds[] = {
#define COHORT_CDL_KIND(name, severity, stage, example, summary) \
  {kinds::name, #name, DiagnosticStage::stage, DiagnosticExample::example, summary},
#include "cohort/cdl/diagnostic_kinds.def"
#undef COHORT_CDL_KIND
};

}  // namespace

std::span<const DiagnosticKind> diagnostic_kinds() { return kKinds; }

const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic) {
  const support::DiagnosticKindId& id = diagnostic.kind;
  if (id.catalogue != kDiagnosticCatalogue || id.index < 0 || id.index >= static_cast<int>(std::size(kKinds)))
    return nullptr;
  return &kKinds[id.index];
}

}  // namespace cohort::cdl
