#include "cohort/runtime/aura/competitive.hpp"

namespace cohort::runtime {

CompetitionResult compete(CompetitionRule rule, std::span<const Competitor> competitors, const DriveLimits& limits) {
  CompetitionResult result;
  double best_strength = 0.0;
  int best_priority = 0;
  for (std::size_t i = 0; i < competitors.size(); ++i) {
    const Vec2 term = competitors[i].vector * competitors[i].gain;
    if (!is_finite(term)) continue;
    const double strength = term.norm();
    if (strength == 0.0) continue;
    bool better;
    if (!result.has_winner) {
      better = true;
    } else if (rule == CompetitionRule::priority && competitors[i].priority != best_priority) {
      better = competitors[i].priority > best_priority;
    } else {
      better = strength > best_strength;
    }
    if (better) {
      result.has_winner = true;
      result.winner = i;
      best_strength = strength;
      best_priority = competitors[i].priority;
    }
  }
  if (result.has_winner) {
    CooperativeSum only;
    only.add(competitors[result.winner].vector, competitors[result.winner].gain);
    result.velocity_mps = only.velocity(limits);
  }
  return result;
}

}  // namespace cohort::runtime
