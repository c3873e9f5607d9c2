#pragma once
/// The world state as the lcmt_sim_state message (COHORT/SIM/STATE): every robot's
/// pose, speed, liveness, collision counts and FSA state after a tick, and every
/// object's place.

#include "cohort/lcmt_sim_state.hpp"
#include "cohort/sim/world_state.hpp"

namespace cohort::sim {

/// Fills `out` from `world` (reusing its vectors' capacity); `utime` is simulated time.
void to_message(const WorldState& world, lcmt_sim_state& out);

}  // namespace cohort::sim
