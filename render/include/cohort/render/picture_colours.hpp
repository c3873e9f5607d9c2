#pragma once
/// The colours of a run's picture, one per thing drawn, so that whatever else draws a
/// run (the web console's map) reads like the picture. Robots' colours are the
/// palette's (robot_palette.hpp); objects' are their own (x11_colour.hpp).

#include "cohort/render/rgb.hpp"

namespace cohort::render::colours {

// The overlay's control measures.
inline constexpr Rgb kPassagePoint{30, 70, 120};    ///< PP.
inline constexpr Rgb kAssemblyArea{40, 90, 190};    ///< AA.
inline constexpr Rgb kBattlePosition{20, 120, 50};  ///< BP.
inline constexpr Rgb kObjective{190, 30, 30};       ///< OBJ.
inline constexpr Rgb kAttackPosition{200, 100, 0};  ///< ATK.
inline constexpr Rgb kAxis{110, 50, 150};           ///< AXIS.
inline constexpr Rgb kBoundary{70, 70, 70};         ///< BOUNDARY.
inline constexpr Rgb kLine{30, 30, 30};             ///< PL, LDLC, SP.
inline constexpr Rgb kGap{0, 120, 120};             ///< GAP.
inline constexpr Rgb kDoor{150, 90, 30};            ///< DOOR.
inline constexpr Rgb kHallway{120, 120, 120};       ///< HALLWAY.
inline constexpr Rgb kRoomLabel{60, 60, 60};        ///< ROOM and HALLWAY names.
inline constexpr Rgb kMissionArea{180, 180, 180};   ///< The mission area's outline.
inline constexpr Rgb kTerrainLow{238, 232, 214};    ///< HEIGHTMAP: a cell at height 0 (or below).
inline constexpr Rgb kTerrainHigh{150, 120, 80};    ///< HEIGHTMAP: a cell at size_z (or above).

// The world.
inline constexpr Rgb kObstacle{51, 51, 51};
inline constexpr Rgb kWall{15, 15, 15};
inline constexpr Rgb kObjectOutline{40, 40, 40};

// The robots' marks.
inline constexpr Rgb kMarkOutline{20, 20, 20};  ///< Around a robot's end mark, and its heading and lost cross.
inline constexpr Rgb kWhite{255, 255, 255};     ///< Inside a robot's start mark.

}  // namespace cohort::render::colours
