#pragma once
/// An ODL overlay (MissionLab's Overlay Description Language) as plain data: the
/// scenario's header statements and its control measures, in file order.
/// Coordinates are the overlay's own (metres in the original demos).

#include "cohort/runtime/geometry.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::odl {

using runtime::Vec2;

/// Every statement kind that can stand under CONTROL MEASURES.
enum class MeasureKind : std::uint8_t {
  pp,         ///< Passage point: PP name x y [radius].
  obstacle,   ///< OBSTACLE x y radius.
  boundary,   ///< BOUNDARY name points...
  aa,         ///< Assembly area: AA name points...
  bp,         ///< Battle position: BP name points... [radius].
  obj,        ///< Objective: OBJ name points... [radius].
  atk,        ///< Attack position: ATK name points... [radius].
  axis,       ///< Axis of advance: AXIS name points... [width].
  gap,        ///< GAP name x1 y1 x2 y2 [width].
  pl,         ///< Phase line: PL name points...
  ldlc,       ///< Line of departure / line of contact: LDLC name points...
  sp,         ///< Start point: SP name points...
  attractor,  ///< ATTRACTOR x y radius [colour].
  basket,     ///< BASKET x y radius [colour].
  object,     ///< OBJECT x y radius MOVABLE|FIXED|CONTAINER colour.
  wall,       ///< WALL [name] points... (a polyline).
  room,       ///< ROOM name points... (a closed polygon of walls).
  door,       ///< DOOR name x1 y1 x2 y2 (an opening in a wall).
  hallway,    ///< HALLWAY name points... width, or HALLWAY name CENTERLINE ... WIDTH w [EXTENTS ...].
};

/// The keyword of a kind, as ODL writes it ("PP", "OBSTACLE", ...).
std::string_view keyword(MeasureKind kind);

/// How an OBJECT behaves.
enum class Mobility : std::uint8_t { fixed, movable, container };

/// One control measure.
struct Measure {
  MeasureKind kind = MeasureKind::pp;
  std::string name;             ///< Without quotes and without a trailing '*'; "" when unnamed.
  bool hidden = false;          ///< The name ended in '*': not drawn with a label.
  std::vector<Vec2> points;     ///< One or more, as written.
  std::optional<double> size;   ///< A radius (PP, OBSTACLE, BP, ...) or a width (AXIS, GAP, HALLWAY).
  Mobility mobility = Mobility::fixed;  ///< OBJECT only.
  std::string colour;           ///< OBJECT, ATTRACTOR, BASKET; "" when not given.
  std::vector<Vec2> extents;    ///< HALLWAY ... EXTENTS: its four corners as written; kept, not used.
  int line = 0;                 ///< Where the statement starts (1-based).
  int column = 0;
};

/// ORIGIN UTM LAT lat LON lon: where the overlay's (0, 0) lies on the Earth.
struct GeoOrigin {
  double lat_deg = 0.0;  ///< North positive, -90..90.
  double lon_deg = 0.0;  ///< East positive, -180..180.
};

/// HEIGHTMAP file size_x size_y size_z scale: the terrain under the overlay, and the
/// heights read from its file (docs/odl.md, "Heightmaps", gives the file's format).
struct Heightmap {
  std::string file;            ///< As written; found relative to the overlay's folder.
  Vec2 size_m;                 ///< The terrain's extent, from (0, 0) to (size_x, size_y).
  double size_z_m = 0.0;       ///< The height drawn darkest; lower ones are lighter.
  double scale = 1.0;          ///< Metres per unit of the file's numbers.
  int columns = 0;             ///< Heights per row; 0 while the file is not read.
  int rows = 0;                ///< Rows; 0 while the file is not read.
  std::vector<double> heights_m;  ///< rows x columns, metres (the file's numbers x scale); row 0 is the top (largest y).
  int line = 0;                ///< Where the statement starts (1-based).
  int column = 0;
};

struct Overlay {
  std::string file;                    ///< As given to the parser.
  std::string scenario;                ///< SCENARIO "..."
  std::string site;                    ///< SITE "..."
  std::optional<Vec2> origin;          ///< ORIGIN x y (the last ORIGIN holds: unset when it is UTM)
  std::optional<GeoOrigin> utm_origin; ///< ORIGIN UTM LAT lat LON lon (unset when the last ORIGIN is x y)
  std::optional<double> heading_deg;   ///< HEADING degrees, as written
  std::optional<Heightmap> heightmap;  ///< HEIGHTMAP file size_x size_y size_z scale
  std::optional<Vec2> mission_area;    ///< MISSION-AREA width height
  std::vector<std::string> maps;       ///< LOAD-MAP "file", as written
  std::vector<Measure> measures;       ///< In file order.

  /// The measure of `kind` named `name` (case-insensitive), or null.
  const Measure* find(MeasureKind kind, std::string_view name) const;
  /// How many measures of `kind` the overlay holds.
  std::size_t count(MeasureKind kind) const;
};

}  // namespace cohort::odl
