#pragma once
/// What one console's pages are fed, whatever the run: the scene, the robots' trails
/// so far (for a page that opens late), and frames that carry only what changed of
/// the robots' reports and what happened since the frame before. `mlab run --serve`
/// and `mlab watch` each fill one.

#include "cohort/console/frame.hpp"
#include "cohort/console/scene.hpp"

#include <chrono>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace cohort::console {

/// How trails are kept.
struct TrailOptions {
  /// A trail takes a point once its robot is this far from the last, m (at least a
  /// two-thousandth of the mission area's diagonal).
  double step_m = 0.25;
  /// Points a trail keeps; past it every other older point goes (the trail coarsens,
  /// it never ends).
  std::size_t max_points = 4000;
};

class ConsoleFeed {
 public:
  explicit ConsoleFeed(ConsoleScene scene = {}, TrailOptions trails = {});

  /// A new scene. For another run (`fresh_run`) trails, reports and events start
  /// again; otherwise (a robot more in the same run) they go on.
  void set_scene(ConsoleScene scene, bool fresh_run = true);
  const ConsoleScene& scene() const { return scene_; }

  /// Takes where the robots are now (every turn: the trails miss nothing).
  void track(const mlab::TeamView& view);
  /// Something for the next frame.
  void add_event(FrameEvent event);

  /// The next frame: `frame` with the reports in `reports` that changed since the
  /// frame before, the events added since then after its own, and the measured pace
  /// (from `wall_s` and `time_s`). Forgets the events.
  std::string next_frame(ConsoleFrame frame, const std::vector<mlab::RobotReport>& reports);

  /// {"type":"trails", ...}: every robot's trail so far, for a page that opens now.
  std::string trails_json() const;
  /// {"type":"reports", ...}: every robot's latest report, for a page that opens now.
  std::string reports_json() const;
  /// {"type":"log", ...}: the latest events (up to kLogLength), for a page that opens now.
  std::string log_json() const;

  /// How many of the latest events a page that opens gets.
  static constexpr std::size_t kLogLength = 200;

  /// Points kept in every trail together.
  std::size_t trail_points() const;

 private:
  ConsoleScene scene_;
  TrailOptions options_;
  double step_m_ = 0.25;
  std::map<std::int32_t, std::vector<runtime::Vec2>> trails_;
  std::map<std::int32_t, mlab::RobotReport> reports_;
  std::vector<FrameEvent> events_;
  std::deque<FrameEvent> log_;  // the latest kLogLength events sent
  std::deque<std::pair<double, double>> pace_samples_;  // (wall s, mission s), the last seconds
};

}  // namespace cohort::console
