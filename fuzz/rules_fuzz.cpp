// libFuzzer entry point for the Formation Expert's rule bases (mlab advise --rules):
// any bytes as a rule base; never a crash, a hang or a broken promise of the parser's
// contract, and every expression of an accepted rule base evaluates on any leg.

#include "cohort/mlab/advise/diagnostic_kinds.hpp"
#include "cohort/mlab/advise/rule_base.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

void require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cohort::mlab::advise;
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  cohort::support::Diagnostics diags;
  RuleBase base;
  const bool parsed = parse_rule_base(text, "fuzz.rules", &base, diags);
  require(parsed == !diags.has_errors());
  require(!parsed || !base.rules.empty());
  for (const auto& d : diags.all()) {
    require(d.line >= 1 && d.column >= 1);
    require(!d.message.empty());
    require(kind_of(d) != nullptr);
  }
  require(diags.all().empty() == diags.render().empty());

  // Every node points at nodes before it, and every rule's expressions evaluate.
  for (std::size_t k = 0; k < base.exprs.size(); ++k) {
    const Expr& e = base.exprs[k];
    require(e.lhs < static_cast<int>(k) && e.rhs < static_cast<int>(k));
  }
  const double keys[6] = {120.0, 90.0, 4.0, 30.0, 4.0, 50.0};
  for (const auto& rule : base.rules) {
    require(!rule.name.empty() && !rule.recommendations.empty());
    if (rule.when >= 0) {
      const double holds = evaluate(base, rule.when, keys, Architecture::aura);
      require(holds == 0.0 || holds == 1.0);
    }
    for (const auto& r : rule.recommendations)
      if (r.value >= 0) (void)evaluate(base, r.value, keys, Architecture::ugv);
  }
  return 0;
}
