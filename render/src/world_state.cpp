#include "cohort/render/world_state.hpp"

namespace cohort::render {

WorldState world_of(odl::OverlayScene scene) {
  WorldState w;
  w.area_min_m = scene.area_min_m;
  w.area_max_m = scene.area_max_m;
  w.obstacles = std::move(scene.obstacles);
  w.walls = std::move(scene.walls);
  w.objects = std::move(scene.objects);
  return w;
}

}  // namespace cohort::render
