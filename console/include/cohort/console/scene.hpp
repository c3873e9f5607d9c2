#pragma once
/// What a console shows of a run that does not change while it goes: the mission's
/// overlay and world, its robots with their colours, its units and steps, and what
/// the operator can move (personality traits, parameters). Sent to a page when it
/// opens, and again when it changes (`mlab watch` sees a new run start).

#include "cohort/mlab/plan.hpp"
#include "cohort/odl/overlay.hpp"
#include "cohort/render/rgb.hpp"
#include "cohort/render/world_state.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace cohort::console {

struct SceneRobot {
  std::int32_t id = -1;
  std::string name;        ///< "scouts-1-2", as the picture's legend names it.
  std::string unit;        ///< Its innermost unit; "" when not known.
  double radius_m = 0.5;
  render::Rgb colour;      ///< The picture's colour for it (by its place in the list).
};

struct SceneStep {
  std::string label;  ///< "2a".
  std::string text;   ///< Its commands in words: "scouts MOVETO PP-Bend (wedge)".
};

/// A personality trait: a slider that moves several parameters at once.
struct SceneTrait {
  std::string title;              ///< "Aggressiveness".
  std::vector<std::string> keys;  ///< The parameters it moves.
};

/// A parameter the operator can set by itself.
struct SceneParameter {
  std::string key;
  double min = 0.0, max = 0.0;  ///< The range the robots take.
  std::string units;
  std::string description;
};

struct ConsoleScene {
  std::string source = "run";   ///< "run" (mlab run --serve) or "watch" (mlab watch).
  std::string mission_name;
  std::string script_path;
  odl::Overlay overlay;         ///< Its control measures are drawn.
  render::WorldState world;     ///< The static world: area, obstacles, walls, objects (robots unused).
  std::vector<SceneRobot> robots;
  std::vector<std::string> units;
  std::vector<SceneStep> steps;
  std::vector<SceneTrait> traits;
  std::vector<SceneParameter> parameters;
  bool pacing = false;          ///< The run can be paused and stepped (a lockstep simulation).
};

/// The scene of `plan` over `world` (the simulator's first state, or the overlay's
/// scene for robots out there): robots named and coloured in plan order, as the
/// picture does; units and steps in script order.
ConsoleScene scene_of(const mlab::Plan& plan, const render::WorldState& world);

/// The scene as the page takes it: {"type":"scene", ...} (docs/console.md).
/// `may_control` tells the page whether to offer the controls.
std::string scene_json(const ConsoleScene& scene, bool may_control);

}  // namespace cohort::console
