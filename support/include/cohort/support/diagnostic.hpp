#pragma once
/// Source locations and GCC-style diagnostics for every Cohort language and file
/// format (personality files, ODL, CMDL, CNL, CDL): `file:line:col: error: message`,
/// then the source line and a caret. Library code reports into a `Diagnostics`
/// collector; only a tool's main prints.

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::support {

/// 1-based line and column in a named file.
struct SourceLocation {
  std::string_view file;
  int line = 1;
  int column = 1;
};

/// Renders one diagnostic: "file:line:col: error: message\n<source line>\n<caret>\n".
/// `source` is the whole text the location points into (empty: no source line).
std::string render_diagnostic(const SourceLocation& where, std::string_view severity, std::string_view message,
                              std::string_view source);

enum class Severity { error, warning, note };

/// Whether `text` is all of `pattern`, where `*` stands for any run of characters:
/// how a catalogue of diagnostic kinds recognises each message.
bool matches_pattern(std::string_view pattern, std::string_view text);

std::string_view to_string(Severity severity);

/// One reported problem. Owns its strings, so it outlives the parser that made it.
struct Diagnostic {
  Severity severity = Severity::error;
  std::string file;
  int line = 1;
  int column = 1;
  std::string message;
};

/// Collects diagnostics in the order they are reported, and the text of each source
/// file so that they can be rendered with their line and caret.
class Diagnostics {
 public:
  /// Registers the text of `file` for rendering (a copy is kept).
  void add_source(std::string_view file, std::string_view text);
  /// Registers shared text without copying it (a compiler that keeps its files).
  void add_source(std::string_view file, std::shared_ptr<const std::string> text);

  void report(Severity severity, const SourceLocation& where, std::string message);
  void error(const SourceLocation& where, std::string message) { report(Severity::error, where, std::move(message)); }
  void warning(const SourceLocation& where, std::string message) {
    report(Severity::warning, where, std::move(message));
  }
  void note(const SourceLocation& where, std::string message) { report(Severity::note, where, std::move(message)); }

  const std::vector<Diagnostic>& all() const { return diagnostics_; }
  std::size_t error_count() const { return errors_; }
  std::size_t warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }

  /// Every diagnostic rendered, in order, each with its line and caret.
  std::string render() const;
  /// One rendered diagnostic.
  std::string render(const Diagnostic& diagnostic) const;

 private:
  std::vector<Diagnostic> diagnostics_;
  std::map<std::string, std::shared_ptr<const std::string>, std::less<>> sources_;
  std::size_t errors_ = 0;
  std::size_t warnings_ = 0;
};

/// The one kind in a catalogue (`kinds`: entries with `severity` and `pattern`) that
/// `diagnostic` is of: the same severity and a pattern matching the whole message.
/// Null when no kind or several kinds match.
template <class Kind, class Kinds>
const Kind* unique_kind_of(const Kinds& kinds, const Diagnostic& diagnostic) {
  const Kind* found = nullptr;
  for (const Kind& k : kinds) {
    if (k.severity != diagnostic.severity || !matches_pattern(k.pattern, diagnostic.message)) continue;
    if (found != nullptr) return nullptr;
    found = &k;
  }
  return found;
}

}  // namespace cohort::support
