#include "cohort/odl/find_point.hpp"

#include <algorithm>
#include <cctype>

namespace cohort::odl {
namespace {

bool same(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::optional<MeasureKind> kind_named(std::string_view text) {
  using K = MeasureKind;
  for (K k : {K::pp, K::obstacle, K::boundary, K::aa, K::bp, K::obj, K::atk, K::axis, K::gap, K::pl, K::ldlc, K::sp,
              K::attractor, K::basket, K::object, K::wall, K::room, K::door, K::hallway})
    if (same(keyword(k), text)) return k;
  return std::nullopt;
}

}  // namespace

std::optional<runtime::Vec2> find_point(const Overlay& overlay, std::string_view reference) {
  const auto dash = reference.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const auto kind = kind_named(reference.substr(0, dash));
  if (!kind) return std::nullopt;
  const Measure* m = overlay.find(*kind, reference.substr(dash + 1));
  if (m == nullptr || m->points.empty()) return std::nullopt;
  runtime::Vec2 sum = runtime::Vec2::Zero();
  for (const auto& p : m->points) sum += p;
  return runtime::Vec2(sum / static_cast<double>(m->points.size()));
}

}  // namespace cohort::odl
