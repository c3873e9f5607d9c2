// libFuzzer entry point for the ODL parser: any bytes in, never a crash, a hang or a
// broken promise of parse_overlay's contract.

#include "cohort/odl/describe.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

// Stops the run with the input saved, as any crash would.
void require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cohort::odl;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  cohort::support::Diagnostics diags;
  Overlay overlay;
  const bool ok = parse_overlay(text, "fuzz.ovl", &overlay, diags);

  // The result says whether there were errors, and there are never more than the limit.
  require(ok == !diags.has_errors());
  require(diags.error_count() <= static_cast<std::size_t>(kMaxErrors));
  for (const auto& d : diags.all()) {
    require(d.line >= 1 && d.column >= 1);
    require(!d.message.empty());
  }
  // Every measure that was read is whole: points, finite numbers, a positive size.
  for (std::size_t i = 0; i < overlay.measures.size(); ++i) {
    const Measure& m = overlay.measures[i];
    require(!m.points.empty());
    for (const Vec2& p : m.points) require(std::isfinite(p.x()) && std::isfinite(p.y()));
    if (m.size) require(std::isfinite(*m.size) && *m.size > 0.0);
    // find() is a linear search: checking it on the first few keeps each run linear.
    if (i < 16) require(overlay.find(m.kind, m.name) != nullptr);
  }
  if (overlay.mission_area) require(overlay.mission_area->x() > 0.0 && overlay.mission_area->y() > 0.0);

  // Rendering and describing must cope with whatever was read.
  const std::string rendered = diags.render();
  require(diags.all().empty() == rendered.empty());
  const std::string description = describe(overlay);
  require(!description.empty() && description.back() == '\n');
  return 0;
}
