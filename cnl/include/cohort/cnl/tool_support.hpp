#pragma once
/// What cnlc and cdlc share as tools: writing their output files, the Makefile rule a
/// depfile holds, and where an installed tool finds its library.

#include <string>
#include <string_view>
#include <vector>

namespace cohort::cnl {

/// Writes `text` to `path`; false with the reason in `*error`.
bool write_text_file(const std::string& path, const std::string& text, std::string* error);

/// "out1 out2: in1 in2\n", spaces and '#' escaped: what CMake's DEPFILE reads.
std::string make_rule(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

/// `<prefix>/share/cohort/<folder>` beside the running executable (`<prefix>/bin`)
/// when it holds `probe`, else `fallback` (the source tree's, compiled in).
std::string installed_library_dir(std::string_view folder, std::string_view probe, std::string fallback);

}  // namespace cohort::cnl
