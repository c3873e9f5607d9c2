#pragma once
/// The CDL parser: one file's text into the Program, with `file:line:col`
/// diagnostics; it keeps going after an error, so one run reports many.

#include "cohort/cdl/ast.hpp"
#include "cohort/support/diagnostic.hpp"

#include <string_view>

namespace cohort::cdl {

/// Parses `text`, the contents of program.files[file_index], appending what it
/// declares to `program`. The caller registers the text with diagnostics.add_source.
void parse(std::string_view text, int file_index, Program& program, support::Diagnostics& diagnostics);

/// The type a name stands for (number, bool, point, label, command); unknown otherwise.
Type type_named(std::string_view name);

}  // namespace cohort::cdl
