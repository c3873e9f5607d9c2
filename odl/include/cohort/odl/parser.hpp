#pragma once
/// Reading ODL overlays: text (or a file) in, an `Overlay` and diagnostics out.
/// The language is described in docs/odl.md.

#include "cohort/odl/overlay.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace cohort::support {
class Diagnostics;
struct SourceLocation;
}

namespace cohort::odl {

/// Parses the ODL text `text`, read from `file` (the name used in diagnostics and kept
/// in `out->file`). Registers `text` with `diags` so that each diagnostic renders with
/// its line and caret, and reports every problem it finds there (it keeps going after
/// an error, resuming at the next line that starts a statement, and stops after
/// `kMaxErrors` errors). `*out` is reset first and then holds everything that could
/// be read, even when the result is false. Never throws on bad input.
/// Returns true when the text has no errors (warnings allowed).
/// Precondition: `out` is not null.
bool parse_overlay(std::string_view text, std::string_view file, Overlay* out, support::Diagnostics& diags);

/// Reads the file at `path` and parses it as `parse_overlay(text, path, out, diags)`,
/// then reads its HEIGHTMAP's file beside it (load_heightmap: a missing one is a warning).
/// A file that cannot be read is reported as an error at `path:1:1` whose message
/// names the path and the reason; the result is then false and `*out` is empty.
/// `*unreadable`, when given, tells that case apart from errors in the text (a tool
/// exits 2 for the one and 1 for the other).
bool load_overlay(const std::string& path, Overlay* out, support::Diagnostics& diags, bool* unreadable = nullptr);

/// After this many errors in one text the parser reports a note and stops.
inline constexpr int kMaxErrors = 20;

/// Parses control-measure statements (PP, SP, AA, ...) that stand inside another file,
/// as CMDL scripts hold them (drv's `SP StartPlace* 3.4 1.84`). `text` is the
/// statements' own text, which starts at `start` (line and column) of `start.file`;
/// every diagnostic points into that file, whose whole text the caller registers with
/// `diags` (this function registers nothing). The measures are open from the start:
/// no CONTROL MEASURES: line is needed (a header statement in `text` is reported as
/// coming after it). Appends each measure read to `*out`, in order. Reports at most
/// `max_errors` errors (>= 0), then a "too many errors" note, and stops; `*stopped`,
/// when given, tells whether it did. Never throws on bad input.
/// Returns true when `text` has no errors. Precondition: `out` is not null.
bool parse_measures(std::string_view text, const support::SourceLocation& start, int max_errors,
                    std::vector<Measure>* out, support::Diagnostics& diags, bool* stopped = nullptr);

}  // namespace cohort::odl
