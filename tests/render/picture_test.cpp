#include "cohort/runtime/rng.hpp"
#include "cohort/render/picture_colours.hpp"
#include "cohort/render/picture_frame.hpp"
#include "cohort/render/render.hpp"
#include "cohort/render/robot_palette.hpp"

#include <cairo/cairo.h>
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace cohort::render;
namespace odl = cohort::odl;
namespace fs = std::filesystem;

namespace {

using render_test::body;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "cohort_sim_render_tests" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

odl::Measure measure(odl::MeasureKind kind, std::string name, std::vector<Vec2> points,
                     std::optional<double> size = std::nullopt, bool hidden = false) {
  odl::Measure m;
  m.kind = kind;
  m.name = std::move(name);
  m.points = std::move(points);
  m.size = size;
  m.hidden = hidden;
  return m;
}

WorldObject object(std::int32_t id, double x, double y, double r, const char* colour) {
  WorldObject o;
  o.id = id;
  o.kind = "object";
  o.colour = colour;
  o.position_m = Vec2(x, y);
  o.radius_m = r;
  return o;
}

// A 100 m x 50 m world: an obstacle in the middle, two objects beside it, a passage
// point, a hidden one, a phase line and an assembly area; robot Alpha drives east
// along y = 10, Bravo along y = 40.
RunRecord small_run() {
  odl::Overlay overlay;
  overlay.scenario = "Test Scenario";
  overlay.site = "Test Site";
  overlay.measures.push_back(measure(odl::MeasureKind::pp, "Charlie", {Vec2(20, 30)}, 2.0));
  overlay.measures.push_back(measure(odl::MeasureKind::pp, "Secret", {Vec2(80, 30)}, 1.0, true));
  overlay.measures.push_back(measure(odl::MeasureKind::pl, "Phase1", {Vec2(60, 5), Vec2(60, 45)}));
  overlay.measures.push_back(
      measure(odl::MeasureKind::aa, "Home", {Vec2(2, 2), Vec2(8, 2), Vec2(8, 8), Vec2(2, 8)}));

  WorldState w;
  w.area_min_m = Vec2(0, 0);
  w.area_max_m = Vec2(100, 50);
  w.obstacles = {{Vec2(50, 25), 3.0}};
  w.objects = {object(1, 40, 25, 2.0, "orange"), object(2, 70, 25, 2.0, "Mauve-ish")};

  RunRecordConfig config;
  config.sample_every_ticks = 1;
  RunRecord record(config);
  record.set_mission_name("Test Mission");
  record.set_overlay(overlay);
  record.set_robot_name(0, "Alpha");
  record.set_robot_name(1, "Bravo");
  for (std::uint64_t tick = 0; tick <= 80; ++tick) {
    w.tick = tick;
    w.time_s = 0.5 * static_cast<double>(tick);
    const double x = 10.0 + static_cast<double>(tick);
    w.robots = {body(0, x, 10.0), body(1, x, 40.0)};
    if (tick == 0) record.start(w);
    else record.sample(w);
  }
  record.finish(w);
  return record;
}

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> pixels;  // 0x00RRGGBB
  Rgb at(double x_px, double y_px) const {
    const int x = static_cast<int>(std::floor(x_px));
    const int y = static_cast<int>(std::floor(y_px));
    const std::uint32_t p =
        pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
    return {static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8), static_cast<std::uint8_t>(p)};
  }
  Rgb at(const Vec2& p) const { return at(p.x(), p.y()); }
};

Image read_png(const fs::path& path) {
  cairo_surface_t* surface = cairo_image_surface_create_from_png(path.c_str());
  REQUIRE(cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS);
  Image image;
  image.width = cairo_image_surface_get_width(surface);
  image.height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  image.pixels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    std::memcpy(&image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width)],
                data + static_cast<std::ptrdiff_t>(y) * stride, static_cast<std::size_t>(image.width) * 4);
  cairo_surface_destroy(surface);
  return image;
}

bool near(const Rgb& got, const Rgb& want, int tolerance = 1) {
  return std::abs(got.r - want.r) <= tolerance && std::abs(got.g - want.g) <= tolerance &&
         std::abs(got.b - want.b) <= tolerance;
}

std::string describe(const Rgb& c) {
  std::ostringstream s;
  s << int(c.r) << "," << int(c.g) << "," << int(c.b);
  return s.str();
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RenderOptions small_options() {
  RenderOptions options;
  options.width_px = 800;
  return options;
}

}  // namespace

TEST_CASE("the view fits the mission area with its margin, one scale for both axes, world y up") {
  const RunRecord record = small_run();
  PictureFrame f;
  std::string error;
  REQUIRE(frame_picture(record, small_options(), &f, &error));
  // 100 x 50 m plus 4 m each side = 108 x 58 m; 800 px wide at 9 px text.
  CHECK(f.font_size_px == 9.0);
  CHECK(f.width_px == 800);
  CHECK(f.title_band_px == 23.0);      // round(2.6 x 9)
  CHECK(f.map_top_px == 23.0);
  CHECK(f.map_height_px == 430.0);     // round(800 x 58 / 108)
  CHECK(f.legend_top_px == 453.0);
  CHECK(f.height_px == 480);           // + round(2 x 5.4 + 16.2) for one legend row
  CHECK(f.scale_px_per_m == Approx(800.0 / 108.0));
  CHECK(f.view_width_m() == Approx(108.0));
  const Vec2 centre = f.to_pixel(Vec2(50, 25));
  CHECK(centre.x() == Approx(400.0));
  CHECK(centre.y() == Approx(23.0 + 215.0));
  CHECK(f.to_pixel(Vec2(50, 26)).y() < centre.y());  // North is up.
  CHECK(f.to_pixel(Vec2(-4, 25)).x() == Approx(0.0));
}

TEST_CASE("a very flat or very tall view is clamped between a quarter and twice the width") {
  WorldState w;
  w.area_max_m = Vec2(100, 1);
  RunRecord flat;
  flat.start(w);
  PictureFrame f;
  std::string error;
  REQUIRE(frame_picture(flat, small_options(), &f, &error));
  CHECK(f.map_height_px == 200.0);
  CHECK(f.scale_px_per_m == Approx(800.0 / 108.0));

  w.area_max_m = Vec2(1, 100);
  RunRecord tall;
  tall.start(w);
  REQUIRE(frame_picture(tall, small_options(), &f, &error));
  CHECK(f.map_height_px == 1600.0);
  CHECK(f.scale_px_per_m == Approx(1600.0 / 108.0));
  CHECK(f.to_pixel(Vec2(0.5, 50)).x() == Approx(400.0));  // Centred across.
}

TEST_CASE("without a mission area the view fits the overlay's MISSION-AREA, else everything drawn") {
  odl::Overlay overlay;
  overlay.mission_area = Vec2(21.0, 15.0);
  RunRecord from_overlay;
  from_overlay.set_overlay(overlay);
  PictureFrame f;
  std::string error;
  REQUIRE(frame_picture(from_overlay, small_options(), &f, &error));
  // 21 x 15 m plus 0.84 m each side; the map's height is a whole number of pixels, so
  // the view is a hair wider than that.
  CHECK(f.view_width_m() >= 21.0 * 1.08);
  CHECK(f.view_width_m() == Approx(21.0 * 1.08).epsilon(1e-3));
  CHECK(f.view_height_m() >= 15.0 + 2 * 0.84 - 1e-9);
  CHECK(f.to_pixel(Vec2(10.5, 7.5)).x() == Approx(400.0));

  RunRecord trails_only;
  WorldState w;
  w.robots = {body(0, 10, 10), body(1, 90, 40)};
  trails_only.record(w);
  REQUIRE(frame_picture(trails_only, small_options(), &f, &error));
  // 9.6 .. 90.4 m across (the robots' radius included), plus 4% of 80.8 m each side.
  CHECK(f.view_width_m() == Approx(80.8 * 1.08));
  CHECK(f.to_pixel(Vec2(50, 25)).x() == Approx(400.0));
  CHECK(f.to_pixel(Vec2(50, 25)).y() == Approx(f.map_top_px + f.map_height_px / 2.0));
}

TEST_CASE("a PNG of a run has trails in palette colours, dark obstacles, coloured objects, white background") {
  const fs::path dir = fresh_dir("png");
  const RunRecord record = small_run();
  const RenderOptions options = small_options();
  std::string error;
  const fs::path path = dir / "run.png";
  REQUIRE(render_png(record, options, path.string(), &error));
  CHECK(error.empty());
  PictureFrame f;
  REQUIRE(frame_picture(record, options, &f, &error));
  const Image image = read_png(path);
  CHECK(image.width == 800);
  CHECK(image.height == f.height_px);

  const Rgb alpha = image.at(f.to_pixel(Vec2(30, 10)));
  INFO("Alpha's trail pixel " << describe(alpha));
  CHECK(near(alpha, robot_colour(0)));
  const Rgb bravo = image.at(f.to_pixel(Vec2(30, 40)));
  INFO("Bravo's trail pixel " << describe(bravo));
  CHECK(near(bravo, robot_colour(1)));

  const Rgb obstacle = image.at(f.to_pixel(Vec2(50, 25)));
  INFO("obstacle centre " << describe(obstacle));
  CHECK(std::max({obstacle.r, obstacle.g, obstacle.b}) <= 60);
  CHECK(near(image.at(f.to_pixel(Vec2(40, 25))), Rgb{255, 165, 0}));  // orange
  CHECK(near(image.at(f.to_pixel(Vec2(70, 25))), Rgb{190, 190, 190}));  // unknown: grey

  // The start mark is hollow (white inside), the end mark filled in the robot's colour.
  CHECK(near(image.at(f.to_pixel(Vec2(10, 10))), Rgb{255, 255, 255}));
  const Vec2 end = f.to_pixel(Vec2(90, 10));
  CHECK(near(image.at(end.x() - 3.0, end.y()), robot_colour(0)));  // Behind the heading tick.

  const Rgb white{255, 255, 255};
  CHECK(image.at(0, 0) == white);
  CHECK(image.at(799, image.height - 1) == white);
  CHECK(image.at(2, f.map_top_px + 2) == white);                    // The map's margin.
  CHECK(image.at(797, f.map_top_px + f.map_height_px - 3) == white);
}

TEST_CASE("a PNG draws the overlay's HEIGHTMAP as shaded cells under it, the first row at the top") {
  const fs::path dir = fresh_dir("terrain");
  RunRecord record = small_run();
  odl::Overlay overlay = *record.overlay();
  odl::Heightmap h;
  h.size_m = Vec2(100, 50);
  h.size_z_m = 10;
  h.rows = 2;
  h.columns = 2;
  h.heights_m = {10, 0, 5, 0};  // Top left high, bottom left half way, the right side low.
  overlay.heightmap = h;
  record.set_overlay(overlay);
  const RenderOptions options = small_options();
  std::string error;
  const fs::path path = dir / "terrain.png";
  REQUIRE(render_png(record, options, path.string(), &error));
  PictureFrame f;
  REQUIRE(frame_picture(record, options, &f, &error));
  const Image image = read_png(path);
  CHECK(near(image.at(f.to_pixel(Vec2(5, 45))), colours::kTerrainHigh));
  CHECK(near(image.at(f.to_pixel(Vec2(95, 45))), colours::kTerrainLow));
  CHECK(near(image.at(f.to_pixel(Vec2(95, 2))), colours::kTerrainLow));
  const Rgb mid = image.at(f.to_pixel(Vec2(30, 20)));
  INFO("half way " << describe(mid));
  CHECK(near(mid, Rgb{194, 176, 147}));
}

TEST_CASE("an SVG of a run holds its labels, legend, title and scale as text, hidden labels left out") {
  const fs::path dir = fresh_dir("svg");
  RunRecord record = small_run();
  record.set_robot_name(1, "R&D <2>");
  std::string error;
  const fs::path path = dir / "run.svg";
  REQUIRE(render_svg(record, small_options(), path.string(), &error));
  const std::string svg = read_text(path);
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find(">Charlie</text>") != std::string::npos);
  CHECK(svg.find(">PL Phase1</text>") != std::string::npos);
  CHECK(svg.find(">AA Home</text>") != std::string::npos);
  CHECK(svg.find(">Alpha</text>") != std::string::npos);
  CHECK(svg.find(">R&amp;D &lt;2&gt;</text>") != std::string::npos);
  CHECK(svg.find(">Test Mission \u2014 Test Scenario</text>") != std::string::npos);
  CHECK(svg.find(">20 m</text>") != std::string::npos);  // 108 m wide view.
  CHECK(svg.find("Secret") == std::string::npos);
  // Shapes are drawn by cairo: the obstacle's fill is in the document.
  CHECK(svg.find("rgb(20%,20%,20%)") != std::string::npos);
  CHECK(svg.rfind("</svg>") > svg.rfind("</text>"));
}

TEST_CASE("a lost robot and collisions are named in the legend") {
  const fs::path dir = fresh_dir("legend");
  RunRecord record(RunRecordConfig{1, 8});
  WorldState w;
  w.area_max_m = Vec2(20, 20);
  RobotBody a = body(0, 2, 2);
  RobotBody b = body(1, 5, 5);
  w.robots = {a, b};
  record.start(w);
  w.tick = 1;
  a.alive = false;
  b.obstacle_collisions = 2;
  b.robot_collisions = 1;
  w.robots = {a, b};
  record.finish(w);
  std::string error;
  REQUIRE(render_svg(record, small_options(), (dir / "legend.svg").string(), &error));
  const std::string svg = read_text(dir / "legend.svg");
  CHECK(svg.find(">robot 0 (lost)</text>") != std::string::npos);
  CHECK(svg.find(">robot 1, 3 collisions</text>") != std::string::npos);
}

TEST_CASE("the legend names at most legend_max_robots robots and counts the rest") {
  const fs::path dir = fresh_dir("many");
  RunRecord record(RunRecordConfig{1, 4});
  WorldState w;
  w.area_max_m = Vec2(50, 50);
  for (int i = 0; i < 12; ++i) w.robots.push_back(body(i, 2.0 + 4.0 * i, 10.0));
  record.start(w);
  RenderOptions options = small_options();
  options.legend_max_robots = 5;
  std::string error;
  REQUIRE(render_svg(record, options, (dir / "many.svg").string(), &error));
  const std::string svg = read_text(dir / "many.svg");
  CHECK(svg.find(">robot 4</text>") != std::string::npos);
  CHECK(svg.find(">robot 5</text>") == std::string::npos);
  CHECK(svg.find(">+ 7 more</text>") != std::string::npos);
}

TEST_CASE("a file that cannot be written is reported as an error, not printed") {
  const RunRecord record = small_run();
  const std::string path = "/nonexistent-cohort-dir/run.png";
  std::string error;
  CHECK_FALSE(render_png(record, small_options(), path, &error));
  CHECK(error == "render_png: cannot open '/nonexistent-cohort-dir/run.png' for writing: No such file or directory");
  CHECK_FALSE(render_svg(record, small_options(), "/nonexistent-cohort-dir/run.svg", &error));
  CHECK(error == "render_svg: cannot open '/nonexistent-cohort-dir/run.svg' for writing: No such file or directory");
  const fs::path dir = fresh_dir("unwritable");
  CHECK_FALSE(render_png(record, small_options(), dir.string(), &error));
  CHECK(error == "render_png: cannot open '" + dir.string() + "' for writing: Is a directory");
}

TEST_CASE("invalid picture options are refused with the parameter and its value") {
  const RunRecord record = small_run();
  std::string error;
  RenderOptions options;
  CHECK(validate(options, &error));
  options.width_px = 199;
  CHECK_FALSE(render_png(record, options, "/tmp/never.png", &error));
  CHECK(error == "render.width_px = 199: must be in [200, 16384]");
  options.width_px = 200;
  CHECK(validate(options, &error));
  options.height_px = 199;
  CHECK_FALSE(validate(options, &error));
  CHECK(error == "render.height_px = 199: must be 0 (from the aspect) or in [200, 16384]");
  options = RenderOptions{};
  options.margin_fraction = 0.41;
  CHECK_FALSE(validate(options, &error));
  CHECK(error == "render.margin_fraction = 0.41: must be in [0, 0.4]");
  options = RenderOptions{};
  options.trail_width_px = 0.4;
  CHECK_FALSE(validate(options, &error));
  CHECK(error == "render.trail_width_px = 0.4: must be in [0.5, 20]");
  options = RenderOptions{};
  options.font_size_px = 3.0;
  CHECK_FALSE(validate(options, &error));
  CHECK(error == "render.font_size_px = 3: must be 0 (automatic) or in [4, 100]");

  // A fixed height too small for the bands: title round(2.6 x 60) = 156 px, legend
  // (one row: no robots) round(2 x 36 + 108) = 180 px, a map of at least 50 px.
  WorldState w;
  w.area_max_m = Vec2(10, 10);
  RunRecord empty;
  empty.start(w);
  options = small_options();
  options.font_size_px = 60.0;
  options.height_px = 385;
  PictureFrame f;
  CHECK_FALSE(frame_picture(empty, options, &f, &error));
  CHECK(error == "render.height_px = 385: must be at least 386 here (the title and legend take 336 px)");
  options.height_px = 386;
  CHECK(frame_picture(empty, options, &f, &error));
  CHECK(f.map_height_px == 50.0);
}

TEST_CASE("an overlay alone is drawn with its own obstacles, walls and objects") {
  const fs::path dir = fresh_dir("overlay_only");
  odl::Overlay overlay;
  overlay.mission_area = Vec2(20.0, 10.0);
  overlay.measures.push_back(measure(odl::MeasureKind::obstacle, "", {Vec2(5, 5)}, 1.0));
  odl::Measure tree = measure(odl::MeasureKind::object, "", {Vec2(15, 5)}, 1.0);
  tree.colour = "DarkSeaGreen";
  overlay.measures.push_back(tree);
  overlay.file = "worlds/World_A.ovl";
  overlay.site = "Mine Field A";
  RunRecord record;
  record.set_overlay(overlay);
  RenderOptions options = small_options();
  std::string error;
  REQUIRE(render_png(record, options, (dir / "overlay.png").string(), &error));
  REQUIRE(render_svg(record, options, (dir / "overlay.svg").string(), &error));
  // No mission and no scenario: the overlay's file names the picture; no robot count.
  const std::string svg = read_text(dir / "overlay.svg");
  CHECK(svg.find(">World_A.ovl</text>") != std::string::npos);
  CHECK(svg.find(">Mine Field A</text>") != std::string::npos);
  CHECK(svg.find("robot") == std::string::npos);
  PictureFrame f;
  REQUIRE(frame_picture(record, options, &f, &error));
  const Image image = read_png(dir / "overlay.png");
  CHECK(std::max({image.at(f.to_pixel(Vec2(5, 5))).r, image.at(f.to_pixel(Vec2(5, 5))).g}) <= 60);
  CHECK(near(image.at(f.to_pixel(Vec2(15, 5))), Rgb{143, 188, 143}));
}

namespace {

// A made-up run of four robots crossing an obstacle field in a wedge, with every
// kind of control measure around them, to look at.
RunRecord four_robot_run() {
  odl::Overlay overlay;
  overlay.scenario = "Wedge across the field";
  overlay.site = "Made-up range";
  overlay.mission_area = Vec2(100.0, 60.0);
  using K = odl::MeasureKind;
  overlay.measures.push_back(measure(K::aa, "Start", {Vec2(4, 22), Vec2(16, 22), Vec2(16, 38), Vec2(4, 38)}));
  overlay.measures.push_back(measure(K::ldlc, "Go", {Vec2(20, 8), Vec2(20, 52)}));
  overlay.measures.push_back(measure(K::pp, "Charlie", {Vec2(35, 30)}, 3.0));
  overlay.measures.push_back(measure(K::pp, "Waypoint", {Vec2(60, 34)}, 0.01, true));
  overlay.measures.push_back(measure(K::pl, "Amber", {Vec2(55, 6), Vec2(58, 30), Vec2(55, 54)}));
  overlay.measures.push_back(measure(K::axis, "Gamma", {Vec2(22, 14), Vec2(50, 12), Vec2(80, 18)}, 6.0));
  overlay.measures.push_back(measure(K::gap, "North", {Vec2(70, 44), Vec2(70, 50)}, 6.0));
  overlay.measures.push_back(measure(K::door, "Side", {Vec2(88, 50), Vec2(92, 50)}));
  overlay.measures.push_back(
      measure(K::obj, "Delta", {Vec2(84, 24), Vec2(96, 24), Vec2(96, 40), Vec2(84, 40)}));
  overlay.measures.push_back(measure(K::bp, "Hill", {Vec2(75, 8)}, 3.0));
  overlay.measures.push_back(measure(K::boundary, "Left", {Vec2(0, 56), Vec2(100, 56)}, std::nullopt, true));

  WorldState w;
  w.area_min_m = Vec2(0, 0);
  w.area_max_m = Vec2(100, 60);
  cohort::runtime::Rng rng(7);
  while (w.obstacles.size() < 28) {
    const Vec2 c(rng.uniform(25.0, 80.0), rng.uniform(10.0, 50.0));
    const double r = rng.uniform(0.6, 1.8);
    if ((c - Vec2(35, 30)).norm() < 5.0) continue;  // Keep Charlie clear.
    w.obstacles.push_back({c, r});
  }
  w.walls = {{Vec2(70, 50), Vec2(70, 58)}, {Vec2(70, 44), Vec2(70, 36)}, {Vec2(86, 50), Vec2(88, 50)},
             {Vec2(92, 50), Vec2(98, 50)}};
  w.objects = {object(1, 30, 46, 1.2, "DarkSeaGreen"), object(2, 44, 50, 1.0, "DarkSeaGreen"),
               object(3, 62, 12, 0.5, "Black"),        object(4, 90, 32, 0.5, "purple"),
               object(5, 12, 50, 0.6, "orange"),       object(6, 8, 8, 0.8, "green")};
  w.objects[5].container = true;

  // Move to places in a wedge at the goal while going round obstacles and avoiding
  // each other (the AuRA schemas, crudely).
  const std::array<Vec2, 4> offsets{Vec2(3, 0), Vec2(-1, 4), Vec2(-1, -4), Vec2(-5, 8)};
  const Vec2 goal(90, 32);
  for (int i = 0; i < 4; ++i) w.robots.push_back(body(i, 8.0 + offsets[i].x(), 30.0 + offsets[i].y()));
  RunRecordConfig config;
  config.sample_every_ticks = 5;
  RunRecord record(config);
  record.set_mission_name("Four-robot demo");
  record.set_overlay(overlay);
  const char* names[] = {"Ajax", "Brisk", "Comet", "Dart"};
  for (int i = 0; i < 4; ++i) record.set_robot_name(i, names[i]);
  const double dt = 0.1;
  for (std::uint64_t tick = 0; tick < 2400; ++tick) {
    w.tick = tick;
    w.time_s = dt * static_cast<double>(tick);
    if (tick == 0) record.start(w);
    else record.sample(w);
    bool all_there = true;
    for (int i = 0; i < 4; ++i) {
      RobotBody& r = w.robots[static_cast<std::size_t>(i)];
      // Each robot heads for its own place in the wedge around the goal.
      const Vec2 own_goal = goal + offsets[static_cast<std::size_t>(i)];
      if (!r.alive || (own_goal - r.pose.position_m).norm() < 0.5) continue;
      all_there = false;
      const Vec2 p = r.pose.position_m;
      Vec2 v = (own_goal - p).normalized();
      for (const CircleObstacle& o : w.obstacles) {
        const double d = (p - o.centre_m).norm();
        const double edge = o.radius_m + r.radius_m + 0.5;
        if (d < edge + 2.0) {
          // Away from the obstacle, and round it on the side of the goal (a swirl).
          const Vec2 away = (p - o.centre_m).normalized();
          const Vec2 round(-away.y(), away.x());
          const double side = cohort::runtime::cross(away, own_goal - p) > 0.0 ? 1.0 : -1.0;
          v += std::min(1.0, (edge + 2.0 - d) / 2.0) * (1.2 * away + 0.8 * side * round);
        }
      }
      for (const RobotBody& other : w.robots)
        if (other.id != r.id && (other.pose.position_m - p).norm() < 2.0)
          v += 2.0 * (p - other.pose.position_m).normalized();
      v += 0.1 * cohort::runtime::unit_vector(rng.uniform(0.0, 2.0 * cohort::runtime::kPi));
      v = cohort::runtime::clip_length(v * 1.5, 1.6);
      r.pose.position_m += v * dt;
      if (v.norm() > 1e-6) r.pose.heading_rad = std::atan2(v.y(), v.x());
      for (const CircleObstacle& o : w.obstacles)
        if ((r.pose.position_m - o.centre_m).norm() < o.radius_m + r.radius_m) ++r.obstacle_collisions;
    }
    if (tick == 450) w.robots[3].alive = false;  // Dart is lost halfway.
    if (all_there) break;
  }
  record.finish(w);
  return record;
}

}  // namespace

TEST_CASE("a four-robot run is drawn as PNG and SVG with every robot in the legend") {
  const fs::path dir = fs::temp_directory_path() / "cohort_sim_render_tests" / "four_robots";
  fs::create_directories(dir);
  const RunRecord record = four_robot_run();
  REQUIRE(record.robots().size() == 4);
  CHECK(record.robots()[0].trail.size() > 100);
  CHECK_FALSE(record.robots()[3].alive);
  std::string error;
  REQUIRE(render_png(record, RenderOptions{}, (dir / "four_robots.png").string(), &error));
  REQUIRE(render_svg(record, RenderOptions{}, (dir / "four_robots.svg").string(), &error));
  const Image image = read_png(dir / "four_robots.png");
  CHECK(image.width == 1200);
  PictureFrame f;
  REQUIRE(frame_picture(record, RenderOptions{}, &f, &error));
  CHECK(image.height == f.height_px);
  const std::string svg = read_text(dir / "four_robots.svg");
  for (const char* text : {">Ajax", ">Brisk", ">Comet", ">Dart (lost)", ">Charlie</text>", ">AXIS Gamma</text>",
                           ">LD/LC Go</text>", ">GAP North</text>", ">Side</text>", ">OBJ Delta</text>",
                           ">BP Hill</text>", ">PL Amber</text>"})
    CHECK(svg.find(text) != std::string::npos);
  CHECK(svg.find("Waypoint") == std::string::npos);
  CHECK(svg.find(">Left</text>") == std::string::npos);
}

TEST_CASE("a name that is not valid UTF-8 and a trail sample that is not finite still make a picture") {
  const fs::path dir = fresh_dir("robust");
  RunRecord record(RunRecordConfig{1, 8});
  record.set_robot_name(0, "bad\xff name\x01");
  WorldState w;
  w.area_max_m = Vec2(20, 20);
  w.robots = {body(0, 2, 2)};
  record.start(w);
  w.tick = 1;
  w.robots[0].pose.position_m = Vec2(std::nan(""), 3.0);
  record.record(w);
  w.tick = 2;
  w.robots[0].pose.position_m = Vec2(10, 2);
  record.finish(w);
  std::string error;
  REQUIRE(render_png(record, small_options(), (dir / "robust.png").string(), &error));
  REQUIRE(render_svg(record, small_options(), (dir / "robust.svg").string(), &error));
  CHECK(read_text(dir / "robust.svg").find(">bad? name?</text>") != std::string::npos);
  // The trail joins the finite samples: its middle has the robot's colour.
  PictureFrame f;
  REQUIRE(frame_picture(record, small_options(), &f, &error));
  CHECK(near(read_png(dir / "robust.png").at(f.to_pixel(Vec2(6, 2))), robot_colour(0)));
}

TEST_CASE("the run's marks are numbered diamonds on the trails with their time and words, in time order") {
  const fs::path dir = fresh_dir("marks");
  RunRecord record = small_run();
  record.add_mark({25.0, Vec2(60, 40), "joystick off"});
  record.add_mark({5.0, Vec2(20, 10), "joystick 0 1"});
  record.add_mark({7.0, Vec2(std::nan(""), 10), "dropped"});
  record.add_mark({25.0, Vec2(60, 40), "param k 1"});  // given together: one diamond
  REQUIRE(record.marks().size() == 3);
  CHECK(record.marks()[0].text == "joystick 0 1");  // by time, not by the order added
  const RenderOptions options = small_options();
  std::string error;
  REQUIRE(render_png(record, options, (dir / "marks.png").string(), &error));
  REQUIRE(render_svg(record, options, (dir / "marks.svg").string(), &error));
  PictureFrame f;
  REQUIRE(frame_picture(record, options, &f, &error));
  const Image image = read_png(dir / "marks.png");
  // The diamond's fill, beside its number.
  const Vec2 first = f.to_pixel(Vec2(20, 10));
  const Rgb fill = image.at(first.x() + 4.0, first.y());
  INFO("mark pixel " << describe(fill));
  CHECK(near(fill, Rgb{200, 60, 0}, 2));
  const std::string svg = read_text(dir / "marks.svg");
  CHECK(svg.find(">1: 5 s  joystick 0 1</text>") != std::string::npos);
  CHECK(svg.find(">2: 25 s  joystick off; param k 1</text>") != std::string::npos);
  CHECK(svg.find(">3</text>") == std::string::npos);
  CHECK(svg.find(">1</text>") != std::string::npos);
  CHECK(svg.find("dropped") == std::string::npos);
}

TEST_CASE("a mark outside the mission area widens the view to take it in") {
  RunRecord record = small_run();
  const RenderOptions options = small_options();
  PictureFrame plain, marked;
  std::string error;
  REQUIRE(frame_picture(record, options, &plain, &error));
  record.add_mark({10.0, Vec2(50, 120), "joystick 0 1"});
  REQUIRE(frame_picture(record, options, &marked, &error));
  const Vec2 p = marked.to_pixel(Vec2(50, 120));
  CHECK(p.y() > marked.map_top_px);
  CHECK(p.y() < marked.map_top_px + marked.map_height_px);
  CHECK(marked.scale_px_per_m < plain.scale_px_per_m);
}
