#include "cohort/mlab/experiment/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cohort::mlab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The continued fraction of I_x(a, b) (valid for x < (a + 1) / (a + b + 2)), by the
// modified Lentz method.
double beta_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300, eps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double f = d;
  for (int m = 1; m <= 500; ++m) {
    // The even step, then the odd one.
    const double even = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
    d = 1.0 + even * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + even / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    f *= d * c;
    const double odd = -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
    d = 1.0 + odd * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + odd / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    f *= delta;
    if (std::abs(delta - 1.0) < eps) break;
  }
  return f;
}

std::vector<double> finite(std::span<const double> s) {
  std::vector<double> v;
  for (double x : s)
    if (std::isfinite(x)) v.push_back(x);
  return v;
}

double mean_of(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double variance_of(const std::vector<double>& v, double mean) {
  double sum = 0.0;
  for (double x : v) sum += (x - mean) * (x - mean);
  return sum / static_cast<double>(v.size() - 1);
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
  if (!(x > 0.0)) return 0.0;
  if (!(x < 1.0)) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, 1.0 - x) / b;  // I_x(a, b) = 1 - I_{1-x}(b, a)
}

double student_t_cdf(double t, double df) {
  if (std::isnan(t) || !(df > 0.0)) return kNaN;
  const double tail = 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t * t));  // P(T > |t|)
  return t >= 0.0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0) || !(df > 0.0)) return kNaN;
  double lo = -1e6, hi = 1e6;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleSummary summarize(std::span<const double> sample) {
  const std::vector<double> v = finite(sample);
  SampleSummary s;
  s.n = v.size();
  if (v.empty()) {
    s.mean = s.sd = s.ci95_low = s.ci95_high = kNaN;
    return s;
  }
  s.mean = mean_of(v);
  if (v.size() < 2) {
    s.sd = s.ci95_low = s.ci95_high = kNaN;
    return s;
  }
  s.sd = std::sqrt(variance_of(v, s.mean));
  const double half = student_t_quantile(0.975, static_cast<double>(v.size() - 1)) * s.sd /
                      std::sqrt(static_cast<double>(v.size()));
  s.ci95_low = s.mean - half;
  s.ci95_high = s.mean + half;
  return s;
}

WelchResult welch_t_test(std::span<const double> a, std::span<const double> b) {
  const std::vector<double> x = finite(a), y = finite(b);
  if (x.size() < 2 || y.size() < 2) return {kNaN, kNaN, kNaN};
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double mx = mean_of(x), my = mean_of(y);
  const double vx = variance_of(x, mx) / nx, vy = variance_of(y, my) / ny;
  if (!(vx + vy > 0.0)) return {kNaN, kNaN, kNaN};
  WelchResult r;
  r.t = (mx - my) / std::sqrt(vx + vy);
  r.df = (vx + vy) * (vx + vy) / (vx * vx / (nx - 1.0) + vy * vy / (ny - 1.0));
  r.p = incomplete_beta(0.5 * r.df, 0.5, r.df / (r.df + r.t * r.t));  // 2 P(T > |t|)
  return r;
}

MannWhitneyResult mann_whitney_u_test(std::span<const double> a, std::span<const double> b) {
  const std::vector<double> x = finite(a), y = finite(b);
  if (x.empty() || y.empty()) return {kNaN, kNaN, kNaN};
  std::vector<std::pair<double, bool>> all;  // value, from a
  for (double v : x) all.emplace_back(v, true);
  for (double v : y) all.emplace_back(v, false);
  std::sort(all.begin(), all.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  const double n = static_cast<double>(all.size());
  double rank_sum_a = 0.0, ties = 0.0;  // ties: the sum of t^3 - t over groups of equal values
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    const double rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k)
      if (all[k].second) rank_sum_a += rank;
    const double t = static_cast<double>(j - i);
    ties += t * t * t - t;
    i = j;
  }
  const double na = static_cast<double>(x.size()), nb = static_cast<double>(y.size());
  MannWhitneyResult r;
  r.u = rank_sum_a - na * (na + 1.0) / 2.0;
  const double mu = na * nb / 2.0;
  const double variance = na * nb / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (!(variance > 0.0)) return {r.u, kNaN, kNaN};
  const double off = std::abs(r.u - mu);
  r.z = std::max(0.0, off - 0.5) / std::sqrt(variance) * (r.u >= mu ? 1.0 : -1.0);
  r.p = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));
  return r;
}

}  // namespace cohort::mlab
