// X11 colour names to RGB: the names MissionLab's overlays use (black, brown,
// DarkSeaGreen, green, orange, purple, white) and a common set around them, with the
// values of X11's rgb.txt.

#include "cohort/render/x11_colour.hpp"

#include <array>
#include <cstddef>
#include <string>

namespace cohort::render {
namespace {

struct NamedColour {
  std::string_view name;  // Lower case, no spaces, "grey" spelling.
  Rgb rgb;
};

constexpr std::array kColours{
    // The names in the MissionLab corpus.
    NamedColour{"black", {0, 0, 0}},
    NamedColour{"white", {255, 255, 255}},
    NamedColour{"brown", {165, 42, 42}},
    NamedColour{"darkseagreen", {143, 188, 143}},
    NamedColour{"green", {0, 255, 0}},
    NamedColour{"orange", {255, 165, 0}},
    NamedColour{"purple", {160, 32, 240}},
    // Primaries and greys.
    NamedColour{"red", {255, 0, 0}},
    NamedColour{"blue", {0, 0, 255}},
    NamedColour{"yellow", {255, 255, 0}},
    NamedColour{"cyan", {0, 255, 255}},
    NamedColour{"magenta", {255, 0, 255}},
    NamedColour{"grey", {190, 190, 190}},
    NamedColour{"darkgrey", {169, 169, 169}},
    NamedColour{"lightgrey", {211, 211, 211}},
    NamedColour{"dimgrey", {105, 105, 105}},
    NamedColour{"slategrey", {112, 128, 144}},
    NamedColour{"darkslategrey", {47, 79, 79}},
    // Greens.
    NamedColour{"darkgreen", {0, 100, 0}},
    NamedColour{"forestgreen", {34, 139, 34}},
    NamedColour{"seagreen", {46, 139, 87}},
    NamedColour{"mediumseagreen", {60, 179, 113}},
    NamedColour{"lightseagreen", {32, 178, 170}},
    NamedColour{"limegreen", {50, 205, 50}},
    NamedColour{"lightgreen", {144, 238, 144}},
    NamedColour{"palegreen", {152, 251, 152}},
    NamedColour{"springgreen", {0, 255, 127}},
    NamedColour{"lawngreen", {124, 252, 0}},
    NamedColour{"chartreuse", {127, 255, 0}},
    NamedColour{"olivedrab", {107, 142, 35}},
    NamedColour{"darkolivegreen", {85, 107, 47}},
    NamedColour{"yellowgreen", {154, 205, 50}},
    // Blues.
    NamedColour{"navy", {0, 0, 128}},
    NamedColour{"navyblue", {0, 0, 128}},
    NamedColour{"darkblue", {0, 0, 139}},
    NamedColour{"midnightblue", {25, 25, 112}},
    NamedColour{"royalblue", {65, 105, 225}},
    NamedColour{"steelblue", {70, 130, 180}},
    NamedColour{"dodgerblue", {30, 144, 255}},
    NamedColour{"deepskyblue", {0, 191, 255}},
    NamedColour{"skyblue", {135, 206, 235}},
    NamedColour{"lightblue", {173, 216, 230}},
    NamedColour{"cadetblue", {95, 158, 160}},
    NamedColour{"darkslateblue", {72, 61, 139}},
    NamedColour{"darkcyan", {0, 139, 139}},
    NamedColour{"turquoise", {64, 224, 208}},
    NamedColour{"aquamarine", {127, 255, 212}},
    // Reds, oranges, pinks.
    NamedColour{"darkred", {139, 0, 0}},
    NamedColour{"firebrick", {178, 34, 34}},
    NamedColour{"indianred", {205, 92, 92}},
    NamedColour{"maroon", {176, 48, 96}},
    NamedColour{"tomato", {255, 99, 71}},
    NamedColour{"orangered", {255, 69, 0}},
    NamedColour{"darkorange", {255, 140, 0}},
    NamedColour{"coral", {255, 127, 80}},
    NamedColour{"salmon", {250, 128, 114}},
    NamedColour{"darksalmon", {233, 150, 122}},
    NamedColour{"lightsalmon", {255, 160, 122}},
    NamedColour{"pink", {255, 192, 203}},
    NamedColour{"hotpink", {255, 105, 180}},
    NamedColour{"deeppink", {255, 20, 147}},
    // Purples.
    NamedColour{"violet", {238, 130, 238}},
    NamedColour{"darkviolet", {148, 0, 211}},
    NamedColour{"blueviolet", {138, 43, 226}},
    NamedColour{"mediumpurple", {147, 112, 219}},
    NamedColour{"orchid", {218, 112, 214}},
    NamedColour{"plum", {221, 160, 221}},
    NamedColour{"thistle", {216, 191, 216}},
    NamedColour{"lavender", {230, 230, 250}},
    NamedColour{"darkmagenta", {139, 0, 139}},
    // Browns and yellows.
    NamedColour{"saddlebrown", {139, 69, 19}},
    NamedColour{"sienna", {160, 82, 45}},
    NamedColour{"chocolate", {210, 105, 30}},
    NamedColour{"peru", {205, 133, 63}},
    NamedColour{"burlywood", {222, 184, 135}},
    NamedColour{"sandybrown", {244, 164, 96}},
    NamedColour{"rosybrown", {188, 143, 143}},
    NamedColour{"tan", {210, 180, 140}},
    NamedColour{"wheat", {245, 222, 179}},
    NamedColour{"beige", {245, 245, 220}},
    NamedColour{"khaki", {240, 230, 140}},
    NamedColour{"darkkhaki", {189, 183, 107}},
    NamedColour{"gold", {255, 215, 0}},
    NamedColour{"goldenrod", {218, 165, 32}},
    NamedColour{"lightyellow", {255, 255, 224}},
    NamedColour{"ivory", {255, 255, 240}},
    NamedColour{"peachpuff", {255, 218, 185}},
};

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::optional<Rgb> parse_hex(std::string_view text) {
  if (text.size() != 7 || text[0] != '#') return std::nullopt;
  std::array<std::uint8_t, 3> channel{};
  for (std::size_t i = 0; i < 3; ++i) {
    const int hi = hex_digit(text[1 + 2 * i]);
    const int lo = hex_digit(text[2 + 2 * i]);
    if (hi < 0 || lo < 0) return std::nullopt;
    channel[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return Rgb{channel[0], channel[1], channel[2]};
}

// Lower case, without spaces and underscores, "gray" spelt "grey".
std::string normalise(std::string_view name) {
  std::string out;
  out.reserve(name.size());
  for (const char c : name) {
    if (c == ' ' || c == '_' || c == '\t') continue;
    out.push_back((c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c);
  }
  for (std::size_t at = out.find("gray"); at != std::string::npos; at = out.find("gray", at + 4)) out[at + 2] = 'e';
  return out;
}

}  // namespace

std::optional<Rgb> x11_colour(std::string_view name) {
  if (!name.empty() && name.front() == '#') return parse_hex(name);
  const std::string key = normalise(name);
  for (const NamedColour& entry : kColours)
    if (entry.name == key) return entry.rgb;
  return std::nullopt;
}

Rgb object_colour(std::string_view name) {
  const std::optional<Rgb> known = x11_colour(name);
  return known ? *known : Rgb{190, 190, 190};
}

}  // namespace cohort::render
