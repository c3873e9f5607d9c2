#include "corpus.hpp"

#include "cohort/render/robot_palette.hpp"
#include "cohort/render/x11_colour.hpp"

#include <catch2/catch.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace cohort::render;

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The colour word of every OBJECT statement in the corpus's overlays.
std::vector<std::string> corpus_object_colours(const std::filesystem::path& corpus) {
  std::vector<std::string> colours;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(corpus)) {
    if (!entry.is_regular_file() || lower(entry.path().extension().string()) != ".ovl") continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      const std::size_t comment = line.find("--");
      if (comment != std::string::npos) line.erase(comment);
      std::istringstream words(line);
      std::vector<std::string> tokens;
      for (std::string w; words >> w;) tokens.push_back(w);
      if (tokens.size() < 6 || lower(tokens[0]) != "object") continue;
      std::string colour = tokens.back();
      if (colour.size() >= 2 && colour.front() == '"' && colour.back() == '"')
        colour = colour.substr(1, colour.size() - 2);
      colours.push_back(colour);
    }
  }
  return colours;
}

}  // namespace

TEST_CASE("every object colour in the MissionLab corpus has an X11 value") {
  const auto corpus = cohort::test::corpus_or_skip();
  if (!corpus) return;
  const std::vector<std::string> colours = corpus_object_colours(*corpus);
  REQUIRE(colours.size() >= 150);  // 188 OBJECT statements across the usability demos.
  std::set<std::string> names;
  for (const std::string& colour : colours) {
    INFO(colour);
    CHECK(x11_colour(colour).has_value());
    names.insert(lower(colour));
  }
  CHECK(names == std::set<std::string>{"black", "brown", "darkseagreen", "green", "orange", "purple", "white"});
}

TEST_CASE("the corpus's colour names map to X11's values, not CSS's") {
  CHECK(x11_colour("DarkSeaGreen") == Rgb{143, 188, 143});
  CHECK(x11_colour("purple") == Rgb{160, 32, 240});
  CHECK(x11_colour("orange") == Rgb{255, 165, 0});
  CHECK(x11_colour("green") == Rgb{0, 255, 0});
  CHECK(x11_colour("Brown") == Rgb{165, 42, 42});
  CHECK(x11_colour("Black") == Rgb{0, 0, 0});
  CHECK(x11_colour("White") == Rgb{255, 255, 255});
  CHECK(x11_colour("grey") == Rgb{190, 190, 190});
  CHECK(x11_colour("maroon") == Rgb{176, 48, 96});
  CHECK(x11_colour("SteelBlue") == Rgb{70, 130, 180});
}

TEST_CASE("X11 names ignore case, spaces and underscores, and gray is grey") {
  CHECK(x11_colour("dark sea green") == Rgb{143, 188, 143});
  CHECK(x11_colour("DARKSEAGREEN") == Rgb{143, 188, 143});
  CHECK(x11_colour("dark_sea_green") == Rgb{143, 188, 143});
  CHECK(x11_colour("gray") == x11_colour("grey"));
  CHECK(x11_colour("DarkSlateGray") == Rgb{47, 79, 79});
  CHECK(x11_colour("light gray") == Rgb{211, 211, 211});
  CHECK(x11_colour("#1a2B3c") == Rgb{0x1a, 0x2b, 0x3c});
  CHECK_FALSE(x11_colour("#1a2B3").has_value());
  CHECK_FALSE(x11_colour("#1a2B3g").has_value());
}

TEST_CASE("an unknown object colour falls back to grey without being an error") {
  CHECK_FALSE(x11_colour("Chartreusey").has_value());
  CHECK_FALSE(x11_colour("").has_value());
  CHECK(object_colour("Chartreusey") == Rgb{190, 190, 190});
  CHECK(object_colour("") == Rgb{190, 190, 190});
  CHECK(object_colour("orange") == Rgb{255, 165, 0});
}

TEST_CASE("robot colours are fixed by index and distinct for the first 64 robots") {
  CHECK(robot_colour(0) == Rgb{31, 95, 191});
  CHECK(robot_colour(1) == Rgb{212, 55, 28});
  CHECK(robot_colour(9) == Rgb{255, 95, 162});
  std::set<std::tuple<int, int, int>> seen;
  for (std::size_t i = 0; i < 64; ++i) {
    const Rgb c = robot_colour(i);
    CHECK(c == robot_colour(i));
    seen.insert({c.r, c.g, c.b});
    // Never so pale it vanishes on white, never as dark as an obstacle.
    CHECK(c.r + c.g + c.b < 3 * 230);
    CHECK(std::max({c.r, c.g, c.b}) >= 90);
  }
  CHECK(seen.size() == 64);
}
