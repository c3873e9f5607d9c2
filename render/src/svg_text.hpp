#pragma once
// A picture's texts as SVG <text> elements (cairo's SVG surface would turn them into
// glyph outlines, which nobody can search or select).

#include "text.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cohort::render {

/// `text` with &, <, >, " and ' written as XML entities.
std::string xml_escape(std::string_view text);

/// One <text> element per item, each on its own line, inside a <g> element.
std::string svg_text_elements(const std::vector<TextItem>& items);

/// Inserts `elements` before the closing </svg> of `document`; false when there is none.
bool insert_before_svg_end(std::string* document, const std::string& elements);

}  // namespace cohort::render
