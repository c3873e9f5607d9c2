#include "cohort/render/scale_bar.hpp"

#include <catch2/catch.hpp>

#include <limits>

using cohort::render::scale_bar_length_m;

TEST_CASE("scale bar is the largest 1-2-5 length at most a fifth of the view width") {
  // At each switch point and just below it.
  CHECK(scale_bar_length_m(5.0) == 1.0);
  CHECK(scale_bar_length_m(4.99) == 0.5);
  CHECK(scale_bar_length_m(10.0) == 2.0);
  CHECK(scale_bar_length_m(9.99) == 1.0);
  CHECK(scale_bar_length_m(25.0) == 5.0);
  CHECK(scale_bar_length_m(24.99) == 2.0);
  CHECK(scale_bar_length_m(50.0) == 10.0);
  CHECK(scale_bar_length_m(49.99) == 5.0);
  // Typical views.
  CHECK(scale_bar_length_m(21.84) == 2.0);    // The usability demos' 21 m area with margins.
  CHECK(scale_bar_length_m(108.0) == 20.0);
  CHECK(scale_bar_length_m(1080.0) == 200.0);  // example_formation's 1000 m.
  CHECK(scale_bar_length_m(1664.0) == 200.0);  // democ's 1600 m.
  CHECK(scale_bar_length_m(2500.0) == 500.0);
  CHECK(scale_bar_length_m(1.0e6) == 2.0e5);
  CHECK(scale_bar_length_m(0.3) == 0.05);
  CHECK(scale_bar_length_m(0.1) == 0.02);
  CHECK(scale_bar_length_m(0.0499) == 0.005);
}

TEST_CASE("scale bar falls back to one metre for a width that is not positive and finite") {
  CHECK(scale_bar_length_m(0.0) == 1.0);
  CHECK(scale_bar_length_m(-4.0) == 1.0);
  CHECK(scale_bar_length_m(std::numeric_limits<double>::quiet_NaN()) == 1.0);
  CHECK(scale_bar_length_m(std::numeric_limits<double>::infinity()) == 1.0);
}

TEST_CASE("scale bar always spans more than 2/25 and at most 1/5 of the view") {
  for (double width = 0.01; width < 1.0e5; width *= 1.37) {
    const double bar = scale_bar_length_m(width);
    CHECK(bar <= width / 5.0 * (1.0 + 1e-9));
    CHECK(bar > width * 2.0 / 25.0);
  }
}
