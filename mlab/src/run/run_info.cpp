#include "cohort/mlab/run/run_info.hpp"

#include "cohort/odl/parser.hpp"
#include "cohort/odl/scene.hpp"
#include "cohort/support/diagnostic.hpp"

#include <cmath>
#include <filesystem>

namespace cohort::mlab {

lcmt_run_info make_run_info(const Plan& plan, const render::WorldState& world, bool solid_boundaries,
                            const RunMeasure& measure, std::int64_t utime) {
  auto absolute = [](const std::string& path) {
    std::error_code ec;
    const auto p = std::filesystem::absolute(path, ec);
    return ec ? path : p.lexically_normal().string();
  };
  lcmt_run_info info{};
  info.utime = utime;
  info.mission_name = plan.mission_name;
  info.script_path = absolute(plan.script_path);
  info.overlay_path = plan.overlay_path.empty() ? "" : absolute(plan.overlay_path);
  for (const auto& body : world.robots) {
    info.robot_ids.push_back(body.id);
    const auto id = static_cast<std::size_t>(body.id);
    info.robot_names.push_back(id < plan.robots.size() ? plan.robots[id].name : "robot " + std::to_string(body.id));
    info.robot_radii_m.push_back(body.radius_m);
  }
  info.num_robots = static_cast<std::int32_t>(info.robot_ids.size());
  for (const auto& o : world.obstacles) {
    lcmt_vec2 c{};
    c.x = o.centre_m.x();
    c.y = o.centre_m.y();
    info.obstacle_centres_m.push_back(c);
    info.obstacle_radii_m.push_back(o.radius_m);
  }
  info.num_obstacles = static_cast<std::int32_t>(info.obstacle_radii_m.size());
  info.solid_boundaries = solid_boundaries;
  info.formation_spacing_m = measure.formation_spacing_m;
  info.formation_slop_m = measure.formation_slop_m;
  info.arrival_radius_m = measure.arrival_radius_m;
  return info;
}

RunInfoWorld world_of_run_info(const lcmt_run_info& info, const std::string& overlay_path) {
  RunInfoWorld r;
  r.overlay_path = overlay_path.empty() ? info.overlay_path : overlay_path;
  if (!r.overlay_path.empty()) {
    support::Diagnostics diags;
    r.overlay_read = odl::load_overlay(r.overlay_path, &r.overlay, diags);
    if (!r.overlay_read) r.overlay = {};
  }
  std::string why;
  odl::SceneOptions drawn;
  drawn.solid_boundaries = info.solid_boundaries;
  odl::OverlayScene scene;
  if (!odl::build_overlay_scene(r.overlay, drawn, &scene, &why)) scene = {};
  r.world = render::world_of(std::move(scene));
  for (std::size_t i = 0; i < info.obstacle_radii_m.size() && i < info.obstacle_centres_m.size(); ++i) {
    const render::CircleObstacle o{{info.obstacle_centres_m[i].x, info.obstacle_centres_m[i].y}, info.obstacle_radii_m[i]};
    if (o.radius_m > 0 && std::isfinite(o.radius_m) && runtime::is_finite(o.centre_m)) r.world.obstacles.push_back(o);
  }
  return r;
}

}  // namespace cohort::mlab
