#pragma once
// Private: the experiment report's charts, drawn with cairo to PNG and SVG: a bar a
// cell with its 95% interval, or a box plot a cell (median, quartiles, whiskers to the
// furthest value within 1.5 IQR, the values beyond as points).

#include <string>
#include <vector>

namespace cohort::mlab {

struct ChartColumn {
  std::string label;
  std::vector<double> values;  ///< Finite values only.
  double mean = 0.0, ci95_low = 0.0, ci95_high = 0.0;  ///< Bars: NaN interval for none.
};

struct Chart {
  enum class Kind { bars, box };
  Kind kind = Kind::bars;
  std::string title, y_label;
  std::vector<ChartColumn> columns;
};

/// Draws `chart` to `png` and `svg` (each "" for none); false with `error` when a file
/// cannot be written.
bool draw_chart(const Chart& chart, const std::string& png, const std::string& svg, std::string* error);

}  // namespace cohort::mlab
