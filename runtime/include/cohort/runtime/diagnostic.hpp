#pragma once
/// Source locations and GCC-style diagnostics for the runtime's small file formats
/// (the personality file): `file:line:col: error: message`, the line and a caret.

#include <string>
#include <string_view>

namespace cohort::runtime {

/// 1-based line and column in a named file.
struct SourceLocation {
  std::string_view file;
  int line = 1;
  int column = 1;
};

/// Renders one diagnostic: "file:line:col: error: message\n<source line>\n<caret>\n".
/// `source` is the whole text the location points into.
std::string render_diagnostic(const SourceLocation& where, std::string_view severity, std::string_view message,
                              std::string_view source);

}  // namespace cohort::runtime
