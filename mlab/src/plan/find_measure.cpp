#include "find_measure.hpp"

#include "cmdl/keywords.hpp"
#include "cohort/odl/find_point.hpp"

#include <algorithm>

namespace cohort::mlab::plan {
namespace {

using odl::MeasureKind;

std::optional<MeasureKind> kind_named(std::string_view text) {
  for (int k = 0; k <= static_cast<int>(MeasureKind::hallway); ++k)
    if (support::same_text_ignoring_case(odl::keyword(static_cast<MeasureKind>(k)), text)) return static_cast<MeasureKind>(k);
  return std::nullopt;
}

// KIND and name of a KIND-name reference; none when what stands before '-' is no kind.
std::optional<std::pair<MeasureKind, std::string_view>> split(std::string_view reference) {
  const auto dash = reference.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const auto kind = kind_named(reference.substr(0, dash));
  if (!kind) return std::nullopt;
  return std::make_pair(*kind, reference.substr(dash + 1));
}

}  // namespace

FoundMeasure find_measure(const odl::Overlay& overlay, std::string_view reference) {
  const auto parts = split(reference);
  if (parts) {
    if (const auto* m = overlay.find(parts->first, parts->second)) return {m, false};
  }
  for (const auto& m : overlay.measures)
    if (!m.name.empty() && support::same_text_ignoring_case(m.name, reference)) return {&m, false};
  if (parts) {
    for (const auto& m : overlay.measures)
      if (!m.name.empty() && support::same_text_ignoring_case(m.name, parts->second)) return {&m, true};
  }
  return {};
}

runtime::Vec2 goal_of(const odl::Overlay& overlay, std::string_view reference, const odl::Measure& m) {
  if (const auto p = odl::find_point(overlay, reference); p && overlay.find(m.kind, m.name) == &m) return *p;
  runtime::Vec2 sum = runtime::Vec2::Zero();
  for (const auto& p : m.points) sum += p;
  return m.points.empty() ? sum : runtime::Vec2(sum / static_cast<double>(m.points.size()));
}

double radius_of(const odl::Measure& m) {
  switch (m.kind) {
    case MeasureKind::pp:
    case MeasureKind::obstacle:
    case MeasureKind::bp:
    case MeasureKind::obj:
    case MeasureKind::atk:
    case MeasureKind::attractor:
    case MeasureKind::basket:
    case MeasureKind::object:
      return m.size.value_or(0.0);
    default:
      return 0.0;
  }
}

}  // namespace cohort::mlab::plan
