#pragma once
/// Normally distributed noise for the simulated sensors, drawn from the runtime's one
/// random number generator by the Box-Muller transform (written here, not taken from
/// <random>, whose distributions differ between standard libraries).

#include "cohort/runtime/geometry.hpp"
#include "cohort/runtime/rng.hpp"

namespace cohort::sim {

/// Two independent standard normal values (mean 0, sigma 1) from two uniform draws:
/// with u1 in (0, 1] and u2 in [0, 1), r = sqrt(-2 ln u1) and the pair is
/// (r cos 2 pi u2, r sin 2 pi u2). Always finite (|value| < 8.6). Advances `rng` by
/// two draws.
runtime::Vec2 standard_normal_pair(runtime::Rng& rng);

/// One standard normal value (the first of a pair; the second is discarded).
double standard_normal(runtime::Rng& rng);

}  // namespace cohort::sim
