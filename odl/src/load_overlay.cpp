#include "cohort/odl/diagnostic_kinds.hpp"
#include "cohort/odl/heightmap.hpp"
#include "cohort/odl/parser.hpp"
#include "cohort/support/diagnostic.hpp"
#include "cohort/support/read_file.hpp"

namespace cohort::odl {

bool load_overlay(const std::string& path, Overlay* out, support::Diagnostics& diags, bool* unreadable) {
  std::string text, reason;
  const bool read = support::read_file(path, &text, &reason);
  if (unreadable != nullptr) *unreadable = !read;
  if (!read) {
    *out = Overlay{};
    out->file = path;
    diags.report(kinds::cannot_read, {path, 1, 1}, "cannot read '" + path + "': " + reason);
    return false;
  }
  const bool ok = parse_overlay(text, path, out, diags);
  load_heightmap(out, folder_of(path), diags, support::read_file);
  return ok;
}

}  // namespace cohort::odl
