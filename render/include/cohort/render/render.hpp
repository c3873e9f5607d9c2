#pragma once
/// The picture of a run, drawn with cairo: the overlay's control measures with their
/// labels, walls and obstacles, objects in their colours, each robot's trail with its
/// start and end marks, a legend, a title and a scale bar. PNG or SVG.

#include "cohort/render/render_options.hpp"
#include "cohort/render/run_record.hpp"

#include <string>

namespace cohort::render {

/// Writes the picture of `record` as a PNG file at `path`. Returns false with `error`
/// set (invalid options, a file that cannot be written, a cairo failure); prints nothing.
bool render_png(const RunRecord& record, const RenderOptions& options, const std::string& path,
                std::string* error);

/// Writes the picture of `record` as an SVG file at `path`; every text (labels,
/// legend, title, scale) is an SVG <text> element, so it can be searched and
/// selected. Errors as `render_png`.
bool render_svg(const RunRecord& record, const RenderOptions& options, const std::string& path,
                std::string* error);

}  // namespace cohort::render
