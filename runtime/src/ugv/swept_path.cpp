#include "cohort/runtime/ugv/swept_path.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {
namespace {

// path_point_m: below this |curvature * s| the point is (s, 0) to double precision
// (the next term is of order k s^2); it only keeps 1/k finite.
constexpr double kStraightBend = 1e-12;

// first_contact_m: below this |curvature| * reach the path is taken as straight. Its
// lateral error is at most ~ 1e-8 * reach / 2, while the circle formulas, whose
// angles lose ~2e-16 rad against a turn radius of reach / 1e-8, err by ~ 2e-8 * reach:
// both well under a micrometre for any sensible reach.
constexpr double kStraightContact = 1e-8;

std::optional<double> first_contact_straight(const Vec2& p, double clearance_m, double lookahead_m) {
  const double lateral_sq = p.y() * p.y();
  const double clearance_sq = clearance_m * clearance_m;
  if (lateral_sq > clearance_sq) return std::nullopt;
  const double s = p.x() - std::sqrt(clearance_sq - lateral_sq);  // entry into the disc
  if (s > lookahead_m) return std::nullopt;
  if (s >= 0.0) return s;
  // Entry behind the origin: the origin is inside (handled before) or the disc is behind.
  return std::nullopt;
}

}  // namespace

bool validate(const VehicleGeometry& v, std::string* error, std::string_view owner) {
  ConfigCheck check(owner, error);
  check.positive("wheelbase_m", v.wheelbase_m);
  check.non_negative("half_width_m", v.half_width_m);
  return check.ok();
}

double path_curvature_per_m(double steer_rad, double wheelbase_m) { return std::tan(steer_rad) / wheelbase_m; }

double held_clearance_m(double distance_m, double contact_m, double margin_m) {
  const double clearance = contact_m + margin_m;
  if (!(distance_m < clearance)) return clearance;
  const double leeway = distance_m - 0.25 * clearance;
  if (distance_m > contact_m) return std::max(contact_m, leeway);
  return std::max(leeway, 0.0);
}

Vec2 path_point_m(double curvature_per_m, double arc_length_m) {
  const double k = curvature_per_m, s = arc_length_m;
  const double bend = k * s;
  if (std::fabs(bend) < kStraightBend) return {s, 0.0};
  // x = sin(ks)/k, y = (1 - cos ks)/k = 2 sin^2(ks/2)/k (no cancellation for small ks).
  const double h = std::sin(0.5 * bend);
  return {std::sin(bend) / k, 2.0 * h * h / k};
}

std::optional<double> first_contact_m(double curvature_per_m, const Vec2& point_m, double clearance_m,
                                      double lookahead_m) {
  if (!std::isfinite(curvature_per_m) || !is_finite(point_m) || !std::isfinite(clearance_m) ||
      !std::isfinite(lookahead_m) || lookahead_m < 0.0)
    return std::nullopt;
  const double clearance = std::max(clearance_m, 0.0);
  const double distance_sq = point_m.squaredNorm();
  if (distance_sq <= clearance * clearance) return 0.0;
  // Every point of the path within `lookahead_m` of arc length lies within that
  // distance of the origin, so a farther disc cannot be touched.
  const double reach_limit = lookahead_m + clearance;
  if (distance_sq > reach_limit * reach_limit) return std::nullopt;

  const double k = curvature_per_m;
  const double reach = lookahead_m + std::sqrt(distance_sq) + clearance;
  if (std::fabs(k) * reach < kStraightContact) return first_contact_straight(point_m, clearance, lookahead_m);

  // The path is the circle of radius |rho| about C = (0, rho), rho = 1/k, run
  // counter-clockwise for a left turn (k > 0), clockwise for a right turn.
  const double rho = 1.0 / k;
  const double radius = std::fabs(rho);
  const Vec2 q{point_m.x(), point_m.y() - rho};  // obstacle relative to C
  const double d = q.norm();
  // e = d - |rho|, the obstacle centre's distance from the path circle, in the
  // cancellation-free form (d^2 - rho^2) / (d + |rho|).
  const double e = (distance_sq - 2.0 * point_m.y() * rho) / (d + radius);
  if (std::fabs(e) > clearance) return std::nullopt;

  // Half-angle alpha of the path arc within the clearance, seen from C:
  // |P(psi) - q|^2 = rho^2 + d^2 - 2 |rho| d cos(psi - psi_q) <= clearance^2
  // <=> sin^2(dpsi / 2) <= h^2 = (clearance^2 - e^2) / (4 |rho| d).
  // h >= 1 means the whole circle is within the clearance: contact is immediate, as
  // the path starts at the origin, which is outside the disc only when h < 1.
  if (!(d > 0.0)) return 0.0;
  const double h2 = (clearance * clearance - e * e) / (4.0 * radius * d);
  if (h2 >= 1.0) return 0.0;
  // The contact point is q's direction turned back (against the travel) by alpha.
  // With cos(alpha) = 1 - 2h^2 and sin(alpha) = 2h sqrt(1 - h^2) no arcsine is needed;
  // one atan2 gives its angle from the start point in the direction of travel.
  const double dir = k > 0.0 ? 1.0 : -1.0;
  const double cos_a = 1.0 - 2.0 * h2;
  const double sin_a = 2.0 * std::sqrt(h2 * (1.0 - h2));
  // Unit vector of q turned by -dir * alpha.
  const double ux = q.x() / d, uy = q.y() / d;
  const double cx = ux * cos_a + dir * uy * sin_a;
  const double cy = uy * cos_a - dir * ux * sin_a;
  // The start point relative to C is (0, -rho), direction a = (0, -dir). The angle
  // from a to (cx, cy) in the travel sense is atan2(dir * cross(a, c), dot(a, c)),
  // with cross(a, c) = dir * cx and dot(a, c) = -dir * cy.
  double angle = std::atan2(cx, -dir * cy);
  if (angle < 0.0) angle += 2.0 * kPi;
  // The origin is outside the disc, so the contact lies strictly ahead; an angle a
  // hair under a full turn is rounding of a contact at the very start.
  if (angle > 2.0 * kPi - 1e-12) angle = 0.0;
  const double s = angle * radius;
  if (s > lookahead_m) return std::nullopt;
  return s;
}

}  // namespace cohort::runtime::ugv
