// The experiments' statistics against values worked out by hand. The p-values of the t
// distribution were computed independently of the code under test, by Simpson's rule
// over the t density (200,000 intervals), and the table value t(0.975, 10) = 2.228139
// is the one in every statistics textbook's table of Student's t.

#include "cohort/mlab/experiment/statistics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace cohort::mlab;

TEST_CASE("the incomplete beta function gives its closed forms") {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 - (1 - x)^b; I_x(a, b) = 1 - I_{1-x}(b, a).
  CHECK(incomplete_beta(1, 1, 0.3) == Approx(0.3).epsilon(1e-12));
  CHECK(incomplete_beta(3, 1, 0.6) == Approx(0.216).epsilon(1e-12));
  CHECK(incomplete_beta(1, 4, 0.2) == Approx(1 - std::pow(0.8, 4)).epsilon(1e-12));
  CHECK(incomplete_beta(2.5, 4.5, 0.7) == Approx(1 - incomplete_beta(4.5, 2.5, 0.3)).epsilon(1e-12));
  CHECK(incomplete_beta(2, 3, 0.0) == 0.0);
  CHECK(incomplete_beta(2, 3, 1.0) == 1.0);
}

TEST_CASE("Student's t distribution matches the textbook table") {
  CHECK(student_t_cdf(0.0, 7) == Approx(0.5));
  CHECK(student_t_cdf(2.228139, 10) == Approx(0.975).epsilon(1e-6));
  CHECK(student_t_quantile(0.975, 10) == Approx(2.228139).epsilon(1e-6));
  CHECK(student_t_quantile(0.975, 4) == Approx(2.776445).epsilon(1e-6));
  // df = 1 is the Cauchy distribution: P(T <= 1) = 3/4.
  CHECK(student_t_cdf(1.0, 1) == Approx(0.75).epsilon(1e-12));
}

TEST_CASE("a sample's summary is its mean, sd and Student's t interval") {
  const std::vector<double> x{1, 2, 3, 4, 5, NAN};  // NaN: no value, left out
  const SampleSummary s = summarize(x);
  CHECK(s.n == 5);
  CHECK(s.mean == Approx(3.0));
  CHECK(s.sd == Approx(std::sqrt(2.5)));
  // 3 -+ 2.776445 * sqrt(2.5) / sqrt(5) = 3 -+ 1.963243
  CHECK(s.ci95_low == Approx(3.0 - 1.963243).epsilon(1e-6));
  CHECK(s.ci95_high == Approx(3.0 + 1.963243).epsilon(1e-6));
  const SampleSummary one = summarize(std::vector<double>{4.0});
  CHECK(one.n == 1);
  CHECK(one.mean == 4.0);
  CHECK(std::isnan(one.sd));
  CHECK(summarize(std::vector<double>{}).n == 0);
}

TEST_CASE("Welch's t test on two samples worked out by hand") {
  // a: mean 3, variance 2.5; b: mean 6, variance 10. va/na = 0.5, vb/nb = 2:
  // t = -3 / sqrt(2.5) = -1.897367; df = 2.5^2 / (0.5^2/4 + 2^2/4) = 5.882353;
  // two-sided p = 0.107531 (Simpson's rule over the t density).
  const std::vector<double> a{1, 2, 3, 4, 5}, b{2, 4, 6, 8, 10};
  const WelchResult w = welch_t_test(a, b);
  CHECK(w.t == Approx(-1.8973666).epsilon(1e-7));
  CHECK(w.df == Approx(5.8823529).epsilon(1e-7));
  CHECK(w.p == Approx(0.1075312).epsilon(1e-5));
  CHECK(std::isnan(welch_t_test(std::vector<double>{1}, b).p));
}

TEST_CASE("the Mann-Whitney U test on samples worked out by hand, with and without ties") {
  // a = {1, 2, 3}, b = {4, 5, 6}: U = 0; mean 4.5, variance 9/12 * 7 = 5.25;
  // z = -(4.5 - 0.5) / sqrt(5.25) = -1.745743; p = erfc(1.745743 / sqrt 2) = 0.080856.
  const MannWhitneyResult plain = mann_whitney_u_test(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
  CHECK(plain.u == 0.0);
  CHECK(plain.z == Approx(-1.7457431).epsilon(1e-7));
  CHECK(plain.p == Approx(0.0808556).epsilon(1e-5));
  // a = {1, 2, 2, 3}, b = {2, 3, 4, 5}: the three 2s share rank 3, the two 3s rank 5.5;
  // a's rank sum 1 + 3 + 3 + 5.5 = 12.5, U = 12.5 - 10 = 2.5; ties: (27 - 3) + (8 - 2) = 30;
  // variance 16/12 * (9 - 30/56) = 11.285714; z = -(8 - 2.5 - 0.5) / sqrt(11.285714) = -1.488351;
  // p = 0.136658.
  const MannWhitneyResult tied = mann_whitney_u_test(std::vector<double>{1, 2, 2, 3}, std::vector<double>{2, 3, 4, 5});
  CHECK(tied.u == 2.5);
  CHECK(tied.z == Approx(-1.4883514).epsilon(1e-7));
  CHECK(tied.p == Approx(0.1366582).epsilon(1e-5));
  CHECK(std::isnan(mann_whitney_u_test(std::vector<double>{1, 1}, std::vector<double>{1, 1}).p));
}
