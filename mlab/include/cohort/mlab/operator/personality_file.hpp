#pragma once
/// The personality file of a run (report, section 3: the sliders' traits and the
/// parameters each moves), in MissionLab's format (runtime/params/personality.hpp).

#include "cohort/runtime/params/personality.hpp"

#include <optional>
#include <string>

namespace cohort::mlab {

/// The personality of a run: the file `given_path` when not "", else
/// `personality_file` in the folder of the mission script `script_path` when there
/// is one (MissionLab's console read that file), else none (`*path` "", true).
/// False when the file cannot be read (`*unreadable` set, when given, and the reason
/// in `error`) or parsed (the rendered diagnostic in `error`: file:line:col, the line
/// and a caret).
bool load_run_personality(const std::string& given_path, const std::string& script_path, std::string* path,
                          std::optional<runtime::Personality>* out, std::string* error, bool* unreadable = nullptr);

}  // namespace cohort::mlab
