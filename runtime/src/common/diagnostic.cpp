#include "cohort/runtime/diagnostic.hpp"

namespace cohort::runtime {

std::string render_diagnostic(const SourceLocation& where, std::string_view severity, std::string_view message,
                              std::string_view source) {
  std::string out;
  out.append(where.file).append(":").append(std::to_string(where.line)).append(":");
  out.append(std::to_string(where.column)).append(": ").append(severity).append(": ").append(message).append("\n");
  // Find the line.
  std::size_t start = 0;
  for (int l = 1; l < where.line && start != std::string_view::npos; ++l) {
    start = source.find('\n', start);
    if (start != std::string_view::npos) ++start;
  }
  if (start == std::string_view::npos || start > source.size()) return out;
  std::size_t end = source.find('\n', start);
  if (end == std::string_view::npos) end = source.size();
  std::string_view line = source.substr(start, end - start);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  out.append(line).append("\n");
  // Tabs are kept under the caret so it lines up in a terminal.
  for (int c = 1; c < where.column && static_cast<std::size_t>(c - 1) < line.size(); ++c)
    out.push_back(line[static_cast<std::size_t>(c - 1)] == '\t' ? '\t' : ' ');
  out.append("^\n");
  return out;
}

}  // namespace cohort::runtime
