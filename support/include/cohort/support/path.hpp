#pragma once
/// Paths as the compilers resolve `use` and `import`: '/'-separated text, never
/// touching the disk.

#include <string>

namespace cohort::support {

/// The folder part of `path`, with its trailing '/' ("lib/aura.cnl" gives "lib/");
/// empty when `path` has no '/'.
std::string folder_of(const std::string& path);

/// `file` inside `folder` ("lib" and "aura.cnl" give "lib/aura.cnl"); `file` itself
/// when it is absolute or `folder` is empty.
std::string join_path(const std::string& folder, const std::string& file);

}  // namespace cohort::support
