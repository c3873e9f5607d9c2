#pragma once
/// Source locations and GCC-style diagnostics for every Cohort language and file
/// format (personality files, ODL, CMDL, CNL, CDL): `file:line:col: error: message`,
/// then the source line and a caret. Library code reports into a `Diagnostics`
/// collector; only a tool's main prints. Each diagnostic carries its kind, an entry of
/// its language's catalogue, so that tests and tools tell kinds apart by id and never
/// by their text.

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

std::string_view to_string(Severity severity);

/// Which kind of problem a diagnostic reports: the catalogue that lists the kind (one
/// per language or file format: "cnl", "cdl", "cmdl", "odl") and its place there, and
/// the severity every diagnostic of the kind has. Each catalogue defines one constant
/// per kind (cnl::kinds::cycle, odl::kinds::bad_number, ...) to report with.
struct DiagnosticKindId {
  std::string_view catalogue;  ///< Empty in a Diagnostic built by hand.
  int index = -1;              ///< The kind's place in its catalogue, from 0.
  Severity severity = Severity::error;

  friend constexpr bool operator==(const DiagnosticKindId&, const DiagnosticKindId&) = default;
};

/// One reported problem. Owns its strings, so it outlives the parser that made it.
struct Diagnostic {
  DiagnosticKindId kind;
  std::string file;
  int line = 1;
  int column = 1;
  std::string message;

  Severity severity() const { return kind.severity; }
};

/// Collects diagnostics in the order they are reported, and the text of each source
/// file so that they can be rendered with their line and caret.
class Diagnostics {
 public:
  /// Registers the text of `file` for rendering (a copy is kept).
  void add_source(std::string_view file, std::string_view text);
  /// Registers shared text without copying it (a compiler that keeps its files).
  void add_source(std::string_view file, std::shared_ptr<const std::string> text);

  /// Reports a diagnostic of `kind` (which gives its severity) at `where`.
  void report(const DiagnosticKindId& kind, const SourceLocation& where, std::string message);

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

}  // namespace cohort::support
