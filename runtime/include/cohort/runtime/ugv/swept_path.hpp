#pragma once
/// The path a car-like vehicle sweeps at a fixed steering angle: a circle of
/// curvature tan(steer) / wheelbase (bicycle model) through the vehicle's reference
/// point, and where along it the vehicle first touches a round obstacle. Used by
/// avoid_obstacles_steer (per arc) and obstacle_speed (along the current arc).
///
/// Egocentric frame: origin at the vehicle's reference point, +x forward, +y left.

#include "cohort/runtime/geometry.hpp"

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace cohort::runtime::ugv {

/// The vehicle's size as the obstacle checks see it.
struct VehicleGeometry {
  double wheelbase_m = 3.3;   ///< Axle to axle (a HMMWV's: 3.30 m), > 0.
  double half_width_m = 1.1;  ///< Half the body width (a HMMWV is 2.16 m wide), >= 0.
};

/// wheelbase_m finite and > 0, half_width_m finite and >= 0. Messages name
/// "<owner>.wheelbase_m = <value>" etc.
bool validate(const VehicleGeometry& vehicle, std::string* error, std::string_view owner = "vehicle");

/// Path curvature, 1/m (+ bends left), for front-wheel angle `steer_rad`
/// (+ left, |steer| < pi/2) and `wheelbase_m` > 0.
double path_curvature_per_m(double steer_rad, double wheelbase_m);

/// Point reached after driving `arc_length_m` from the origin along the path of
/// curvature `curvature_per_m`, starting along +x. Exact for any curvature,
/// including 0 (a straight line).
Vec2 path_point_m(double curvature_per_m, double arc_length_m);

/// The smallest arc length s in [0, lookahead_m] at which the path of curvature
/// `curvature_per_m` comes within `clearance_m` of `point_m` (egocentric), or
/// nullopt when it stays farther over the whole lookahead. 0 when the origin is
/// already within the clearance. Closed form (circle-circle contact), no sampling.
/// Non-finite inputs give nullopt; a negative clearance is taken as 0.
std::optional<double> first_contact_m(double curvature_per_m, const Vec2& point_m, double clearance_m,
                                      double lookahead_m);

/// The clearance the obstacle checks hold a vehicle to from an obstacle whose centre
/// is `distance_m` away, where `contact_m` (the obstacle's radius and the vehicle's
/// half width) is where they touch and `margin_m` is kept beyond: the whole
/// clearance, contact + margin, while the vehicle is outside it. Once it is inside
/// (a teammate that turned into it, an obstacle seen late), holding it to the whole
/// clearance would block every path, and two vehicles inside each other's would
/// stand still for ever. Then a path is blocked only where it comes nearer than
/// touching, or, already touching (emulated vehicles pass through each other), nearer
/// than the distance it is at less a quarter of the clearance (at least 0): a path
/// that leads away is free, as is one that turns away after coming a little closer
/// (every path starts straight ahead), and one that leads in is still blocked.
double held_clearance_m(double distance_m, double contact_m, double margin_m);

/// The robot's own frame (+x forward, +y left) for a robot heading `heading_rad`:
/// turns world-aligned, robot-centred offsets (as in Perception) into egocentric
/// positions. The sine and cosine are taken once, not per reading.
class EgocentricFrame {
 public:
  explicit EgocentricFrame(double heading_rad) : cos_(std::cos(heading_rad)), sin_(std::sin(heading_rad)) {}
  Vec2 operator()(const Vec2& world_offset_m) const {
    return {cos_ * world_offset_m.x() + sin_ * world_offset_m.y(), -sin_ * world_offset_m.x() + cos_ * world_offset_m.y()};
  }

 private:
  double cos_, sin_;
};

}  // namespace cohort::runtime::ugv
