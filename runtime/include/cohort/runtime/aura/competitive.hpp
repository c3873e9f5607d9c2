#pragma once
/// Competitive coordination (AuRA): one behavior wins and alone drives the robot.

#include "cohort/runtime/aura/cooperative.hpp"
#include "cohort/runtime/geometry.hpp"

#include <cstddef>
#include <span>

namespace cohort::runtime {

enum class CompetitionRule {
  priority,   ///< The highest-priority behavior with a non-zero output wins.
  strongest,  ///< The behavior with the longest gain-weighted output wins.
};

/// One competitor's output this cycle.
struct Competitor {
  Vec2 vector = Vec2::Zero();
  double gain = 1.0;
  int priority = 0;  ///< Higher wins under CompetitionRule::priority.
};

struct CompetitionResult {
  bool has_winner = false;  ///< False when every output is zero (or not finite).
  std::size_t winner = 0;   ///< Index into the competitors.
  Vec2 velocity_mps = Vec2::Zero();
};

/// Picks the winner. Ties are broken by strength, then by the lower index, so the
/// result never depends on anything but the inputs. The winner's gain-weighted
/// vector is scaled and clipped as in cooperative coordination.
CompetitionResult compete(CompetitionRule rule, std::span<const Competitor> competitors, const DriveLimits& limits);

}  // namespace cohort::runtime
