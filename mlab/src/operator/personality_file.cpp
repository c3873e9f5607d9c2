#include "cohort/mlab/operator/personality_file.hpp"

#include "cohort/support/read_file.hpp"

#include <filesystem>
#include <system_error>

namespace cohort::mlab {

bool load_run_personality(const std::string& given_path, const std::string& script_path, std::string* path,
                          std::optional<runtime::Personality>* out, std::string* error, bool* unreadable) {
  out->reset();
  path->clear();
  if (unreadable != nullptr) *unreadable = false;
  std::string file = given_path;
  if (file.empty()) {
    const std::filesystem::path beside = std::filesystem::path(script_path).parent_path() / "personality_file";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(beside, ec)) return true;
    file = beside.string();
  }
  std::string text, reason;
  if (!support::read_file(file, &text, &reason)) {
    *error = "cannot read the personality file '" + file + "': " + reason;
    if (unreadable != nullptr) *unreadable = true;
    return false;
  }
  runtime::Personality personality;
  if (!runtime::parse_personality(text, file, &personality, error)) return false;
  *path = file;
  *out = std::move(personality);
  return true;
}

}  // namespace cohort::mlab
