#pragma once
/// Reading the terrain a HEIGHTMAP statement names: a plain grid of heights, one row a
/// line (docs/odl.md, "Heightmaps").

#include "cohort/odl/overlay.hpp"

#include <functional>
#include <string>
#include <string_view>

namespace cohort::support {
class Diagnostics;
}

namespace cohort::odl {

/// Reads a file's text: true and `*text`, or false and `*error` (the reason).
using ReadFileFn = std::function<bool(const std::string& path, std::string* text, std::string* error)>;

/// Parses the text of a .hm file into `out`'s rows, columns and heights (each number
/// times `out->scale`). False, with `*problem` saying where and what, when the text is
/// not a grid of at least 2 x 2 finite numbers with the same count on every row; `out`'s
/// grid is then left empty. Never throws on bad input. Precondition: `out` and `problem`
/// are not null.
bool parse_heightmap(std::string_view text, Heightmap* out, std::string* problem);

/// Reads the file of `overlay->heightmap`, when there is one, found relative to
/// `folder` (as written when absolute or when `folder` is empty), with `read`.
/// A file that is not there, or not a grid, is a warning at the HEIGHTMAP statement
/// naming the file (the terrain is then not drawn); the overlay is otherwise unchanged.
/// Precondition: `overlay` is not null and its text is registered with `diags`.
void load_heightmap(Overlay* overlay, const std::string& folder, support::Diagnostics& diags,
                    const ReadFileFn& read);

/// The folder of an overlay file's path ("" for a bare name), for load_heightmap.
std::string folder_of(const std::string& path);

}  // namespace cohort::odl
