#include "cohort/runtime/ugv/turn_arbiter.hpp"

#include "cohort/runtime/config_check.hpp"

#include <algorithm>
#include <cmath>

namespace cohort::runtime::ugv {
namespace {

double clip_vote(double v) { return std::clamp(v, -1.0, 1.0); }

}  // namespace

bool validate(const TurnArbiterConfig& c, std::string* error) {
  if (!validate(SteeringArcsConfig{c.arc_count, c.max_steer_rad}, error, "turn_arbiter")) return false;
  ConfigCheck check("turn_arbiter", error);
  check.non_negative("smoothing_sigma_arcs", c.smoothing_sigma_arcs);
  return check.ok();
}

TurnArbiter::TurnArbiter() : TurnArbiter(TurnArbiterConfig{}) {}

TurnArbiter::TurnArbiter(const TurnArbiterConfig& config)
    : config_(config), arcs_(SteeringArcsConfig{config.arc_count, config.max_steer_rad}) {
  const double sigma = config_.smoothing_sigma_arcs;
  if (sigma > 0.0) {
    // Three sigma covers all but 0.3% of the kernel; no use reaching past the last arc.
    const double reach = std::min(std::ceil(3.0 * sigma), static_cast<double>(arcs_.count() - 1));
    kernel_radius_ = static_cast<std::size_t>(reach);
    for (std::size_t d = 0; d <= kernel_radius_; ++d) {
      const double x = static_cast<double>(d);
      kernel_[d] = std::exp(-(x * x) / (2.0 * sigma * sigma));
    }
    // The kernel renormalised over the arcs that exist near each end.
    const auto r = static_cast<std::ptrdiff_t>(kernel_radius_);
    const auto last = static_cast<std::ptrdiff_t>(arcs_.count()) - 1;
    for (std::ptrdiff_t k = 0; k <= last; ++k) {
      double norm = 0.0;
      for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, k - r); j <= std::min(last, k + r); ++j)
        norm += kernel_[static_cast<std::size_t>(j > k ? j - k : k - j)];
      inverse_norm_[static_cast<std::size_t>(k)] = 1.0 / norm;
    }
  }
}

std::optional<TurnArbiter> TurnArbiter::create(const TurnArbiterConfig& config, std::string* error) {
  if (!validate(config, error)) return std::nullopt;
  return TurnArbiter(config);
}

void TurnArbiter::clear() {
  totals_.fill(0.0);
  accepted_ = 0;
  ignored_ = 0;
}

bool TurnArbiter::vote_gaussian(double centre_rad, double value, double sigma_rad, double weight) {
  if (std::isnan(value) || !std::isfinite(centre_rad) || !std::isfinite(sigma_rad) || !std::isfinite(weight) ||
      weight < 0.0) {
    ++ignored_;
    return false;
  }
  const double scaled = weight * clip_vote(value);
  const std::size_t n = arcs_.count();
  if (sigma_rad <= 0.0) {
    totals_[arcs_.nearest(centre_rad)] += scaled;
  } else {
    // exp(-(a_k - c)^2 / 2s^2) over evenly spaced a_k by the recurrence
    // g_{k+1} = g_k r_k, r_{k+1} = r_k q with q = exp(-h^2 / s^2): three exponentials
    // per side instead of one per arc. It starts at the arc nearest the centre and
    // runs outward, where the terms shrink, so rounding stays at a few ulps; it stops
    // once a term underflows to zero.
    const double two_sigma_sq = 2.0 * sigma_rad * sigma_rad;
    const double h = arcs_.spacing_rad();
    const double q = std::exp(-(h * h) / (two_sigma_sq / 2.0));
    const std::size_t j = arcs_.nearest(centre_rad);
    const double d0 = arcs_.angle_rad(j) - centre_rad;
    const double g0 = std::exp(-(d0 * d0) / two_sigma_sq);
    totals_[j] += scaled * g0;
    // Upward (k > j): d_{k+1} = d_k + h, so g_{k+1} / g_k = exp(-(2 d_k h + h^2) / 2s^2).
    double g = g0, r = std::exp(-(2.0 * d0 * h + h * h) / two_sigma_sq);
    for (std::size_t k = j + 1; k < n && g > 0.0; ++k) {
      g *= r;
      r *= q;
      totals_[k] += scaled * g;
    }
    // Downward: d_{k-1} = d_k - h, ratio exp(-(-2 d_k h + h^2) / 2s^2).
    g = g0;
    r = std::exp(-(-2.0 * d0 * h + h * h) / two_sigma_sq);
    for (std::size_t k = j; k-- > 0 && g > 0.0;) {
      g *= r;
      r *= q;
      totals_[k] += scaled * g;
    }
  }
  ++accepted_;
  return true;
}

bool TurnArbiter::vote_arcs(std::span<const double> per_arc, double weight) {
  if (per_arc.size() != arcs_.count() || !std::isfinite(weight) || weight < 0.0) {
    ++ignored_;
    return false;
  }
  bool took_any = false;
  for (std::size_t k = 0; k < per_arc.size(); ++k) {
    if (std::isnan(per_arc[k])) {
      ++ignored_;
      continue;
    }
    totals_[k] += weight * clip_vote(per_arc[k]);
    took_any = true;
  }
  if (took_any) ++accepted_;
  return took_any;
}

TurnDecision TurnArbiter::decide() const {
  const std::size_t n = arcs_.count();
  TurnDecision out;
  if (accepted_ == 0) {
    out.arc_index = arcs_.straight_index();
    return out;  // steer 0, no_votes.
  }
  out.no_votes = false;

  // The values the pick is made on: smoothed with a kernel renormalised over the
  // arcs that exist, so a uniform vote stays uniform up to the ends.
  std::array<double, kMaxArcs> y{};
  if (kernel_radius_ == 0) {
    std::copy_n(totals_.begin(), n, y.begin());
  } else {
    const auto r = static_cast<std::ptrdiff_t>(kernel_radius_);
    const auto last = static_cast<std::ptrdiff_t>(n) - 1;
    for (std::ptrdiff_t k = 0; k <= last; ++k) {
      double sum = 0.0;
      for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, k - r); j <= std::min(last, k + r); ++j)
        sum += kernel_[static_cast<std::size_t>(j > k ? j - k : k - j)] * totals_[static_cast<std::size_t>(j)];
      y[static_cast<std::size_t>(k)] = sum * inverse_norm_[static_cast<std::size_t>(k)];
    }
  }

  double best = y[0];
  for (std::size_t k = 1; k < n; ++k) best = std::max(best, y[k]);
  // Among the (near-)best: smallest |angle|, then the left one (larger angle).
  std::size_t pick = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (y[k] < best - kTurnTieTolerance) continue;
    if (pick == n) {
      pick = k;
      continue;
    }
    const double a = arcs_.angle_rad(k), p = arcs_.angle_rad(pick);
    if (std::fabs(a) < std::fabs(p) || (std::fabs(a) == std::fabs(p) && a > p)) pick = k;
  }

  out.arc_index = pick;
  out.vote = y[pick];
  out.raw_vote = totals_[pick];
  out.steer_rad = arcs_.angle_rad(pick);
  if (config_.interpolate_peak && pick > 0 && pick + 1 < n) {
    const double left = y[pick + 1], mid = y[pick], right = y[pick - 1];
    const double curvature = right - 2.0 * mid + left;
    if (curvature < 0.0) {
      // Vertex of the parabola through (-1, right), (0, mid), (+1, left), in arcs.
      const double offset = std::clamp(0.5 * (right - left) / curvature, -0.5, 0.5);
      out.steer_rad = arcs_.clip(out.steer_rad + offset * arcs_.spacing_rad());
    }
  }
  return out;
}

}  // namespace cohort::runtime::ugv
