#pragma once
/// The CNL parser: one file's text into the Program, with `file:line:col` diagnostics.
/// It keeps going after an error (to the next statement), so one run reports many.

#include "cohort/cnl/ast.hpp"
#include "cohort/support/diagnostic.hpp"

#include <string_view>

namespace cohort::cnl {

/// Parses `text`, the contents of program.files[file_index], appending what it
/// declares to `program`. The text must also be registered with
/// `diagnostics.add_source` by the caller to render carets.
void parse(std::string_view text, int file_index, Program& program, support::Diagnostics& diagnostics);

}  // namespace cohort::cnl
