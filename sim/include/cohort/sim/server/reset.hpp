#pragma once
/// What the simulation server does on a RESET control message: the same run again from
/// its start, under the same server and robot processes.

#include "cohort/odl/overlay.hpp"
#include "cohort/sim/server/lcm_server.hpp"
#include "cohort/sim/server/simulation.hpp"

#include <memory>
#include <string>

namespace cohort::sim {

/// Carries out the RESET `server` reported (`reset_requested()`): builds the run again
/// from `overlay` and `config` -- robots at their starts, time 0, the same obstacle
/// field, a fresh trajectory hash -- takes out again the robots the server has lost
/// (they stay out), and hands the new run to the server, which clears the request and
/// counts ticks from 0. `simulation` then holds the new run; the old one is gone.
/// Returns false, with `error` set and nothing changed, when the run cannot be built.
bool apply_reset(LcmServer& server, const odl::Overlay& overlay, const SimulationConfig& config,
                 std::unique_ptr<Simulation>& simulation, std::string* error);

}  // namespace cohort::sim
