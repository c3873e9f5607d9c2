#include "cohort/odl/describe.hpp"

#include "cohort/support/format_number.hpp"

#include <array>

namespace cohort::odl {
namespace {

// Every kind in keyword order (the order of MeasureKind).
constexpr std::array<MeasureKind, 19> kKinds{
    MeasureKind::pp,        MeasureKind::obstacle, MeasureKind::boundary, MeasureKind::aa,   MeasureKind::bp,
    MeasureKind::obj,       MeasureKind::atk,      MeasureKind::axis,     MeasureKind::gap,  MeasureKind::pl,
    MeasureKind::ldlc,      MeasureKind::sp,       MeasureKind::attractor, MeasureKind::basket,
    MeasureKind::object,    MeasureKind::wall,     MeasureKind::room,     MeasureKind::door, MeasureKind::hallway,
};

bool is_named(MeasureKind kind) {
  switch (kind) {
    case MeasureKind::obstacle:
    case MeasureKind::attractor:
    case MeasureKind::basket:
    case MeasureKind::object:
    case MeasureKind::wall: return false;
    default: return true;
  }
}

std::string_view size_word(MeasureKind kind) {
  switch (kind) {
    case MeasureKind::axis:
    case MeasureKind::gap:
    case MeasureKind::hallway: return "width";
    default: return "radius";
  }
}

std::string_view mobility_word(Mobility mobility) {
  switch (mobility) {
    case Mobility::fixed: return "FIXED";
    case Mobility::movable: return "MOVABLE";
    case Mobility::container: return "CONTAINER";
  }
  return "FIXED";
}

std::string text_or_dash(const std::string& s) { return s.empty() ? "-" : s; }

void append_point(std::string& out, const Vec2& p) {
  out += "(" + support::shortest_number(p.x()) + ", " + support::shortest_number(p.y()) + ")";
}

}  // namespace

std::string describe(const Overlay& overlay) {
  std::string out;
  out += "file: " + text_or_dash(overlay.file) + "\n";
  out += "scenario: " + text_or_dash(overlay.scenario) + "\n";
  out += "site: " + text_or_dash(overlay.site) + "\n";
  out += "origin: ";
  if (overlay.utm_origin) {
    out += "UTM lat " + support::shortest_number(overlay.utm_origin->lat_deg) + " lon " +
           support::shortest_number(overlay.utm_origin->lon_deg);
  } else {
    out += overlay.origin
               ? support::shortest_number(overlay.origin->x()) + " " + support::shortest_number(overlay.origin->y())
               : "-";
  }
  if (overlay.heading_deg) out += "\nheading: " + support::shortest_number(*overlay.heading_deg) + " deg";
  out += "\nmission area: ";
  out += overlay.mission_area ? support::shortest_number(overlay.mission_area->x()) + " x " +
                                    support::shortest_number(overlay.mission_area->y())
                              : "-";
  if (const auto& h = overlay.heightmap) {
    out += "\nheightmap: \"" + h->file + "\" " + support::shortest_number(h->size_m.x()) + " x " +
           support::shortest_number(h->size_m.y()) + " x " + support::shortest_number(h->size_z_m) + " scale " +
           support::shortest_number(h->scale) + ", ";
    out += h->rows == 0 ? std::string("not read")
                        : std::to_string(h->columns) + " x " + std::to_string(h->rows) + " heights";
  }
  out += "\nmaps: ";
  if (overlay.maps.empty()) out += "-";
  for (std::size_t i = 0; i < overlay.maps.size(); ++i) out += (i == 0 ? "" : ", ") + overlay.maps[i];
  out += "\nmeasures: " + std::to_string(overlay.measures.size());
  std::string counts;
  for (const MeasureKind kind : kKinds) {
    const std::size_t n = overlay.count(kind);
    if (n == 0) continue;
    counts += (counts.empty() ? "" : ", ") + std::string(keyword(kind)) + " " + std::to_string(n);
  }
  if (!counts.empty()) out += " (" + counts + ")";
  out += "\n";
  for (const Measure& m : overlay.measures) {
    out += keyword(m.kind);
    if (is_named(m.kind) || !m.name.empty() || m.hidden) {
      out += " \"" + m.name + "\"";
      if (m.hidden) out += " (hidden)";
    }
    for (const Vec2& p : m.points) {
      out += " ";
      append_point(out, p);
    }
    if (m.size) out += " " + std::string(size_word(m.kind)) + " " + support::shortest_number(*m.size);
    if (!m.extents.empty()) {
      out += " extents";
      for (const Vec2& p : m.extents) {
        out += " ";
        append_point(out, p);
      }
    }
    if (m.kind == MeasureKind::object) out += " " + std::string(mobility_word(m.mobility));
    if (!m.colour.empty()) out += " colour \"" + m.colour + "\"";
    out += "\n";
  }
  return out;
}

}  // namespace cohort::odl
