#include "cohort/odl/overlay.hpp"

#include <algorithm>

namespace cohort::odl {

std::string_view keyword(MeasureKind kind) {
  switch (kind) {
    case MeasureKind::pp: return "PP";
    case MeasureKind::obstacle: return "OBSTACLE";
    case MeasureKind::boundary: return "BOUNDARY";
    case MeasureKind::aa: return "AA";
    case MeasureKind::bp: return "BP";
    case MeasureKind::obj: return "OBJ";
    case MeasureKind::atk: return "ATK";
    case MeasureKind::axis: return "AXIS";
    case MeasureKind::gap: return "GAP";
    case MeasureKind::pl: return "PL";
    case MeasureKind::ldlc: return "LDLC";
    case MeasureKind::sp: return "SP";
    case MeasureKind::attractor: return "ATTRACTOR";
    case MeasureKind::basket: return "BASKET";
    case MeasureKind::object: return "OBJECT";
    case MeasureKind::wall: return "WALL";
    case MeasureKind::room: return "ROOM";
    case MeasureKind::door: return "DOOR";
    case MeasureKind::hallway: return "HALLWAY";
  }
  return "?";
}

namespace {

bool same_name(std::string_view a, std::string_view b) {
  auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [&](char x, char y) { return lower(x) == lower(y); });
}

}  // namespace

const Measure* Overlay::find(MeasureKind kind, std::string_view name) const {
  for (const auto& m : measures)
    if (m.kind == kind && same_name(m.name, name)) return &m;
  return nullptr;
}

std::size_t Overlay::count(MeasureKind kind) const {
  return static_cast<std::size_t>(
      std::count_if(measures.begin(), measures.end(), [&](const Measure& m) { return m.kind == kind; }));
}

}  // namespace cohort::odl
