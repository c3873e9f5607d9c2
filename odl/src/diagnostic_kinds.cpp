#include "cohort/odl/diagnostic_kinds.hpp"

#include "cohort/support/diagnostic_catalogue.hpp"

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
  return support::find_kind<DiagnosticKind>(kKinds, kDiagnosticCatalogue, diagnostic.kind);
}

}  // namespace cohort::odl
