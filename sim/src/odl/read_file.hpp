#pragma once
// Reads a whole file into a string, for load_overlay and check_overlay.

#include <string>

namespace cohort::sim::odl {

// The bytes of the file at `path` in `*text`. False with the reason in `*error`
// ("No such file or directory", "Is a directory", ...) when it cannot be read.
bool read_file(const std::string& path, std::string* text, std::string* error);

}  // namespace cohort::sim::odl
