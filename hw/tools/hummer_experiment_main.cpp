// hummer-experiment: the report's section 3.2 experiments on an emulated Hummer, in
// simulated time (docs/hardware.md). A script gives, over time, the compass heading and
// the speed the operator asks for, in the operator's own words, and the ground's slope:
//
//   at T joystick heading DEG speed MPH     (DEG clockwise from north, MPH 0..10)
//   at T slope S toward DEG                 (the ground rises S, rise over run, toward DEG)
//   at T end
//
// The Hummer's body (its real classes on the emulated stack and vehicle) gets the
// heading and speed as a velocity command, as a teleautonomous robot's command gives
// them, ten times a second. It writes what was asked and what the vehicle did to a CSV
// file and plots commanded and achieved heading and speed over time to a PNG (cairo).
// Exit status: 0 done, 1 a script with errors or a Hummer that faulted, 2 usage or I/O.

#include "cohort/hw/emulator/hummer_vehicle.hpp"
#include "cohort/hw/hummer/hummer_body.hpp"
#include "cohort/hw/hummer/stack_map.hpp"
#include "cohort/runtime/geometry.hpp"
#include "cohort/support/command_line.hpp"
#include "cohort/support/parse_number.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace cohort;
using namespace cohort::hw;
namespace cli = cohort::support::cli;

namespace {

constexpr double kMph = hummer::stack::kMpsPerMph;

struct Event {
  double time_s = 0;
  enum Kind { joystick, slope, end } kind = joystick;
  double a = 0, b = 0;  // heading and mph; slope and its direction (compass degrees)
};

bool read_script(const std::string& path, std::vector<Event>* out, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::stringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (w.empty()) continue;
    auto bad = [&](const std::string& why) {
      *error = path + ":" + std::to_string(n) + ": " + why;
      return false;
    };
    Event e;
    if (w.size() < 3 || w[0] != "at" || !support::parse_finite_number(w[1], &e.time_s) || e.time_s < 0)
      return bad("needs 'at T' and an action");
    if (!out->empty() && e.time_s < out->back().time_s) return bad("times must not go back");
    if (w[2] == "joystick" && w.size() == 7 && w[3] == "heading" && w[5] == "speed" &&
        support::parse_finite_number(w[4], &e.a) && support::parse_finite_number(w[6], &e.b)) {
      if (e.a < 0 || e.a > 360 || e.b < 0 || e.b > 10) return bad("a heading 0..360 and a speed 0..10 mph");
      e.kind = Event::joystick;
    } else if (w[2] == "slope" && w.size() == 6 && w[4] == "toward" && support::parse_finite_number(w[3], &e.a) &&
               support::parse_finite_number(w[5], &e.b) && e.a >= 0) {
      e.kind = Event::slope;
    } else if (w[2] == "end" && w.size() == 3) {
      e.kind = Event::end;
    } else {
      return bad("not 'joystick heading DEG speed MPH', 'slope S toward DEG' or 'end'");
    }
    out->push_back(e);
  }
  if (out->empty() || out->back().kind != Event::end) {
    *error = path + ": needs an 'at T end' last";
    return false;
  }
  return true;
}

struct Sample {
  double time_s, asked_heading_deg, heading_deg, asked_mph, mph, slope;
};

double compass_of(double heading_rad) {
  double c = 90.0 - runtime::rad_to_deg(heading_rad);
  c = std::fmod(c, 360.0);
  return c < 0 ? c + 360.0 : c;
}

// One panel: time across, `lo`..`hi` up; the asked (dashed) and the achieved line.
void panel(cairo_t* cr, double x0, double y0, double w, double h, const std::vector<Sample>& s, double end_s,
           double lo, double hi, double step, const char* title, double Sample::*asked, double Sample::*got,
           bool wraps) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 13);
  cairo_move_to(cr, x0, y0 - 8);
  cairo_show_text(cr, title);
  cairo_set_font_size(cr, 10);
  auto X = [&](double t) { return x0 + w * t / end_s; };
  auto Y = [&](double v) { return y0 + h - h * (v - lo) / (hi - lo); };
  for (double v = lo; v <= hi + 1e-9; v += step) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, x0, Y(v));
    cairo_line_to(cr, x0 + w, Y(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    char label[16];
    std::snprintf(label, sizeof label, "%g", v);
    cairo_move_to(cr, x0 - 30, Y(v) + 4);
    cairo_show_text(cr, label);
  }
  const double tick = end_s > 200 ? 50 : end_s > 60 ? 20 : 10;
  for (double t = 0; t <= end_s + 1e-9; t += tick) {
    char label[16];
    std::snprintf(label, sizeof label, "%g s", t);
    cairo_move_to(cr, X(t) - 8, y0 + h + 14);
    cairo_show_text(cr, label);
  }
  auto line = [&](double Sample::*field, double r, double g, double b, bool dashed) {
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_line_width(cr, dashed ? 1.5 : 2.0);
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dashed ? dash : nullptr, dashed ? 2 : 0, 0);
    bool pen = false;
    double last = 0;
    for (const Sample& x : s) {
      const double v = x.*field;
      if (pen && wraps && std::fabs(v - last) > 180) pen = false;  // across north
      if (pen) cairo_line_to(cr, X(x.time_s), Y(v));
      else cairo_move_to(cr, X(x.time_s), Y(v));
      pen = true;
      last = v;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  };
  line(asked, 0.85, 0.3, 0.1, true);
  line(got, 0.1, 0.35, 0.75, false);
}

bool plot(const std::vector<Sample>& s, const std::string& title, const std::string& path) {
  const int width = 1000, height = 640;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 16);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, 20, 26);
  cairo_show_text(cr, title.c_str());
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double end_s = s.empty() ? 1.0 : s.back().time_s;
  double top_mph = 5;
  for (const Sample& x : s) top_mph = std::max({top_mph, x.mph, x.asked_mph});
  top_mph = std::ceil(top_mph / 5.0) * 5.0;
  panel(cr, 60, 70, 900, 230, s, end_s, 0, 360, 90, "compass heading, degrees (dashed: asked; solid: achieved)",
        &Sample::asked_heading_deg, &Sample::heading_deg, true);
  panel(cr, 60, 360, 900, 200, s, end_s, 0, top_mph, 5, "speed, mph (dashed: asked; solid: achieved)",
        &Sample::asked_mph, &Sample::mph, false);
  // Where the ground slopes, shaded under the speed panel.
  cairo_set_source_rgba(cr, 0.4, 0.7, 0.3, 0.5);
  for (const Sample& x : s)
    if (x.slope > 0) cairo_rectangle(cr, 60 + 900 * x.time_s / end_s, 584, 900 * 0.1 / end_s + 0.5, 8);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 10);
  cairo_move_to(cr, 60, 608);
  cairo_show_text(cr, "green: on a slope");
  cairo_destroy(cr);
  const bool ok = cairo_surface_write_to_png(surface, path.c_str()) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(surface);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The report's section 3.2 experiments on an emulated Hummer: heading and speed asked and achieved"};
  cli::set_up(app, "hummer-experiment");
  std::string script, csv_path, png_path, title = "Hummer";
  app.add_option("SCRIPT", script, "The operator's script (at T joystick heading DEG speed MPH | slope S toward DEG | "
                                   "end)")->required();
  app.add_option("--csv", csv_path, "Write the samples here")->type_name("FILE");
  app.add_option("--png", png_path, "Plot them here")->type_name("FILE");
  app.add_option("--title", title, "The plot's title")->type_name("TEXT");
  app.footer("Exit status: 0 done, 1 a script with errors or a Hummer that faulted, 2 usage or I/O.");
  if (const auto status = cli::parse(app, argc, argv)) return *status;
  std::vector<Event> events;
  std::string error;
  if (!read_script(script, &events, &error)) {
    std::fprintf(stderr, "hummer-experiment: %s\n", error.c_str());
    return error.rfind("cannot read", 0) == 0 ? cli::kExitUsage : cli::kExitBadInput;
  }

  emulator::HummerVehicle vehicle({.heading_rad = runtime::kPi / 2});  // facing north
  auto stack = hummer::HummerStack::open(vehicle.bus(), &error);
  auto body = stack ? hummer::HummerBody::create(std::move(stack), {}, &error) : nullptr;
  if (!body) {
    std::fprintf(stderr, "hummer-experiment: %s\n", error.c_str());
    return cli::kExitBadInput;
  }
  vehicle.advance(2.5);  // the set-up's closing pulse
  std::vector<Sample> samples;
  double heading = 0, mph = 0, slope = 0;
  std::size_t next = 0;
  const double end_s = events.back().time_s;
  for (int k = 0;; ++k) {
    const double t = k * 0.1;
    if (t > end_s + 1e-9) break;
    while (next < events.size() && events[next].time_s <= t + 1e-9) {
      const Event& e = events[next++];
      if (e.kind == Event::joystick) {
        heading = e.a;
        mph = e.b;
      } else if (e.kind == Event::slope) {
        slope = e.a;
        vehicle.set_slope(e.a, runtime::deg_to_rad(90.0 - e.b));
      }
    }
    // The push as the console makes it: (sin, cos) of the compass heading, east and north.
    runtime::Command c;
    c.velocity_mps = runtime::Vec2(std::sin(runtime::deg_to_rad(heading)), std::cos(runtime::deg_to_rad(heading))) *
                     mph * kMph;
    body->act(t, c);
    runtime::Perception p;
    if (!body->sense(t, p)) {
      std::string why;
      body->faulted(&why);
      std::fprintf(stderr, "hummer-experiment: t=%.1f s: %s\n", t, why.c_str());
      return cli::kExitBadInput;
    }
    samples.push_back({t, heading, compass_of(vehicle.truth().heading_rad), mph, vehicle.truth().speed_mps / kMph,
                       slope});
    vehicle.advance(0.1);
  }
  if (!csv_path.empty()) {
    std::ofstream csv(csv_path);
    csv << "time_s,asked_heading_deg,heading_deg,asked_mph,mph,slope\n";
    char row[160];
    for (const Sample& s : samples) {
      std::snprintf(row, sizeof row, "%.1f,%.1f,%.2f,%.2f,%.3f,%.3f\n", s.time_s, s.asked_heading_deg, s.heading_deg,
                    s.asked_mph, s.mph, s.slope);
      csv << row;
    }
    if (!csv) {
      std::fprintf(stderr, "hummer-experiment: cannot write %s\n", csv_path.c_str());
      return cli::kExitUsage;
    }
  }
  if (!png_path.empty() && !plot(samples, title, png_path)) {
    std::fprintf(stderr, "hummer-experiment: cannot write %s\n", png_path.c_str());
    return cli::kExitUsage;
  }
  std::printf("hummer-experiment: %zu samples over %.1f s\n", samples.size(), end_s);
  return cli::kExitOk;
}
