#pragma once
/// The legs of a mission, as the Formation Expert sees them (report, section 2.5): for
/// every command that moves a unit (MOVETO, SWEEPTO, FOLLOW), the way from where the
/// unit stands when the step starts through the command's points, and what a rule can
/// ask of it (rule_base.hpp's keys). The obstacles are those `mlab run` would simulate:
/// the overlay's, and the random field of the SET lines made by the same seeded
/// generator with the same keep-clear circles (run/world_setup.hpp).

#include "cohort/mlab/advise/rule_base.hpp"
#include "cohort/mlab/plan.hpp"
#include "cohort/mlab/run/mission_executor.hpp"
#include "cohort/mlab/run/world_setup.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace cohort::mlab::advise {

/// The maintain-formation zones of an architecture's robots: the keys a NEW-ROBOT
/// sets them with, and the values the robot has when it sets none.
struct ZoneKeys {
  const char* dead_zone_key;         ///< The dead zone's radius, m.
  const char* controlled_zone_key;   ///< The controlled zone: its length beyond the dead zone, or its outer radius.
  bool controlled_is_length;         ///< True: the key holds outer radius - dead zone (the scouts' saturation length).
  double dead_zone_m;                ///< The robot's own default dead zone.
  double controlled_zone_m;          ///< The robot's own default outer radius of the controlled zone.
};

/// aura: the scouts (robots/scouts.cdl): formation_dead_zone_radius 5 m and
/// formation_saturation_length 20 m (outer radius 25 m); ugv: the Hummer platoon
/// (examples/hummer_platoon): formation_dead_zone 2 m and formation_controlled_zone 10 m.
ZoneKeys zone_keys(Architecture architecture);

/// What a rule can ask of a leg, and what the unit does there now.
struct LegFacts {
  double length_m = 0.0;       ///< Along the leg's path.
  double turn_deg = 0.0;       ///< The largest turn at its points (FOLLOW) and from its last segment into the unit's next leg.
  double density = 0.0;        ///< Percent of the corridor covered by obstacles, 0..100.
  double narrowest_m = 0.0;    ///< The narrowest free width across the corridor along the leg.
  int team_size = 0;           ///< The unit's robots.
  double spacing_m = 0.0;      ///< The unit's formation_spacing (the largest its robots set; mlab's 50 m when none).
  Architecture architecture = Architecture::aura;
  double corridor_half_width_m = 0.0;  ///< team_size * spacing_m / 2: as wide as the team abreast.
  runtime::FormationShape formation = runtime::FormationShape::none;  ///< The formation the command moves in now.
  double dead_zone_m = 0.0;        ///< The unit's robots' zones now (their keys, else zone_keys' defaults).
  double controlled_zone_m = 0.0;

  /// The keys' values, by rule_base.hpp's Key.
  void key_values(double (&out)[6]) const;
};

/// One leg: one moving command of one step.
struct Leg {
  std::size_t step = 0;     ///< Index into Plan::steps.
  std::size_t command = 0;  ///< Index into the step's commands.
  std::size_t unit = 0;     ///< Index into Plan::units.
  std::vector<runtime::Vec2> path;  ///< The unit's centre when the step starts, then the command's points.
  LegFacts facts;
};

/// How the legs are measured: the world as `mlab run` would make it.
struct LegOptions {
  RobotDefaults defaults;
  WorldOptions world;
};

/// Every leg of `plan`, in step order. The unit's centre starts at its robots' START
/// places and moves to each command's last point (OCCUPY's too). False with `*error`
/// when the world cannot be made as `mlab run` would refuse it (an invalid obstacle
/// field, an overlay measure that cannot be built).
bool analyse_legs(const Plan& plan, const LegOptions& options, std::vector<Leg>* out, std::string* error);

}  // namespace cohort::mlab::advise
