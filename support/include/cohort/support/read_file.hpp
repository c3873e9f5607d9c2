#pragma once
/// Reads a whole file into a string: what the tools read their inputs with (overlays,
/// CNL and CDL files, personality files). Set-up code only, never the control loop.

#include <string>

namespace cohort::support {

/// The bytes of the file at `path` in `*text`. False with the reason in `*error`
/// ("No such file or directory", "Is a directory", ...) when it cannot be read.
bool read_file(const std::string& path, std::string* text, std::string* error);

}  // namespace cohort::support
