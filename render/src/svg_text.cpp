// SVG text elements for the picture's labels, legend, title and scale.

#include "svg_text.hpp"

#include <cstdio>

namespace cohort::render {
namespace {

std::string hex(const Rgb& c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
  return buffer;
}

std::string fixed(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

std::string svg_text_elements(const std::vector<TextItem>& items) {
  std::string out = "<g id=\"texts\" font-family=\"" + std::string(kFontFamily) + "\">\n";
  for (const TextItem& item : items) {
    out += "<text x=\"" + fixed(item.x_px) + "\" y=\"" + fixed(item.y_px) + "\" font-size=\"" +
           fixed(item.style.size_px) + "\" fill=\"" + hex(item.style.colour) + "\"";
    if (item.style.bold) out += " font-weight=\"bold\"";
    if (item.style.halo)
      out += " stroke=\"#ffffff\" stroke-width=\"" + fixed(halo_width_px(item.style.size_px)) +
             "\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
    out += " xml:space=\"preserve\">" + xml_escape(item.text) + "</text>\n";
  }
  out += "</g>\n";
  return out;
}

bool insert_before_svg_end(std::string* document, const std::string& elements) {
  const std::size_t end = document->rfind("</svg>");
  if (end == std::string::npos) return false;
  document->insert(end, elements);
  return true;
}

}  // namespace cohort::render
