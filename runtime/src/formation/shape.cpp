#include "cohort/runtime/formation/shape.hpp"

#include <array>
#include <utility>

namespace cohort::runtime {
namespace {

// Compares ignoring case and treating '-' and '_' alike ("LINE-LEFT" == "line_left").
bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto fold = [](char c) {
      if (c >= 'A' && c <= 'Z') return static_cast<char>(c - 'A' + 'a');
      return c == '-' ? '_' : c;
    };
    if (fold(a[i]) != fold(b[i])) return false;
  }
  return true;
}

constexpr std::array<std::pair<std::string_view, FormationShape>, 10> kShapes{{
    {"none", FormationShape::none},
    {"line", FormationShape::line},
    {"line_left", FormationShape::line_left},
    {"line_right", FormationShape::line_right},
    {"column", FormationShape::column},
    {"diamond", FormationShape::diamond},
    {"wedge", FormationShape::wedge},
    {"wedge_left", FormationShape::wedge_left},
    {"wedge_right", FormationShape::wedge_right},
    {"sweep", FormationShape::sweep},
}};

constexpr std::array<std::pair<std::string_view, FormationReference>, 3> kReferences{{
    {"unit_center", FormationReference::unit_center},
    {"leader", FormationReference::leader},
    {"neighbor", FormationReference::neighbor},
}};

}  // namespace

std::optional<FormationShape> parse_formation_shape(std::string_view name) {
  if (same_name(name, "no_formation")) return FormationShape::none;
  for (const auto& [text, shape] : kShapes)
    if (same_name(name, text)) return shape;
  return std::nullopt;
}

std::optional<FormationReference> parse_formation_reference(std::string_view name) {
  if (same_name(name, "unit_centre")) return FormationReference::unit_center;
  if (same_name(name, "neighbour")) return FormationReference::neighbor;
  for (const auto& [text, reference] : kReferences)
    if (same_name(name, text)) return reference;
  return std::nullopt;
}

std::string_view to_string(FormationShape shape) {
  for (const auto& [text, s] : kShapes)
    if (s == shape) return text;
  return "none";
}

std::string_view to_string(FormationReference reference) {
  for (const auto& [text, r] : kReferences)
    if (r == reference) return text;
  return "unit_center";
}

}  // namespace cohort::runtime
