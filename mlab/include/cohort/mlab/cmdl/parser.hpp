#pragma once
/// Reading CMDL scripts: text (or a file) in, a `Script` and diagnostics out. The
/// language is described in docs/cmdl.md.

#include "cohort/mlab/cmdl/script.hpp"

#include <string>
#include <string_view>

namespace cohort::support {
class Diagnostics;
}

namespace cohort::mlab::cmdl {

/// Parses the CMDL text `text`, read from `file` (the name used in diagnostics and
/// kept in `out->file`). Registers `text` with `diags` so that each diagnostic renders
/// with its line and caret, and reports every problem of syntax it finds (it keeps
/// going after an error, resuming at the next statement, command or step, and stops
/// after `kMaxErrors` errors with a note). Control measures written in the script
/// (`SP StartPlace* 3.4 1.84`) are parsed with ODL's grammar (odl::parse_measures).
/// `*out` is reset first and then holds everything that could be read, even when the
/// result is false. Names are not checked here (make_plan does). Never throws on bad
/// input. Returns true when the text has no errors (warnings allowed).
/// Precondition: `out` is not null.
bool parse_script(std::string_view text, std::string_view file, Script* out, support::Diagnostics& diags);

/// Reads the file at `path` and parses it as `parse_script(text, path, out, diags)`.
/// A file that cannot be read is reported as an error at `path:1:1` whose message
/// names the path and the reason; the result is then false and `*out` is empty.
/// `*unreadable`, when given, tells that case apart from errors in the text.
bool load_script(const std::string& path, Script* out, support::Diagnostics& diags, bool* unreadable = nullptr);

/// After this many errors in one script the parser reports a note and stops.
inline constexpr int kMaxErrors = 20;

}  // namespace cohort::mlab::cmdl
