// libFuzzer entry point for operator scripts (mlab run --operator) and actions (mlab
// send, the web console): any bytes as a script and as one action; never a crash, a
// hang or a broken promise of the parsers' contracts, and every action parsed reads
// back the same from the words format_operator_action writes.

#include "cohort/mlab/operator/diagnostic_kinds.hpp"
#include "cohort/mlab/operator/operator_action.hpp"
#include "cohort/mlab/operator/operator_script.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace {

void require(bool condition) {
  if (!condition) __builtin_trap();
}

// An action's fields in their ranges, and its words parse back to it.
void check_action(const cohort::mlab::OperatorAction& a) {
  using cohort::mlab::OperatorVerb;
  require(std::isfinite(a.push.x()) && std::isfinite(a.push.y()) && a.push.norm() <= 1.0 + 1e-6);
  if (a.verb == OperatorVerb::personality) require(a.value >= 0.0 && a.value <= 1.0);
  if (a.verb == OperatorVerb::param) require(std::isfinite(a.value));
  const std::string words = cohort::mlab::format_operator_action(a);
  cohort::mlab::OperatorAction again;
  std::string error;
  require(cohort::mlab::parse_operator_action(words, &again, &error));
  again.origin = a.origin;
  require(again == a);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cohort::mlab;
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  cohort::support::Diagnostics diags;
  OperatorScript script;
  const bool parsed = parse_operator_script(text, "fuzz.op", &script, diags);
  require(parsed == !diags.has_errors());
  double last = 0.0;
  for (const auto& line : script.lines) {
    require(std::isfinite(line.time_s) && line.time_s >= last);
    last = line.time_s;
    require(line.line >= 1 && !line.word_columns.empty());
    check_action(line.action);
  }
  for (const auto& d : diags.all()) {
    require(d.line >= 1 && d.column >= 1);
    require(!d.message.empty());
    require(op::kind_of(d) != nullptr);
  }
  require(diags.all().empty() == diags.render().empty());

  // The same bytes as one action, as mlab send and the web console give them.
  OperatorAction action;
  OperatorSyntaxError error;
  if (parse_operator_action(text, &action, &error)) {
    check_action(action);
  } else {
    require(error.column >= 1 && static_cast<std::size_t>(error.column) <= text.size() + 1);
    require(!error.message.empty());
    require(error.kind.catalogue == op::kDiagnosticCatalogue);
  }
  return 0;
}
