#include "cohort/odl/diagnostic_kinds.hpp"

#include <iterator>

namespace cohort::odl {
namespace {

constexpr DiagnosticKind kKinds[] = {
#define COHORT_ODL_KIND(name, severity, example, summary) {kinds::name, #name, DiagnosticExample::example, summary},
#include "cohort/odl/diagnostic_kinds.def"
#undef COHORT_ODL_KIND
};

}  // namespace

std::span<const DiagnosticKind> diagnostic_kinds() { return kKinds; }

const DiagnosticKind* kind_of(const support::Diagnostic& diagnostic) {
  const support::DiagnosticKindId& id = diagnostic.kind;
  if (id.catalogue != kDiagnosticCatalogue || id.index < 0 || id.index >= static_cast<int>(std::size(kKinds)))
    return nullptr;
  return &kKinds[id.index];
}

}  // namespace cohort::odl
