// latency_plot: the picture of the latency lesson (bench/latency_lesson.sh), drawn with
// cairo. Reads the rows the script writes, one a line, tab-separated:
//   mission  teammates  latency_s  completed  mission_s  collisions  error_mean_m  error_max_m  out_of_formation_pct
// and draws two panels against the teammates' latency: the mean formation error and
// the share of time out of formation, one line per mission and teammate source: a
// colour a mission, a dash a source (the first source named solid, the second dashed,
// the third dotted).
//   latency_plot ROWS.tsv OUT.png
// Exit status: 0 written, 1 rows it cannot read, 2 usage or I/O.

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Row {
  std::string mission;
  std::string teammates;
  double latency_s = 0.0;
  double error_mean_m = 0.0;
  double out_of_formation_pct = 0.0;
};

bool read_rows(const std::string& path, std::vector<Row>* rows, std::string* why) {
  std::ifstream in(path);
  if (!in) {
    *why = "cannot read " + path;
    return false;
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, '\t');) cells.push_back(cell);
    Row r;
    try {
      if (cells.size() != 9) throw std::invalid_argument("cells");
      r.mission = cells[0];
      r.teammates = cells[1];
      r.latency_s = std::stod(cells[2]);
      r.error_mean_m = std::stod(cells[6]);
      r.out_of_formation_pct = std::stod(cells[8]);
    } catch (const std::exception&) {
      *why = path + ":" + std::to_string(number) + ": expected 9 tab-separated cells with numbers";
      return false;
    }
    rows->push_back(r);
  }
  if (rows->empty()) {
    *why = path + ": no rows";
    return false;
  }
  return true;
}

// A round step for an axis running to `top`, about five ticks.
double tick_step(double top) {
  const double raw = top / 5.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * decade) return m * decade;
  return 10.0 * decade;
}

// One colour a mission, in the order of their names.
constexpr double kColours[4][3] = {{0.12, 0.38, 0.75}, {0.85, 0.37, 0.01}, {0.2, 0.6, 0.2}, {0.6, 0.2, 0.6}};
constexpr double kTwoPi = 6.283185307179586;

using Series = std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, double>>>;

// Each mission's colour and each source's dash, in the order the rows name them.
struct Styles {
  std::map<std::string, std::size_t> colour;
  std::map<std::string, std::size_t> dash;
};

void panel(cairo_t* cr, double x0, double y0, double w, double h, const Series& series, const Styles& styles,
           double max_latency_s, const char* title, const char* unit) {
  double top = 0.0;
  for (const auto& [key, points] : series)
    for (const auto& p : points) top = std::max(top, p.second);
  const double step = tick_step(top > 0.0 ? top : 1.0);
  top = step * std::ceil((top > 0.0 ? top : 1.0) / step);
  auto X = [&](double latency) { return x0 + w * latency / max_latency_s; };
  auto Y = [&](double v) { return y0 + h - h * v / top; };

  cairo_set_font_size(cr, 13);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, x0, y0 - 10);
  cairo_show_text(cr, title);
  cairo_set_font_size(cr, 10);
  for (double v = 0.0; v <= top + 1e-9; v += step) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x0, Y(v));
    cairo_line_to(cr, x0 + w, Y(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    char label[32];
    std::snprintf(label, sizeof label, "%g%s", v, unit);
    cairo_move_to(cr, x0 - 42, Y(v) + 4);
    cairo_show_text(cr, label);
  }
  for (double t = 0.0; t <= max_latency_s + 1e-9; t += 1.0) {
    char label[16];
    std::snprintf(label, sizeof label, "%g", t);
    cairo_move_to(cr, X(t) - 3, y0 + h + 14);
    cairo_show_text(cr, label);
  }
  cairo_move_to(cr, x0 + w / 2 - 60, y0 + h + 30);
  cairo_show_text(cr, "teammates' latency (s)");
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_stroke(cr);

  for (const auto& [key, points] : series) {
    const auto* c = kColours[styles.colour.at(key.first) % 4];
    const std::size_t dash = styles.dash.at(key.second) % 3;
    const double dashes[3][2] = {{1.0, 0.0}, {7.0, 4.0}, {2.0, 3.0}};
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, 2.0);
    cairo_set_dash(cr, dashes[dash], dash == 0 ? 0 : 2, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (i == 0) cairo_move_to(cr, X(points[i].first), Y(points[i].second));
      else cairo_line_to(cr, X(points[i].first), Y(points[i].second));
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (const auto& p : points) {
      cairo_arc(cr, X(p.first), Y(p.second), 3.0, 0, kTwoPi);
      cairo_fill(cr);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: latency_plot ROWS.tsv OUT.png\n");
    return 2;
  }
  std::vector<Row> rows;
  std::string why;
  if (!read_rows(argv[1], &rows, &why)) {
    std::fprintf(stderr, "latency_plot: %s\n", why.c_str());
    return std::ifstream(argv[1]) ? 1 : 2;
  }
  Series error, out;
  Styles styles;
  double max_latency_s = 1.0;
  for (const Row& r : rows) {
    styles.colour.emplace(r.mission, styles.colour.size());
    styles.dash.emplace(r.teammates, styles.dash.size());
    error[{r.mission, r.teammates}].push_back({r.latency_s, r.error_mean_m});
    out[{r.mission, r.teammates}].push_back({r.latency_s, r.out_of_formation_pct});
    max_latency_s = std::max(max_latency_s, r.latency_s);
  }
  for (auto* s : {&error, &out})
    for (auto& [key, points] : *s) std::sort(points.begin(), points.end());

  const int width = 1000, height = 470;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 16);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, 20, 26);
  cairo_show_text(cr, "The latency lesson: teammates from late reports or from the robots' own sensors");
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  panel(cr, 70, 70, 380, 300, error, styles, max_latency_s, "mean formation error", " m");
  panel(cr, 580, 70, 380, 300, out, styles, max_latency_s, "time out of formation", "%");

  // The legend: a colour a mission, a dash a source.
  double x = 70;
  cairo_set_font_size(cr, 12);
  cairo_set_line_width(cr, 2.0);
  for (const auto& [mission, k] : styles.colour) {
    const auto* c = kColours[k % 4];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_rectangle(cr, x, 425, 14, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x + 20, 435);
    cairo_show_text(cr, mission.c_str());
    x += 40 + 7.0 * static_cast<double>(mission.size());
  }
  x = 70;
  std::vector<std::pair<std::size_t, std::string>> sources;
  for (const auto& [name, k] : styles.dash) sources.emplace_back(k, name);
  std::sort(sources.begin(), sources.end());
  const double dashes[3][2] = {{1.0, 0.0}, {7.0, 4.0}, {2.0, 3.0}};
  for (const auto& [k, name] : sources) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_dash(cr, dashes[k % 3], k % 3 == 0 ? 0 : 2, 0);
    cairo_move_to(cr, x, 452);
    cairo_line_to(cr, x + 30, 452);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_move_to(cr, x + 36, 456);
    cairo_show_text(cr, (name + " teammates").c_str());
    x += 60 + 7.0 * static_cast<double>(name.size() + 10);
  }
  cairo_destroy(cr);
  const bool ok = cairo_surface_write_to_png(surface, argv[2]) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(surface);
  if (!ok) {
    std::fprintf(stderr, "latency_plot: cannot write %s\n", argv[2]);
    return 2;
  }
  return 0;
}
