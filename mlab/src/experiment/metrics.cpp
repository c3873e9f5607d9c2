#include "cohort/mlab/experiment/metrics.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace cohort::mlab {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// Ratios of counts over every robot of the run, or of one robot.
template <class Numerator, class Denominator>
double ratio_over_robots(const RunTrace& t, Numerator num, Denominator den) {
  double n = 0.0, d = 0.0;
  for (const auto& r : t.robots) {
    n += num(r);
    d += den(r);
  }
  return d > 0.0 ? n / d : kNone;
}

double formation_error_of(const RobotTrace& r) {
  return r.formation_samples > 0 ? r.formation_error_sum_m / static_cast<double>(r.formation_samples) : kNone;
}
double out_of_formation_of(const RobotTrace& r) {
  return r.formation_samples > 0
             ? 100.0 * static_cast<double>(r.out_of_formation_samples) / static_cast<double>(r.formation_samples)
             : kNone;
}
// Straight lines shorter than this give no ratio (a robot that stayed, or came back).
constexpr double kMinStraightLineM = 1.0;
double path_ratio_of(const RobotTrace& r) {
  const double straight = std::hypot(r.end_x_m - r.start_x_m, r.end_y_m - r.start_y_m);
  return r.seen && straight >= kMinStraightLineM ? r.path_length_m / straight : kNone;
}

const std::array kMetrics{
    Metric{"formation_error_m", "m", MetricScope::per_robot,
           "Distance from the robot to its formation station, averaged over the ticks at which it keeps one "
           "(the run: over all its robots' such ticks)",
           [](const RunTrace& t) {
             return ratio_over_robots(
                 t, [](const RobotTrace& r) { return r.formation_error_sum_m; },
                 [](const RobotTrace& r) { return static_cast<double>(r.formation_samples); });
           },
           [](const RunTrace&, const RobotTrace& r) { return formation_error_of(r); }},
    Metric{"formation_error_max_m", "m", MetricScope::per_robot,
           "The largest distance from the robot to its station at any tick",
           [](const RunTrace& t) {
             double m = kNone;
             for (const auto& r : t.robots)
               if (r.formation_samples > 0 && (std::isnan(m) || r.formation_error_max_m > m)) m = r.formation_error_max_m;
             return m;
           },
           [](const RunTrace&, const RobotTrace& r) { return r.formation_samples > 0 ? r.formation_error_max_m : kNone; }},
    Metric{"out_of_formation_pct", "%", MetricScope::per_robot,
           "Share of the ticks with a station at which the robot is farther from it than the formation slop",
           [](const RunTrace& t) {
             const double share = ratio_over_robots(
                 t, [](const RobotTrace& r) { return static_cast<double>(r.out_of_formation_samples); },
                 [](const RobotTrace& r) { return static_cast<double>(r.formation_samples); });
             return 100.0 * share;
           },
           [](const RunTrace&, const RobotTrace& r) { return out_of_formation_of(r); }},
    Metric{"path_ratio", "ratio", MetricScope::per_robot,
           "Length of the robot's path over the straight line from its first position to its last "
           "(none under 1 m; the run: the mean over its robots)",
           [](const RunTrace& t) {
             double sum = 0.0;
             int n = 0;
             for (const auto& r : t.robots)
               if (const double x = path_ratio_of(r); !std::isnan(x)) {
                 sum += x;
                 ++n;
               }
             return n > 0 ? sum / n : kNone;
           },
           [](const RunTrace&, const RobotTrace& r) { return path_ratio_of(r); }},
    Metric{"path_length_m", "m", MetricScope::per_robot,
           "Length of the robot's path, its positions tick to tick (the run: the mean over its robots)",
           [](const RunTrace& t) {
             double sum = 0.0;
             for (const auto& r : t.robots) sum += r.path_length_m;
             return t.robots.empty() ? kNone : sum / static_cast<double>(t.robots.size());
           },
           [](const RunTrace&, const RobotTrace& r) { return r.path_length_m; }},
    Metric{"completed", "bool", MetricScope::per_run, "1 when the mission completed, 0 otherwise",
           [](const RunTrace& t) { return t.completed ? 1.0 : 0.0; }, nullptr},
    Metric{"time_to_complete_s", "s", MetricScope::per_run,
           "Mission time at which the mission completed; none when it did not",
           [](const RunTrace& t) { return t.completed ? t.completed_time_s : kNone; }, nullptr},
    Metric{"mission_time_s", "s", MetricScope::per_run, "Mission time of the run's last world state",
           [](const RunTrace& t) { return t.end_time_s; }, nullptr},
    Metric{"steps_done", "count", MetricScope::per_run, "Mission steps reported done",
           [](const RunTrace& t) { return static_cast<double>(t.steps_done); }, nullptr},
    Metric{"obstacle_collisions", "count", MetricScope::per_robot,
           "Contacts begun between the robot and obstacles or walls (the run: the sum over its robots)",
           [](const RunTrace& t) {
             double n = 0.0;
             for (const auto& r : t.robots) n += static_cast<double>(r.obstacle_collisions);
             return n;
           },
           [](const RunTrace&, const RobotTrace& r) { return static_cast<double>(r.obstacle_collisions); }},
    Metric{"robot_collisions", "count", MetricScope::per_robot,
           "Contacts begun between the robot and other robots (the run: each contact once, half the sum over "
           "its robots)",
           [](const RunTrace& t) {
             double n = 0.0;
             for (const auto& r : t.robots) n += static_cast<double>(r.robot_collisions);
             return n / 2.0;
           },
           [](const RunTrace&, const RobotTrace& r) { return static_cast<double>(r.robot_collisions); }},
    Metric{"attractors_delivered", "count", MetricScope::per_run,
           "Attractors in a container and carried by no robot in the last world state (foraging); none "
           "without attractors",
           [](const RunTrace& t) { return t.attractors > 0 ? static_cast<double>(t.delivered) : kNone; }, nullptr},
    Metric{"all_delivered_s", "s", MetricScope::per_run,
           "Mission time of the first world state in which every attractor was delivered; none when that never "
           "happened",
           [](const RunTrace& t) { return t.all_delivered_s >= 0.0 ? t.all_delivered_s : kNone; }, nullptr},
    Metric{"grazed_pct", "%", MetricScope::per_run,
           "Share of the mission area's 5 m cells that a live robot's centre was in at some tick (grazing)",
           [](const RunTrace& t) { return t.grazed_pct >= 0.0 ? t.grazed_pct : kNone; }, nullptr},
    Metric{"robots_penned", "count", MetricScope::per_run,
           "Live robots within the radius of the container coloured \"pen\" in the last world state (herding)",
           [](const RunTrace& t) { return static_cast<double>(t.penned); }, nullptr},
};

}  // namespace

std::span<const Metric> all_metrics() { return kMetrics; }

const Metric* find_metric(std::string_view name) {
  for (const auto& m : kMetrics)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace cohort::mlab
