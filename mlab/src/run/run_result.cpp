#include "cohort/mlab/run/run_result.hpp"

#include <cstdio>

namespace cohort::mlab {

void print_summary(const Plan& plan, const RunResult& r, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line,
                "mlab: mission \"%s\" %s: %zu of %zu steps in %.1f s simulated (%llu ticks), %.2f s wall\n",
                plan.mission_name.c_str(), r.completed ? "completed" : "NOT completed", r.steps_done, r.steps_total,
                r.mission_time_s, static_cast<unsigned long long>(r.ticks), r.wall_s);
  out << line;
  if (r.simulated)
    std::snprintf(line, sizeof line,
                  "mlab: %zu robots, %zu lost; collisions robot-obstacle %llu, robot-robot %llu; trajectory hash %016llx\n",
                  r.robots, r.robots_lost, static_cast<unsigned long long>(r.obstacle_collisions),
                  static_cast<unsigned long long>(r.robot_collisions), static_cast<unsigned long long>(r.trajectory_hash));
  else if (r.robots_rejoined > 0)
    std::snprintf(line, sizeof line, "mlab: %zu robots, %zu lost; %zu times a lost robot rejoined\n", r.robots,
                  r.robots_lost, r.robots_rejoined);
  else
    std::snprintf(line, sizeof line, "mlab: %zu robots, %zu lost\n", r.robots, r.robots_lost);
  out << line;
  if (r.simulated && r.formation_samples > 0) {
    std::snprintf(line, sizeof line,
                  "mlab: formation error mean %.2f m, max %.2f m; out of formation %.1f%% of the time\n",
                  r.mean_formation_error_m, r.max_formation_error_m, 100.0 * r.out_of_formation_share);
    out << line;
  }
  if (r.team_key) {
    const auto& m = r.mlab_auth;
    const auto& t = r.robots_auth;
    std::snprintf(line, sizeof line,
                  "mlab: team key: mlab refused %llu unsigned, %llu forged, %llu replayed (took %llu); the robots "
                  "refused %llu unsigned, %llu forged, %llu replayed (took %llu)\n",
                  static_cast<unsigned long long>(m.unsigned_refused), static_cast<unsigned long long>(m.forged),
                  static_cast<unsigned long long>(m.replayed), static_cast<unsigned long long>(m.accepted),
                  static_cast<unsigned long long>(t.unsigned_refused), static_cast<unsigned long long>(t.forged),
                  static_cast<unsigned long long>(t.replayed), static_cast<unsigned long long>(t.accepted));
    out << line;
  }
}

}  // namespace cohort::mlab
