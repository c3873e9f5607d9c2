// libFuzzer entry point for the ODL parser: any bytes in, never a crash, a hang or a
// broken promise of parse_overlay's contract (nor of parse_heightmap's, on the same bytes).

#include "cohort/odl/describe.hpp"
#include "cohort/odl/heightmap.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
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
  for (const Measure& m : overlay.measures) require(m.extents.empty() || m.extents.size() == 4);
  require(!(overlay.origin && overlay.utm_origin));
  if (overlay.utm_origin)
    require(std::abs(overlay.utm_origin->lat_deg) <= 90.0 && std::abs(overlay.utm_origin->lon_deg) <= 180.0);
  if (overlay.heading_deg) require(std::isfinite(*overlay.heading_deg));
  if (const auto& h = overlay.heightmap) {
    require(!h->file.empty() || h->line >= 1);
    require(h->size_m.x() > 0.0 && h->size_m.y() > 0.0 && h->size_z_m > 0.0 && h->scale > 0.0);
    require(h->rows == 0 && h->heights_m.empty());  // parse_overlay reads no file.
  }

  // The same bytes as a heightmap's file: a whole grid, or nothing and a reason.
  Heightmap grid;
  grid.scale = 0.5;
  std::string problem;
  if (parse_heightmap(text, &grid, &problem)) {
    require(grid.rows >= 2 && grid.columns >= 2);
    require(grid.heights_m.size() == static_cast<std::size_t>(grid.rows) * static_cast<std::size_t>(grid.columns));
    for (const double v : grid.heights_m) require(std::isfinite(v));
  } else {
    require(!problem.empty() && grid.rows == 0 && grid.heights_m.empty());
  }

  // Rendering and describing must cope with whatever was read.
  const std::string rendered = diags.render();
  require(diags.all().empty() == rendered.empty());
  const std::string description = describe(overlay);
  require(!description.empty() && description.back() == '\n');
  return 0;
}
