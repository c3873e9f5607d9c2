#include "cohort/support/diagnostic.hpp"

namespace cohort::support {

std::string render_diagnostic(const SourceLocation& where, std::string_view severity, std::string_view message,
                              std::string_view source) {
  std::string out;
  out.append(where.file).append(":").append(std::to_string(where.line)).append(":");
  out.append(std::to_string(where.column)).append(": ").append(severity).append(": ").append(message).append("\n");
  // No text (an unreadable or empty file): nothing to quote under the message.
  if (source.empty()) return out;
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

std::string_view to_string(Severity severity) {
  switch (severity) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "note";
  }
  return "error";
}

void Diagnostics::add_source(std::string_view file, std::string_view text) {
  sources_.insert_or_assign(std::string(file), std::make_shared<const std::string>(text));
}

void Diagnostics::add_source(std::string_view file, std::shared_ptr<const std::string> text) {
  sources_.insert_or_assign(std::string(file), std::move(text));
}

void Diagnostics::report(const DiagnosticKindId& kind, const SourceLocation& where, std::string message) {
  diagnostics_.push_back({kind, std::string(where.file), where.line, where.column, std::move(message)});
  if (kind.severity == Severity::error) ++errors_;
  if (kind.severity == Severity::warning) ++warnings_;
}

std::string Diagnostics::render(const Diagnostic& d) const {
  const auto source = sources_.find(d.file);
  return render_diagnostic({d.file, d.line, d.column}, to_string(d.severity()), d.message,
                           source == sources_.end() ? std::string_view() : std::string_view(*source->second));
}

std::string Diagnostics::render() const {
  std::string out;
  for (const auto& d : diagnostics_) out += render(d);
  return out;
}

}  // namespace cohort::support
