#pragma once
/// The statistics of experiments: a sample's mean, standard deviation and Student's t
/// confidence interval, and two tests of the difference between two samples (Welch's
/// t test, the Mann-Whitney U test). Written here, with the regularized incomplete
/// beta function they rest on. NaN in a sample is no value and is left out by the caller.

#include <span>

namespace cohort::mlab {

/// I_x(a, b), the regularized incomplete beta function; a, b > 0, 0 <= x <= 1.
/// Continued fraction (Lentz's method), to about 1e-14.
double incomplete_beta(double a, double b, double x);

/// P(T <= t) for Student's t distribution with `df` > 0 degrees of freedom.
double student_t_cdf(double t, double df);

/// The t with P(T <= t) = p (0 < p < 1), by bisection on student_t_cdf.
double student_t_quantile(double p, double df);

/// n, mean, sample standard deviation (n - 1) and the 95% confidence interval of the
/// mean, mean -+ t(0.975, n - 1) sd / sqrt(n). sd and the interval are NaN below 2 values;
/// everything but n is NaN for none.
struct SampleSummary {
  std::size_t n = 0;
  double mean = 0.0, sd = 0.0, ci95_low = 0.0, ci95_high = 0.0;
};
SampleSummary summarize(std::span<const double> sample);

/// Welch's unequal-variances t test: t = (mean_a - mean_b) / sqrt(va/na + vb/nb), its
/// Welch-Satterthwaite degrees of freedom, and the two-sided p-value from Student's t.
/// NaN throughout when a sample has fewer than 2 values or both have no variance.
struct WelchResult {
  double t = 0.0, df = 0.0, p = 0.0;
};
WelchResult welch_t_test(std::span<const double> a, std::span<const double> b);

/// The Mann-Whitney U test: U of `a` (its rank sum, ties given their mean rank, less
/// na(na + 1)/2), and the two-sided p-value of the normal approximation with the tie
/// correction of the variance and a continuity correction of 1/2. NaN for an empty
/// sample or when every value is the same.
struct MannWhitneyResult {
  double u = 0.0, z = 0.0, p = 0.0;
};
MannWhitneyResult mann_whitney_u_test(std::span<const double> a, std::span<const double> b);

}  // namespace cohort::mlab
