#pragma once
// The layers of a run's picture, drawn onto a Canvas in this order: the overlay's
// control measures, the world (walls, obstacles, objects), the robots' trails and
// marks, the run's marks (the operator's actions), then the title band and the
// scale-bar-and-legend band.

#include "canvas.hpp"
#include "cohort/render/render_options.hpp"
#include "cohort/render/run_record.hpp"

namespace cohort::render {

/// The mission area's outline and every control measure (labels queued on the
/// canvas). Without a recorded world it also draws the overlay's own obstacles,
/// walls and objects.
void draw_overlay(Canvas& canvas, const RunRecord& record, const RenderOptions& options);

/// The recorded world's walls, obstacles and objects (nothing without a world).
void draw_world(Canvas& canvas, const RunRecord& record);

/// Every robot's trail, then the start marks, then the end marks with headings.
void draw_trails(Canvas& canvas, const RunRecord& record, const RenderOptions& options);

/// The run's marks (operator actions), numbered in time order, with their labels queued.
void draw_marks(Canvas& canvas, const RunRecord& record, const RenderOptions& options);

/// The title band (title, site, robot count, duration) and the band under the map
/// (scale bar, legend).
void draw_bands(Canvas& canvas, const RunRecord& record, const RenderOptions& options);

/// The shared look of obstacles and walls, also used for the overlay's own.
void fill_obstacle(Canvas& canvas, const Vec2& centre_m, double radius_m);
void stroke_wall(Canvas& canvas, const std::vector<Vec2>& points_m, bool closed);
void draw_object(Canvas& canvas, const Vec2& centre_m, double radius_m, const Rgb& colour, bool container);

}  // namespace cohort::render
